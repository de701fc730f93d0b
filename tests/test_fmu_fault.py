"""ActuatorFault.fmu against (58) and the fault kinds of docs/models.md, sample for sample.

At every 1 ms communication point t_k = k h the input tauIn(t_k) is set and the outputs are read
at the same instant (direct feedthrough): gamma(t_k) and tauOut(t_k) must be those of the closed
forms, with ``reference_laws.fault58`` as the reference of (58).
"""

from __future__ import annotations

import math

import numpy as np
from fmpy import simulate_fmu

from conftest import fmu_file
from support.reference_laws import fault58
from support.fmu_helpers import FmuDriver, run_cs

H = 1e-3
OUTPUTS = ("tauOut[1]", "tauOut[2]", "gamma[1]", "gamma[2]")


def tau_in(t: float) -> tuple[float, float]:
    """An arbitrary smooth, sign-changing input torque, N m."""
    return (10.0 * math.sin(3.0 * t) + 5.0, -7.0 * math.cos(2.0 * t) + 3.0)


def run_fault(values: dict, t_end: float, source=tau_in):
    """Rows (t, tauIn1, tauIn2, tauOut1, tauOut2, gamma1, gamma2) at every communication point."""
    applied = []

    def inputs(t, _y):
        u = source(t)
        applied.append(u)
        return {"tauIn[1]": u[0], "tauIn[2]": u[1]}

    with FmuDriver("ActuatorFault") as fmu:
        fmu.initialize(values)
        out = run_cs(fmu, t_end, H, OUTPUTS, inputs)
    return np.column_stack([out[:, 0], np.array(applied), out[:, 1:]])


def test_default_fault_is_equation_58_sample_for_sample():
    """Defaults: Gamma = I before 8 s, diag(0.7 + 0.01 sin 10t, 0.65) from t = 8 s exactly."""
    rows = run_fault({}, 20.0)
    worst = 0.0
    for t, u1, u2, out1, out2, g1, g2 in rows:
        e1, e2 = fault58(t)
        worst = max(worst, abs(g1 - e1), abs(g2 - e2), abs(out1 - e1 * u1), abs(out2 - e2 * u2))
    print(f"(58): worst deviation over {len(rows)} samples {worst:.2e}")
    assert worst < 1e-13
    k8 = int(round(8.0 / H))
    assert rows[k8, 0] == 8.0
    assert tuple(rows[k8 - 1, 5:7]) == (1.0, 1.0), "gamma before the onset"
    assert abs(rows[k8, 5] - (0.7 + 0.01 * math.sin(80.0))) < 1e-15 and rows[k8, 6] == 0.65, \
        f"gamma at t = 8 s exactly: {rows[k8, 5:7]}"


def test_bias_fault():
    """effectiveness 1, no ripple, bias b: tauOut = tauIn + b from the onset, tauIn before."""
    values = {"effectiveness[1]": 1.0, "effectiveness[2]": 1.0, "rippleAmplitude[1]": 0.0,
              "bias[1]": 2.5, "bias[2]": -3.0, "tOnset[1]": 1.0, "tOnset[2]": 2.0}
    rows = run_fault(values, 3.0)
    t = rows[:, 0]
    b1 = np.where(t >= 1.0, 2.5, 0.0)
    b2 = np.where(t >= 2.0, -3.0, 0.0)
    assert np.abs(rows[:, 3] - (rows[:, 1] + b1)).max() < 1e-13
    assert np.abs(rows[:, 4] - (rows[:, 2] + b2)).max() < 1e-13
    assert np.all(rows[:, 5:7] == 1.0)


def test_effectiveness_and_ripple_of_both_joints():
    """gamma_i = effectiveness_i + rippleAmplitude_i sin(rippleOmega_i t) from tOnset_i on."""
    values = {"effectiveness[1]": 0.5, "effectiveness[2]": 0.8, "rippleAmplitude[1]": 0.2,
              "rippleAmplitude[2]": -0.15, "rippleOmega[1]": 7.0, "rippleOmega[2]": 3.0,
              "bias[1]": 0.4, "bias[2]": 0.0, "tOnset[1]": 0.25, "tOnset[2]": 1.3}
    rows = run_fault(values, 2.0)
    t = rows[:, 0]
    g1 = np.where(t >= 0.25, 0.5 + 0.2 * np.sin(7.0 * t), 1.0)
    g2 = np.where(t >= 1.3, 0.8 - 0.15 * np.sin(3.0 * t), 1.0)
    assert np.abs(rows[:, 5] - g1).max() < 1e-13
    assert np.abs(rows[:, 6] - g2).max() < 1e-13
    assert np.abs(rows[:, 3] - (g1 * rows[:, 1] + np.where(t >= 0.25, 0.4, 0.0))).max() < 1e-12
    assert np.abs(rows[:, 4] - g2 * rows[:, 2]).max() < 1e-12


