"""fmi2GetFMUstate / fmi2SetFMUstate and (de)serialization repeat a step bit for bit.

A saved state must carry everything that determines the future: continuous states, time (the
disturbance (56) and the fault (58) depend on it), inputs, parameters, the integrator's step-size
proposal and discrete states such as a fault's onset flag. Replaying the same steps from a
restored state must therefore give exactly the same doubles (np.array_equal), in the same
instance and in a fresh instance that was initialized differently.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

from support.fmu_helpers import FmuDriver

H = 1e-3

CASES = {
    # model: (initial values, inputs set before saving, inputs set after saving, steps before)
    "TwoLinkArm": ({"q[1]": 1.0, "q[2]": 1.0, "disturbance": True},
                   {"tau[1]": 3.0, "tau[2]": -2.0, "d[1]": 0.1},
                   {"tau[1]": -7.0, "tau[2]": 9.0, "d[1]": -0.4}, 500),
    "HarmonicDrive": ({"Tlag[1]": 0.05, "Tlag[2]": 0.2, "fv[1]": 0.3, "fc[2]": 0.5},
                      {"tauRef[1]": 30.0, "tauRef[2]": 100.0, "dq[2]": 0.4},
                      {"tauRef[1]": -12.0, "tauRef[2]": 1.0, "dq[2]": -0.1}, 20),
    "ActuatorFault": ({"tOnset[1]": 0.505, "tOnset[2]": 0.5, "stuck[2]": True},
                      {"tauIn[1]": 4.0, "tauIn[2]": -6.0},
                      {"tauIn[1]": 1.0, "tauIn[2]": 2.0}, 495),
}


def all_reals(fmu: FmuDriver) -> np.ndarray:
    """Every Real variable of the model description, in value-reference order."""
    vrs = sorted(v.valueReference for v in fmu.md.modelVariables if v.type == "Real")
    return np.array(fmu.fmu.getReal(vrs))


def replay(fmu: FmuDriver, t0: float, n: int) -> np.ndarray:
    """n steps of H from t0, all Real variables after each."""
    rows = []
    for k in range(n):
        fmu.fmu.doStep(currentCommunicationPoint=t0 + k * H, communicationStepSize=H)
        rows.append(all_reals(fmu))
    return np.array(rows)


def prepared(name: str) -> tuple[FmuDriver, float]:
    """An instance initialized and stepped to the point where the state is saved."""
    values, inputs, _, steps = CASES[name]
    fmu = FmuDriver(name)
    fmu.initialize(values)
    fmu.set(inputs)
    for k in range(steps):
        fmu.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    return fmu, steps * H


@pytest.mark.parametrize("name", list(CASES))
def test_set_state_repeats_the_steps_bit_for_bit(name):
    """Save, step 20 times, change inputs, restore, step again: identical outputs."""
    fmu, t0 = prepared(name)
    with fmu:
        state = fmu.fmu.getFMUstate()
        first = replay(fmu, t0, 20)
        fmu.set(CASES[name][2])
        replay(fmu, t0 + 20 * H, 5)
        fmu.fmu.setFMUstate(state)
        second = replay(fmu, t0, 20)
        fmu.fmu.freeFMUstate(state)
    assert np.ptp(first, axis=0).max() > 0.0, "nothing moved during the replay"
    assert np.array_equal(first, second)


@pytest.mark.parametrize("name", list(CASES))
def test_serialized_state_repeats_the_steps_in_another_instance(name):
    """Serialize, free the state, deserialize into a differently initialized instance."""
    fmu, t0 = prepared(name)
    with fmu:
        state = fmu.fmu.getFMUstate()
        blob = fmu.fmu.serializeFMUstate(state)
        fmu.fmu.freeFMUstate(state)
        first = replay(fmu, t0, 20)
        again = fmu.fmu.deSerializeFMUstate(blob)
        fmu.fmu.setFMUstate(again)
        same_instance = replay(fmu, t0, 20)
        fmu.fmu.freeFMUstate(again)
    with FmuDriver(name, instance_name="other") as other:
        other.initialize({})
        other.set(CASES[name][2])
        other.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.25)
        state = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUstate(state)
        other_instance = replay(other, t0, 20)
        other.fmu.freeFMUstate(state)
    assert np.array_equal(first, same_instance)
    assert np.array_equal(first, other_instance)


def test_get_state_reuses_an_existing_state():
    """fmi2GetFMUstate into an existing state overwrites it with the current state."""
    fmu, t0 = prepared("TwoLinkArm")
    with fmu:
        state = fmu.fmu.getFMUstate()
        replay(fmu, t0, 7)
        fmu.fmu.fmi2GetFMUstate(fmu.fmu.component, ctypes.byref(state))
        first = replay(fmu, t0 + 7 * H, 10)
        fmu.fmu.setFMUstate(state)
        second = replay(fmu, t0 + 7 * H, 10)
        fmu.fmu.freeFMUstate(state)
    assert np.array_equal(first, second)


def test_state_round_trip_in_model_exchange():
    """ME: a restored state gives back the same continuous states, time and derivatives."""
    with FmuDriver("TwoLinkArm", kind="ME") as fmu:
        fmu.initialize({"q[1]": 1.0, "q[2]": 1.0, "disturbance": True, "tau[1]": 2.0})
        fmu.fmu.newDiscreteStates()
        fmu.fmu.enterContinuousTimeMode()
        before = fmu.derivatives(1.2345, [0.3, -0.2, 1.5, -0.5])
        state = fmu.fmu.getFMUstate()
        fmu.derivatives(7.0, [2.0, 2.0, 2.0, 2.0])
        fmu.set({"tau[1]": -30.0})
        fmu.fmu.setFMUstate(state)
        assert fmu.continuous_states(4) == [0.3, -0.2, 1.5, -0.5]
        assert fmu.get(["tau[1]"]) == [2.0]
        x = fmu.continuous_states(4)
        after = fmu.derivatives(1.2345, x)
        fmu.fmu.freeFMUstate(state)
    assert before == after


def fresh_run(fmu: FmuDriver, name: str) -> np.ndarray:
    """Initialize with the case's values and inputs, then 200 steps: all Reals after each."""
    values, inputs, _, _ = CASES[name]
    fmu.initialize(values)
    fmu.set(inputs)
    return replay(fmu, 0.0, 200)


