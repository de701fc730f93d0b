"""Where Section 6 works: the tracking map of ``scenarios/campaigns/section6_map.yaml``.

The campaign runs the Section 6 laws on the simulated SCARA over sampling period x joint-side
inertia x torque limits x initial error, on Dask (:func:`cosim.verify.sweep.run_campaign`). A run
*tracks* when it passes the campaign's requirements (completed, Ep of (66) below 1e-2 rad, no
|e_i| above 0.5 rad after 3 s: :func:`cosim.verify.requirements.run_passed`). This module reduces
the rows to ``section6_map.csv`` / ``.md``, draws ``section6_map.png`` and says what the map
shows.

The inertia band is the one the paper's bound (12) allows with Table 3's gb1, gb2: the smallest
eigenvalue of M(q) (52) within [5, 11] kg.m2 for every q (:func:`inertia_band`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .arm import ArmModel

CAMPAIGN = Path("campaigns") / "section6_map.yaml"
"""The map's campaign, relative to the scenarios folder."""

EIGENVALUE_BAND = (5.0, 11.0)
"""kg.m2: the smallest eigenvalue of M(q) that (12) allows with gb2 = 0.2 (1/gb2 = 5) and
gb1 = 0.09 (1/gb1 = 11.1), rounded down to 11 as the study states it."""

LAW_LABELS = {"aftc_ism": "AFTC-ISM", "rftc_ism": "RFTC-ISM", "fibc": "FIBC", "anftsmc": "ANFTSMC"}

LIMITS_OFF = 1.0e5
"""N.m: a tauMax at or above this is "no torque limits"."""


def eigenvalue_range(J: float, m1: float, m2: float, l1: float, l2: float) -> tuple[float, float]:
    """(min, max) over q of the smallest eigenvalue of M(q) (52) with J1 = J2 = J (M depends on q2 only)."""
    arm = ArmModel(m1=m1, m2=m2, l1=l1, l2=l2, J1=J, J2=J, g=0.0)
    smallest = [float(np.linalg.eigvalsh(np.array(arm.M((0.0, q2)))).min())
                for q2 in np.linspace(0.0, np.pi, 1441)]
    return min(smallest), max(smallest)


def inertia_band(m1: float, m2: float, l1: float, l2: float, band=EIGENVALUE_BAND) -> tuple[float, float]:
    """J1 = J2 values (kg.m2) between which the smallest eigenvalue of M(q) stays inside ``band`` for every q."""
    from scipy.optimize import brentq

    low = brentq(lambda J: eigenvalue_range(J, m1, m2, l1, l2)[0] - band[0], 1e-6, 1e3, xtol=1e-10)
    high = brentq(lambda J: eigenvalue_range(J, m1, m2, l1, l2)[1] - band[1], 1e-6, 1e3, xtol=1e-10)
    return low, high


def variant_inertias(campaign) -> dict[str, float]:
    """The J1 = J2 each variant of the map campaign sets."""
    return {v.name: float(v.set["components.arm.parameters.J1"]) for v in campaign.variant_list()}


def variant_law(name: str) -> str:
    """The law's label from a variant name ``<law>_J<inertia>``."""
    return LAW_LABELS.get(name.rsplit("_J", 1)[0], name)


def start_text(q0) -> str:
    """The initial condition as the map names it."""
    return "e(0) = ±pi/4" if all(x == 0.0 for x in q0) else "on the reference"


@dataclass(frozen=True)
class MapPoint:
    """One run of the map: the law, the point of the grid, the indexes and the verdict.

    Attributes
    ----------
    law : str
        The law's label.
    period : float
        Sampling period T, ms.
    J : float
        J1 = J2, kg.m2.
    limits, start : str
        The condition, as :data:`CONDITIONS` names it (``"on"`` / ``"off"``; :func:`start_text`).
    Ep, Etau : float or None
        The indexes (66)-(67), rad and N.m.
    tracks : bool
        The run passed the campaign's requirements.
    status : str
        The run's status.
    """

    law: str
    period: float
    J: float
    limits: str
    start: str
    Ep: float | None = None
    Etau: float | None = None
    tracks: bool = False
    status: str = "completed"


