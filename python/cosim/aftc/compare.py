"""``cosim compare``: run several scenarios and lay their results out as the paper's tables.

``cosim compare SCENARIO... [--out DIR] [--published table2|table4|none] [--set PATH=VALUE]``
runs each scenario with the co-simulation master and writes into DIR:

- ``<table>.csv`` and ``<table>.md``: one row per controller, the indexes (66)-(67) next to the
  published values of Table 2 (Section 5) or Table 4 (Section 6) and their ratio;
- ``fault.csv`` / ``fault.md``: peak and RMS of each joint's position error before the fault
  (3 s < t <= onset) and after it (onset < t <= stop);
- ``saturation.csv`` / ``saturation.md`` when a drive with torque limits is in the loop: how often
  each controller's request exceeded the limit;
- ``runs.json``: per run, the status, the indexes, the controller's readings (the tau1/tau2
  coupling used, warnings such as ANFTSMC's a <= b) and the wall time;
- figures in the style of the paper's Figs. 1-5 and 7-9 (PNG, units on every axis).

The published table is chosen from the scenario names (``section5_*``: Table 2, ``section6_*``:
Table 4) unless ``--published`` says otherwise.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.errors import Interrupted, RunError, ScenarioError, exit_code
from cosim.engine.output import write_atomic
from cosim.engine.signals import window_mask
from cosim.engine.tables import records_markdown, write_table

from .figures import study_figures
from .indexes import TRANSIENT
from .paper_data import PUBLISHED  # Tables 2 and 4 (paper_data.yaml)

TABLE_INDEXES = {"table2": ("Ep", "Ev", "Es", "Etau"), "table4": ("Ep", "Etau", "Ev", "Es"),
                 "indexes": ("Ep", "Ev", "Es", "Etau")}
"""Index columns per table; Table 4 publishes Ep and Etau only, ours add Ev and Es."""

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


# -- tables ----------------------------------------------------------------------------------

def index_rows(runs, table: str) -> list[dict]:
    """One row per run: our indexes, the published ones (when the table has the controller), ratios."""
    published = PUBLISHED.get(table, {})
    rows = []
    for run in runs:
        row = {"controller": run.label, "scenario": run.name, "tracks": "yes" if run.tracks else "no"}
        keys_published = {k for values in published.values() for k in values}
        for key in TABLE_INDEXES.get(table, TABLE_INDEXES["indexes"]):
            ours = run.indexes.get(key)
            paper = published.get(run.label, {}).get(key)
            row[key] = ours
            if key in keys_published:
                row[f"{key} paper"] = paper
                row[f"{key} ratio"] = ours / paper if ours is not None and paper else None
        rows.append(row)
    return rows


def error_statistics(t, e, lo, hi) -> tuple[list[float], list[float]]:
    """Peak |e_i| and RMS e_i per joint over lo < t <= hi."""
    mask = window_mask(t, lo, hi)
    if not mask.any():
        return [math.nan, math.nan], [math.nan, math.nan]
    seg = e[mask]
    return list(np.max(np.abs(seg), axis=0)), list(np.sqrt(np.mean(seg * seg, axis=0)))


@dataclass(frozen=True)
class FaultStats:
    """One joint's position error before (3 s, onset] and after (onset, stop] the fault.

    Attributes
    ----------
    law, scenario : str
        Row label and scenario name of the run.
    joint : int
        1 or 2.
    peak_before, rms_before, peak_after, rms_after : float
        Peak |e_i| and RMS e_i in each window, rad.
    """

    law: str
    scenario: str
    joint: int
    peak_before: float
    rms_before: float
    peak_after: float
    rms_after: float

    @property
    def ratio(self) -> float | None:
        """RMS after / before."""
        return self.rms_after / self.rms_before if self.rms_before else None


def fault_records(runs, onset: float = 8.0) -> list[FaultStats]:
    """Position error before (3 s, onset] and after (onset, stop] the fault, per run and joint."""
    records = []
    for run in runs:
        peak_b, rms_b = error_statistics(run.t, run.e, TRANSIENT, onset)
        peak_a, rms_a = error_statistics(run.t, run.e, onset, float(run.t[-1]))
        records += [FaultStats(run.label, run.name, j + 1, peak_b[j], rms_b[j], peak_a[j], rms_a[j])
                    for j in range(2)]
    return records


def fault_rows(records) -> list[dict]:
    """The display rows of ``fault.csv`` from :func:`fault_records`."""
    return [{"controller": f.law, "scenario": f.scenario, "joint": f.joint,
             "peak before (rad)": f.peak_before, "RMS before (rad)": f.rms_before,
             "peak after (rad)": f.peak_after, "RMS after (rad)": f.rms_after,
             "RMS after / before": f.ratio} for f in records]


def _episodes(flags: np.ndarray) -> int:
    """Number of rising edges (saturation episodes) in a 0/1 sequence."""
    on = flags > 0.5
    return int(on[0]) + int(np.count_nonzero(on[1:] & ~on[:-1]))


@dataclass(frozen=True)
class Saturation:
    """How often one run's torque request on one joint exceeded the drive's limit.

    Attributes
    ----------
    law, scenario : str
        Row label and scenario name of the run.
    joint : int
        1 or 2.
    limit : float
        The drive's limit, N.m.
    all_samples, late : float or None
        Share of saturated samples over the run and for t > 3 s, %.
    episodes : int
        Saturation episodes (rising edges).
    peak_request : float
        The controller's largest |tau_i|, N.m.
    """

    law: str
    scenario: str
    joint: int
    limit: float
    all_samples: float
    late: float | None
    episodes: int
    peak_request: float


def saturation_records(runs) -> list[Saturation]:
    """How often each run's torque request exceeded the drive limits, per joint."""
    records = []
    for run in runs:
        if run.tau_max is None:
            continue
        late = window_mask(run.t, TRANSIENT)
        for j in range(2):
            request = np.abs(run.tau[:, j]) > run.tau_max[j]
            flags = run.saturated[:, j] if run.saturated is not None else request.astype(float)
            records.append(Saturation(
                run.label, run.name, j + 1, run.tau_max[j], 100.0 * float(np.mean(flags > 0.5)),
                100.0 * float(np.mean(flags[late] > 0.5)) if late.any() else None, _episodes(flags),
                float(np.max(np.abs(run.tau[:, j])))))
    return records


