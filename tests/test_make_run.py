"""``make run`` builds the FMUs scenarios/section5.yaml runs, and no other: the Makefile's list
(read from the scenario's text) against the files the engine opens for the scenario when
``COSIM_FMU_PATH`` names the folder ``make run`` builds them into."""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

from cosim.engine.run import prepare

ROOT = Path(__file__).resolve().parents[1]


def make_variable(name: str, target: str) -> list[str]:
    """A variable of the Makefile as make expands it for ``target`` (nothing is built)."""
    done = subprocess.run(["make", "-s", "-p", "-n", "-q", target], cwd=ROOT, capture_output=True, text=True)
    [line] = [line for line in done.stdout.splitlines() if line.startswith(f"{name} :=")]
    return line.split(":=", 1)[1].split()


def test_make_run_builds_exactly_the_fmus_the_scenario_opens(tmp_path, monkeypatch):
    fmus = make_variable("RUN_FMUS", "run")
    [folder] = make_variable("RUN_DIR", "run")
    for fmu in fmus:  # the archives' contents do not matter here, only which files are opened
        (tmp_path / Path(fmu).relative_to(folder)).write_bytes((ROOT / "fmus" / "dist" / Path(fmu).name).read_bytes())
    monkeypatch.setenv("COSIM_FMU_PATH", str(tmp_path))
    built = prepare(ROOT / "scenarios" / "section5.yaml")
    opened = sorted(str(c.path.relative_to(tmp_path)) for c in built.fmus.values())
    assert sorted(str(Path(f).relative_to(folder)) for f in fmus) == opened and len(opened) == 3


def test_the_first_runs_fmu_is_the_full_archive_without_the_other_platforms():
    """The archive ``make run`` builds for this machine holds the same model description and the
    same binary for this machine as the archive ``make fmus`` builds, and no other binary."""
    [fmu] = [f for f in make_variable("RUN_FMUS", "run") if f.endswith("/TwoLinkArm.fmu")]
    done = subprocess.run(["make", "--no-print-directory", "-o", ".venv/.installed", "-o", ".venv/.installed-dev",
                           fmu], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(ROOT / fmu) as host, zipfile.ZipFile(ROOT / "fmus" / "dist" / "TwoLinkArm.fmu") as full:
        binaries = [n for n in host.namelist() if n.startswith("binaries/") and not n.endswith("/")]
        assert binaries == ["binaries/linux64/TwoLinkArm.so"]
        for name in binaries + ["modelDescription.xml"]:
            assert host.read(name) == full.read(name), name
