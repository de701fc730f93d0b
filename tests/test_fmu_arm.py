"""TwoLinkArm.fmu against scipy integrations of the same equations (1), (52)-(56).

The reference is ``cosim.aftc.arm.ArmModel`` (an independent statement of the equations in Python)
integrated by scipy's DOP853 at rtol 1e-11, atol 1e-13, piece by piece between the instants
where the torques change, with the disturbance (56) evaluated inside the integrator.

The torques are piecewise constant on the communication grid: every 0.1 s a sampled PD law with
gravity compensation computes them from the state at that instant (the FMU's outputs for the
FMU, the reference's own state for scipy), and they are held for the next 0.1 s. An open-loop
torque sequence would let the unforced arm (an inverted double pendulum at q = [1, 1]) fall and
spin, amplifying any 1e-10 difference by orders of magnitude; the held feedback keeps the motion
within about [0.5, 1.5] rad, so the comparison measures the integrators, not chaos.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

from conftest import fmu_file
from cosim.aftc.arm import ArmModel
from support.reference_laws import disturbance56
from support.fmu_helpers import FmuDriver, run_cs

H = 1e-3          # communication step, s (the paper's 1 ms sampling period)
HOLD = 0.1        # the prescribed torques change every HOLD seconds
KP, KD = 40.0, 25.0
OUTPUTS = ("q[1]", "q[2]", "dq[1]", "dq[2]", "ddq[1]", "ddq[2]", "Ekin", "dGen[1]", "dGen[2]")
Q_TOL = 1e-7      # rad: the agreement bound for q over 20 s


PER_PIECE = int(round(HOLD / H))


def target(j: int) -> tuple[float, float]:
    """Set point of the sampled PD law during piece ``j``: a new value every 2 s."""
    k = j // int(round(2.0 / HOLD))
    return (1.0 + 0.4 * math.sin(1.3 * k), 1.0 - 0.5 * math.cos(0.9 * k))


def held_torque(arm: ArmModel, j: int, x) -> tuple[float, float]:
    """Torque tau held over piece ``j``: PD toward ``target(j)`` plus G(q) of (54), from x(t_j)."""
    r = target(j)
    G = arm.G((x[0], x[1]))
    return tuple(KP * (r[i] - x[i]) - KD * x[2 + i] + G[i] for i in range(2))


def held_input_d(j: int) -> tuple[float, float]:
    """External disturbance input d held over piece ``j``: an arbitrary step signal."""
    return (0.3 * math.sin(0.77 * j), -0.2 * math.cos(0.31 * j))


def rhs(arm: ArmModel, dist: dict | None):
    """State derivative of (1) for scipy; ``dist`` holds the (56) parameters or None (off)."""

    def f(t, x, tau, d):
        dg = disturbance56(t, **dist) if dist is not None else (0.0, 0.0)
        a = arm.ddq((x[0], x[1]), (x[2], x[3]), (tau[0] + d[0] + dg[0], tau[1] + d[1] + dg[1]))
        return (x[2], x[3], a[0], a[1])

    return f


def reference(arm: ArmModel, x0, t_end: float, dist: dict | None, method: str = "DOP853"):
    """scipy solution at every communication point k H, integrated piece by piece.

    Piece ``j`` spans [j PER_PIECE H, (j + 1) PER_PIECE H] with the inputs held. Returns
    ``(t, x)``: times and states [q1, q2, dq1, dq2] at every communication point.
    """
    f = rhs(arm, dist)
    n_pieces = int(round(t_end / HOLD))
    x = np.array(x0, dtype=float)
    ts, xs = [0.0], [x.copy()]
    for j in range(n_pieces):
        t_eval = [(j * PER_PIECE + i) * H for i in range(PER_PIECE + 1)]
        sol = solve_ivp(f, (t_eval[0], t_eval[-1]), x, method=method, rtol=1e-11, atol=1e-13,
                        t_eval=t_eval, args=(held_torque(arm, j, x), held_input_d(j)))
        assert sol.success, sol.message
        ts.extend(sol.t[1:])
        xs.extend(sol.y.T[1:])
        x = sol.y[:, -1]
    return np.array(ts), np.array(xs)


def fmu_run(arm: ArmModel, x0, t_end: float, values: dict):
    """TwoLinkArm in Co-Simulation with the same held inputs, computed from its outputs.

    Returns ``(out, u)``: rows (t, OUTPUTS) per communication point and the inputs
    (tau1, tau2, d1, d2) in effect there.
    """
    held = []

    def inputs(t, y):
        k = int(round(t / H))
        if k % PER_PIECE == 0:
            j = k // PER_PIECE
            held.append((*held_torque(arm, j, y[:4]), *held_input_d(j)))
        else:
            held.append(held[-1])
        u = held[-1]
        return {"tau[1]": u[0], "tau[2]": u[1], "d[1]": u[2], "d[2]": u[3]}

    start = {"q[1]": x0[0], "q[2]": x0[1], "dq[1]": x0[2], "dq[2]": x0[3], **values}
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize(start)
        out = run_cs(fmu, t_end, H, OUTPUTS, inputs)
    return out, np.array(held)


def check_algebraic_outputs(arm: ArmModel, out, u, dist: dict | None):
    """ddq, Ekin and dGen at each communication point from the FMU's own q, dq: (1), (56)."""
    worst = {"ddq": 0.0, "Ekin": 0.0, "dGen": 0.0}
    for row, (tau1, tau2, d1, d2) in zip(out, u):
        t, q, dq = row[0], row[1:3], row[3:5]
        dg = disturbance56(t, **dist) if dist is not None else (0.0, 0.0)
        ddq = arm.ddq(q, dq, (tau1 + d1 + dg[0], tau2 + d2 + dg[1]))
        worst["ddq"] = max(worst["ddq"], abs(row[5] - ddq[0]), abs(row[6] - ddq[1]))
        worst["Ekin"] = max(worst["Ekin"], abs(row[7] - arm.kinetic_energy(q, dq)))
        worst["dGen"] = max(worst["dGen"], abs(row[8] - dg[0]), abs(row[9] - dg[1]))
    print("algebraic outputs, worst absolute deviation:", worst)
    assert worst["ddq"] < 1e-10, worst
    assert worst["Ekin"] < 1e-11, worst
    # dGen: t = k H and the FMU's own time may differ by a few ulps (4e-15 s at 20 s), which
    # moves 0.5 sin(200 pi t) by up to 0.5 * 628 * 4e-15 per ulp.
    assert worst["dGen"] < 1e-11, worst


