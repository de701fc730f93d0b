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
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.errors import RunError, ScenarioError, exit_code
from cosim.engine.output import write_atomic
from cosim.engine.signals import window_mask
from cosim.engine.tables import records_markdown, write_table

from .figures import study_figures
from .indexes import TRANSIENT
from .paper_data import PUBLISHED  # Tables 2 and 4 (paper_data.yaml)
from .runs import run_scenario

TABLE_INDEXES = {"table2": ("Ep", "Ev", "Es", "Etau"), "table4": ("Ep", "Etau", "Ev", "Es"),
                 "indexes": ("Ep", "Ev", "Es", "Etau")}
"""Index columns per table; Table 4 publishes Ep and Etau only, ours add Ev and Es."""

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
