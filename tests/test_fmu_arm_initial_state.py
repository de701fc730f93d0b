"""The arm's initial state as the parameters q0 and dq0, as Modelica writes
q(start = q0, fixed = true): TwoLinkArm.fmu (FMI 2.0 and 3.0) started through q0/dq0 moves as
scipy's solve_ivp integration of (1) from that state, and exactly as the same FMU started through
the start values of its states q and dq, which stay settable; and a scenario gives the same
recording with the arm's initial state in start: {q, dq} or in parameters: {q0, dq0}.

The arm is held by the constant torque tau = G(q*) near the stable pose q* = (-1.2, 0.4) with the
disturbance (56) on (as in tests/test_fmu_arm.py), and started 0.1 rad away with a velocity.
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

from conftest import DIST, ROOT, fmu_file
from cosim.aftc.arm import ArmModel
from support.fmu_helpers import FMICallException, FmuDriver
from test_fmu_arm import Q_TOL, SECTION5_DIST, rhs

STOP = 10.0
OUT = ["q[1]", "q[2]", "dq[1]", "dq[2]"]
X0 = (-1.1, 0.3, 0.2, -0.1)
PARAMETERS = {"q0[1]": X0[0], "q0[2]": X0[1], "dq0[1]": X0[2], "dq0[2]": X0[3]}
STARTS = {"q[1]": X0[0], "q[2]": X0[1], "dq[1]": X0[2], "dq[2]": X0[3]}


def arm_fmu(fmi: str) -> str:
    return str(fmu_file("TwoLinkArm") if fmi == "fmi2" else DIST / "fmi3" / "TwoLinkArm.fmu")


def simulate(fmi: str, kind: str, initial: dict) -> np.ndarray:
    """q, dq at every 10 ms over STOP, started from ``initial``; rows are the OUT variables."""
    arm = ArmModel()
    tau = arm.G((-1.2, 0.4))
    start = {**initial, "disturbance": True, "tau[1]": tau[0], "tau[2]": tau[1]}
    solver = dict(solver="CVode", relative_tolerance=1e-10) if kind == "ModelExchange" else {}
    res = simulate_fmu(arm_fmu(fmi), fmi_type=kind, stop_time=STOP, output_interval=1e-2,
                       start_values=start, output=OUT, record_events=False, **solver)
    return res["time"], np.array([res[name] for name in OUT])


def scipy_reference(times) -> np.ndarray:
    arm = ArmModel()
    tau = arm.G((-1.2, 0.4))
    sol = solve_ivp(rhs(arm, SECTION5_DIST), (0.0, STOP), X0, method="DOP853", rtol=1e-11,
                    atol=1e-13, t_eval=times, args=(tau, (0.0, 0.0)))
    assert sol.success, sol.message
    return sol.y


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("fmi", ["fmi2", "fmi3"])
def test_q0_dq0_start_the_arm_as_the_state_start_values_do(fmi, kind):
    """Through fmpy: q0/dq0 as parameters give the trajectory of the old start values, bit for
    bit, and both agree with solve_ivp to Q_TOL."""
    times, by_parameters = simulate(fmi, kind, PARAMETERS)
    _, by_starts = simulate(fmi, kind, STARTS)
    np.testing.assert_array_equal(by_parameters, by_starts)
    reference = scipy_reference(times)
    err = np.abs(by_parameters[:2] - reference[:2]).max()
    print(f"{fmi} {kind}: max |q - scipy| = {err:.3e} rad over {STOP} s")
    assert err < Q_TOL
    assert np.ptp(reference[:2], axis=1).min() > 0.05  # the arm moves


def test_a_state_start_value_and_its_parameter_are_one_value():
    """In Initialization Mode, setting q[1]'s start value sets q0[1], and the other way round;
    after initialization q0 is fixed while q moves."""
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.set({"q[1]": 0.7, "dq0[2]": -0.4})
        fmu.fmu.enterInitializationMode()
        assert fmu.get(["q0[1]", "dq[2]"]) == [0.7, -0.4]
        fmu.set({"q0[1]": 0.9})
        assert fmu.get(["q[1]", "q0[2]", "q[2]"]) == [0.9, 0.0, 0.0]
        fmu.fmu.exitInitializationMode()
        assert fmu.get(["q[1]", "q0[1]", "dq[2]", "dq0[2]"]) == [0.9, 0.9, -0.4, -0.4]
        fmu.step(0.1)
        q1, q01 = fmu.get(["q[1]", "q0[1]"])
        assert q01 == 0.9 and q1 != 0.9
        with pytest.raises(FMICallException):
            fmu.set({"q0[1]": 0.1})


def test_a_scenario_sets_the_arm_through_q0_or_through_start(tmp_path):
    """scenarios/chain_fmu.yaml as written (start: {q, dq} on the arm) and with the arm's
    initial state moved to parameters: {q0, dq0}: the same recording, bit for bit."""
    import yaml
    from cosim.engine.run import run

    document = yaml.safe_load((ROOT / "scenarios" / "chain_fmu.yaml").read_text())
    for component in document["components"].values():
        component["fmu"] = str((ROOT / "scenarios" / component["fmu"]).resolve())
    document["time"]["stop"] = 2.0
    arm = document["components"]["arm"]
    start = dict(arm["start"])
    recordings = []
    for variant in ("start", "parameters"):
        if variant == "parameters":
            arm["parameters"].update({f"{name}0": value for name, value in start.items()})
            del arm["start"]
        path = tmp_path / f"{variant}.yaml"
        path.write_text(yaml.safe_dump(document))
        recordings.append(run(path).recording)
    assert recordings[0].names == recordings[1].names
    np.testing.assert_array_equal(recordings[0].data, recordings[1].data)
    q1 = recordings[0].data[:, recordings[0].names.index("arm.q[1]")]
    assert q1[0] == start["q"][0] and np.ptp(q1) > 0.05
