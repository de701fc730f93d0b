"""Bad input to the FMUs: fmi2Error, a log message naming where and what, the instance intact.

The rules come from docs/models.md (valid ranges) and the glue's contract: an invalid value is
refused with fmi2Error and a message naming the variable and the value, the old value is kept;
a call in the wrong state is refused with fmi2Error naming the function and the state, and the
state is unchanged. Messages are collected with logging off, as a plain master would run.
"""

from __future__ import annotations

import ctypes
import math
import re

import pytest

from conftest import MODELS
from support.fmu_helpers import FMICallException, FmuDriver, model_description

FMI2_ERROR = 3
STATE_WORDS = ("instantiated", "initialization", "stepcomplete", "terminated", "event",
               "continuous", "error")


def value_texts(value: float) -> list[str]:
    """Ways a C or Python program may print ``value`` in a message."""
    if math.isnan(value):
        return ["nan"]
    if math.isinf(value):
        return ["-inf"] if value < 0 else ["inf"]
    return [f"{value:g}", repr(value), f"{value:.17g}", f"{value:.16g}", f"{value:.15g}"]


def names_value(message: str, name: str, value: float) -> bool:
    """True when ``message`` contains the variable ``name`` and a rendering of ``value``."""
    low = message.lower()
    return name in message and any(text.lower() in low for text in value_texts(value))


def names_state(message: str) -> bool:
    """True when ``message`` names an FMI state (instantiated, initialization mode, ...)."""
    squashed = re.sub(r"[\s_-]", "", message.lower())
    return any(word in squashed for word in STATE_WORDS)


def refused(fmu: FmuDriver, call, *args, **kwargs) -> str:
    """Run an FMI call that must fail with fmi2Error; return the messages it logged."""
    fmu.messages.clear()
    with pytest.raises(FMICallException) as info:
        call(*args, **kwargs)
    assert info.value.status == FMI2_ERROR, f"{info.value}: expected fmi2Error"
    text = fmu.text()
    assert text, f"{info.value} logged no message"
    return text


# -- invalid parameter and input values -------------------------------------------------------

# dqSmooth divides the speed in tanh(dq / dqSmooth): it must be positive too.
NON_POSITIVE = [("TwoLinkArm", n) for n in ("m1", "m2", "l1", "l2", "J1", "J2")] + \
               [("HarmonicDrive", n) for n in ("tauMax[1]", "tauMax[2]", "ratio[1]", "ratio[2]",
                                               "dqSmooth")]


@pytest.mark.parametrize("model,name", NON_POSITIVE)
@pytest.mark.parametrize("value", [0.0, -1.5])
def test_non_positive_parameter_is_refused(model, name, value):
    """m1, m2, l1, l2, J1, J2, tauMax, ratio <= 0: error naming it; the old value stays."""
    with FmuDriver(model) as fmu:
        text = refused(fmu, fmu.set, {name: value})
        assert names_value(text, name, value), text
        fmu.initialize({})
        assert fmu.get([name]) == [float(fmu.variables[name].start)]
        fmu.step(1e-3)


@pytest.mark.parametrize("name", ["effectiveness[1]", "effectiveness[2]"])
@pytest.mark.parametrize("value", [-0.01, 1.01, 7.0])
def test_effectiveness_outside_unit_interval_is_refused(name, value):
    """effectiveness in [0, 1]: outside it, an error naming the variable and the value."""
    with FmuDriver("ActuatorFault") as fmu:
        text = refused(fmu, fmu.set, {name: value})
        assert names_value(text, name, value), text
        fmu.initialize({})
        assert fmu.get([name]) == [float(fmu.variables[name].start)]


@pytest.mark.parametrize("name", ["effectiveness[1]", "effectiveness[2]"])
@pytest.mark.parametrize("value", [0.0, 1.0])
def test_effectiveness_bounds_are_valid(name, value):
    """0 (total failure) and 1 (healthy) are valid effectiveness values."""
    with FmuDriver("ActuatorFault") as fmu:
        fmu.initialize({name: value, "rippleAmplitude[1]": 0.0})
        assert fmu.get([name]) == [value]


def test_ripple_reaching_exactly_0_and_1_is_valid():
    """effectiveness +- |rippleAmplitude| may touch 0 and 1 (values exact in binary)."""
    with FmuDriver("ActuatorFault") as fmu:
        fmu.initialize({"effectiveness[1]": 0.75, "rippleAmplitude[1]": 0.25,
                        "effectiveness[2]": 0.25, "rippleAmplitude[2]": -0.25})
        fmu.step(1e-3)


@pytest.mark.parametrize("amplitude", [0.02, -0.02])
def test_ripple_beyond_the_unit_interval_is_refused_at_initialization(amplitude):
    """effectiveness +- |rippleAmplitude| must stay in [0, 1]: checked by exitInitialization."""
    with FmuDriver("ActuatorFault") as fmu:
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.set({"effectiveness[1]": 0.99, "rippleAmplitude[1]": amplitude})
        fmu.fmu.enterInitializationMode()
        text = refused(fmu, fmu.fmu.exitInitializationMode)
        assert "effectiveness[1]" in text and "rippleAmplitude[1]" in text, text