# (56) with the FMU's default dOmegaHF of docs/models.md (200 pi rounded to 628.3185307179587).
SECTION5_DIST = dict(amp=(2.0, 1.0), omega=(1.0, 2.0), amp_hf=0.5, omega_hf=628.3185307179587)


@pytest.mark.slow
def test_section5_cosimulation_matches_scipy_over_20_s():
    """Section 5 defaults, disturbance on, q(0) = [1, 1]: |q_FMU - q_scipy| < 1e-7 rad to 20 s.

    dq is compared to 1e-6 rad/s. The 100 Hz term of (56) must act at every integrator stage:
    sampled once per communication step and held, it moves q by about 3e-6 rad and dq by about
    4e-5 rad/s within 2 s (scipy against scipy), far outside both bounds.
    """
    arm = ArmModel()
    x0 = (1.0, 1.0, 0.0, 0.0)
    t_ref, x_ref = reference(arm, x0, 20.0, SECTION5_DIST)
    out, u = fmu_run(arm, x0, 20.0, {"disturbance": True})
    assert np.allclose(out[:, 0], t_ref, rtol=0, atol=1e-12)
    err_q = np.abs(out[:, 1:3] - x_ref[:, :2]).max()
    err_dq = np.abs(out[:, 3:5] - x_ref[:, 2:]).max()
    excursion = np.ptp(x_ref[:, :2], axis=0)
    print(f"max |q error| = {err_q:.3e} rad, max |dq error| = {err_dq:.3e} rad/s, "
          f"q excursion {excursion} rad, torques held in [{u[:, :2].min():.1f}, "
          f"{u[:, :2].max():.1f}] N.m")
    assert excursion.min() > 0.3, "the test motion is too small to be meaningful"
    assert err_q < Q_TOL
    assert err_dq < 10 * Q_TOL
    check_algebraic_outputs(arm, out, u, SECTION5_DIST)


