"""Helpers of the Modelica tests: the benches of ``AFTC.Examples`` restated in Python, their
simulation with rumoca, and a Model Exchange run of the FMUs driven by scipy.

Each bench of ``modelica/AFTC/Examples`` appears here a second time, written independently of
the Modelica text: the same instances, parameters, start values and prescribed inputs. The tests
run the Modelica bench with rumoca and compare it with this statement, integrated by scipy
(``tests/test_modelica.py``) or applied to the FMUs (``tests/test_modelica_fmu.py``).
"""

from __future__ import annotations

import ctypes
import functools
import math
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[2]
MODELICA = ROOT / "modelica"
PACKAGE = MODELICA / "AFTC"
RUMOCA_TOLERANCES = dict(solver="rk-like", rtol=1e-12, atol=1e-14)
"""Solver and tolerances of every rumoca run of the tests: its defaults are loose, and its
default solver (BDF) stays about 100 times above the tolerance on the arm."""
SCIPY_TOLERANCES = dict(rtol=1e-11, atol=1e-12)
"""Tolerances of every scipy reference integration and Model Exchange run."""

Inputs = Callable[[float], Mapping[str, float]]


@dataclass(frozen=True)
class Instance:
    """One model instance of a bench, in the FMUs' terms.

    Parameters
    ----------
    name : str
        Instance name in the Modelica bench (``arm``, ``drive``, ...).
    fmu : str
        The FMU stating the same model: ``TwoLinkArm``, ``HarmonicDrive`` or ``ActuatorFault``.
    parameters : mapping of str to float or bool
        Parameters that differ from the defaults of docs/models.md, by FMU variable name.
    starts : mapping of str to float
        Start values of states that differ from 0, by FMU variable name.
    inputs : callable
        ``inputs(t)`` returns the value at time ``t`` of every input that is not bound to
        another instance (see ``Bench.connections``), by FMU variable name.
    outputs : tuple of str
        The outputs the tests compare.
    """

    name: str
    fmu: str
    parameters: Mapping[str, float | bool] = field(default_factory=dict)
    starts: Mapping[str, float] = field(default_factory=dict)
    inputs: Inputs = lambda t: {}
    outputs: tuple[str, ...] = ()


@dataclass(frozen=True)
class Bench:
    """A bench of ``AFTC.Examples``: its instances, horizon and output interval (s), and the
    connections between instances (inputs bound to another instance's outputs)."""

    name: str
    stop: float
    dt: float
    instances: tuple[Instance, ...]
    connections: tuple[tuple[str, str], ...] = ()
    """(source, target) pairs such as ("arm.dq[1]", "drive.dq[1]"), in an order where each
    source is known when its connection comes."""

    @property
    def grid(self) -> np.ndarray:
        """The sample times 0, dt, ..., stop."""
        return np.linspace(0.0, self.stop, int(round(self.stop / self.dt)) + 1)


ARM_OUTPUTS = ("q[1]", "q[2]", "dq[1]", "dq[2]", "ddq[1]", "ddq[2]", "Ekin", "dGen[1]", "dGen[2]")
DRIVE_OUTPUTS = ("tau[1]", "tau[2]", "tauMotor[1]", "tauMotor[2]", "saturated[1]", "saturated[2]")
FAULT_OUTPUTS = ("tauOut[1]", "tauOut[2]", "gamma[1]", "gamma[2]")


def _arm_bench_inputs(t: float) -> dict[str, float]:
    """ArmBench: tau = [11.4 + 3 sin 2t, 0.8 + cos t], d = 0."""
    return {"tau[1]": 11.4 + 3 * math.sin(2 * t), "tau[2]": 0.8 + math.cos(t), "d[1]": 0.0, "d[2]": 0.0}