def test_per_joint_onset_times():
    """Each joint's fault starts at its own tOnset, on the first sample t_k >= tOnset."""
    values = {"tOnset[1]": 3.0, "tOnset[2]": 5.5}
    rows = run_fault(values, 7.0)
    t = rows[:, 0]
    first1 = t[np.argmax(rows[:, 5] != 1.0)]
    first2 = t[np.argmax(rows[:, 6] != 1.0)]
    assert (first1, first2) == (3.0, 5.5)
    assert np.all(rows[t < 5.5, 6] == 1.0) and np.all(rows[t >= 5.5, 6] == 0.65)


def test_total_failure_delivers_no_torque():
    """effectiveness = 0 (no ripple, no bias): gamma = 0 and tauOut = 0 from the onset."""
    values = {"effectiveness[1]": 0.0, "effectiveness[2]": 0.0, "rippleAmplitude[1]": 0.0,
              "tOnset[1]": 0.5, "tOnset[2]": 0.75}
    rows = run_fault(values, 1.0)
    t = rows[:, 0]
    assert np.all(rows[t >= 0.5, 3] == 0.0) and np.all(rows[t >= 0.5, 5] == 0.0)
    assert np.all(rows[t >= 0.75, 4] == 0.0) and np.all(rows[t >= 0.75, 6] == 0.0)
    assert np.all(rows[t < 0.5, 3] == rows[t < 0.5, 1])
    assert np.all(rows[t < 0.75, 4] == rows[t < 0.75, 2])


def test_stuck_actuator_holds_the_input_at_the_onset():
    """stuck[i]: tauOut holds tauIn at the onset, gamma = 0; the other joint is unaffected.

    Joint 1's onset is on the grid (0.5 s: the value set at t = 0.5 is held); joint 2's is
    between two points (0.7004 s): the input in effect then is the one set at t = 0.700 and
    held over [0.700, 0.701].
    """
    values = {"stuck[1]": True, "stuck[2]": True, "rippleAmplitude[1]": 0.0,
              "tOnset[1]": 0.5, "tOnset[2]": 0.7004}
    rows = run_fault(values, 1.5)
    t = rows[:, 0]
    k1, k2 = int(round(0.5 / H)), int(round(0.700 / H))
    held1, held2 = rows[k1, 1], rows[k2, 2]
    assert np.all(rows[t >= 0.5, 3] == held1), "joint 1 does not hold tauIn(0.5)"
    assert np.all(rows[t >= 0.5, 5] == 0.0)
    assert np.all(rows[t < 0.5, 3] == rows[t < 0.5, 1])
    after2 = t > 0.7004
    assert np.all(rows[after2, 4] == held2), "joint 2 does not hold the input of [0.700, 0.701]"
    assert np.all(rows[after2, 6] == 0.0)
    assert np.all(rows[t <= 0.7, 4] == rows[t <= 0.7, 2])
    assert np.ptp(rows[after2, 2]) > 1.0, "the input must keep moving for the test to mean much"


def test_stuck_value_is_the_local_variable_tauStuck():
    """tauStuck (local, discrete) reports the held value after the onset."""
    values = {"stuck[1]": True, "tOnset[1]": 0.2, "tOnset[2]": 100.0}
    with FmuDriver("ActuatorFault") as fmu:
        fmu.initialize(values)
        out = run_cs(fmu, 0.4, H, ("tauOut[1]", "tauStuck[1]"),
                     lambda t, _y: {"tauIn[1]": tau_in(t)[0], "tauIn[2]": tau_in(t)[1]})
    t = out[:, 0]
    assert np.all(out[t >= 0.2, 2] == tau_in(0.2)[0])
    assert np.all(out[t >= 0.2, 1] == out[t >= 0.2, 2])


def test_model_exchange_fault_is_a_time_event():
    """ME under fmpy: the onsets are time events; gamma and tauOut follow (58) at every output.

    The input is a constant start value (2 N m on both joints), so every output row is
    gamma(t) * 2 with gamma from ``fault58``; the onset row t = 8 s must already be faulted.
    """
    res = simulate_fmu(str(fmu_file("ActuatorFault")), fmi_type="ModelExchange", solver="CVode",
                       stop_time=10.0, output_interval=1e-3, record_events=False,
                       start_values={"tauIn[1]": 2.0, "tauIn[2]": 2.0},
                       output=list(OUTPUTS))
    expected = np.array([fault58(t) for t in res["time"]])
    assert len(res["time"]) == 10001
    assert np.abs(res["gamma[1]"] - expected[:, 0]).max() < 1e-13
    assert np.abs(res["gamma[2]"] - expected[:, 1]).max() < 1e-13
    assert np.abs(res["tauOut[1]"] - 2.0 * expected[:, 0]).max() < 1e-12
    k8 = int(np.flatnonzero(res["time"] == 8.0)[0])
    assert res["gamma[2]"][k8] == 0.65 and res["gamma[2]"][k8 - 1] == 1.0