@pytest.mark.slow
def test_coriolis_as_printed_matches_scipy():
    """`coriolisAsPrinted=true` integrates (53) as printed (ArmModel(coriolis_as_printed=True))."""
    arm = ArmModel(coriolis_as_printed=True)
    x0 = (1.0, 1.0, 0.3, -0.4)
    t_ref, x_ref = reference(arm, x0, 5.0, SECTION5_DIST)
    out, u = fmu_run(arm, x0, 5.0, {"disturbance": True, "coriolisAsPrinted": True})
    err_q = np.abs(out[:, 1:3] - x_ref[:, :2]).max()
    consistent = reference(ArmModel(), x0, 5.0, SECTION5_DIST)[1]
    gap = np.abs(consistent[:, :2] - x_ref[:, :2]).max()
    print(f"printed C: max |q error| = {err_q:.3e} rad; printed vs consistent C differ by "
          f"{gap:.3e} rad")
    assert err_q < Q_TOL
    assert gap > 1e3 * Q_TOL, "the two Coriolis forms should be distinguishable here"
    check_algebraic_outputs(arm, out, u, SECTION5_DIST)


def test_every_parameter_reaches_the_equations():
    """Non-default values of all (55), (56) parameters and tolerances, 3 s against scipy."""
    values = {"m1": 0.4, "m2": 1.2, "l1": 0.9, "l2": 0.7, "J1": 4.0, "J2": 3.5, "g": 9.81,
              "dAmp[1]": 1.5, "dAmp[2]": 0.5, "dOmega[1]": 1.7, "dOmega[2]": 2.9,
              "dAmpHF": 0.3, "dOmegaHF": 300.0, "rtol": 1e-11, "atol": 1e-13,
              "disturbance": True}
    arm = ArmModel(m1=0.4, m2=1.2, l1=0.9, l2=0.7, J1=4.0, J2=3.5, g=9.81)
    dist = dict(amp=(1.5, 0.5), omega=(1.7, 2.9), amp_hf=0.3, omega_hf=300.0)
    x0 = (0.8, 1.2, -0.2, 0.1)
    t_ref, x_ref = reference(arm, x0, 3.0, dist)
    out, u = fmu_run(arm, x0, 3.0, values)
    err_q = np.abs(out[:, 1:3] - x_ref[:, :2]).max()
    print(f"non-default parameters: max |q error| = {err_q:.3e} rad")
    assert err_q < Q_TOL
    check_algebraic_outputs(arm, out, u, dist)


def test_disturbance_off_gives_zero_dgen():
    """`disturbance=false`: dGen = 0 and the motion is that of (1) without (56)."""
    arm = ArmModel()
    x0 = (1.0, 1.0, 0.0, 0.0)
    t_ref, x_ref = reference(arm, x0, 2.0, None)
    out, u = fmu_run(arm, x0, 2.0, {"disturbance": False})
    assert np.all(out[:, 8:10] == 0.0)
    assert np.abs(out[:, 1:3] - x_ref[:, :2]).max() < Q_TOL
    check_algebraic_outputs(arm, out, u, None)


def test_variable_communication_steps_match_scipy():
    """canHandleVariableCommunicationStepSize: steps from 0.05 to 20 ms, 2 s against scipy.

    The torque is held at G(q(0)) so that only (56) and the inputs d move the arm; the
    communication points are irregular, the equations the same, so q must agree as before.
    """
    arm = ArmModel()
    x0 = (1.0, 1.0, 0.0, 0.0)
    tau = arm.G(x0[:2])
    rng = np.random.default_rng(11)
    steps = rng.choice([5e-5, 3e-4, 1e-3, 1.7e-3, 7e-3, 2e-2], size=400)
    times = np.concatenate([[0.0], np.cumsum(steps)])
    f = rhs(arm, SECTION5_DIST)
    sol = solve_ivp(f, (0.0, times[-1]), x0, method="DOP853", rtol=1e-11, atol=1e-13,
                    t_eval=times, args=(tau, (0.0, 0.0)))
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize({"q[1]": 1.0, "q[2]": 1.0, "disturbance": True,
                        "tau[1]": tau[0], "tau[2]": tau[1]})
        q = [fmu.get(["q[1]", "q[2]"])]
        for t, h in zip(times[:-1], steps):
            fmu.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            q.append(fmu.get(["q[1]", "q[2]"]))
    err = np.abs(np.array(q) - sol.y[:2].T).max()
    print(f"variable steps over {times[-1]:.3f} s: max |q error| = {err:.3e} rad")
    assert err < Q_TOL


