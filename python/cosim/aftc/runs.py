"""One scenario's run with the co-simulation master, reduced to the signals the study's tables
and figures need (:class:`Run`, :func:`run_scenario`); :mod:`cosim.aftc.compare` lays runs out
as tables, :mod:`cosim.aftc.figures` draws them."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cosim.engine.errors import Interrupted, ScenarioError
from cosim.engine.signals import window_mask

from .indexes import TRANSIENT

LABELS = {"AftcIsm": "AFTC-ISM", "RftcIsm": "RFTC-ISM", "Anftsmc": "ANFTSMC", "Fibc": "FIBC",
          "ComputedTorquePd": "PD (computed torque)"}
"""Row labels by controller class, as the paper names them."""

LOST_TRACKING = 0.5
"""rad: a run whose |e_i| exceeds this after the transient (t > 3 s) has lost tracking."""


@dataclass
class Run:
    """One scenario's run, reduced to the signals the tables and figures need.

    Attributes
    ----------
    file : Path
        The scenario file.
    name, label : str
        Scenario name and row label (the controller as the paper names it).
    status : str
        ``"ok"`` or ``"failed"``; ``error`` holds the reason.
    t : ndarray
        Sample times, s.
    q, q_ref, e, de, tau : ndarray, shape (n, 2)
        Joint positions and reference (rad), errors (rad, rad/s), requested torque (N.m).
    S : ndarray or None
        Sliding variable, when the controller has one.
    saturated : ndarray or None
        The drive's saturation flags, when a drive is in the loop.
    tau_max : tuple or None
        The drive's torque limits, N.m.
    indexes : dict
        Ep, Ev, Es, Etau over the scenario's metrics window.
    info : dict
        The controller's readings: class, coupling, warnings.
    interrupted : bool
        Stopped by Ctrl-C or SIGTERM.
    """

    file: Path
    name: str
    label: str
    status: str
    t: np.ndarray
    q: np.ndarray
    q_ref: np.ndarray
    e: np.ndarray
    de: np.ndarray
    tau: np.ndarray
    S: np.ndarray | None
    saturated: np.ndarray | None
    tau_max: tuple | None
    indexes: dict
    info: dict
    window: tuple
    wall_time: float
    error: str | None = None
    extra: dict = field(default_factory=dict)
    interrupted: bool = False

    @property
    def tracks(self) -> bool:
        """Ran to the end, finite, and |e_i| < LOST_TRACKING after the transient."""
        late = window_mask(self.t, TRANSIENT)
        return (self.status == "ok" and bool(np.all(np.isfinite(self.e)))
                and bool(np.all(np.isfinite(self.tau)))
                and float(np.max(np.abs(self.e[late]), initial=0.0)) < LOST_TRACKING)


def controller_info(function) -> dict:
    """What a run's summary must say about the controller: class, readings, warnings."""
    if hasattr(function, "summary"):
        return function.summary()
    return {"class": type(function).__name__, "warnings": list(getattr(function, "warnings", []))}


PLANT_MODELS = {"arm": "TwoLinkArm", "drive": "HarmonicDrive"}
"""The plant FMUs a study reads, by role, as their modelIdentifier names them."""


def _find(master, predicate):
    """The first component satisfying ``predicate``, or None."""
    return next((c for c in master.components.values() if predicate(c)), None)


def _model(master, role: str):
    """The FMU component of ``role`` (PLANT_MODELS), or None."""
    return _find(master, lambda c: c.kind == "fmu" and c.md.coSimulation.modelIdentifier == PLANT_MODELS[role])


def _source(master, component: str, variable: str):
    """The component whose output feeds ``component.variable``, or None."""
    link = master.links.get((component, variable))
    return master.components[link[0]] if link else None


def _columns(result, component, base):
    """The recorded ``component.base[1]``, ``[2]`` as an (n, 2) array, or None."""
    names = [f"{component}.{base}[{i}]" for i in (1, 2)]
    if not all(n in result.names for n in names):
        return None
    return np.column_stack([result.column(n) for n in names])


def _tau_max(built, drive):
    """The drive's torque limits: the scenario's ``tauMax`` or the FMU's start values."""
    value = built.scenario.components[drive.name].parameters.get("tauMax")
    if value is None:
        value = [float(drive.variables[f"tauMax[{i}]"].start) for i in (1, 2)]
    return tuple(float(v) for v in (value if isinstance(value, list) else [value, value]))


def _extras(result, controller):
    """The ISM parts tau0, tau1, tau2 and mu (n, 2) and the estimates k0_hat, k1_hat (n,) when
    recorded."""
    extra = {name: _columns(result, controller, name) for name in ("tau0", "tau1", "tau2", "mu")}
    for name in ("k0_hat", "k1_hat"):
        full = f"{controller}.{name}"
        extra[name] = result.column(full) if full in result.names else None
    return extra


def run_scenario(path, overrides=(), name=None) -> Run:
    """Load, build and run one scenario with the master; reduce its result to a :class:`Run`.

    Parameters
    ----------
    path : str or Path
        Scenario file.
    overrides : sequence of str
        ``PATH=VALUE`` assignments, as ``cosim run --set``.
    name : str, optional
        Replaces the scenario's name in the tables (sweeps and ablations).

    Raises
    ------
    ScenarioError
        The scenario cannot run, or has no tracking controller with e, de and tau outputs.
    """
    from cosim.engine.run import execute, prepare

    from .controllers.common import TrackingController

    path = Path(path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)   # kept in the controller's `warnings`
        built = prepare(path, list(overrides))
    master = built.master
    ctrl = _find(master, lambda c: c.kind == "python" and isinstance(c.function, TrackingController))
    if ctrl is None:
        raise ScenarioError("components", "no controller from cosim.aftc.controllers to compare", str(path))
    arm, drive = _model(master, "arm"), _model(master, "drive")
    ref = _source(master, ctrl.name, "qRef[1]")
    outcome = execute(built)
    result = outcome.recording
    if not len(result.time):
        raise result.error          # a RunError: the run failed before its first sample
    indexes = dict(outcome.fields.get("metrics", {}))
    window = outcome.fields.get("metrics_window") or (TRANSIENT, built.scenario.time.stop)
    e = _columns(result, ctrl.name, "e")
    de = _columns(result, ctrl.name, "de")
    tau = _columns(result, ctrl.name, "tau")
    if e is None or de is None or tau is None:
        raise ScenarioError("record.variables", f"{ctrl.name}.e, .de and .tau must be recorded", str(path))
    info = controller_info(ctrl.function)
    return Run(
        file=path, name=name or built.scenario.name, label=LABELS.get(info["class"], info["class"]),
        status=result.status, t=np.asarray(result.time), q=_columns(result, arm.name, "q") if arm else None,
        q_ref=_columns(result, ref.name, "qRef") if ref else None, e=e, de=de, tau=tau,
        S=_columns(result, ctrl.name, "S"), saturated=_columns(result, drive.name, "saturated") if drive else None,
        tau_max=_tau_max(built, drive) if drive else None, indexes=indexes, info=info,
        window=tuple(window), wall_time=result.wall_time,
        error=str(result.error) if result.error is not None else None,
        extra=dict(_extras(result, ctrl.name), tau_applied=_columns(result, drive.name, "tau") if drive else None),
        interrupted=isinstance(result.error, Interrupted),
    )
