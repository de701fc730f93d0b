"""The wheel carries everything: built once (``pip wheel .``), installed into a new virtual
environment outside the checkout, and used from an empty folder. Its FMUs are the files the
Makefile builds, its kernel is manylinux (auditwheel), and the metrics it prints are those of
the same scenario run from the checkout."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "fmus" / "dist"

pytestmark = pytest.mark.slow


@pytest.fixture(scope="session")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                           "--no-build-isolation", "--wheel-dir", str(out), str(ROOT)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    [path] = out.glob("aftc_cosim-*.whl")
    return path


@pytest.fixture(scope="session")
def venv(wheel, tmp_path_factory) -> Path:
    """A new virtual environment with the wheel installed; its dependencies are this
    environment's (a path line in a .pth file: the checkout's editable install stays out)."""
    env = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env)], check=True)
    python = env / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
                    "--no-deps", str(wheel)], check=True, capture_output=True)
    site = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                               check=True, capture_output=True, text=True).stdout.strip())
    (site / "zz_dependencies.pth").write_text(sysconfig.get_path("purelib") + "\n")
    return env


def cosim(venv: Path, *args, cwd: Path) -> subprocess.CompletedProcess:
    """The installed ``cosim`` command, run in ``cwd`` with nothing of the checkout on the path."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run([str(venv / "bin" / "cosim"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True)


def metrics(stdout: str) -> dict[str, str]:
    """The ``  Ep    = 0.0107592`` lines of ``cosim run``."""
    pairs = (line.split("=") for line in stdout.splitlines() if line.startswith("  ") and "=" in line)
    return {name.strip(): value.strip() for name, value in pairs}


@pytest.fixture(scope="session")
def checkout_metrics(tmp_path_factory) -> dict[str, str]:
    out = tmp_path_factory.mktemp("checkout") / "section5"
    code = ("import sys; from cosim.cli import main; sys.exit(main(['run', 'scenarios/section5.yaml', "
            f"'--out', {str(out)!r}, '--no-progress']))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return metrics(done.stdout)


def test_the_wheel_carries_the_kernel_the_plugins_every_fmu_and_scenario(wheel):
    archive = zipfile.ZipFile(wheel)
    names = archive.namelist()
    assert any(n.startswith("cosim/engine/_kernel") and n.endswith(".so") for n in names)
    points = archive.read(next(n for n in names if n.endswith("entry_points.txt"))).decode()
    assert "reference57 = cosim.aftc.references:Reference57" in points
    assert "metrics = cosim.aftc.indexes:SECTION" in points
    built = sorted(p.relative_to(DIST).as_posix() for p in DIST.rglob("*.fmu"))
    shipped = sorted(n.removeprefix("cosim/data/fmus/") for n in names if n.endswith(".fmu"))
    assert shipped == built and "fmi3/TwoLinkArm.fmu" in built and "exported/TwoLinkArm.fmu" in built
    for name in built:
        assert archive.read(f"cosim/data/fmus/{name}") == (DIST / name).read_bytes(), name
    scenarios = sorted(p.relative_to(ROOT / "scenarios").as_posix()
                       for p in (ROOT / "scenarios").rglob("*.yaml"))
    assert sorted(n.removeprefix("cosim/data/scenarios/") for n in names
                  if n.startswith("cosim/data/scenarios/")) == scenarios
    text = archive.read("cosim/data/scenarios/section5.yaml").decode()
    assert "fmu: TwoLinkArm\n" in text and ".fmu" not in text.split("components:")[1]


def test_auditwheel_finds_the_wheel_manylinux2014(wheel):
    done = subprocess.run([sys.executable, "-m", "auditwheel", "show", str(wheel)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert '"manylinux_2_17_x86_64"' in " ".join(done.stdout.split())


def test_cosim_examples_lists_the_shipped_scenarios(venv, tmp_path):
    done = cosim(venv, "examples", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    listed = [line.split()[0] for line in done.stdout.splitlines() if line and line[0] != " "][:-1]
    expected = sorted(p.relative_to(ROOT / "scenarios").with_suffix("").as_posix()
                      for p in (ROOT / "scenarios").rglob("*.yaml"))
    assert listed == expected


def test_cosim_run_by_name_prints_the_checkouts_metrics(venv, tmp_path, checkout_metrics):
    done = cosim(venv, "run", "section5", "--no-progress", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert metrics(done.stdout) == checkout_metrics and set(checkout_metrics) == {"Ep", "Ev", "Etau"}
    summary = (tmp_path / "results" / "section5" / "summary.json").read_text()
    assert str(venv) in summary and str(ROOT) not in summary  # the installed FMUs ran


@pytest.mark.parametrize("args, built", [(["TwoLinkArm"], "TwoLinkArm.fmu"),
                                         (["TwoLinkArm", "--fmi", "3"], "fmi3/TwoLinkArm.fmu"),
                                         (["exported/HarmonicDrive"], "exported/HarmonicDrive.fmu")])
def test_cosim_fmu_prints_the_installed_fmu(venv, tmp_path, args, built):
    done = cosim(venv, "fmu", *args, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    path = Path(done.stdout.strip())
    assert path.is_relative_to(venv) and path.read_bytes() == (DIST / built).read_bytes()


def test_cosim_fmu_refuses_an_unknown_name(venv, tmp_path):
    done = cosim(venv, "fmu", "NoSuchArm", cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.startswith("error: no FMU named 'NoSuchArm'")
    assert "Traceback" not in done.stderr


def test_a_copied_scenario_runs_from_its_folder(venv, tmp_path, checkout_metrics):
    copy = tmp_path / "mine"
    done = cosim(venv, "examples", "--copy", "section5", str(copy), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (copy / "section5.yaml").read_text().count("fmu: ") == 3
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    done = cosim(venv, "run", str(copy / "section5.yaml"), "--out", "out", "--no-progress", cwd=elsewhere)
    assert done.returncode == 0, done.stderr
    assert metrics(done.stdout) == checkout_metrics
    again = cosim(venv, "examples", "--copy", "section5", str(copy), cwd=tmp_path)
    assert again.returncode == 2 and "exists (nothing written)" in again.stderr