# -- Model Exchange ---------------------------------------------------------------------------

def test_model_exchange_derivatives_match_equation_1():
    """fmi2GetDerivatives at random (t, q, dq, tau, d) is [dq, M^-1 (tau + d + dGen - C dq - G)]."""
    rng = np.random.default_rng(7)
    arm = ArmModel()
    with FmuDriver("TwoLinkArm", kind="ME") as fmu:
        fmu.initialize({"disturbance": True})
        fmu.fmu.newDiscreteStates()
        fmu.fmu.enterContinuousTimeMode()
        worst = 0.0
        for _ in range(200):
            t = rng.uniform(0.0, 20.0)
            x = rng.uniform(-3.0, 3.0, 4)
            tau, d = rng.uniform(-50.0, 50.0, 2), rng.uniform(-5.0, 5.0, 2)
            fmu.set({"tau[1]": tau[0], "tau[2]": tau[1], "d[1]": d[0], "d[2]": d[1]})
            dx = fmu.derivatives(t, list(x))
            dg = disturbance56(t)
            ddq = arm.ddq(x[:2], x[2:], (tau[0] + d[0] + dg[0], tau[1] + d[1] + dg[1]))
            expected = np.array([x[2], x[3], ddq[0], ddq[1]])
            worst = max(worst, np.abs(np.array(dx) - expected).max() / (1 + np.abs(expected).max()))
    print(f"ME derivatives: worst relative deviation {worst:.2e}")
    assert worst < 1e-13


def test_model_exchange_derivatives_along_a_path_match_equation_1():
    """fmi2GetDerivatives along a path of nearby (t, q), as an integrator asks for them: the FMU
    then takes the joint angles' and (56)'s slow angles' sines and cosines from kept angles by
    angle addition (fmus/TwoLinkArm/model.c, near_sincos), and one sincos call each time an
    angle has moved 1/64 rad from its kept one; both ways agree with (1) and (56) to rounding."""
    arm = ArmModel()
    direction = np.array([0.9, -1.3])
    with FmuDriver("TwoLinkArm", kind="ME") as fmu:
        fmu.initialize({"disturbance": True, "tau[1]": 3.0, "tau[2]": -2.0})
        fmu.fmu.newDiscreteStates()
        fmu.fmu.enterContinuousTimeMode()
        worst = 0.0
        for k in range(400):  # q moves 0.36 and 0.52 rad: both ways, many times over
            t, q, dq = 3.0 + 1e-3 * k, np.array([0.4, -0.7]) + 1e-3 * k * direction, direction
            dx = fmu.derivatives(t, [*q, *dq])
            dg = disturbance56(t)
            ddq = arm.ddq(q, dq, (3.0 + dg[0], -2.0 + dg[1]))
            worst = max(worst, np.abs(np.array(dx[2:]) - ddq).max() / (1 + np.abs(ddq).max()))
    print(f"ME derivatives along a path: worst relative deviation {worst:.2e}")
    assert worst < 1e-14


