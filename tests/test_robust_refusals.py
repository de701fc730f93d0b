"""Refusals and limits seen by a user, with real `cosim` processes on the real FMUs.

- the memory guard counts the recorded columns only (``record.variables``), as the loop keeps;
- a requirement name that is not a plain name and a clipped normal with low > high are
  refused in one line;
- an FMU whose instantiation token is not its binary's is refused (exit 2) by ``run`` as by
  ``validate``;
- a folder whose lock is kept by a child of a process that has exited names the live holder.
"""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import yaml
from fmpy import read_model_description

from conftest import ROOT, fmu_file
from support.robust_helpers import cosim, environment, one_line

pytestmark = pytest.mark.slow

CHAIN = ROOT / "scenarios" / "chain_fmu.yaml"


def test_the_memory_guard_counts_the_recorded_columns(tmp_path):
    outputs = sum(sum(v.causality == "output" for v in read_model_description(str(fmu_file(n))).modelVariables)
                  for n in ("ActuatorFault", "HarmonicDrive", "TwoLinkArm"))
    rows = 50_000 * 1000 + 2
    refused = cosim("validate", CHAIN, "--set", "time.stop=50000")
    assert refused.returncode == 2
    assert (f"{rows:.3g} samples of {outputs} signals need {8 * rows * outputs / 2**30:.3g} GiB"
            in one_line(refused.stderr))
    kept = cosim("validate", CHAIN, "--set", "time.stop=50000", "--set", 'record.variables=["arm.q[1]"]')
    assert kept.returncode == 0, kept.stderr   # 1 column of 5e7 samples: 0.37 GiB


def test_a_requirement_name_must_be_a_plain_name(tmp_path):
    scenario = yaml.safe_load(CHAIN.read_text())
    for name in ("fault", "drive", "arm"):
        scenario["components"][name]["fmu"] = str(fmu_file(Path(scenario["components"][name]["fmu"]).stem))
    scenario["requirements"] = [{"name": "x/../../evil", "kind": "bound", "signal": "arm.q[1]", "max": 9}]
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scenario))
    done = cosim("verify", path, "--out", tmp_path / "out")
    assert done.returncode == 2
    assert "'x/../../evil' must be a plain name" in one_line(done.stderr)
    assert not (tmp_path / "out").exists()


def test_a_normal_distribution_with_low_above_high_is_refused(tmp_path):
    (tmp_path / "c.yaml").write_text(yaml.safe_dump({
        "name": "c", "base": str(CHAIN), "runs": 3,
        "monte_carlo": {"components.arm.parameters.m1": {"distribution": "normal", "mean": 0.5, "std": 0.1,
                                                         "low": 0.7, "high": 0.3}}}))
    done = cosim("sweep", tmp_path / "c.yaml", "--out", tmp_path / "out", "--workers", 1)
    assert done.returncode == 2
    assert "high (0.3) is below low (0.7)" in one_line(done.stderr)


def test_an_instantiation_token_mismatch_is_refused_by_run_as_by_validate(tmp_path):
    source = fmu_file("ActuatorFault")
    wrong = tmp_path / "ActuatorFault.fmu"
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(wrong, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                guid = read_model_description(str(source)).guid
                data = data.replace(guid.encode(), b"{00000000-0000-0000-0000-000000000000}")
            dst.writestr(item, data)
    scenario = yaml.safe_load(CHAIN.read_text())
    for name in ("drive", "arm"):
        scenario["components"][name]["fmu"] = str(fmu_file(Path(scenario["components"][name]["fmu"]).stem))
    scenario["components"]["fault"]["fmu"] = str(wrong)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scenario))
    env = environment(tmp_path / "tmp")
    validated = cosim("validate", path, env=env)
    ran = cosim("run", path, "--out", tmp_path / "out", "--set", "time.stop=0.05", env=env)
    assert validated.returncode == ran.returncode == 2, (validated.stderr, ran.stderr)
    assert "components.fault" in one_line(validated.stderr) and "components.fault" in one_line(ran.stderr)
    assert not (tmp_path / "out" / "summary.json").exists()


FORKER = """
import os, sys, time
from cosim.engine.outfolder import claim_folder
claim_folder(sys.argv[1])
child = os.fork()
if child == 0:   # a child forked by the user's code keeps the lock's descriptor
    quiet = os.open(os.devnull, os.O_RDWR)
    os.dup2(quiet, 1)
    os.dup2(quiet, 2)
    time.sleep(60)
    os._exit(0)
print(os.getpid(), child, flush=True)
os._exit(0)
"""


