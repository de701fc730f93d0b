"""`fmpy validate` finds no problem in the three FMUs, and each declares what the spec requires.

Beyond fmpy's validator: the glue's promised capabilities (both FMI interfaces, get/set and
serialization of the FMU state, a variable communication step); every variable of the model's
table fmus/<Model>/model.toml, attribute by attribute, in the built FMU's modelDescription.xml
(read by fmpy) and in the compiled C table (start values read back from the binary, the bounds
probed with fmi2SetReal); docs/models.md's tables up to date; and the paper's defaults.
"""

from __future__ import annotations

import math
import subprocess
import sys

import pytest
from fmpy.validation import validate_fmu

from conftest import MODELS, ROOT, fmu_file
from support.fmu_helpers import FMICallException, FmuDriver, model_description, model_table

# Defaults the paper states: Section 5 for the arm, (56), (58), Section 6's drives. Booleans
# whose default the spec states (disturbance's default is not stated).
BOOLEAN_DEFAULT_FALSE = ("coriolisAsPrinted", "stuck[1]", "stuck[2]")
DEFAULTS = {
    "TwoLinkArm": {
        "m1": 0.5, "m2": 1.5, "l1": 1.0, "l2": 0.8, "J1": 5.0, "J2": 5.0, "g": 9.8,
        "dAmp[1]": 2.0, "dAmp[2]": 1.0, "dOmega[1]": 1.0, "dOmega[2]": 2.0, "dAmpHF": 0.5,
        "dOmegaHF": 628.3185307179587, "rtol": 1e-10, "atol": 1e-12,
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
    """The interfaces of the table (both, or Co-Simulation for a sampled controller), with FMU
    state get/set and serialization and a variable step."""
    md = model_description(name)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None
    assert (md.modelExchange is not None) == ("ModelExchange" in model_table(name).interfaces)
    cs = md.coSimulation
    for interface in (i for i in (cs, md.modelExchange) if i is not None):
        assert interface.canGetAndSetFMUstate, interface.modelIdentifier
        assert interface.canSerializeFMUstate, interface.modelIdentifier
        assert not interface.providesDirectionalDerivative, interface.modelIdentifier
    assert cs.canHandleVariableCommunicationStepSize


@pytest.mark.parametrize("name", MODELS)
def test_model_description_declares_the_model_table(name):
    """Every variable of model.toml, and no other, with each of its attributes."""
    table = model_table(name)
    md = model_description(name)
    assert [v.name for v in md.modelVariables] == [s.name for s in table.scalars]
    index = {s.name: s.index for s in table.scalars}
    for s, v in zip(table.scalars, md.modelVariables):
        # an input has no initial attribute (fmpy reports the default)
        assert (v.type, v.valueReference, v.causality, v.variability) == (
            s.type, s.vr, s.causality, s.variability), s.name
        assert s.initial in (None, v.initial), s.name
        # an excluded bound, which min/max cannot declare, is stated in the description
        assert v.description.startswith(s.description), s.name
        assert ("(valid: " in v.description) == (s.above is not None or s.below is not None), s.name
        if s.type == "Real":
            assert v.unit == s.unit, s.name
            assert v.derivative == (None if s.der is None else md.modelVariables[index[s.der] - 1]), s.name
            assert (v.min, v.max) == tuple(None if b is None else repr(b) for b in (s.min, s.max)), s.name
            assert v.start == (None if s.start is None else repr(s.start)), s.name
        else:
            assert v.start == (None if s.start is None else str(s.start).lower()), s.name
    for interface in (i for i in (md.coSimulation, md.modelExchange) if i is not None):
        assert interface.modelIdentifier == table.identifier
    assert (md.modelName, md.guid, md.description) == (table.model_name, table.guid, table.description)


@pytest.mark.parametrize("name", MODELS)
def test_compiled_table_holds_the_model_table(name):
    """The binary's start values are the table's; it accepts a declared (inclusive) bound and
    refuses the next double beyond it, and refuses an excluded bound itself."""
    table = model_table(name)
    with FmuDriver(name) as fmu:
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.fmu.enterInitializationMode()
        reals = [s for s in table.scalars if s.type == "Real" and s.start is not None]
        assert fmu.get([s.name for s in reals]) == [s.start for s in reals]
        booleans = [s for s in table.scalars if s.type == "Boolean"]
        assert fmu.get_bool([s.name for s in booleans]) == [s.start for s in booleans]
        for s in reals:
            if s.causality != "parameter":
                continue
            refused = [s.above, s.below,
                       None if s.min is None else math.nextafter(s.min, -math.inf),
                       None if s.max is None else math.nextafter(s.max, math.inf)]
            for bound in (s.min, s.max):
                if bound is not None:
                    fmu.set({s.name: bound})
                    fmu.set({s.name: s.start})
            for value in refused:
                if value is not None:
                    with pytest.raises(FMICallException):
                        fmu.set({s.name: value})


def test_docs_tables_are_generated_from_the_model_tables():
    """docs/models.md holds exactly what fmus/generate.py writes from the model tables."""
    run = subprocess.run([sys.executable, str(ROOT / "fmus" / "generate.py"), "docs", "--check",
                          str(ROOT / "docs" / "models.md"), *(str(ROOT / "fmus" / m) for m in MODELS)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr


@pytest.mark.parametrize("name", sorted(DEFAULTS))  # the controllers: tests/test_fmu_controllers.py
def test_parameter_defaults_match_the_model_table(name):
    """Start values of parameters and inputs are the table's defaults (Section 5, (56), (58))."""
    md = model_description(name)
    by_name = {v.name: v for v in md.modelVariables}
    for var, default in DEFAULTS[name].items():
        start = by_name[var].start
        assert start is not None, f"{name}: {var} has no start value"
        assert float(start) == pytest.approx(default, rel=1e-15, abs=0.0), (
            f"{name}: {var} starts at {start}, the table says {default}")
