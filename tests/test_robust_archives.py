"""Archives that inflate too much, and extraction leftovers: real `cosim` processes.

The cap is lowered with ``COSIM_MAX_INFLATED`` so that a 100 MB resource stands in for the
1.5 GiB zip bomb (the same check, quicker): the run is refused in one line before anything is
extracted, and runs once the cap is raised. An SSP whose ``SystemStructure.ssd`` inflates
beyond the cap is refused the same way. An extraction folder left by a process that no longer
runs is removed by the next run; one of a running process is left alone.
"""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, fmu_file
from support.robust_helpers import cosim, environment, one_line

CHAIN = ROOT / "scenarios" / "chain_fmu.yaml"
CAP = 50_000_000


def scenario_with(tmp_path: Path, fault: Path) -> Path:
    scenario = yaml.safe_load(CHAIN.read_text())
    for name in ("drive", "arm"):
        scenario["components"][name]["fmu"] = str(fmu_file(Path(scenario["components"][name]["fmu"]).stem))
    scenario["components"]["fault"]["fmu"] = str(fault)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scenario))
    return path


def bomb(tmp_path: Path) -> Path:
    """ActuatorFault.fmu with a 100 MB resource of zeros (about 100 kB compressed)."""
    path = tmp_path / "ActuatorFault.fmu"
    with zipfile.ZipFile(fmu_file("ActuatorFault")) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            dst.writestr(item, src.read(item))
        with dst.open("resources/zeros.bin", "w") as stream:
            for _ in range(100):
                stream.write(bytes(1_000_000))
    assert path.stat().st_size < 2_000_000
    return path


def test_an_fmu_inflating_beyond_the_cap_is_refused_before_extraction(tmp_path):
    path = scenario_with(tmp_path, bomb(tmp_path))
    tmp = tmp_path / "tmp"
    env = {**environment(tmp), "COSIM_MAX_INFLATED": str(CAP)}
    done = cosim("run", path, "--out", tmp_path / "out", "--set", "time.stop=0.05", env=env)
    assert done.returncode == 2
    assert "inflates to 0.0932 GiB, more than the 0.0466 GiB allowed" in one_line(done.stderr)
    assert sorted(p.name for p in tmp.iterdir()) == []   # nothing extracted
    raised = {**env, "COSIM_MAX_INFLATED": str(4 * CAP)}
    done = cosim("run", path, "--out", tmp_path / "out", "--set", "time.stop=0.05", env=raised)
    assert done.returncode == 0, done.stderr


def test_an_ssd_inflating_beyond_the_cap_is_refused(tmp_path):
    archive = tmp_path / "big.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as ssp:
        with ssp.open("SystemStructure.ssd", "w") as stream:
            stream.write(b"<?xml version='1.0'?>\n")
            for _ in range(60):
                stream.write(b" " * 1_000_000)
    env = {**environment(tmp_path / "tmp"), "COSIM_MAX_INFLATED": str(CAP)}
    done = cosim("validate", archive, env=env)
    assert done.returncode == 2
    assert "SystemStructure.ssd inflates to" in one_line(done.stderr)


def test_extraction_folders_of_dead_processes_are_removed_on_the_next_start(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True).stdout.strip()
    left = tmp / f"cosim-fmu-{dead}-ActuatorFault-abc123"
    (left / "resources").mkdir(parents=True)
    (left / "resources" / "big.bin").write_bytes(bytes(1000))
    alive = tmp / f"cosim-fmu-{os.getpid()}-ActuatorFault-def456"
    alive.mkdir()
    done = cosim("run", CHAIN, "--out", tmp_path / "out", "--set", "time.stop=0.05", env=environment(tmp))
    assert done.returncode == 0, done.stderr
    assert not left.exists() and alive.exists()
