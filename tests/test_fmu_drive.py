"""HarmonicDrive.fmu against the closed forms of docs/models.md (Section 6's harmonic drives).

Per joint: tauSat = clamp(tauRef, -tauMax, tauMax), saturated = |tauRef| > tauMax, the first
order lag Tlag der(tauLag) = tauSat - tauLag with tauLag(0) = tauSat(0), tauMotor = tauLag / ratio
and tau = tauLag - fv dq - fc tanh(dq / dqSmooth).
"""

from __future__ import annotations

import math

import numpy as np
from fmpy import simulate_fmu

from conftest import fmu_file
from support.fmu_helpers import FmuDriver, run_cs

H = 1e-3
OUTPUTS = ("tau[1]", "tau[2]", "tauMotor[1]", "tauMotor[2]", "saturated[1]", "saturated[2]",
           "tauLag[1]", "tauLag[2]")
TAU_MAX = (51.2, 16.0)   # Section 6: 0.64 and 0.32 N m motor torque times the ratio
RATIO = (80.0, 50.0)


def drive_run(values: dict, t_end: float, source):
    """Rows (t, inputs..., OUTPUTS...) at every communication point, inputs from ``source``."""
    applied = []

    def inputs(t, _y):
        u = source(t)
        applied.append(u)
        return u

    with FmuDriver("HarmonicDrive") as fmu:
        fmu.initialize(values)
        out = run_cs(fmu, t_end, H, OUTPUTS, inputs)
    names = list(applied[0])
    u = np.array([[a[n] for n in names] for a in applied])
    return out, dict(zip(names, u.T))


def test_saturation_limits_and_flags():
    """A ramp of tauRef through +-80 N m: tau = clamp(tauRef, +-tauMax), saturated flags."""
    ramp = lambda t: {"tauRef[1]": -80.0 + 160.0 * t, "tauRef[2]": 60.0 - 120.0 * t}
    out, u = drive_run({}, 1.0, ramp)
    for i in range(2):
        ref = u[f"tauRef[{i + 1}]"]
        expected = np.clip(ref, -TAU_MAX[i], TAU_MAX[i])
        assert np.abs(out[:, 1 + i] - expected).max() < 1e-12, f"tau[{i + 1}]"
        assert np.all(out[:, 5 + i] == (np.abs(ref) > TAU_MAX[i])), f"saturated[{i + 1}]"
        assert np.abs(out[:, 3 + i] - expected / RATIO[i]).max() < 1e-14, f"tauMotor[{i + 1}]"
        assert out[:, 1 + i].max() == TAU_MAX[i] and out[:, 1 + i].min() == -TAU_MAX[i]


def test_saturation_boundary_is_strict():
    """|tauRef| = tauMax exactly is not saturated; the next double above it is."""
    with FmuDriver("HarmonicDrive") as fmu:
        fmu.initialize({})
        for value, flag in ((51.2, 0.0), (math.nextafter(51.2, 100.0), 1.0),
                            (-51.2, 0.0), (math.nextafter(-51.2, -100.0), 1.0)):
            fmu.set({"tauRef[1]": value})
            tau, sat = fmu.get(["tau[1]", "saturated[1]"])
            assert sat == flag, f"tauRef = {value!r}: saturated = {sat}"
            assert tau == math.copysign(51.2, value)


def test_other_limits_and_ratios():
    """Non-default tauMax and ratio reach the outputs."""
    values = {"tauMax[1]": 10.0, "tauMax[2]": 3.0, "ratio[1]": 100.0, "ratio[2]": 7.5}
    out, u = drive_run(values, 0.2, lambda t: {"tauRef[1]": 20.0 * math.sin(40 * t),
                                               "tauRef[2]": -5.0 * math.cos(30 * t)})
    for i, (lim, ratio) in enumerate(((10.0, 100.0), (3.0, 7.5))):
        expected = np.clip(u[f"tauRef[{i + 1}]"], -lim, lim)
        assert np.abs(out[:, 1 + i] - expected).max() < 1e-12
        assert np.abs(out[:, 3 + i] - expected / ratio).max() < 1e-14
        assert np.any(out[:, 5 + i] == 1.0) and np.any(out[:, 5 + i] == 0.0)


def test_first_order_lag_matches_its_closed_form():
    """Held step after tauLag(0) = tauSat(0): tauLag = tauSat + (tau0 - tauSat) exp(-t / Tlag).

    Joint 1 steps from 10 to 30 N m (unsaturated), joint 2 from -5 to 100 N m, which saturates
    at 16 N m: the lag follows the clamped value. tauLag(0) is set by the input's start value.
    """
    tlag = (0.05, 0.2)
    values = {"Tlag[1]": tlag[0], "Tlag[2]": tlag[1], "tauRef[1]": 10.0, "tauRef[2]": -5.0}
    out, _ = drive_run(values, 1.0, lambda t: {"tauRef[1]": 30.0, "tauRef[2]": 100.0})
    t = out[:, 0]
    worst = 0.0
    for i, (tau0, tau_sat) in enumerate(((10.0, 30.0), (-5.0, 16.0))):
        expected = tau_sat + (tau0 - tau_sat) * np.exp(-t / tlag[i])
        worst = max(worst, np.abs(out[:, 7 + i] - expected).max())
        assert np.abs(out[:, 1 + i] - out[:, 7 + i]).max() == 0.0, "no friction: tau = tauLag"
        assert np.abs(out[:, 3 + i] - out[:, 7 + i] / RATIO[i]).max() < 1e-14
    print(f"lag: worst deviation from the closed form {worst:.2e} N.m")
    assert out[0, 7] == 10.0 and out[0, 8] == -5.0, "tauLag(0) = tauSat(0)"
    assert worst < 1e-9
    assert np.all(out[:, 6] == 1.0), "joint 2's request exceeds tauMax from t = 0"


