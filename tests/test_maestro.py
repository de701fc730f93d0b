"""Maestro 2 (INTO-CPS, Java) runs what ``cosim export-maestro`` writes, as it is.

``tools/fetch_maestro.sh`` fetches Maestro 2.3.0 once from Maven Central (through mvn) into
~/.cache/aftc-cosim/maestro-2.3.0. For ``scenarios/chain_fmu.yaml`` in each initialization and
the five ``scenarios/section5_fmu/*.yaml``, ``cosim export-maestro SCENARIO --out DIR`` writes
the MaBL specification and its FMUs; ``java -jar maestro.jar interpret spec.mabl`` runs it in
DIR, and every recorded output at every step of its ``outputs.csv`` must agree with ``cosim run
--set algorithm=jacobi --set initialization=...`` to 1e-9 (measured: bit for bit). Maestro is an
independent FMI 2.0 runtime (its own JNI FMU loader, interpreter and CSV writer).
"""

from __future__ import annotations

import csv
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from support.java import JAVA

pytestmark = pytest.mark.fmu_tools

AGREEMENT = 1e-9
COSIM = ROOT / ".venv" / "bin" / "cosim"
SECTION5_STOP = 9.0
"""The Section 5 runs' stop time, s: 1 s after the fault (58) sets in at 8 s, the arm on (57)."""


@pytest.fixture(scope="module")
def maestro() -> Path:
    """The Maestro jar (fetched once into the cache)."""
    if shutil.which("java") is None:
        pytest.skip("java not found: Maestro 2 is a Java program (Debian: default-jre-headless)")
    done = subprocess.run(["bash", ROOT / "tools" / "fetch_maestro.sh"], capture_output=True,
                          text=True, timeout=1200)
    assert done.returncode == 0, done.stderr
    return Path(done.stdout.strip())


def run_in_maestro(jar: Path, scenario: Path, out: Path, *settings) -> tuple[list[str], np.ndarray]:
    """``cosim export-maestro`` then Maestro's interpreter: the header and rows of outputs.csv."""
    sets = [a for s in settings for a in ("--set", s)]
    done = subprocess.run([COSIM, "export-maestro", scenario, "--out", out, *sets],
                          capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    run = subprocess.run([*JAVA, "-jar", jar, "interpret", "spec.mabl", "-output", "results"],
                         capture_output=True, text=True, cwd=out, timeout=1200)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    with open(out / "results" / "outputs.csv") as handle:
        rows = list(csv.reader(handle))
    return rows[0], np.array(rows[1:], dtype=float)


def ours(scenario: Path, *settings):
    """Our master's recording, stepped as Maestro's specification is (jacobi)."""
    from cosim.engine.build import build
    from cosim.engine.scenario import load
    recording = build(load(scenario, ["algorithm=jacobi", *settings]), scenario).master.run()
    assert recording.error is None, recording.error
    return recording


def compare(header, theirs, recording) -> float:
    """The largest difference over every recorded output and sample (times equal)."""
    assert header == ["time", *recording.names]
    assert theirs.shape == (len(recording.time), len(header))
    assert np.array_equal(theirs[:, 0], recording.time)
    return float(np.abs(theirs[:, 1:] - recording.data).max())


@pytest.mark.parametrize("initialization", ["start", "propagate", "zero"])
def test_maestro_runs_the_chain(maestro, tmp_path, initialization):
    """The open-loop chain in each initialization: Maestro = cosim, to 1e-9, every output."""
    scenario = ROOT / "scenarios" / "chain_fmu.yaml"
    setting = f"initialization={initialization}"
    header, theirs = run_in_maestro(maestro, scenario, tmp_path / "chain", setting)
    recording = ours(scenario, setting)
    difference = compare(header, theirs, recording)
    print(f"chain, {initialization}: |Maestro - cosim| = {difference:.1e}")
    assert np.ptp(recording.column("arm.q[1]")) > 0.5, "the arm should swing"
    assert difference <= AGREEMENT


@pytest.mark.parametrize("law, initialization", [
    ("pd", "start"), ("aftc_ism", "start"), ("rftc_ism", "start"), ("anftsmc", "start"),
    ("fibc", "start"), ("fibc", "propagate")])
def test_maestro_runs_the_section5_loop(maestro, tmp_path, law, initialization):
    """The all-FMU Section 5 loop: Maestro = cosim, to 1e-9, every output, for SECTION5_STOP s,
    through the fault's onset (FIBC also with the passes in initialization mode, which its
    controller sees)."""
    scenario = ROOT / "scenarios" / "section5_fmu" / f"{law}.yaml"
    settings = (f"initialization={initialization}", f"time.stop={SECTION5_STOP}")
    header, theirs = run_in_maestro(maestro, scenario, tmp_path / law, *settings)
    recording = ours(scenario, *settings)
    difference = compare(header, theirs, recording)
    print(f"section 5 {law}, {initialization}: |Maestro - cosim| = {difference:.1e}")
    assert abs(recording.column("arm.q[1]")[-1] - 1.25) < 0.05, "the arm should track (57)"
    assert difference <= AGREEMENT


def test_a_python_component_is_refused_in_one_line(tmp_path):
    """Maestro runs FMUs only: a scenario with a Python source is a user error (exit 2)."""
    done = subprocess.run([COSIM, "export-maestro", ROOT / "scenarios" / "section5.yaml",
                           "--out", tmp_path / "x"], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 2
    assert "not an FMU: Maestro runs FMUs only" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_a_folder_with_other_files_is_left_alone(tmp_path):
    """--out naming a folder with files of the user's and no spec.mabl: exit 2, nothing lost;
    an earlier export there is replaced."""
    chain = ROOT / "scenarios" / "chain_fmu.yaml"
    (tmp_path / "notes.txt").write_text("mine")
    done = subprocess.run([COSIM, "export-maestro", chain, "--out", tmp_path], capture_output=True,
                          text=True, cwd=ROOT)
    assert done.returncode == 2 and "no spec.mabl" in done.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]
    for _ in range(2):
        again = subprocess.run([COSIM, "export-maestro", chain, "--out", tmp_path / "m"],
                               capture_output=True, text=True, cwd=ROOT)
        assert again.returncode == 0, again.stderr
    assert sorted(p.name for p in (tmp_path / "m").iterdir()) == ["resources", "spec.mabl"]