def _printed_bench_inputs(t: float) -> dict[str, float]:
    """ArmPrintedCoriolisBench: tau = [14.4 + 4 sin t, 7.3 + 2 sin 3t], d = [0.3 sin 5t, 0.2 cos 7t]."""
    return {
        "tau[1]": 14.4 + 4 * math.sin(t),
        "tau[2]": 7.3 + 2 * math.sin(3 * t),
        "d[1]": 0.3 * math.sin(5 * t),
        "d[2]": 0.2 * math.cos(7 * t),
    }


def _scara_bench_inputs(t: float) -> dict[str, float]:
    """ScaraBench: tau = [4 sin t, -2 cos 1.5t], d = 0."""
    return {"tau[1]": 4 * math.sin(t), "tau[2]": -2 * math.cos(1.5 * t), "d[1]": 0.0, "d[2]": 0.0}


def _drive_bench_inputs(t: float) -> dict[str, float]:
    """DriveBench: tauRef = [80 sin 2t, 20 sin 3t], dq = [2 sin t, 0.05 cos t/2]."""
    return {
        "tauRef[1]": 80 * math.sin(2 * t),
        "tauRef[2]": 20 * math.sin(3 * t),
        "dq[1]": 2 * math.sin(t),
        "dq[2]": 0.05 * math.cos(0.5 * t),
    }


def _fault_inputs_a(t: float) -> dict[str, float]:
    """FaultBench58 and FaultKindsBench.stuckAndBias: tauIn = [10 sin t + 3, 5 cos 2t]."""
    return {"tauIn[1]": 10 * math.sin(t) + 3, "tauIn[2]": 5 * math.cos(2 * t)}


def _fault_inputs_b(t: float) -> dict[str, float]:
    """FaultKindsBench.totalFailure and .stuckFromStart: tauIn = [4 cos t, -2 + sin 5t]."""
    return {"tauIn[1]": 4 * math.cos(t), "tauIn[2]": -2 + math.sin(5 * t)}


def _chain_drive_inputs(t: float) -> dict[str, float]:
    """ScaraChainBench.drive: tauRef = [60 sin t, 20 cos 2t]; dq comes from the arm."""
    return {"tauRef[1]": 60 * math.sin(t), "tauRef[2]": 20 * math.cos(2 * t)}


def _no_disturbance(t: float) -> dict[str, float]:
    """d = 0 for an arm whose tau comes from another instance."""
    return {"d[1]": 0.0, "d[2]": 0.0}


CHAIN_CONNECTIONS = (
    ("arm.dq[1]", "drive.dq[1]"), ("arm.dq[2]", "drive.dq[2]"),
    ("drive.tau[1]", "fault.tauIn[1]"), ("drive.tau[2]", "fault.tauIn[2]"),
    ("fault.tauOut[1]", "arm.tau[1]"), ("fault.tauOut[2]", "arm.tau[2]"),
)

