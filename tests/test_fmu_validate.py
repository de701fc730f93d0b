"""`fmpy validate` finds no problem in the three FMUs, and each declares what the spec requires.

The checks beyond fmpy's validator are read from docs/models.md and the glue's promised
capabilities: both FMI interfaces, get/set and serialization of the FMU state, a variable
communication step, and every variable of the model table with its value reference,
causality and unit.
"""

from __future__ import annotations

import pytest
from fmpy.validation import validate_fmu

from conftest import MODELS, fmu_file
from fmu_helpers import model_description

# (name, value reference, causality, unit) of docs/models.md; unit None: dimensionless "1"
# or Boolean.
TABLE = {
    "TwoLinkArm": [
        ("m1", 0, "parameter", "kg"), ("m2", 1, "parameter", "kg"),
        ("l1", 2, "parameter", "m"), ("l2", 3, "parameter", "m"),
        ("J1", 4, "parameter", "kg.m2"), ("J2", 5, "parameter", "kg.m2"),
        ("g", 6, "parameter", "m/s2"),
        ("dAmp[1]", 7, "parameter", "N.m"), ("dAmp[2]", 8, "parameter", "N.m"),
        ("dOmega[1]", 9, "parameter", "rad/s"), ("dOmega[2]", 10, "parameter", "rad/s"),
        ("dAmpHF", 11, "parameter", "N.m"), ("dOmegaHF", 12, "parameter", "rad/s"),
        ("rtol", 13, "parameter", None), ("atol", 14, "parameter", None),
        ("tau[1]", 20, "input", "N.m"), ("tau[2]", 21, "input", "N.m"),
        ("d[1]", 22, "input", "N.m"), ("d[2]", 23, "input", "N.m"),
        ("q[1]", 30, "output", "rad"), ("q[2]", 31, "output", "rad"),
        ("dq[1]", 32, "output", "rad/s"), ("dq[2]", 33, "output", "rad/s"),
        ("ddq[1]", 34, "output", "rad/s2"), ("ddq[2]", 35, "output", "rad/s2"),
        ("Ekin", 36, "output", "J"),
        ("dGen[1]", 37, "output", "N.m"), ("dGen[2]", 38, "output", "N.m"),
    ],
    "HarmonicDrive": [
        ("tauMax[1]", 0, "parameter", "N.m"), ("tauMax[2]", 1, "parameter", "N.m"),
        ("ratio[1]", 2, "parameter", None), ("ratio[2]", 3, "parameter", None),
        ("Tlag[1]", 4, "parameter", "s"), ("Tlag[2]", 5, "parameter", "s"),
        ("fv[1]", 6, "parameter", "N.m.s/rad"), ("fv[2]", 7, "parameter", "N.m.s/rad"),
        ("fc[1]", 8, "parameter", "N.m"), ("fc[2]", 9, "parameter", "N.m"),
        ("dqSmooth", 10, "parameter", "rad/s"),
        ("tauRef[1]", 20, "input", "N.m"), ("tauRef[2]", 21, "input", "N.m"),
        ("dq[1]", 22, "input", "rad/s"), ("dq[2]", 23, "input", "rad/s"),
        ("tau[1]", 30, "output", "N.m"), ("tau[2]", 31, "output", "N.m"),
        ("tauMotor[1]", 32, "output", "N.m"), ("tauMotor[2]", 33, "output", "N.m"),
        ("saturated[1]", 34, "output", None), ("saturated[2]", 35, "output", None),
        ("tauLag[1]", 40, "local", "N.m"), ("tauLag[2]", 41, "local", "N.m"),
    ],
    "ActuatorFault": [
        ("effectiveness[1]", 0, "parameter", None), ("effectiveness[2]", 1, "parameter", None),
        ("rippleAmplitude[1]", 2, "parameter", None), ("rippleAmplitude[2]", 3, "parameter", None),
        ("rippleOmega[1]", 4, "parameter", "rad/s"), ("rippleOmega[2]", 5, "parameter", "rad/s"),
        ("bias[1]", 6, "parameter", "N.m"), ("bias[2]", 7, "parameter", "N.m"),
        ("tOnset[1]", 8, "parameter", "s"), ("tOnset[2]", 9, "parameter", "s"),
        ("tauIn[1]", 20, "input", "N.m"), ("tauIn[2]", 21, "input", "N.m"),
        ("tauOut[1]", 30, "output", "N.m"), ("tauOut[2]", 31, "output", "N.m"),
        ("gamma[1]", 32, "output", None), ("gamma[2]", 33, "output", None),
        ("tauStuck[1]", 40, "local", "N.m"), ("tauStuck[2]", 41, "local", "N.m"),
    ],
}
BOOLEANS = {
    "TwoLinkArm": [("coriolisAsPrinted", 0), ("disturbance", 1)],
    "HarmonicDrive": [],
    "ActuatorFault": [("stuck[1]", 0), ("stuck[2]", 1)],
}

