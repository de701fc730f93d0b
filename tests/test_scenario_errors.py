"""A wrong scenario is refused before anything runs: exit code 2 and one line
``file: field.path: what is wrong`` on stderr, no traceback. One case per test."""

from __future__ import annotations

import copy
import zipfile

import pytest
import yaml

from conftest import ROOT, fmu_file
from support.pd_for_tests import write_scenario

from cosim import cli

TEST_COMPONENTS = ROOT / "tests" / "support" / "pd_for_tests.py"


def base():
    """A valid scenario: reference, PD controller, arm FMU."""
    return {
        "name": "base",
        "time": {"start": 0.0, "stop": 0.01, "step": 0.001},
        "components": {
            "ref": {"source": "reference57"},
            "ctl": {"python": f"{TEST_COMPONENTS}:SimplePD", "parameters": {"kp": 100.0}},
            "arm": {"fmu": str(fmu_file("TwoLinkArm")), "parameters": {"disturbance": True},
                    "start": {"q": [1.0, 1.0]}},
        },
        "connections": ["ref.qRef -> ctl.qRef", "ref.dqRef -> ctl.dqRef",
                        "ref.ddqRef -> ctl.ddqRef", "arm.q -> ctl.q", "arm.dq -> ctl.dq",
                        "ctl.tau -> arm.tau"],
        "metrics": {"e": "ctl.e", "window": [0.0, 0.01]},
    }


def edit(path, value):
    """A change to the base scenario: set the dotted ``path`` (None deletes it)."""
    def apply(doc):
        keys = path.split(".")
        node = doc
        for key in keys[:-1]:
            node = node[int(key)] if isinstance(node, list) else node[key]
        last = int(keys[-1]) if isinstance(node, list) else keys[-1]
        if value is None:
            del node[last]
        else:
            node[last] = value
        return doc
    return apply


CASES = {
    "unknown top-level field": (edit("colour", "red"), "colour", "unknown field"),
    "unknown component field": (edit("components.arm.fmux", "x.fmu"), "components.arm.fmux", "unknown field"),
    "wrong type": (edit("time.stop", "soon"), "time.stop", "valid number"),
    "missing field": (edit("time.step", None), "time.step", "Field required"),
    "missing FMU": (edit("components.arm.fmu", "nowhere/Arm.fmu"), "components.arm.fmu", "no such file"),
    "two kinds in one component": (edit("components.ref.python", "cosim.engine.sources:Step"),
                                   "components.ref", "exactly one of fmu, python, source"),
    "unknown source": (edit("components.ref.source", "reference99"), "components.ref.source", "reference57"),
    "entry point not importable": (edit("components.ctl.python", "no_such_module:PD"),
                                   "components.ctl.python", "cannot import no_such_module"),
    "entry point without class": (edit("components.ctl.python", "cosim.engine.sources:Nothing"),
                                  "components.ctl.python", "no StepFunction subclass 'Nothing'"),
    "unknown Python parameter": (edit("components.ctl.parameters.kq", 5.0),
                                 "components.ctl.parameters.kq", "unknown parameter of SimplePD"),
    "Python parameter refused by the class": (edit("components.ctl.parameters.kp", "high"),
                                              "components.ctl.parameters", "SimplePD:"),
    "parameter refused by a project controller, named": (
        lambda doc: doc["components"]["ctl"].update(
            python="cosim.aftc.controllers.pd:ComputedTorquePd", parameters={"q_e": -1.0}) or doc,
        "components.ctl.parameters.q_e", "ComputedTorquePd"),
    "unknown FMU variable": (edit("components.arm.parameters.mass", 1.0),
                             "components.arm.parameters.mass", "has no variable 'mass'"),
    "FMU parameter out of its domain": (edit("components.arm.parameters.m1", -1.0),
                                        "components.arm.parameters.m1", "refused by the FMU: "),
    "Boolean given as a number": (edit("components.arm.parameters.disturbance", 1),
                                  "components.arm.parameters.disturbance", "is Boolean"),
    "start value of a parameter": (edit("components.arm.start.m1", 1.0),
                                   "components.arm.start.m1", "not a start value"),
    "array of the wrong length": (edit("components.arm.start.q", [1.0, 2.0, 3.0]),
                                  "components.arm.start.q", "has 2 elements"),
    "connection to a missing variable": (edit("connections.3", "arm.qq -> ctl.q"),
                                         "connections[3]", "arm has no output 'qq'"),
    "connection to a missing component": (edit("connections.5", "ctl.tau -> robot.tau"),
                                          "connections[5]", "no component 'robot'"),
    "connection syntax": (edit("connections.5", "ctl.tau => arm.tau"), "connections[5]",
                          "is not of the form 'a.out -> b.in'"),
    "unit mismatch": (edit("connections.3", "arm.dq -> ctl.q"), "connections[3]",
                      "unit mismatch: arm.dq[1] is in rad/s, ctl.q[1] in rad"),
    "input connected twice": (lambda doc: doc["connections"].append("arm.q -> ctl.q") or doc,
                              "connections[6]",
                              "ctl.q[1] is already connected to arm.q[1]"),
    "Python input not connected": (edit("connections.0", None), "components.ctl",
                                   "input(s) not connected: qRef[1], qRef[2]"),
    "array sizes differ": (edit("connections.5", "ctl.e -> arm.d[1]"), "connections[5]",
                           "ctl.e has 2 elements, arm.d[1] has 1"),
    "stop before start": (edit("time.start", 1.0), "time", "stop (0.01) must be after start (1.0)"),
    "span not a multiple of the step": (edit("time.stop", 0.0105), "time.stop", "not a multiple"),
    "period not a multiple of the step": (edit("components.ctl.period", 0.0015),
                                          "components.ctl.period", "not a multiple of the base step"),
    "record interval not a multiple": (edit("record", {"interval": 0.0025}), "record.interval",
                                       "not a multiple"),
    "recording a missing variable": (edit("record", {"variables": ["arm.qq"]}),
                                     "record.variables[0]", "arm has no output 'qq'"),
    "metrics window reversed": (edit("metrics.window", [3.0, 1.0]), "metrics",
                                "window end (1.0) must be after its start (3.0)"),
    "metrics of a missing signal": (edit("metrics.e", "ctl.S"), "metrics.e", "ctl has no output 'S'"),
    "negative step": (edit("time.step", -0.001), "time.step", "greater than 0"),
    "absurdly many steps": (edit("time.step", 1e-300), "time.step", "steps from 0 to 0.01 s, more than"),
    "samples that do not fit in memory": (
        lambda doc: doc["time"].update(stop=5e3, step=1e-4) or doc, "record.interval", "GiB"),
    "FMU variable set twice": (
        lambda doc: doc["components"]["arm"]["start"].update({"q[2]": 0.5}) or doc,
        "components.arm.start.q[2]", "'q[2]' is already set by components.arm.start.q"),
}