BENCHES: dict[str, Bench] = {
    bench.name: bench
    for bench in (
        Bench("ArmBench", 10.0, 0.01, (
            Instance("arm", "TwoLinkArm", {"disturbance": True}, {"q[1]": -1.0, "q[2]": -0.5},
                     _arm_bench_inputs, ARM_OUTPUTS),
        )),
        Bench("ArmPrintedCoriolisBench", 10.0, 0.01, (
            Instance("arm", "TwoLinkArm", {"coriolisAsPrinted": True},
                     {"q[1]": -1.2, "q[2]": 0.3, "dq[1]": 0.4, "dq[2]": -0.2},
                     _printed_bench_inputs, ARM_OUTPUTS),
        )),
        Bench("ScaraBench", 20.0, 0.01, (
            Instance("arm", "TwoLinkArm", {"g": 0.0}, {}, _scara_bench_inputs, ARM_OUTPUTS),
        )),
        Bench("DriveBench", 10.0, 0.01, (
            Instance("drive", "HarmonicDrive",
                     {"Tlag[1]": 0.05, "Tlag[2]": 0.0, "fv[1]": 0.1, "fv[2]": 0.05,
                      "fc[1]": 0.5, "fc[2]": 0.2},
                     {}, _drive_bench_inputs, DRIVE_OUTPUTS),
        )),
        Bench("FaultBench58", 20.0, 0.01, (
            Instance("fault", "ActuatorFault", {}, {}, _fault_inputs_a, FAULT_OUTPUTS),
        )),
        Bench("FaultKindsBench", 10.0, 0.01, (
            Instance("stuckAndBias", "ActuatorFault",
                     {"stuck[1]": True, "effectiveness[1]": 0.7, "effectiveness[2]": 0.5,
                      "rippleAmplitude[1]": 0.0, "rippleAmplitude[2]": 0.1,
                      "rippleOmega[1]": 0.0, "rippleOmega[2]": 3.0,
                      "bias[2]": 1.5, "tOnset[1]": 2.5, "tOnset[2]": 4.0},
                     {}, _fault_inputs_a, FAULT_OUTPUTS),
            Instance("totalFailure", "ActuatorFault",
                     {"effectiveness[1]": 0.0, "effectiveness[2]": 0.0,
                      "rippleAmplitude[1]": 0.0, "rippleAmplitude[2]": 0.0,
                      "rippleOmega[1]": 0.0, "rippleOmega[2]": 0.0,
                      "tOnset[1]": 0.0, "tOnset[2]": 6.0},
                     {}, _fault_inputs_b, FAULT_OUTPUTS),
            Instance("stuckFromStart", "ActuatorFault",
                     {"stuck[1]": True, "stuck[2]": True, "tOnset[1]": 0.0, "tOnset[2]": 7.25},
                     {}, _fault_inputs_b, FAULT_OUTPUTS),
        )),
        Bench("ScaraChainBench", 10.0, 0.01, (
            Instance("arm", "TwoLinkArm", {"g": 0.0}, {}, _no_disturbance, ARM_OUTPUTS),
            Instance("drive", "HarmonicDrive",
                     {"Tlag[1]": 0.02, "Tlag[2]": 0.02, "fv[1]": 0.5, "fv[2]": 0.2,
                      "fc[1]": 1.0, "fc[2]": 0.5},
                     {}, _chain_drive_inputs, DRIVE_OUTPUTS),
            Instance("fault", "ActuatorFault", {"tOnset[1]": 4.0, "tOnset[2]": 4.0}, {},
                     lambda t: {}, FAULT_OUTPUTS),
        ), CHAIN_CONNECTIONS),
    )
}
"""The benches of AFTC.Examples, stated independently of their Modelica text."""


# --- rumoca ------------------------------------------------------------------------------------


def load_example(name: str):
    """Compile ``AFTC.Examples.<name>`` with rumoca in a fresh session (a session that saw a
    failed compilation reports spurious duplicates afterwards)."""
    import rumoca

    session = rumoca.Session(roots=[str(MODELICA)])
    return session.load(str(PACKAGE / "Examples" / f"{name}.mo"), model=f"AFTC.Examples.{name}")


@functools.lru_cache(maxsize=None)
def simulate_example(name: str) -> dict[str, np.ndarray]:
    """Simulate a bench with rumoca at tight tolerances; returns the bench's grid (``"time"``)
    and every variable sampled on it (right limits at events)."""
    import rumoca

    bench = BENCHES[name]
    result = load_example(name).simulate(
        t=(0.0, bench.stop), dt=bench.dt, config=rumoca.SimConfig(**RUMOCA_TOLERANCES))
    rows = grid_rows(np.asarray(result.time), bench.grid)
    samples = {n: np.asarray(result[n])[rows] for n in result.names}
    samples["time"] = np.asarray(result.time)[rows]
    return samples


