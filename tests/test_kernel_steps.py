"""Whole steps in the C kernel (``kernel_steps``) when only FMUs are due.

- Bit for bit: every all-FMU chain (fault -> drive -> arm with constant inputs, single- and
  multi-rate, Gauss-Seidel and Jacobi; the all-FMU Section 5 AFTC-ISM loop) and a chain with a
  slow Python component mixed in give exactly the samples of the per-step path
  (``Schedule._python_steps``, the loop every step went through before).
- Against scipy: the sampled fault (58) -> drive (saturation, friction) -> arm chain, each
  component held between its own samples, integrated by solve_ivp at tight tolerance.
- Failures raised in C (an FMU's status, a non-finite output) name the same component, call and
  time, and keep the same samples, as on the per-step path.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import ROOT, fmu_file
from support.closed_loop import drive_torque
from support.pd_for_tests import write_scenario
from support.reference_laws import fault58

from cosim.aftc.arm import ArmModel
from cosim.engine.build import build
from cosim.engine.fmu_base import FmuComponent
from cosim.engine.loop import Schedule
from cosim.engine.scenario import load

TAU_IN = (30.0, -8.0)       # N m, the fault's constant (unconnected) input
TAU_MAX = (20.0, 16.0)      # N m: joint 1 saturates
FV, FC = (0.5, 0.3), (0.2, 0.1)
ONSET = 0.3                 # s, fault (58) onset
STOP = 0.6


def chain(algorithm="gauss-seidel", periods=(1, 1, 1), stop=STOP, every=1):
    """fault -> drive -> arm; the fault's input is held at its start value ``TAU_IN``."""
    fault, drive, arm = (f"period: {p * 0.001:.3f}" for p in periods)
    return f"""name: chain
time: {{stop: {stop}, step: 0.001}}
algorithm: {algorithm}
components:
  fault:
    fmu: "{fmu_file("ActuatorFault")}"
    {fault}
    parameters: {{tOnset: [{ONSET}, {ONSET}]}}
    start: {{tauIn: [{TAU_IN[0]}, {TAU_IN[1]}]}}
  drive:
    fmu: "{fmu_file("HarmonicDrive")}"
    {drive}
    parameters: {{tauMax: [{TAU_MAX[0]}, {TAU_MAX[1]}], fv: [{FV[0]}, {FV[1]}], fc: [{FC[0]}, {FC[1]}]}}
  arm:
    fmu: "{fmu_file("TwoLinkArm")}"
    {arm}
    start: {{q: [1.0, 0.5]}}
connections:
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq
  - drive.tau -> arm.tau
record: {{interval: {every * 0.001:.3f}}}
"""


def run(path, overrides=(), per_step=False, monkeypatch=None):
    """Run a scenario file; ``per_step`` sends every step through the Python closures."""
    if not per_step:
        return build(load(path, list(overrides)), path).master.run()
    with monkeypatch.context() as patch:
        patch.setattr(Schedule, "_steps", Schedule._python_steps)
        return build(load(path, list(overrides)), path).master.run()


def assert_same(a, b):
    """Same samples, bit for bit, and the same outcome."""
    assert a.names == b.names
    assert np.array_equal(a.time, b.time)
    assert a.data.shape == b.data.shape
    assert np.array_equal(a.data, b.data, equal_nan=True)
    assert str(a.error) == str(b.error) and a.steps == b.steps


def no_python_steps(monkeypatch):
    """Make any step taken in Python an error (proof that the run stayed in C)."""
    def refuse(self, first, end):
        raise AssertionError(f"step {first} ran in Python")
    monkeypatch.setattr(Schedule, "_python_steps", refuse)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("periods, every", [((1, 1, 1), 1), ((3, 2, 1), 1), ((2, 4, 1), 7)])
def test_all_fmu_chain_equals_the_per_step_path(tmp_path, monkeypatch, algorithm, periods, every):
    path = write_scenario(tmp_path, chain(algorithm, periods, every=every))
    reference = run(path, per_step=True, monkeypatch=monkeypatch)
    no_python_steps(monkeypatch)
    whole = run(path)
    assert whole.error is None and reference.error is None
    assert_same(whole, reference)
    assert whole.data.shape[0] == len(range(0, 601, every)) + (1 if 600 % every else 0)