def saturation_rows(records) -> list[dict]:
    """The display rows of ``saturation.csv`` from :func:`saturation_records`."""
    return [{"controller": s.law, "scenario": s.scenario, "joint": s.joint, "limit (N.m)": s.limit,
             "saturated, all samples (%)": s.all_samples, "saturated, t > 3 s (%)": s.late,
             "episodes": s.episodes, "peak request (N.m)": s.peak_request} for s in records]


def run_records(runs) -> list[dict]:
    """``runs.json``: what each run used and gave."""
    return [{"scenario": r.name, "file": str(r.file), "controller": r.label, "status": r.status,
             "error": r.error, "tracks": r.tracks, "indexes": r.indexes, "window": list(r.window),
             "controller_info": r.info, "wall_time": r.wall_time} for r in runs]


def published_table(runs, choice: str = "auto") -> str:
    """``table2``, ``table4`` or ``indexes`` (no published values) for these runs."""
    if choice != "auto":
        return "indexes" if choice == "none" else choice
    names = {r.name.split("_")[0] for r in runs}
    if names == {"section5"}:
        return "table2"
    if names == {"section6"}:
        return "table4"
    return "indexes"


def write_study(runs, out: Path, table: str, prefix: str = "", onset: float = 8.0, figure_prefix=None) -> dict:
    """Every table and figure of one study into ``out``; returns the index table's rows and the
    fault and saturation records (:class:`FaultStats`, :class:`Saturation`).

    ``prefix`` starts the names of the fault, saturation and runs files; ``figure_prefix``
    (default ``prefix``) those of the figures. The index table is ``<table>.csv`` / ``.md``.
    """
    out.mkdir(parents=True, exist_ok=True)
    study = {"indexes": index_rows(runs, table), "fault": fault_records(runs, onset),
             "saturation": saturation_records(runs)}
    write_table(study["indexes"], out, table)
    write_table(fault_rows(study["fault"]), out, f"{prefix}fault")
    if study["saturation"]:
        write_table(saturation_rows(study["saturation"]), out, f"{prefix}saturation")
    write_atomic(out / f"{prefix}runs.json",
                 (json.dumps(run_records(runs), indent=2, default=float) + "\n").encode())
    study_figures(runs, out, prefix if figure_prefix is None else figure_prefix, onset)
    return study


def parser() -> argparse.ArgumentParser:
    """Arguments of ``cosim compare``."""
    p = argparse.ArgumentParser(prog="cosim compare", description="Run several scenarios and write "
                                "the paper's Table 2 / Table 4 layout and figures.")
    p.add_argument("scenarios", nargs="+", type=Path, metavar="SCENARIO", help="scenario YAML files")
    p.add_argument("--out", type=folder_argument, default=Path("results/compare"), help="output folder (default results/compare)")
    p.add_argument("--published", choices=("auto", "table2", "table4", "none"), default="auto",
                   help="published values to compare with (default: from the scenario names)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="PATH=VALUE",
                   help="override a field in every scenario, as `cosim run --set` (e.g. time.stop=10)")
    p.add_argument("--onset", type=float, default=8.0, help="fault onset for the before/after statistics, s (default 8)")
    return p


def main_compare(argv=None) -> int:
    """Entry point of ``cosim compare``; returns the exit code (0 ok, 1 a run failed, 2 bad input)."""
    args = parser().parse_args(argv)
    try:
        claim = claim_folder(args.out, kind="compare")
    except ScenarioError as err:
        return exit_code(err)
    with claim:
        return _compare(args)


def _compare(args) -> int:
    """Run the scenarios and write the study into the claimed ``--out``."""
    runs = []
    try:
        for path in args.scenarios:
            runs.append(run_scenario(path, args.overrides))
            if runs[-1].interrupted:   # stop at once, as cosim run does
                left = len(args.scenarios) - len(runs)
                print(f"error: {runs[-1].name}: {runs[-1].error}; {left} scenario(s) not run, "
                      "no table written", file=sys.stderr)
                return 1
    except (ScenarioError, RunError) as err:
        return exit_code(err)
    table = published_table(runs, args.published)
    study = write_study(runs, args.out, table, onset=args.onset)
    print(records_markdown(study["indexes"]), end="")
    print(f"tables and figures in {args.out}")
    failed = [r.name for r in runs if r.status != "ok"]
    for r in runs:
        if r.status != "ok":
            print(f"error: {r.name}: {r.error}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main_compare())