@pytest.mark.slow
def test_model_exchange_cvode_matches_scipy():
    """ME under fmpy's CVODE (BDF, rtol 1e-10) agrees with scipy over 20 s to 1e-7 rad.

    The torques are constant start values of the inputs: fmpy then sets them once and CVODE sees
    a smooth right-hand side with no input interpolation or input events, so the only difference
    is the integrators'. Constant torques cannot hold the arm near the unstable q = [1, 1], so
    tau = G(q*) makes q* = [-1.2, 0.4] (both links below the horizontal) a stable equilibrium and
    the arm starts 0.1 rad away from it: it swings (q2 over about 2 rad, pushed by (56)) without
    falling over, and errors are not amplified. CVODE controls only its local error (abstol =
    rtol * nominal); its global error here is a few 1e-8 rad, while an equation or parameter
    error of 1e-4 relative shows up far above the bound (printed figure).
    """
    arm = ArmModel()
    q_star = (-1.2, 0.4)
    tau = arm.G(q_star)
    x0 = (q_star[0] + 0.1, q_star[1] - 0.1, 0.0, 0.0)
    t_end = 20.0
    start = {"q[1]": x0[0], "q[2]": x0[1], "disturbance": True, "tau[1]": tau[0],
             "tau[2]": tau[1]}
    res = simulate_fmu(str(fmu_file("TwoLinkArm")), fmi_type="ModelExchange", solver="CVode",
                       relative_tolerance=1e-10, stop_time=t_end, output_interval=1e-2,
                       start_values=start, output=["q[1]", "q[2]"], record_events=False)
    sol = solve_ivp(rhs(arm, SECTION5_DIST), (0.0, t_end), x0, method="DOP853", rtol=1e-11,
                    atol=1e-13, t_eval=res["time"], args=(tau, (0.0, 0.0)))
    err = max(np.abs(res["q[1]"] - sol.y[0]).max(), np.abs(res["q[2]"] - sol.y[1]).max())
    heavier = ArmModel(m2=1.5 * (1 + 1e-4))
    sol_h = solve_ivp(rhs(heavier, SECTION5_DIST), (0.0, t_end), x0, method="DOP853",
                      rtol=1e-11, atol=1e-13, t_eval=res["time"], args=(tau, (0.0, 0.0)))
    sensitivity = np.abs(sol_h.y[:2] - sol.y[:2]).max()
    print(f"ME/CVODE: max |q error| = {err:.3e} rad over {t_end} s, q range "
          f"{np.ptp(sol.y[:2], axis=1)} rad; a 1e-4 change of m2 moves q by {sensitivity:.3e}")
    assert len(res["time"]) == int(round(t_end / 1e-2)) + 1
    assert err < Q_TOL


# -- kinetic energy: passivity of the consistent Coriolis matrix ------------------------------

def free_motion_energy(coriolis_as_printed: bool):
    """20 s of tau = d = 0, g = 0, disturbance off from dq(0) != 0: Ekin and 0.5 dq' M dq."""
    values = {"g": 0.0, "disturbance": False, "coriolisAsPrinted": coriolis_as_printed,
              "q[1]": 1.0, "q[2]": 1.0, "dq[1]": 0.8, "dq[2]": -1.2}
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize(values)
        out = run_cs(fmu, 20.0, H, ("q[1]", "q[2]", "dq[1]", "dq[2]", "Ekin"))
    arm = ArmModel(g=0.0, coriolis_as_printed=coriolis_as_printed)
    recomputed = np.array([arm.kinetic_energy(r[1:3], r[3:5]) for r in out])
    return out, out[:, 5], recomputed


def test_kinetic_energy_is_conserved_with_the_consistent_coriolis_matrix():
    """With Mdot - 2C skew-symmetric and no forces, 0.5 dq' M dq is constant: relative 1e-8."""
    out, ekin, recomputed = free_motion_energy(False)
    e0 = recomputed[0]
    drift_fmu = np.abs(ekin - e0).max() / e0
    drift_recomputed = np.abs(recomputed - e0).max() / e0
    print(f"E(0) = {e0:.6f} J; relative drift over 20 s: Ekin output {drift_fmu:.2e}, "
          f"0.5 dq'M dq from q, dq {drift_recomputed:.2e}; q travelled "
          f"{np.ptp(out[:, 1:3], axis=0)} rad")
    assert np.ptp(out[:, 2]) > 1.0, "the arm should move"
    assert drift_fmu < 1e-8
    assert drift_recomputed < 1e-8


def test_kinetic_energy_drifts_with_the_printed_coriolis_matrix():
    """(53) as printed is not passivity-consistent: the same free motion changes Ekin."""
    _, ekin, recomputed = free_motion_energy(True)
    e0 = recomputed[0]
    drift_fmu = np.abs(ekin - e0).max() / e0
    drift_recomputed = np.abs(recomputed - e0).max() / e0
    print(f"printed C: relative drift of Ekin over 20 s {drift_fmu:.3e} "
          f"(recomputed {drift_recomputed:.3e})")
    assert drift_fmu > 1e-4
    assert drift_recomputed > 1e-4