def test_a_lock_kept_by_a_child_of_a_dead_holder_names_the_live_one(tmp_path):
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-c", FORKER, str(out)], capture_output=True, text=True, timeout=60)
    parent, child = map(int, done.stdout.split())
    try:
        refused = cosim("run", CHAIN, "--out", out, "--set", "time.stop=0.05")
        assert refused.returncode == 2
        line = one_line(refused.stderr)
        assert f"is in use by pid {child}, which inherited the lock of pid {parent} " in line
        assert "a process no longer running" in line
    finally:
        os.kill(child, 9)


def test_a_set_path_with_a_superscript_digit_is_one_line(tmp_path):
    done = cosim("validate", CHAIN, "--set", "connections.²=x")
    assert done.returncode == 2
    assert "'²' is not an index of the list" in one_line(done.stderr)


@pytest.mark.parametrize("size", ["grid", "runs"])
def test_a_campaign_too_large_to_plan_is_refused_at_once(tmp_path, size):
    campaign = {"name": "big", "base": str(CHAIN)}
    if size == "grid":   # 10 paths x 10 values: 1e10 grid points
        campaign["grid"] = {f"components.arm.parameters.p{i}": list(range(10)) for i in range(10)}
    else:
        campaign["runs"] = 100_000_000
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(campaign))
    done = cosim("sweep", tmp_path / "c.yaml", "--out", tmp_path / "out", "--workers", 1, timeout=60)
    assert done.returncode == 2
    assert "at most 1,000,000 are planned at once" in one_line(done.stderr)
    assert not (tmp_path / "out").exists()


def test_a_scenario_file_that_never_ends_is_refused(tmp_path):
    done = cosim("validate", "/dev/zero", timeout=60)
    assert done.returncode == 2
    assert "larger than 16 MiB" in one_line(done.stderr)


@pytest.mark.parametrize("planted", ["file", "link"])
def test_an_ssp_cache_that_is_not_a_private_folder_is_one_line(tmp_path, planted):
    archive = tmp_path / "chain.ssp"
    assert cosim("export-ssp", CHAIN, "--out", archive).returncode == 0
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    cache = tmp / f"cosim-ssp-{os.getuid()}"
    if planted == "file":
        cache.write_text("x")
    else:
        cache.symlink_to(tmp_path)
    done = cosim("run", archive, "--out", tmp_path / "out", "--set", "time.stop=0.05", env=environment(tmp))
    assert done.returncode == 2
    assert "is not a private folder of this user" in one_line(done.stderr)


def rewritten_fmu(tmp_path: Path, change) -> Path:
    """ActuatorFault.fmu with its modelDescription.xml passed through ``change``."""
    source, path = fmu_file("ActuatorFault"), tmp_path / "ActuatorFault.fmu"
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            dst.writestr(item, change(data) if item.filename == "modelDescription.xml" else data)
    return path


def test_an_fmu_schema_error_is_one_line(tmp_path):
    fmu = rewritten_fmu(tmp_path, lambda xml: xml.replace(b"<fmiModelDescription", b"<fmiModelDescription bogus=\"1\"", 1))
    done = cosim("info", fmu)
    assert done.returncode == 2
    line = one_line(done.stderr)
    assert "Failed to validate modelDescription.xml: " in line and "bogus" in line, line


def test_a_hundred_kilobyte_name_is_not_echoed_whole(tmp_path):
    scenario = yaml.safe_load(CHAIN.read_text())
    for name in ("fault", "drive", "arm"):
        scenario["components"][name]["fmu"] = str(fmu_file(Path(scenario["components"][name]["fmu"]).stem))
    scenario["connections"] = [f"{'n' * 100_000}.y -> arm.tau[1]"]
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scenario))
    done = cosim("validate", path)
    assert done.returncode == 2
    line = one_line(done.stderr)
    assert len(line) < 2000 and "characters)" in line, line[:300]


def test_an_ssp_component_without_a_name_is_one_useful_line(tmp_path):
    archive, broken = tmp_path / "chain.ssp", tmp_path / "broken.ssp"
    assert cosim("export-ssp", CHAIN, "--out", archive).returncode == 0
    with zipfile.ZipFile(archive) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                data = data.replace(b'name="fault"', b"", 1)
            dst.writestr(item, data)
    done = cosim("validate", broken, env=environment(tmp_path / "tmp"))
    assert done.returncode == 2
    assert "ssd:Component: has no name (the attribute name is required)" in one_line(done.stderr)