def held_chain_scipy(periods=(1, 1, 1), stop=STOP, h=1e-3):
    """The same sampled chain in plain Python and scipy: at each step k, the fault (if due)
    gives gamma(t_k) TAU_IN, the drive (if due) saturates it and subtracts the friction at
    dq(t_k), and the arm integrates (1) over [t_k, t_k + h] with that torque held."""
    arm = ArmModel(m1=0.5, m2=1.5, l1=1.0, l2=0.8, J1=5.0, J2=5.0, g=9.8)
    x = np.array([1.0, 0.5, 0.0, 0.0])
    p_fault, p_drive, _ = periods
    tau_out = tau = None
    states = [x.copy()]
    for k in range(round(stop / h)):
        t = k * h
        if k % p_fault == 0:
            gamma = fault58(t, ONSET)
            tau_out = (gamma[0] * TAU_IN[0], gamma[1] * TAU_IN[1])
        if k % p_drive == 0:
            tau = drive_torque(tau_out, (x[2], x[3]), TAU_MAX, FV, FC, 0.01)

        def f(_, y, tau=tau):
            ddq = arm.ddq((y[0], y[1]), (y[2], y[3]), tau)
            return [y[2], y[3], ddq[0], ddq[1]]
        x = solve_ivp(f, (t, t + h), x, method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
        states.append(x.copy())
    return np.array(states)


@pytest.mark.parametrize("periods", [(1, 1, 1), (3, 2, 1)])
def test_all_fmu_chain_in_c_matches_scipy(tmp_path, monkeypatch, periods):
    """Fault onset at 0.3 s and saturation of joint 1, multi-rate holds: within 1e-9 rad."""
    text = chain("gauss-seidel", periods).replace("start: {q: [1.0, 0.5]}",
                                                  "start: {q: [1.0, 0.5]}\n    parameters: {disturbance: false}")
    path = write_scenario(tmp_path, text)
    no_python_steps(monkeypatch)
    result = run(path)
    assert result.error is None, result.error
    got = np.column_stack([result.column(f"arm.{v}[{i}]") for v in ("q", "dq") for i in (1, 2)])
    expected = held_chain_scipy(periods)
    error = np.max(np.abs(got[:, :2] - expected[:, :2]))
    print(f"periods {periods}: max |q - q_scipy| = {error:.3g} rad")
    assert error <= 1e-9
    assert np.max(np.abs(got[:, 2:] - expected[:, 2:])) <= 1e-8


def test_section5_all_fmu_aftc_ism_equals_the_per_step_path(monkeypatch):
    """The four-FMU loop of scenarios/section5_fmu/aftc_ism.yaml over 20 s: the switching law
    amplifies any difference of rounding, so equality here is equality of every call."""
    path = ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml"
    reference = run(path, per_step=True, monkeypatch=monkeypatch)
    no_python_steps(monkeypatch)
    whole = run(path)
    assert whole.error is None
    assert_same(whole, reference)


SLOW_GAIN = ROOT / "tests" / "support" / "pd_for_tests.py"


def mixed(python_period: int) -> str:
    """The chain with a Python gain (due every ``python_period`` steps) feeding the fault."""
    text = chain("gauss-seidel", (1, 1, 1))
    return text.replace("components:\n", f"""components:
  gain:
    python: "{SLOW_GAIN}:Gain"
    period: {python_period * 0.001:.3f}
    parameters: {{k: 2.0}}
  src: {{source: step, parameters: {{time: 0.1, before: 0.0, after: [10.0, -4.0]}}, period: 0.005}}
""").replace("connections:\n", "connections:\n  - src.y -> gain.u\n  - gain.y -> fault.tauIn\n")


@pytest.mark.parametrize("python_period", [5, 1])
def test_python_components_mixed_in_equal_the_per_step_path(tmp_path, monkeypatch, python_period):
    """Steps without a Python component due run in C, the others in Python: same samples."""
    path = write_scenario(tmp_path, mixed(python_period))
    reference = run(path, per_step=True, monkeypatch=monkeypatch)
    whole = run(path)
    assert whole.error is None
    assert_same(whole, reference)
    assert np.ptp(whole.column("arm.q[1]")) > 1e-3  # the torque step moved the arm


def discard_from(self_component, t_fail):
    """Replace an FMU's fmi2DoStep by one returning fmi2Discard from ``t_fail`` on."""
    prototype = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                 ctypes.c_int)
    real = self_component.do_step

    def do_step(comp, t, h, flag):
        if t >= t_fail - 1e-12:
            return 2
        return real(ctypes.c_void_p(comp), ctypes.c_double(t), ctypes.c_double(h), flag)
    self_component.do_step = prototype(do_step)


def nan_after(self_component, calls):
    """Replace an FMU's fmi2GetReal by one writing NaN into its first value after ``calls``."""
    prototype = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t,
                                 ctypes.POINTER(ctypes.c_double))
    real, count = self_component.get_real, [0]

    def get_real(comp, vr, n, values):
        status = real(ctypes.c_void_p(comp), ctypes.c_void_p(vr), ctypes.c_size_t(n), values)
        count[0] += 1
        if count[0] > calls:
            values[0] = math.nan
        return status
    self_component.get_real = prototype(get_real)


@pytest.mark.parametrize("name, sabotage, argument, call, time", [
    ("arm", discard_from, 0.25, "fmi2DoStep", 0.25),
    ("drive", discard_from, 0.4, "fmi2DoStep", 0.4),
    ("fault", nan_after, 100, "fmi2GetReal", 0.1),
])
@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_failure_in_c_names_component_call_and_time(tmp_path, monkeypatch, name, sabotage,
                                                     argument, call, time, algorithm):
    path = write_scenario(tmp_path, chain(algorithm))
    original = FmuComponent._bind_raw_functions

    def bind(self):
        original(self)
        if self.name == name:
            sabotage(self, argument)
    monkeypatch.setattr(FmuComponent, "_bind_raw_functions", bind)
    whole = run(path)
    assert whole.error is not None
    error = whole.error
    assert (error.component, error.call) == (name, call)
    assert error.time == pytest.approx(time, abs=1e-12)
    reference = run(path, per_step=True, monkeypatch=monkeypatch)
    assert_same(whole, reference)