def grid_rows(time: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """Indices of the rows of a rumoca result at the grid times. An event adds a row at its
    time (left and right limits share one time): the last row of a time is taken."""
    last = np.searchsorted(time, grid + 1e-9, side="right") - 1
    if not np.allclose(time[last], grid, rtol=0.0, atol=1e-9):
        raise AssertionError("the rumoca result does not contain every grid time")
    return last


# --- independent references ---------------------------------------------------------------------


def arm_model(instance: Instance):
    """The cosim.aftc.arm.ArmModel with the instance's parameters."""
    from cosim.aftc.arm import ArmModel

    names = ("m1", "m2", "l1", "l2", "J1", "J2", "g")
    values = {n: float(instance.parameters[n]) for n in names if n in instance.parameters}
    printed = bool(instance.parameters.get("coriolisAsPrinted", False))
    return ArmModel(**values, coriolis_as_printed=printed)


def integrate_arm(instance: Instance, grid: np.ndarray) -> dict[str, np.ndarray]:
    """Equation (1) with the disturbance (56) integrated by scipy (DOP853, rtol 1e-11);
    returns q, dq, ddq, Ekin and dGen on the grid, by FMU output name."""
    from support.reference_laws import disturbance56

    arm = arm_model(instance)
    with_disturbance = bool(instance.parameters.get("disturbance", False))

    def torque(t):
        u = instance.inputs(t)
        dgen = disturbance56(t) if with_disturbance else (0.0, 0.0)
        return (u["tau[1]"] + u["d[1]"] + dgen[0], u["tau[2]"] + u["d[2]"] + dgen[1]), dgen

    def rhs(t, x):
        acc = arm.ddq(x[:2], x[2:], torque(t)[0])
        return (x[2], x[3], acc[0], acc[1])

    s = instance.starts
    x0 = [s.get("q[1]", 0.0), s.get("q[2]", 0.0), s.get("dq[1]", 0.0), s.get("dq[2]", 0.0)]
    sol = solve_ivp(rhs, (grid[0], grid[-1]), x0, method="DOP853", t_eval=grid, **SCIPY_TOLERANCES)
    if not sol.success:
        raise AssertionError(f"scipy reference of {instance.name} failed: {sol.message}")
    out = {"q[1]": sol.y[0], "q[2]": sol.y[1], "dq[1]": sol.y[2], "dq[2]": sol.y[3]}
    extra = np.array([_arm_algebraics(arm, t, x, torque) for t, x in zip(grid, sol.y.T)])
    for k, name in enumerate(("ddq[1]", "ddq[2]", "Ekin", "dGen[1]", "dGen[2]")):
        out[name] = extra[:, k]
    return out


def integrate_scara_chain(bench: Bench) -> dict[str, np.ndarray]:
    """ScaraChainBench stated in Python and integrated by scipy (DOP853, rtol 1e-11): the lag
    and friction of docs/models.md, the fault (58) (reference_laws.fault58 with the bench's onset),
    and equation (1) of cosim.aftc.arm; the integration restarts at the onset, where Gamma jumps.
    Returns q, dq and the drive's lag state on the grid."""
    from support.reference_laws import fault58

    arm_i, drive_i, fault_i = bench.instances
    arm, p = arm_model(arm_i), drive_i.parameters
    limits, onset = (51.2, 16.0), fault_i.parameters["tOnset[1]"]
    lag = [p["Tlag[1]"], p["Tlag[2]"]]

    def clamp(t):
        u = drive_i.inputs(t)
        return [min(max(u[f"tauRef[{i + 1}]"], -limits[i]), limits[i]) for i in range(2)]

    def rhs(t, x):
        dq, sat = x[2:4], clamp(t)
        tau = [x[4 + i] - p[f"fv[{i + 1}]"] * dq[i] - p[f"fc[{i + 1}]"] * math.tanh(dq[i] / 0.01)
               for i in range(2)]
        gamma = fault58(t, onset=onset)
        acc = arm.ddq(x[:2], dq, (gamma[0] * tau[0], gamma[1] * tau[1]))
        return (dq[0], dq[1], acc[0], acc[1], (sat[0] - x[4]) / lag[0], (sat[1] - x[5]) / lag[1])

    grid = bench.grid
    x0, pieces = [0.0, 0.0, 0.0, 0.0, *clamp(0.0)], []
    for t0, t1, times in ((0.0, onset, grid[grid < onset]), (onset, grid[-1], grid[grid >= onset])):
        sol = solve_ivp(rhs, (t0, t1), x0, method="DOP853", dense_output=True, **SCIPY_TOLERANCES)
        pieces.append(sol.sol(times))
        x0 = sol.y[:, -1]
    y = np.hstack(pieces)
    names = ("arm.q[1]", "arm.q[2]", "arm.dq[1]", "arm.dq[2]", "drive.tauLag[1]", "drive.tauLag[2]")
    return dict(zip(names, y))


def _arm_algebraics(arm, t, x, torque):
    """ddq, Ekin and dGen of the arm at one sample."""
    total, dgen = torque(t)
    acc = arm.ddq(x[:2], x[2:], total)
    return (acc[0], acc[1], arm.kinetic_energy(x[:2], x[2:]), dgen[0], dgen[1])


def clipped_sine_lag(times, amplitude, omega, limit, tlag):
    """Closed-form response of ``tlag x' = clamp(A sin wt, -L, L) - x``, ``x(0) = 0``.

    Between the instants where ``|A sin wt| = L`` the forcing is either the sine or a constant,
    and the linear lag has the exact solution of each: ``x = c + (x_s - c) exp(-(t - t_s)/T)``
    for a constant c, ``x = x_p(t) + (x_s - x_p(t_s)) exp(-(t - t_s)/T)`` for the sine, with the
    particular solution ``x_p = A (sin wt - wT cos wt) / (1 + (wT)^2)``.
    """
    times = np.asarray(times, dtype=float)
    breaks = _clip_breaks(amplitude, omega, limit, times[-1])
    values = np.empty_like(times)
    t_s, x_s, seg = 0.0, 0.0, 0
    for k, t in enumerate(times):
        while seg < len(breaks) and breaks[seg] <= t:
            x_s = _lag_segment(breaks[seg], t_s, x_s, amplitude, omega, limit, tlag)
            t_s, seg = breaks[seg], seg + 1
        values[k] = _lag_segment(t, t_s, x_s, amplitude, omega, limit, tlag)
    return values


def _clip_breaks(amplitude, omega, limit, stop):
    """Instants in (0, stop] where |A sin wt| crosses L."""
    a = math.asin(limit / amplitude)
    breaks = []
    k = 0
    while (k * math.pi + a) / omega <= stop:
        breaks += [(k * math.pi + a) / omega, (k * math.pi + math.pi - a) / omega]
        k += 1
    return [b for b in sorted(breaks) if 0.0 < b <= stop]


def _lag_segment(t, t_s, x_s, amplitude, omega, limit, tlag):
    """Exact lag state at t from x_s at t_s, the forcing being of one kind over [t_s, t]."""
    u_mid = amplitude * math.sin(omega * 0.5 * (t + t_s))
    decay = math.exp(-(t - t_s) / tlag)
    if abs(u_mid) > limit:
        c = math.copysign(limit, u_mid)
        return c + (x_s - c) * decay
    wt = omega * tlag
    def xp(s):
        return amplitude * (math.sin(omega * s) - wt * math.cos(omega * s)) / (1.0 + wt * wt)
    return xp(t) + (x_s - xp(t_s)) * decay


# --- FMUs through Model Exchange --------------------------------------------------------------


class FmuMember:
    """One FMU instance of a bench, with its Model Exchange calls.

    Parameters
    ----------
    fmu_path : Path
        The FMU file.
    instance : Instance
        Its configuration in the bench.
    """

    def __init__(self, fmu_path: Path, instance: Instance):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.instance = instance
        md = read_model_description(str(fmu_path))
        self.variables = {v.name: v.valueReference for v in md.modelVariables}
        self.unzipped = extract(str(fmu_path))
        self.fmu = FMU2Model(guid=md.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=md.modelExchange.modelIdentifier,
                             instanceName=instance.name)
        self.nx = md.numberOfContinuousStates
        self.x = np.zeros(max(self.nx, 1))
        self.dx = np.zeros(max(self.nx, 1))
        self._px = self.x.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        self._pdx = self.dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        self.input_names = list(instance.inputs(0.0))
        self.input_vrs = [self.vr(n) for n in self.input_names]

    def vr(self, name: str) -> int:
        """Value reference of a variable, by name."""
        if name not in self.variables:
            raise AssertionError(f"{self.instance.fmu}.fmu has no variable {name!r}")
        return self.variables[name]

    def get(self, names) -> list[float]:
        """Real values by name."""
        return self.fmu.getReal([self.vr(n) for n in names])

    def set(self, name: str, value: float) -> None:
        """Set one Real by name."""
        self.fmu.setReal([self.vr(name)], [value])

    def instantiate(self, t0: float) -> None:
        """Instantiate, set parameters and start values, enter initialization mode."""
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=t0)
        for name, value in {**self.instance.parameters, **self.instance.starts}.items():
            if isinstance(value, bool):
                self.fmu.setBoolean([self.vr(name)], [value])
            else:
                self.set(name, float(value))
        self.fmu.enterInitializationMode()

    def set_inputs(self, t: float) -> None:
        """Set the bench's own inputs u(t) (those not bound to another instance)."""
        if self.input_vrs:
            u = self.instance.inputs(t)
            self.fmu.setReal(self.input_vrs, [u[n] for n in self.input_names])

    def load(self, t: float, x) -> None:
        """Set time, the bench's own inputs u(t) and the states."""
        self.fmu.setTime(t)
        self.set_inputs(t)
        if self.nx:
            self.x[: self.nx] = x
            self.fmu.setContinuousStates(self._px, self.nx)

    def states(self) -> np.ndarray:
        """The FMU's continuous states."""
        if self.nx:
            self.fmu.getContinuousStates(self._px, self.nx)
        return self.x[: self.nx].copy()

    def derivatives(self) -> np.ndarray:
        """Derivatives of the continuous states at the values set."""
        if self.nx:
            self.fmu.getDerivatives(self._pdx, self.nx)
        return self.dx[: self.nx].copy()

    def event_iteration(self) -> float:
        """Iterate newDiscreteStates to a fixed point; returns the next time event (inf: none)."""
        while True:
            needed, terminate, _, _, defined, t_next = self.fmu.newDiscreteStates()
            if terminate:
                raise AssertionError(f"{self.instance.fmu}.fmu asked to terminate")
            if not needed:
                return t_next if defined else math.inf

    def close(self) -> None:
        """Terminate, free the instance and remove the unzipped FMU."""
        try:
            self.fmu.terminate()
            self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.unzipped, ignore_errors=True)


