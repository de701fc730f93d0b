"""The display rows of the paper study's older tables: the typed records of
:mod:`cosim.aftc.paper` and :mod:`cosim.aftc.compare` laid out under the column names that
``reports/paper/*.csv`` and ``README.md`` show. Nothing reads a value back from these rows."""

from __future__ import annotations

from .compare import fault_rows, saturation_rows
from .section6_map import map_rows
from .spread_report import fault_step_rows, sweep_rows

STEMS = (("table2", "table2"), ("table4", "table4"), ("section5_torque_split", "split5"),
         ("section5_sweep", "sweep5"), ("section6_ablation", "ablation6"),
         ("section5_ranking", "rank2"), ("section6_ranking", "rank4"),
         ("section5_fault_step", "fault_step5"), ("ensembles", "ensembles"), ("section6_map", "map6"))
"""File stem and results key of each table :func:`cosim.aftc.paper.build_report` writes."""


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def split_rows(records) -> list[dict]:
    """``section5_torque_split``: one row per :class:`cosim.aftc.paper.TorqueSplit`."""
    rows = []
    for r in records:
        row = {"controller": r.law, "Etau (N.m)": r.etau,
               f"Etau of {r.smoothing * 1e3:g} ms average (N.m)": r.etau_smooth,
               "switching share of Etau^2 (%)": r.switching_share}
        row.update({f"RMS {part} (N.m)": value for part, value in r.parts.items()})
        rows.append(row)
    return rows


def ablation_rows(records) -> list[dict]:
    """``section6_ablation``: one row per :class:`cosim.aftc.paper.Ablation`."""
    return [{"variant": r.variant, "tracks": _yes(r.tracks), "max abs(e_i), t > 3 s (rad)": r.late_peak,
             "Ep": r.Ep, "Etau": r.Etau,
             "saturated j1 (%)": r.saturated[0] if r.saturated else None,
             "saturated j2 (%)": r.saturated[1] if r.saturated else None,
             "k0_hat at stop (N.m)": r.k0_hat} for r in records]


def ranking_rows(records) -> list[dict]:
    """``section5_ranking`` / ``section6_ranking``: one row per :class:`cosim.aftc.paper.Ranking`."""
    return [{"index": r.index, "paper (best first)": " < ".join(r.paper),
             "ours (best first)": " < ".join(r.ours) if r.ours is not None else "-",
             "AFTC-ISM best": "no data" if r.aftc_best is None else _yes(r.aftc_best)} for r in records]


DISPLAY = {"split5": split_rows, "ablation6": ablation_rows, "rank2": ranking_rows, "rank4": ranking_rows,
           "fault5": fault_rows, "fault6": fault_rows, "saturation6": saturation_rows,
           "sweep5": sweep_rows, "fault_step5": fault_step_rows, "map6": map_rows}
"""The results kept as records, and the function that lays each out."""


def display(results: dict) -> dict:
    """Every table of ``results`` as display rows, by results key."""
    return {key: DISPLAY[key](value) if key in DISPLAY else value for key, value in results.items()}