def map_points(rows: list[dict], campaign) -> list[MapPoint]:
    """One point per map run (the campaign's result rows), in run order."""
    from cosim.verify.requirements import run_passed

    inertias = variant_inertias(campaign)
    points = []
    for row in sorted(rows, key=lambda r: r["run_id"]):
        values, metrics = row["values"], row["metrics"]
        tau_max = values["components.drive.parameters.tauMax"]
        points.append(MapPoint(
            variant_law(row["variant"]), round(1e3 * values["time.step"], 6), inertias[row["variant"]],
            "off" if min(tau_max) >= LIMITS_OFF else "on", start_text(values["components.arm.start.q"]),
            metrics.get("Ep"), metrics.get("Etau"), run_passed(row), row["status"]))
    return points


def map_rows(points) -> list[dict]:
    """``section6_map``: one row per :class:`MapPoint`."""
    return [{"law": p.law, "T (ms)": p.period, "J1 = J2 (kg.m2)": p.J, "torque limits": p.limits,
             "start": p.start, "Ep (rad)": p.Ep, "Etau (N.m)": p.Etau, "tracks": "yes" if p.tracks else "no",
             "status": p.status} for p in points]


CONDITIONS = (("on", "e(0) = ±pi/4"), ("on", "on the reference"), ("off", "e(0) = ±pi/4"),
              ("off", "on the reference"))
"""(torque limits, start) in the order the figure and the text show them; the first is the paper's."""


def _axes(table, law):
    """The sorted periods and inertias of one law's rows."""
    rows = [r for r in table if r.law == law]
    return sorted({r.period for r in rows}), sorted({r.J for r in rows}), rows


def _cell(rows, T, J, limits, start):
    return next((r for r in rows if (r.period, r.J, r.limits, r.start) == (T, J, limits, start)), None)