INPUTS = [("TwoLinkArm", n) for n in ("tau[1]", "tau[2]", "d[1]", "d[2]")] + \
         [("HarmonicDrive", n) for n in ("tauRef[1]", "tauRef[2]", "dq[1]", "dq[2]")] + \
         [("ActuatorFault", n) for n in ("tauIn[1]", "tauIn[2]")]


@pytest.mark.parametrize("model,name", INPUTS)
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused(model, name, value):
    """NaN and +-inf inputs, before and after initialization: refused, old value kept."""
    with FmuDriver(model) as fmu:
        text = refused(fmu, fmu.set, {name: value})
        assert names_value(text, name, value), text
        fmu.initialize({name: 1.25})
        text = refused(fmu, fmu.set, {name: value})
        assert names_value(text, name, value), text
        assert fmu.get([name]) == [1.25]
        fmu.step(1e-3)


@pytest.mark.parametrize("model", MODELS)
def test_nan_names_every_real_variable_of_the_model_description(model):
    """Setting each Real of modelDescription.xml to NaN logs that variable's XML name.

    This proves that the C name table matches the XML: a shifted or misspelt entry shows here.
    """
    md = model_description(model)
    with FmuDriver(model) as fmu:
        for v in md.modelVariables:
            if v.type != "Real":
                continue
            fmu.messages.clear()
            with pytest.raises(FMICallException):
                fmu.fmu.setReal([v.valueReference], [math.nan])
            assert v.name in fmu.text(), f"vr {v.valueReference}: {fmu.text()!r}"


@pytest.mark.parametrize("model", MODELS)
def test_unknown_value_reference_is_refused(model):
    """A value reference the XML does not declare: get and set fail naming the number."""
    md = model_description(model)
    used = {v.valueReference for v in md.modelVariables if v.type == "Real"}
    unused = next(vr for vr in range(1000) if vr not in used)
    with FmuDriver(model) as fmu:
        fmu.initialize({})
        for vr in (unused, 4_000_000_000):
            text = refused(fmu, fmu.fmu.getReal, [vr])
            assert str(vr) in text, text
            text = refused(fmu, fmu.fmu.setReal, [vr], [1.0])
            assert str(vr) in text, text


@pytest.mark.parametrize("model", MODELS)
def test_values_outside_the_declared_min_max_are_refused(model):
    """Every Real with a min (max) in the XML refuses min - 1 (max + 1), naming it."""
    md = model_description(model)
    checked = 0
    with FmuDriver(model) as fmu:
        for v in md.modelVariables:
            if v.type != "Real" or v.causality not in ("parameter", "input"):
                continue
            for bound, outside in ((v.min, lambda b: float(b) - 1.0),
                                   (v.max, lambda b: float(b) + 1.0)):
                if bound is None:
                    continue
                value = outside(bound)
                text = refused(fmu, fmu.set, {v.name: value})
                assert names_value(text, v.name, value), text
                checked += 1
    print(f"{model}: {checked} bounds checked")


# -- communication steps ----------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("h", [0.0, -1e-3, math.nan])
def test_non_positive_communication_step_is_refused(model, h):
    """doStep with h <= 0 (or NaN): error naming fmi2DoStep and h; the instance goes on."""
    with FmuDriver(model) as fmu:
        fmu.initialize({})
        fmu.step(1e-3)
        text = refused(fmu, fmu.fmu.doStep, currentCommunicationPoint=fmu.time,
                       communicationStepSize=h)
        assert "DoStep" in text and any(s in text.lower() for s in value_texts(h)), text
        fmu.step(1e-3)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("offset", [1e-3, -1e-3, 0.5])
def test_communication_point_must_match_the_fmu_time(model, offset):
    """doStep(t, h) with t not the FMU's time: error naming the time given; then it goes on."""
    with FmuDriver(model) as fmu:
        fmu.initialize({})
        for _ in range(3):
            fmu.step(1e-3)
        wrong = fmu.time + offset
        text = refused(fmu, fmu.fmu.doStep, currentCommunicationPoint=wrong,
                       communicationStepSize=1e-3)
        assert "DoStep" in text and any(s in text for s in value_texts(wrong)), text
        fmu.step(1e-3)


def test_grid_rounding_is_not_a_time_mismatch():
    """Communication points k h computed by a master differ from the FMU's sum of steps by
    rounding; those must be accepted (fmpy and libcosim both compute t = k h)."""
    with FmuDriver("ActuatorFault") as fmu:
        fmu.initialize({})
        for k in range(3000):
            fmu.fmu.doStep(currentCommunicationPoint=k * 0.1, communicationStepSize=0.1)


# -- calls out of order -----------------------------------------------------------------------

def wrong_state(fmu: FmuDriver, function: str, call, *args, **kwargs) -> None:
    """The call fails naming the function and the state."""
    text = refused(fmu, call, *args, **kwargs)
    assert function in text and names_state(text), text


