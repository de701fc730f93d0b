"""The master against a monolithic scipy simulation of the same sampled-data loop.

The reference (tests/support/closed_loop.py's simulate) integrates cosim.aftc.arm.ArmModel with solve_ivp
(DOP853, rtol 1e-11) sample by sample with the PD torque held, the disturbance (56) evaluated
inside the integrator, the desired trajectory (57) in closed form (not cosim.aftc.references); the
master runs the TwoLinkArm FMU, the Reference57 source and the same PD law in Python.
"""

from __future__ import annotations

import numpy as np

from conftest import ROOT, fmu_file
from support.pd_for_tests import sampled_loop_scipy, write_scenario

from cosim.engine.build import build
from cosim.engine.scenario import load

PD_FILE = ROOT / "tests" / "support" / "pd_for_tests.py"

LOOP = """
name: pd_loop
time: {{start: 0, stop: {stop}, step: 0.001}}
components:
  ref: {{source: reference57}}
  ctl:
    python: "{pd}:SimplePD"
    period: {period}
    parameters: {{kp: 100.0, kd: 20.0}}
  arm:
    fmu: "{arm}"
    parameters: {{disturbance: true}}
    start: {{q: [1.0, 1.0]}}
connections:
  - ref.qRef -> ctl.qRef
  - ref.dqRef -> ctl.dqRef
  - ref.ddqRef -> ctl.ddqRef
  - arm.q -> ctl.q
  - arm.dq -> ctl.dq
  - ctl.tau -> arm.tau
record: {{variables: [arm.q, ctl.tau]}}
"""


def run_loop(tmp_path, stop, period):
    """Run the PD loop scenario through the scenario loader and the master."""
    text = LOOP.format(stop=stop, period=period, pd=PD_FILE, arm=fmu_file("TwoLinkArm"))
    path = write_scenario(tmp_path, text)
    result = build(load(path), path).master.run()
    assert result.error is None, result.error
    return result


def max_q_error(result, qs):
    """Largest |q_master - q_scipy| over both joints and every sample, rad."""
    q = np.column_stack([result.column("arm.q[1]"), result.column("arm.q[2]")])
    return float(np.max(np.abs(q - np.array(qs))))


def test_pd_loop_matches_scipy_to_1e_6_rad(tmp_path):
    """Controller every 1 ms, torque held, 2 s (the transient from e(0) = [0.8, -1])."""
    result = run_loop(tmp_path, stop=2.0, period=0.001)
    times, qs = sampled_loop_scipy(2.0, 0.001)
    np.testing.assert_allclose(result.time, times, atol=1e-12)
    error = max_q_error(result, qs)
    print(f"max |q - q_scipy| = {error:.3g} rad")
    assert error <= 1e-6


def test_two_rate_loop_matches_scipy(tmp_path):
    """Controller at 2 ms, arm at 1 ms (torque held over two arm steps)."""
    result = run_loop(tmp_path, stop=1.0, period=0.002)
    times, qs = sampled_loop_scipy(1.0, 0.001, controller_every=2)
    error = max_q_error(result, qs)
    print(f"two-rate: max |q - q_scipy| = {error:.3g} rad")
    assert error <= 1e-6


def test_two_rate_differs_from_single_rate(tmp_path):
    """The 2 ms controller is really sampled at 2 ms: its torque changes only every other step
    and the trajectory departs from the 1 ms loop by more than the comparison tolerance."""
    slow = run_loop(tmp_path, stop=0.2, period=0.002)
    fast = run_loop(tmp_path, stop=0.2, period=0.001)
    tau = slow.column("ctl.tau[1]")
    assert np.all(tau[1::2] == tau[0:-1:2])
    assert np.max(np.abs(slow.column("arm.q[1]") - fast.column("arm.q[1]"))) > 1e-5


def test_fmu_at_twice_the_base_step_equals_a_run_at_that_step(tmp_path):
    """Multi-rate: arm and controller every 2 ms on a 1 ms base gives, at the even samples, the
    run with a 2 ms base step (same fmi2DoStep calls), and holds the arm's outputs in between."""
    fine = LOOP.format(stop=0.2, period=0.002, pd=PD_FILE, arm=fmu_file("TwoLinkArm"))
    fine = fine.replace('fmu: "', 'period: 0.002\n    fmu: "')
    coarse = LOOP.format(stop=0.2, period=0.002, pd=PD_FILE, arm=fmu_file("TwoLinkArm"))
    coarse = coarse.replace("step: 0.001", "step: 0.002")
    a = build(load(write_scenario(tmp_path, fine, "a.yaml")), tmp_path / "a.yaml").master.run()
    b = build(load(write_scenario(tmp_path, coarse, "b.yaml")), tmp_path / "b.yaml").master.run()
    assert a.error is None and b.error is None
    q_fine, q_coarse = a.column("arm.q[1]"), b.column("arm.q[1]")
    assert len(q_fine) == 201 and len(q_coarse) == 101
    np.testing.assert_array_equal(q_fine[::2], q_coarse)
    np.testing.assert_array_equal(q_fine[1::2], q_fine[0:-1:2])


def test_section5_scenario_matches_scipy_through_the_fault_onset():
    """scenarios/section5.yaml to 8.5 s (fault (58) from 8 s, disturbance (56)) against scipy:
    the same controller class stepped every 1 ms by tests/support/closed_loop.py's simulate, the reference
    (57) in closed form, Gamma(t) of (58) applied to its torque, the arm integrated with solve_ivp
    at rtol 1e-11."""
    from support.closed_loop import reference57, simulate
    from support.reference_laws import disturbance56, fault58
    from cosim.aftc.controllers.pd import ComputedTorquePd

    path = ROOT / "scenarios" / "section5.yaml"
    stop, h = 8.5, 1e-3
    result = build(load(path, [f"time.stop={stop}"]), path).master.run()
    assert result.error is None, result.error
    r = simulate(ComputedTorquePd(), stop, period=h, reference=reference57, q0=(1.0, 1.0),
                 disturbance=disturbance56, fault=fault58, rtol=1e-11, atol=1e-12)
    assert not r["diverged"] and np.all(np.isfinite(r["q"]))
    qs = [tuple(q) for q in r["q"]]
    error = max_q_error(result, qs)
    print(f"section5 to {stop} s: max |q - q_scipy| = {error:.3g} rad")
    assert error <= 1e-6