# Booleans whose default the spec states (disturbance's default is not stated).
BOOLEAN_DEFAULT_FALSE = ("coriolisAsPrinted", "stuck[1]", "stuck[2]")
DEFAULTS = {
    "TwoLinkArm": {
        "m1": 0.5, "m2": 1.5, "l1": 1.0, "l2": 0.8, "J1": 5.0, "J2": 5.0, "g": 9.8,
        "dAmp[1]": 2.0, "dAmp[2]": 1.0, "dOmega[1]": 1.0, "dOmega[2]": 2.0, "dAmpHF": 0.5,
        "dOmegaHF": 628.3185307179586, "rtol": 1e-10, "atol": 1e-12,
        "tau[1]": 0.0, "tau[2]": 0.0, "d[1]": 0.0, "d[2]": 0.0,
        "q[1]": 0.0, "q[2]": 0.0, "dq[1]": 0.0, "dq[2]": 0.0,
    },
    "HarmonicDrive": {
        "tauMax[1]": 51.2, "tauMax[2]": 16.0, "ratio[1]": 80.0, "ratio[2]": 50.0,
        "Tlag[1]": 0.0, "Tlag[2]": 0.0, "fv[1]": 0.0, "fv[2]": 0.0, "fc[1]": 0.0, "fc[2]": 0.0,
        "dqSmooth": 0.01, "tauRef[1]": 0.0, "tauRef[2]": 0.0, "dq[1]": 0.0, "dq[2]": 0.0,
    },
    "ActuatorFault": {
        "effectiveness[1]": 0.7, "effectiveness[2]": 0.65,
        "rippleAmplitude[1]": 0.01, "rippleAmplitude[2]": 0.0,
        "rippleOmega[1]": 10.0, "rippleOmega[2]": 0.0, "bias[1]": 0.0, "bias[2]": 0.0,
        "tOnset[1]": 8.0, "tOnset[2]": 8.0, "tauIn[1]": 0.0, "tauIn[2]": 0.0,
    },
}


@pytest.mark.parametrize("name", MODELS)
def test_fmpy_validate_finds_no_problem(name):
    """`fmpy.validation.validate_fmu` (what `fmpy validate` runs) returns an empty list."""
    problems = validate_fmu(str(fmu_file(name)))
    assert problems == [], f"{name}.fmu: " + "; ".join(problems)


@pytest.mark.parametrize("name", MODELS)
def test_capabilities(name):
    """Both interfaces, with FMU state get/set and serialization and a variable step."""
    md = model_description(name)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.modelExchange is not None
    cs = md.coSimulation
    for interface in (cs, md.modelExchange):
        assert interface.canGetAndSetFMUstate, interface.modelIdentifier
        assert interface.canSerializeFMUstate, interface.modelIdentifier
        assert not interface.providesDirectionalDerivative, interface.modelIdentifier
    assert cs.canHandleVariableCommunicationStepSize


@pytest.mark.parametrize("name", MODELS)
def test_variables_match_the_model_table(name):
    """Every variable of docs/models.md is declared with its vr, causality and unit."""
    md = model_description(name)
    by_name = {v.name: v for v in md.modelVariables}
    for var, vr, causality, unit in TABLE[name]:
        assert var in by_name, f"{name}: {var} is missing"
        v = by_name[var]
        assert (v.type, v.valueReference, v.causality) == ("Real", vr, causality), var
        if unit is not None:
            assert v.unit == unit, f"{name}: {var} has unit {v.unit!r}, the table says {unit!r}"
        else:
            assert v.unit in (None, "1"), f"{name}: {var} has unit {v.unit!r}"
    for var, vr in BOOLEANS[name]:
        v = by_name.get(var)
        assert v is not None, f"{name}: Boolean {var} is missing"
        assert (v.type, v.valueReference, v.causality) == ("Boolean", vr, "parameter"), var
        if var in BOOLEAN_DEFAULT_FALSE:
            assert v.start in ("false", "0"), f"{name}: {var} defaults to {v.start!r}"


@pytest.mark.parametrize("name", MODELS)
def test_parameter_defaults_match_the_model_table(name):
    """Start values of parameters and inputs are the table's defaults (Section 5, (56), (58))."""
    md = model_description(name)
    by_name = {v.name: v for v in md.modelVariables}
    for var, default in DEFAULTS[name].items():
        start = by_name[var].start
        assert start is not None, f"{name}: {var} has no start value"
        assert float(start) == pytest.approx(default, rel=1e-15, abs=0.0), (
            f"{name}: {var} starts at {start}, the table says {default}")