def validate(tmp_path, capsys, text):
    path = write_scenario(tmp_path, text)
    code = cli.main(["validate", str(path)])
    captured = capsys.readouterr()
    return code, path, captured.err.strip().splitlines(), captured.out


def test_base_scenario_is_valid(tmp_path, capsys):
    code, _, err, out = validate(tmp_path, capsys, yaml.safe_dump(base()))
    assert (code, err) == (0, [])
    assert "ok" in out


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_scenario_error(tmp_path, capsys, case):
    change, field, fragment = CASES[case]
    doc = change(copy.deepcopy(base()))
    code, path, err, _ = validate(tmp_path, capsys, yaml.safe_dump(doc))
    assert code == 2
    assert len(err) == 1, err
    assert err[0].startswith(f"error: {path}: {field}: "), err[0]
    assert fragment in err[0]


def test_invalid_yaml_names_the_line(tmp_path, capsys):
    code, path, err, _ = validate(tmp_path, capsys, "name: x\ntime: {stop: 1\ncomponents: {}\n")
    assert code == 2 and len(err) == 1
    assert err[0].startswith(f"error: {path}: line ") and "not valid YAML" in err[0]


def test_yaml_1_1_exponent_pitfall_is_explained(tmp_path, capsys):
    """YAML 1.1 reads 1.0e6 as a string: the message says how to write it."""
    doc = base()
    doc["components"]["arm"]["parameters"]["m1"] = "1.0e6"
    code, path, err, _ = validate(tmp_path, capsys, yaml.safe_dump(doc))
    assert code == 2 and "write 1.0e+6" in err[0]


def test_missing_scenario_file(tmp_path, capsys):
    code = cli.main(["validate", str(tmp_path / "absent.yaml")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "cannot read" in err[0]


@pytest.mark.parametrize("assignment, fragment", [("time.stop", "expected PATH=VALUE"),
                                                  ("time.stop.x=3", "is not a mapping"),
                                                  ("time.stop=[", "VALUE is not valid YAML")])
def test_bad_override_is_a_command_line_error(tmp_path, capsys, assignment, fragment):
    path = write_scenario(tmp_path, yaml.safe_dump(base()))
    code = cli.main(["validate", str(path), "--set", assignment])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert err[0].startswith("error: command line: --set ") and fragment in err[0]


def test_override_is_validated_like_the_file(tmp_path, capsys):
    """--set components.arm.parameters.m1=-2 is refused by the FMU, named by field."""
    path = write_scenario(tmp_path, yaml.safe_dump(base()))
    code = cli.main(["validate", str(path), "--set", "components.arm.parameters.m1=-2"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[0].startswith(f"error: {path}: components.arm.parameters.m1: refused")


def test_fmu_without_a_binary_for_this_platform(tmp_path, capsys):
    """An FMU that carries only its sources is refused with what to do, not an fmpy error."""
    source = zipfile.ZipFile(fmu_file("TwoLinkArm"))
    stripped = tmp_path / "Arm.fmu"
    with zipfile.ZipFile(stripped, "w") as out:
        for item in source.namelist():
            if not item.startswith("binaries/"):
                out.writestr(item, source.read(item))
    doc = base()
    doc["components"]["arm"]["fmu"] = str(stripped)
    code, path, err, _ = validate(tmp_path, capsys, yaml.safe_dump(doc))
    assert code == 2 and len(err) == 1
    assert err[0].startswith(f"error: {path}: components.arm.fmu: ")
    assert "no binary for this platform (binaries/linux64/TwoLinkArm.so)" in err[0]


def test_scenario_file_that_is_not_text(tmp_path, capsys):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"\xff\xfe\x00bad")
    code = cli.main(["validate", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == [f"error: {path}: cannot read: not UTF-8 text (byte 0)"]


def test_output_folder_that_is_a_file(tmp_path, capsys):
    """`--out` naming a file is refused before the run, not after it."""
    path = write_scenario(tmp_path, yaml.safe_dump(base()))
    taken = tmp_path / "taken"
    taken.write_text("")
    code = cli.main(["run", str(path), "--out", str(taken)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert err[0].startswith("error: command line: --out: cannot create the folder")
