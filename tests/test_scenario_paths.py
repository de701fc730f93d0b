"""Paths in a scenario are relative to the scenario file, not to the working directory;
``--set`` overrides and array shorthands expand as documented."""

from __future__ import annotations

import os
import shutil

import yaml

from conftest import ROOT, fmu_file

from cosim.build import build
from cosim.scenario import load


def make_project(tmp_path):
    """scenarios/loop.yaml next to models/Arm.fmu and controllers/pd.py."""
    (tmp_path / "models").mkdir()
    (tmp_path / "controllers").mkdir()
    (tmp_path / "scenarios").mkdir()
    shutil.copy(fmu_file("TwoLinkArm"), tmp_path / "models" / "Arm.fmu")
    shutil.copy(ROOT / "tests" / "pd_for_tests.py", tmp_path / "controllers" / "pd.py")
    doc = {
        "name": "relative",
        "time": {"stop": 0.05, "step": 0.001},
        "components": {
            "ref": {"source": "reference57"},
            "ctl": {"python": "../controllers/pd.py:SimplePD"},
            "arm": {"fmu": "../models/Arm.fmu", "start": {"q": [1.0, 1.0]}},
        },
        "connections": ["ref.qRef -> ctl.qRef", "ref.dqRef -> ctl.dqRef", "ref.ddqRef -> ctl.ddqRef",
                        "arm.q -> ctl.q", "arm.dq -> ctl.dq", "ctl.tau -> arm.tau"],
    }
    path = tmp_path / "scenarios" / "loop.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_relative_paths_resolve_from_the_scenario_folder(tmp_path, monkeypatch):
    path = make_project(tmp_path)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    built = build(load(os.path.relpath(path)), os.path.relpath(path))
    assert built.fmus["arm"].path == (tmp_path / "models" / "Arm.fmu").resolve()
    result = built.master.run()
    assert result.error is None
    assert result.column("arm.q[1]")[0] == 1.0


def test_array_shorthand_expands_element_by_element(tmp_path):
    path = make_project(tmp_path)
    master = build(load(path), path).master
    assert master.links[("ctl", "q[2]")] == ("arm", "q[2]")
    assert master.links[("arm", "tau[1]")] == ("ctl", "tau[1]")
    assert len(master.links) == 12


def test_override_changes_the_scenario_before_validation(tmp_path):
    path = make_project(tmp_path)
    scenario = load(path, ["time.stop=0.02", "components.arm.start.q=[0.5, 0.25]",
                           "algorithm=jacobi"])
    assert scenario.time.stop == 0.02
    assert scenario.algorithm == "jacobi"
    result = build(scenario, path).master.run()
    assert result.time[-1] == 0.02
    assert (result.column("arm.q[1]")[0], result.column("arm.q[2]")[0]) == (0.5, 0.25)