@pytest.mark.parametrize("model", MODELS)
def test_do_step_before_initialization(model):
    """doStep after instantiate and in initialization mode is refused; init then works."""
    with FmuDriver(model) as fmu:
        wrong_state(fmu, "DoStep", fmu.fmu.doStep, 0.0, 1e-3)
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.fmu.enterInitializationMode()
        wrong_state(fmu, "DoStep", fmu.fmu.doStep, 0.0, 1e-3)
        fmu.fmu.exitInitializationMode()
        fmu.step(1e-3)


@pytest.mark.parametrize("model,name,value", [("TwoLinkArm", "m1", 0.6),
                                              ("TwoLinkArm", "g", 0.0),
                                              ("HarmonicDrive", "tauMax[1]", 40.0),
                                              ("ActuatorFault", "tOnset[1]", 3.0)])
def test_parameter_after_initialization(model, name, value):
    """Parameters (variability fixed) are settable only before exitInitializationMode."""
    with FmuDriver(model) as fmu:
        fmu.initialize({})
        old = fmu.get([name])
        text = refused(fmu, fmu.set, {name: value})
        assert name in text, text
        assert fmu.get([name]) == old
        fmu.step(1e-3)


@pytest.mark.parametrize("name", ["coriolisAsPrinted", "disturbance"])
def test_boolean_parameter_after_initialization(name):
    """Boolean parameters are fixed after initialization too."""
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize({})
        old = fmu.get_bool([name])
        text = refused(fmu, fmu.set, {name: not old[0]})
        assert name in text, text
        assert fmu.get_bool([name]) == old


def test_state_start_values_after_initialization():
    """q and dq start values (initial exact) are refused after initialization."""
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize({"q[1]": 1.0})
        for name in ("q[1]", "dq[2]"):
            text = refused(fmu, fmu.set, {name: 0.5})
            assert name in text, text
        assert fmu.get(["q[1]"]) == [1.0]


@pytest.mark.parametrize("model,name", [("TwoLinkArm", "ddq[1]"), ("TwoLinkArm", "Ekin"),
                                        ("HarmonicDrive", "tauMotor[2]"),
                                        ("ActuatorFault", "gamma[1]")])
def test_outputs_cannot_be_set(model, name):
    """Calculated outputs are read only, before and after initialization."""
    with FmuDriver(model) as fmu:
        assert name in refused(fmu, fmu.set, {name: 1.0})
        fmu.initialize({})
        assert name in refused(fmu, fmu.set, {name: 1.0})


@pytest.mark.parametrize("model", MODELS)
def test_initialization_calls_out_of_order(model):
    """exitInitializationMode without enter, enter twice, setupExperiment after init."""
    with FmuDriver(model) as fmu:
        wrong_state(fmu, "ExitInitializationMode", fmu.fmu.exitInitializationMode)
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.fmu.enterInitializationMode()
        wrong_state(fmu, "EnterInitializationMode", fmu.fmu.enterInitializationMode)
        fmu.fmu.exitInitializationMode()
        wrong_state(fmu, "SetupExperiment", fmu.fmu.setupExperiment, None, 0.0)
        fmu.step(1e-3)


@pytest.mark.parametrize("model", MODELS)
def test_do_step_after_terminate(model):
    """After terminate, doStep is refused; reset brings the instance back to instantiated."""
    with FmuDriver(model) as fmu:
        fmu.initialize({})
        fmu.step(1e-3)
        fmu.fmu.terminate()
        wrong_state(fmu, "DoStep", fmu.fmu.doStep, fmu.time, 1e-3)
        fmu.fmu.reset()
        fmu.initialize({})
        fmu.step(1e-3)


def test_interface_functions_of_the_other_kind_are_refused():
    """fmi2DoStep on a Model Exchange instance, fmi2SetTime on a Co-Simulation instance."""
    with FmuDriver("TwoLinkArm", kind="ME") as me:
        me.initialize({})
        do_step = me.fmu.dll.fmi2DoStep
        do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        do_step.restype = ctypes.c_int
        me.messages.clear()
        assert do_step(me.fmu.component, 0.0, 1e-3, 1) == FMI2_ERROR
        assert "DoStep" in me.text(), me.text()
    with FmuDriver("TwoLinkArm") as cs:
        cs.initialize({})
        set_time = cs.fmu.dll.fmi2SetTime
        set_time.argtypes = [ctypes.c_void_p, ctypes.c_double]
        set_time.restype = ctypes.c_int
        cs.messages.clear()
        assert set_time(cs.fmu.component, 0.5) == FMI2_ERROR
        assert "SetTime" in cs.text(), cs.text()
        cs.step(1e-3)


def test_wrong_guid_is_refused_at_instantiation():
    """fmi2Instantiate with a GUID of another model returns NULL (fmpy raises)."""
    fmu = FmuDriver("TwoLinkArm", instantiate=False)
    fmu.fmu.guid = model_description("HarmonicDrive").guid
    with pytest.raises(Exception, match="instantiate"):
        fmu.instantiate()
    assert "GUID" in fmu.text() or "guid" in fmu.text().lower(), fmu.text()
    fmu.fmu.freeLibrary()