class ModelExchangeRun:
    """The FMUs of a bench driven together through their Model Exchange interfaces.

    scipy integrates all continuous states at once; at every right-hand-side call the exact
    inputs u(t) are set and the bench's connections are propagated in their listed order (each
    source must be known when its connection comes: a state, or an output of an FMU whose
    inputs are already set). Time events the FMUs announce (``nextEventTime``) end an
    integration interval and are handled in event mode at their instant.

    Parameters
    ----------
    bench : Bench
        The bench.
    fmu_path : callable
        ``fmu_path(name)`` gives the file of the FMU ``name``.
    """

    def __init__(self, bench: Bench, fmu_path: Callable[[str], Path]):
        self.bench = bench
        self.members = {}
        try:
            for instance in bench.instances:
                self.members[instance.name] = FmuMember(fmu_path(instance.fmu), instance)
        except BaseException:
            self.close()
            raise
        offsets = np.cumsum([0] + [m.nx for m in self.members.values()])
        self.slices = {name: slice(a, b) for name, a, b in zip(self.members, offsets, offsets[1:])}

    def _split(self, reference: str) -> tuple[FmuMember, str]:
        """``"arm.dq[1]"`` -> (the arm's member, ``"dq[1]"``)."""
        name, _, variable = reference.partition(".")
        return self.members[name], variable

    def _load(self, t: float, x) -> None:
        """Set time, inputs and states of every FMU, then propagate the connections."""
        for name, member in self.members.items():
            member.load(t, x[self.slices[name]])
        self._propagate()

    def _propagate(self) -> None:
        """Copy each connection's source to its target, in the listed order."""
        for source, target in self.bench.connections:
            src, src_name = self._split(source)
            dst, dst_name = self._split(target)
            dst.set(dst_name, src.get([src_name])[0])

    def rhs(self, t: float, x) -> np.ndarray:
        """Derivatives of all continuous states at (t, x)."""
        self._load(t, x)
        return np.concatenate([m.derivatives() for m in self.members.values()])

    def outputs_at(self, t: float, x) -> dict[str, float]:
        """The compared outputs at (t, x), by ``instance.output`` name."""
        self._load(t, x)
        values = {}
        for name, member in self.members.items():
            for output, value in zip(member.instance.outputs, member.get(member.instance.outputs)):
                values[f"{name}.{output}"] = value
        return values

    def start(self, t0: float) -> tuple[np.ndarray, float]:
        """Initialize every FMU; returns the states and the first time event."""
        for member in self.members.values():
            member.instantiate(t0)
        for member in self.members.values():
            member.set_inputs(t0)
        self._propagate()
        for member in self.members.values():
            member.fmu.exitInitializationMode()
        return self._events_done()

    def _events_done(self) -> tuple[np.ndarray, float]:
        """Event iteration of every FMU, then continuous-time mode; returns states, next event."""
        next_event = min(m.event_iteration() for m in self.members.values())
        for member in self.members.values():
            member.fmu.enterContinuousTimeMode()
        return np.concatenate([m.states() for m in self.members.values()]), next_event

    def run(self) -> dict[str, np.ndarray]:
        """Simulate over the bench's grid; returns the compared outputs on it (right limits at
        events), by ``instance.output`` name."""
        grid = self.bench.grid
        x, next_event = self.start(grid[0])
        rows, t, done = [], grid[0], 0
        while done < len(grid):
            at_event = next_event <= grid[-1]
            t_end = next_event if at_event else grid[-1]
            upto = int(np.searchsorted(grid, t_end - 1e-12, side="left")) if at_event else len(grid)
            samples, x = self._integrate(t, t_end, x, grid[done:upto])
            rows += [self.outputs_at(ts, xs) for ts, xs in samples]
            done, t = upto, t_end
            if at_event:
                x, following = self._handle_event(t_end, x)
                if following <= t_end:
                    raise AssertionError(f"time event at {t_end} s announced again")
                next_event = following
        return {name: np.array([r[name] for r in rows]) for name in rows[0]}

    def _integrate(self, t0, t1, x0, times):
        """States at the given times in [t0, t1] and at t1. Each sample ends an integration
        interval, so that no sample is read from an interpolant across a kink of the inputs
        (the drive's clamp has no event indicator)."""
        samples, t, x = [], t0, np.asarray(x0, dtype=float)
        for ts in [*times, t1]:
            if len(x) and ts > t:
                x = self._solve(t, ts, x)
                t = ts
            samples.append((ts, x))
        return samples[: len(times)], x

    def _solve(self, t0, t1, x0):
        """The states at t1 from x0 at t0."""
        sol = solve_ivp(self.rhs, (t0, t1), x0, method="DOP853", **SCIPY_TOLERANCES)
        if not sol.success:
            raise AssertionError(f"Model Exchange run of {self.bench.name}: {sol.message}")
        return sol.y[:, -1]

    def _handle_event(self, t, x):
        """A time event at t: event mode, discrete updates, back to continuous time."""
        self._load(t, x)
        for member in self.members.values():
            member.fmu.enterEventMode()
        self._propagate()
        return self._events_done()

    def close(self) -> None:
        """Terminate and free every FMU instance."""
        for member in self.members.values():
            member.close()