def default_run(fmu: FmuDriver, name: str) -> np.ndarray:
    """Initialize with the start values of the XML only, set the case's inputs, 200 steps."""
    fmu.initialize({})
    fmu.set(CASES[name][1])
    return replay(fmu, 0.0, 200)


@pytest.mark.parametrize("name", list(CASES))
def test_reset_returns_to_the_instantiated_state(name):
    """fmi2Reset restores start values: after a run with other parameters and start values,
    reset, then a run on the defaults repeats a fresh instance's run bit for bit."""
    with FmuDriver(name) as fresh:
        expected = default_run(fresh, name)
    with FmuDriver(name) as fmu:
        fresh_run(fmu, name)
        fmu.fmu.terminate()
        fmu.fmu.reset()
        again = default_run(fmu, name)
    assert np.array_equal(expected, again)


@pytest.mark.parametrize("name", list(CASES))
def test_instances_are_independent(name):
    """Two instances stepped alternately, one with other inputs, match a lone instance."""
    with FmuDriver(name) as alone:
        expected = fresh_run(alone, name)
    values, inputs, other_inputs, _ = CASES[name]
    with FmuDriver(name, instance_name="a") as a, FmuDriver(name, instance_name="b") as b:
        a.initialize(values)
        b.initialize({})
        a.set(inputs)
        b.set(other_inputs)
        rows = []
        for k in range(200):
            b.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            a.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(all_reals(a))
    assert np.array_equal(expected, np.array(rows))