def test_friction_matches_viscous_plus_smoothed_coulomb():
    """tau = tauLag - fv dq - fc tanh(dq / dqSmooth) over a speed sweep through 0."""
    fv, fc, smooth = (0.5, 0.3), (1.0, 0.4), 0.02
    values = {"fv[1]": fv[0], "fv[2]": fv[1], "fc[1]": fc[0], "fc[2]": fc[1], "dqSmooth": smooth}
    sweep = lambda t: {"tauRef[1]": 5.0, "tauRef[2]": -3.0,
                       "dq[1]": -2.0 + 4.0 * t, "dq[2]": 0.1 * math.sin(50.0 * t)}
    out, u = drive_run(values, 1.0, sweep)
    for i, tau_ref in enumerate((5.0, -3.0)):
        dq = u[f"dq[{i + 1}]"]
        expected = tau_ref - fv[i] * dq - fc[i] * np.tanh(dq / smooth)
        assert np.abs(out[:, 1 + i] - expected).max() < 1e-12, f"tau[{i + 1}]"
        assert np.all(out[:, 3 + i] == tau_ref / RATIO[i]), "tauMotor excludes the friction"


def test_model_exchange_lag_derivative():
    """ME: der(tauLag) = (tauSat - tauLag) / Tlag at arbitrary states and inputs."""
    rng = np.random.default_rng(3)
    with FmuDriver("HarmonicDrive", kind="ME") as fmu:
        fmu.initialize({"Tlag[1]": 0.05, "Tlag[2]": 0.2})
        fmu.fmu.newDiscreteStates()
        fmu.fmu.enterContinuousTimeMode()
        for _ in range(50):
            ref = rng.uniform(-80.0, 80.0, 2)
            x = rng.uniform(-60.0, 60.0, 2)
            fmu.set({"tauRef[1]": ref[0], "tauRef[2]": ref[1]})
            dx = fmu.derivatives(rng.uniform(0, 10), list(x))
            for i, tlag in enumerate((0.05, 0.2)):
                sat = min(max(ref[i], -TAU_MAX[i]), TAU_MAX[i])
                assert math.isclose(dx[i], (sat - x[i]) / tlag, rel_tol=1e-14, abs_tol=1e-12)


def test_model_exchange_lag_under_cvode():
    """ME under fmpy's CVODE: a step of tauRef at 0.1 s (an input event) and the lag's closed form.

    tauRef steps from 10 to 30 N m on joint 1 and from 0 to 100 N m on joint 2 (saturating at
    16); tauLag(t) = tauSat + (tau0 - tauSat) exp(-(t - 0.1) / Tlag) after the step. CVODE at
    rtol 1e-10 controls only its local error: 1e-6 N m is a loose bound on its global error
    that a wrong time constant (1e-4 relative moves tauLag by ~1e-3 N m) still violates.
    """
    rows = [(0.0, 10.0, 0.0), (0.1, 10.0, 0.0), (0.1, 30.0, 100.0), (1.0, 30.0, 100.0)]
    signals = np.array([r + (0.0, 0.0) for r in rows],
                       dtype=[("time", float), ("tauRef[1]", float), ("tauRef[2]", float),
                              ("dq[1]", float), ("dq[2]", float)])
    res = simulate_fmu(str(fmu_file("HarmonicDrive")), fmi_type="ModelExchange", solver="CVode",
                       relative_tolerance=1e-10, stop_time=1.0, output_interval=1e-3,
                       record_events=False, start_values={"Tlag[1]": 0.05, "Tlag[2]": 0.2},
                       input=signals, output=["tauLag[1]", "tauLag[2]", "saturated[2]"])
    t = res["time"]
    after = t > 0.1 + 1e-12
    worst = 0.0
    for i, (tau0, tau_sat, tlag) in enumerate(((10.0, 30.0, 0.05), (0.0, 16.0, 0.2))):
        lag = res[f"tauLag[{i + 1}]"]
        assert np.all(lag[t < 0.1 - 1e-12] == tau0)
        closed = tau_sat + (tau0 - tau_sat) * np.exp(-(t[after] - 0.1) / tlag)
        worst = max(worst, np.abs(lag[after] - closed).max())
    print(f"ME lag under CVODE: worst deviation from the closed form {worst:.2e} N.m")
    assert worst < 1e-6
    assert np.all(res["saturated[2]"][after] == 1.0)
