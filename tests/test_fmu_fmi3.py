"""The FMI 3.0 twins in fmus/dist/fmi3/: the same model.c through fmus/common/fmi3_glue.c.

- `fmpy validate` finds no problem; the archive holds x86_64-linux (and, when the cross
  compiler was present, x86_64-windows) binaries and sources/buildDescription.xml, which
  validates against the FMI 3.0 schema that fmpy ships.
- The variables are the FMI 2.0 twin's: same names, units, starts and bounds; Float64 value
  references are the Real ones, Booleans moved above them, plus the independent variable time.
- fmpy's FMI 3.0 simulation equals the FMI 2.0 twin's to 1e-12 on the arm, drive and fault
  cases, Co-Simulation and Model Exchange.
- fmi3GetFMUState/SetFMUState and serialization repeat a step bit for bit.
- The binary exports the FMI 3.0 functions only.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import DIST, MODELS
from support.fmu_helpers import model_description

AGREEMENT = 1e-12
FMI3_HEADERS = Path(fmpy.__file__).parent / "c-code"
SCHEMA = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3BuildDescription.xsd"

CASES = {
    "TwoLinkArm": ({"tau[1]": 20.0, "tau[2]": 5.0, "disturbance": True},
                   ["q[1]", "q[2]", "dq[1]", "dq[2]", "ddq[1]", "Ekin", "dGen[1]"]),
    "HarmonicDrive": ({"Tlag[2]": 0.05, "tauRef[1]": 60.0, "tauRef[2]": 5.0, "dq[1]": 0.3,
                       "fc[1]": 0.5, "fv[2]": 0.1},
                      ["tau[1]", "tau[2]", "tauMotor[1]", "tauMotor[2]", "saturated[1]"]),
    "ActuatorFault": ({"tOnset[1]": 0.5, "tOnset[2]": 0.7, "tauIn[1]": 10.0, "tauIn[2]": -4.0,
                       "stuck[2]": True},
                      ["tauOut[1]", "tauOut[2]", "gamma[1]", "gamma[2]"]),
}


def fmu3(name: str) -> Path:
    path = DIST / "fmi3" / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus`")
    return path


@pytest.mark.parametrize("name", MODELS)
def test_fmpy_validate_finds_no_problem(name):
    problems = validate_fmu(str(fmu3(name)))
    assert problems == [], f"{name}: " + "; ".join(problems)


@pytest.mark.parametrize("name", MODELS)
def test_archive_holds_binaries_and_a_valid_build_description(name):
    with zipfile.ZipFile(fmu3(name)) as archive:
        names = set(archive.namelist())
        build = archive.read("sources/buildDescription.xml")
    assert f"binaries/x86_64-linux/{name}.so" in names
    if f"binaries/win64/{name}.dll" in zipfile.ZipFile(DIST / f"{name}.fmu").namelist():
        assert f"binaries/x86_64-windows/{name}.dll" in names
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    document = etree.fromstring(build)
    assert schema.validate(document), schema.error_log
    sources = {e.get("name") for e in document.iter("SourceFile")}
    assert {f"sources/{s}" for s in sources} <= names


@pytest.mark.parametrize("name", MODELS)
def test_variables_are_the_fmi2_twins(name):
    md2, md3 = model_description(name), read_model_description(str(fmu3(name)))
    assert md3.fmiVersion == "3.0" and md3.guid == md2.guid
    v3 = {v.name: v for v in md3.modelVariables}
    assert [v.name for v in md3.modelVariables if v.causality != "independent"] == \
           [v.name for v in md2.modelVariables]
    assert [(v.name, v.type) for v in md3.modelVariables if v.causality == "independent"] == [("time", "Float64")]
    for v in md2.modelVariables:
        w = v3[v.name]
        assert (w.causality, w.variability, w.start, w.min, w.max, w.description) == (
            v.causality, v.variability, v.start, v.min, v.max, v.description), v.name
        if v.type == "Real":  # the unit comes with the declared type (fmus/generate.py: type_definitions_3)
            assert (w.type, w.valueReference, w.declaredType.unit) == ("Float64", v.valueReference, v.unit), v.name
            assert w.declaredType.displayUnit == (v.displayUnit or None), v.name
        else:
            assert w.type == "Boolean", v.name
    assert len({v.valueReference for v in md3.modelVariables}) == len(md3.modelVariables)


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_fmpy_fmi3_simulation_equals_the_fmi2_twin(name, kind):
    start, outputs = CASES[name]
    common = dict(fmi_type=kind, start_values=start, output=outputs, output_interval=1e-3, stop_time=2.0)
    r2 = fmpy.simulate_fmu(str(DIST / f"{name}.fmu"), **common)
    r3 = fmpy.simulate_fmu(str(fmu3(name)), **common)
    assert len(r2) == len(r3) and np.array_equal(r2["time"], r3["time"])
    difference = max(float(np.max(np.abs(r2[o] - r3[o]))) for o in outputs)
    print(f"{name} {kind}: FMI 3.0 vs FMI 2.0, {len(r2)} samples: max |difference| = {difference:.3g}")
    assert difference <= AGREEMENT


@pytest.fixture
def arm3(tmp_path):
    md = read_model_description(str(fmu3("TwoLinkArm")))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(fmu3("TwoLinkArm")), unzipdir=str(tmp_path)),
                    modelIdentifier="TwoLinkArm", instanceName="arm")
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.setFloat64([vrs["tau[1]"], vrs["tau[2]"]], [20.0, 5.0])
    fmu.setBoolean([vrs["disturbance"]], [True])
    fmu.exitInitializationMode()
    yield fmu, [vrs[n] for n in ("q[1]", "q[2]", "dq[1]", "dq[2]")]
    fmu.terminate()
    fmu.freeInstance()


def steps(fmu, t0: float, n: int, vrs) -> list[list[float]]:
    rows = []
    for k in range(n):
        fmu.doStep(currentCommunicationPoint=t0 + k * 1e-3, communicationStepSize=1e-3)
        rows.append(fmu.getFloat64(vrs))
    return rows


def test_fmu_state_get_set_and_serialize_repeat_steps_bit_for_bit(arm3):
    fmu, vrs = arm3
    steps(fmu, 0.0, 500, vrs)
    state = fmu.getFMUState()
    first = steps(fmu, 0.5, 300, vrs)
    fmu.setFMUState(state)
    assert steps(fmu, 0.5, 300, vrs) == first
    restored = fmu.deserializeFMUState(fmu.serializeFMUState(state))
    fmu.setFMUState(restored)
    assert steps(fmu, 0.5, 300, vrs) == first
    fmu.freeFMUState(state)
    fmu.freeFMUState(restored)


def fmi3_function_names() -> set[str]:
    text = (FMI3_HEADERS / "fmi3FunctionTypes.h").read_text()
    return {m[:-len("TYPE")] for m in re.findall(r"\b(fmi3\w+TYPE)\b", text)}


@pytest.mark.parametrize("name", MODELS)
def test_binary_exports_only_the_fmi3_functions(name, tmp_path):
    with zipfile.ZipFile(fmu3(name)) as archive:
        archive.extract(f"binaries/x86_64-linux/{name}.so", tmp_path)
    nm = shutil.which("nm")
    out = subprocess.run([nm, "-D", "--defined-only", str(tmp_path / "binaries" / "x86_64-linux" / f"{name}.so")],
                         capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert symbols == fmi3_function_names(), sorted(symbols ^ fmi3_function_names())


# --- refusals: the FMI 2.0 twin's rules, in FMI 3.0 calls --------------------------------------


@pytest.fixture
def arm3_instantiated(tmp_path):
    md = read_model_description(str(fmu3("TwoLinkArm")))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(fmu3("TwoLinkArm")), unzipdir=str(tmp_path)),
                    modelIdentifier="TwoLinkArm", instanceName="arm")
    messages = []
    fmu.instantiate(logMessage=lambda env, status, category, message: messages.append(message.decode()))
    yield fmu, {v.name: v.valueReference for v in md.modelVariables}, messages
    fmu.freeInstance()


@pytest.mark.parametrize("name, value, message", [
    ("m1", 0.0, "fmi3SetFloat64: m1 = 0: must be > 0"),
    ("m1", float("nan"), "fmi3SetFloat64: m1 = nan: must be > 0"),
    ("rtol", 1.0, "fmi3SetFloat64: rtol = 1: must be in (0, 1)"),
    ("time", 1.0, "fmi3SetFloat64: time (independent variable) cannot be set"),
])
def test_a_refused_value_is_named_in_one_message(arm3_instantiated, name, value, message):
    from fmpy.fmi1 import FMICallException
    fmu, vrs, messages = arm3_instantiated
    with pytest.raises(FMICallException):
        fmu.setFloat64([vrs[name]], [value])
    assert messages[-1] == message


def test_unknown_value_references_and_event_mode_are_refused(arm3_instantiated, tmp_path):
    from fmpy.fmi1 import FMICallException
    fmu, vrs, messages = arm3_instantiated
    with pytest.raises(FMICallException):
        fmu.getFloat64([15])
    with pytest.raises(FMICallException):
        fmu.setBoolean([0], [True])  # FMI 2.0's Boolean vr 0 is 1000 here
    assert messages[-1] == "fmi3SetBoolean: no Boolean variable has value reference 0"
    fmu.setBoolean([vrs["disturbance"]], [True])
    fmu.enterInitializationMode(startTime=0.0)
    assert fmu.getBoolean([vrs["disturbance"]]) == [True]
    other = FMU3Slave(guid=read_model_description(str(fmu3("TwoLinkArm"))).guid,
                      unzipDirectory=extract(str(fmu3("TwoLinkArm")), unzipdir=str(tmp_path / "b")),
                      modelIdentifier="TwoLinkArm", instanceName="b")
    with pytest.raises(Exception, match="Failed to instantiate"):
        other.instantiate(eventModeUsed=True, logMessage=lambda *a: None)
