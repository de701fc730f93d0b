"""Paths in a scenario are relative to the scenario file, not to the working directory;
``--set`` overrides and array shorthands expand as documented; ``--set``, campaigns and
requirements follow one set of dotted-path rules (:mod:`cosim.engine.keypaths`)."""

from __future__ import annotations

import os
import shutil

import pytest
import yaml

from conftest import ROOT, fmu_file

from cosim.engine import keypaths
from cosim.verify import plan
from cosim.engine.build import build
from cosim.engine.errors import ScenarioError
from cosim.verify.requirements import parse_requirements
from cosim.engine.scenario import apply_override, load


def make_project(tmp_path):
    """scenarios/loop.yaml next to models/Arm.fmu and controllers/pd.py."""
    (tmp_path / "models").mkdir()
    (tmp_path / "controllers").mkdir()
    (tmp_path / "scenarios").mkdir()
    shutil.copy(fmu_file("TwoLinkArm"), tmp_path / "models" / "Arm.fmu")
    shutil.copy(ROOT / "tests" / "support" / "pd_for_tests.py", tmp_path / "controllers" / "pd.py")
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


# -- one set of dotted-path rules: --set, campaigns, requirements --------------------------------

def nested():
    return {"time": {"stop": 5.0}, "components": {"fault": {"parameters": {"eff": [0.7, 0.8]}}}}


def test_get_and_set_follow_keys_and_list_indexes():
    doc = nested()
    assert keypaths.get_path(doc, "components.fault.parameters.eff.1") == 0.8
    assert keypaths.get_path(doc, " time.stop ") == 5.0
    keypaths.set_path(doc, "components.fault.parameters.eff.0", 0.5)
    keypaths.set_path(doc, "components.arm.parameters.m1", 0.6)  # missing mappings are created
    assert doc["components"]["fault"]["parameters"]["eff"] == [0.5, 0.8]
    assert doc["components"]["arm"] == {"parameters": {"m1": 0.6}}


@pytest.mark.parametrize("path, message", [
    ("time..stop", "PATH has an empty key"),
    ("time.", "PATH has an empty key"),
    (".", "PATH has an empty key"),
    ("time.stop.x", "'stop' is not a mapping"),
    ("components.fault.parameters.eff.2", "'2' is not an index of the list"),
    ("components.fault.parameters.eff.x", "'x' is not an index of the list"),
    ("components.fault.parameters.eff.-1", "'-1' is not an index of the list"),
])
def test_bad_paths_are_refused_alike_by_get_set_and_override(path, message):
    for call in (lambda d: keypaths.get_path(d, path), lambda d: keypaths.set_path(d, path, 1.0)):
        doc = nested()
        with pytest.raises(keypaths.PathError) as info:
            call(doc)
        assert str(info.value) == message
        assert doc == nested()  # nothing half-set
    with pytest.raises(ScenarioError) as info:
        apply_override(nested(), f"{path}=1.0")
    assert str(info.value) == f"command line: --set {path}=1.0: {message}"


def test_get_names_the_missing_key_and_campaigns_use_the_same_helpers():
    with pytest.raises(keypaths.PathError, match="no 'm9' there"):
        keypaths.get_path(nested(), "components.fault.parameters.m9")
    with pytest.raises(keypaths.PathError, match="PATH has an empty key"):
        keypaths.get_path(nested(), " ")
    assert plan.get_path is keypaths.get_path and plan.set_path is keypaths.set_path


def test_settling_event_uses_the_same_rules():
    [req] = parse_requirements([{"name": "s", "kind": "settling", "signal": "x", "band": 0.1,
                                 "max_time": 1.0, "event": "components.fault.parameters.eff.1"}])
    assert req.bind(nested()).event == 0.8
    [missing] = parse_requirements([{"name": "s", "kind": "settling", "signal": "x", "band": 0.1,
                                     "max_time": 1.0, "event": "components.fault.parameters.tOnset"}])
    with pytest.raises(ScenarioError, match="requirements.s.event: components.fault.parameters.tOnset: "
                                            "no 'tOnset' there"):
        missing.bind(nested())
    with pytest.raises(ScenarioError, match="PATH has an empty key"):
        parse_requirements([{"name": "s", "kind": "settling", "signal": "x", "band": 0.1,
                             "max_time": 1.0, "event": "components..tOnset", "event_default": 8.0}])