def map_figure(table: list[dict], path: Path) -> Path:
    """One panel per (law, condition): period across, inertia up; green tracks, red does not; Ep in each cell."""
    from .figures import pyplot

    plt = pyplot()
    laws = list(dict.fromkeys(r.law for r in table))
    fig, axes = plt.subplots(len(laws), len(CONDITIONS), figsize=(3.2 * len(CONDITIONS), 2.8 * len(laws)),
                             squeeze=False)
    for i, law in enumerate(laws):
        periods, inertias, rows = _axes(table, law)
        for j, (limits, start) in enumerate(CONDITIONS):
            ax = axes[i][j]
            grid = np.full((len(inertias), len(periods)), np.nan)
            for a, J in enumerate(inertias):
                for b, T in enumerate(periods):
                    cell = _cell(rows, T, J, limits, start)
                    if cell is None:
                        continue
                    grid[a, b] = 1.0 if cell.tracks else 0.0
                    ep = cell.Ep
                    ax.text(b, a, "-" if ep is None else f"{ep:.1e}", ha="center", va="center", fontsize=6)
            ax.imshow(grid, cmap="RdYlGn", vmin=0.0, vmax=1.0, origin="lower", aspect="auto")
            ax.set_xticks(range(len(periods)), [f"{T:g}" for T in periods], fontsize=7)
            ax.set_yticks(range(len(inertias)), [f"{J:g}" for J in inertias], fontsize=7)
            ax.set_title(f"{law}: limits {limits}, {start}", fontsize=8)
            if i == len(laws) - 1:
                ax.set_xlabel("sampling period T (ms)", fontsize=7)
            if j == 0:
                ax.set_ylabel("J1 = J2 (kg.m2)", fontsize=7)
    fig.suptitle("Section 6 map: green = tracks (Ep < 1e-2 rad over 3 < t <= 20 s, no divergence); "
                 "cells give Ep (rad)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _tracks(point) -> bool:
    """The point exists and tracks."""
    return point is not None and point.tracks


def _listed(values, unit) -> str:
    return ", ".join(f"{v:g}" for v in values) + f" {unit}" if values else "none"


def _condition_sentence(rows, periods, inertias, limits, start) -> str:
    """At which periods one law tracks at every inertia, at none, or at some."""
    always, never, parts = [], [], []
    for T in periods:
        ok = [J for J in inertias if _tracks(_cell(rows, T, J, limits, start))]
        if len(ok) == len(inertias):
            always.append(T)
        elif not ok:
            never.append(T)
        else:
            parts.append(f"at T = {T:g} ms only for J = {_listed(ok, 'kg.m2')}")
    if always:
        parts.insert(0, f"tracks at every inertia of the band for T = {_listed(always, 'ms')}")
    if never:
        parts.append(f"loses tracking at every inertia for T = {_listed(never, 'ms')}")
    return f"  - torque limits {limits}, {start}: " + "; ".join(parts) + "."


def map_sentences(table: list[dict]) -> list[str]:
    """What the map shows, per law and condition, from the rows."""
    lines = []
    for law in dict.fromkeys(r.law for r in table):
        periods, inertias, rows = _axes(table, law)
        tracking = sum(r.tracks for r in rows)
        lines.append(f"- {law} tracks at {tracking} of {len(rows)} points of the map.")
        lines += [_condition_sentence(rows, periods, inertias, limits, start) for limits, start in CONDITIONS]
        paper = [J for J in inertias if _tracks(_cell(rows, 2.0, J, "on", "e(0) = ±pi/4"))]
        lines.append("  - The paper's experiment (T = 2 ms, torque limits on, e(0) = ±pi/4): "
                     + (f"tracks for J = {_listed(paper, 'kg.m2')}." if paper else
                        "tracks at no inertia of the band."))
    return lines


def _verdicts(table, limits, start) -> dict:
    """{(law, T, J): tracks} for one condition."""
    return {(r.law, r.period, r.J): r.tracks for r in table if (r.limits, r.start) == (limits, start)}


def map_summary(table: list[dict]) -> list[str]:
    """What decides tracking across the map: counts per condition and which factor changes the verdict."""
    counts = []
    for limits, start in CONDITIONS:
        v = _verdicts(table, limits, start)
        counts.append(f"limits {limits}, {start}: {sum(v.values())} of {len(v)}")
    lines = ["- Points that track, all laws, periods and inertias: " + "; ".join(counts) + "."]
    for limits in ("on", "off"):
        spec, ref = _verdicts(table, limits, "e(0) = ±pi/4"), _verdicts(table, limits, "on the reference")
        differ = sum(spec[k] != ref.get(k) for k in spec)
        lines.append(f"- With the torque limits {limits}, the initial error changes the verdict at {differ} of "
                     f"{len(spec)} points" + (": it decides." if differ == len(spec) and differ else "."))
    lines.append("- Without the limits, from e(0) = ±pi/4, the longest sampling period that tracks at each "
                 "inertia: " + "; ".join(
                     f"{law} " + ", ".join(f"J = {J:g}: {_longest(table, law, J)}" for J in
                                           sorted({r.J for r in table if r.law == law}))
                     for law in dict.fromkeys(r.law for r in table)) + ".")
    return lines


def _longest(table, law, J) -> str:
    """The longest period at which ``law`` tracks at inertia J (no limits, e(0) = ±pi/4), every shorter one too."""
    periods = sorted({r.period for r in table if r.law == law})
    v = _verdicts(table, "off", "e(0) = ±pi/4")
    longest = None
    for T in periods:
        if not v.get((law, T, J)):
            break
        longest = T
    return "none" if longest is None else f"{longest:g} ms"
