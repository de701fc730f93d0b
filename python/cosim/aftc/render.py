"""The renderer of the Section 6 starts study and the Section 5 window study (:mod:`cosim.aftc.starts`).

The study computes records; this module alone turns them into table rows (the CSV and Markdown
headers), figures and the report's prose. Every sentence is built from the records.
"""

from __future__ import annotations

import math
from pathlib import Path

from cosim.engine.signals import window_mask
from cosim.engine.tables import records_markdown, write_table

from .figures import STYLE, pyplot
from .paper_data import ASSUMPTIONS, READINGS
from .starts import BLENDED, FEASIBLE_TB, crossing


def _g(x) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.3g}"


def start_rows(records) -> list[dict]:
    """``section6_starts.csv``: law, start, Tb, reading, the indexes, tracks, ranges, Table 4."""
    rows = []
    for r in records:
        ranges = "; ".join(f"{k} {_g(lo)}..{_g(hi)}" for k, (lo, hi) in r.ranges.items())
        rows.append({"law": r.law, "start": r.start, "Tb (s)": r.tb, "reading": r.reading,
                     **{k: r.indexes[k] for k in ("Ep", "Ev", "Es", "Etau")},
                     "tracks": "yes" if r.tracks else "no", "runs": r.runs, "ranges": ranges,
                     "Ep Table 4": r.table4.get("Ep"), "Etau Table 4": r.table4.get("Etau")})
    return rows


def rank_rows(records) -> list[dict]:
    return [{"Tb (s)": r.tb, "index": r.index, "ours, best first ('~': within the spread)": r.order,
             "Table 4, best first": r.paper, "AFTC-ISM among the paper's three": r.aftc_ism} for r in records]


def unit_rows(records, verdicts) -> tuple[list[dict], list[dict]]:
    """The normalizations' values and their verdicts."""
    values = [{"normalization": r.normalization, "law": r.law, "Ep": r.ep, "Ep Table 4": r.ep_table4,
               "Etau": r.etau, "Etau Table 4": r.etau_table4} for r in records]
    verdict = [{"normalization": v.normalization,
                "Table 4 / ours, Ep": " / ".join(_g(x) for x in v.ep_ratios),
                "Table 4 / ours, Etau": " / ".join(_g(x) for x in v.etau_ratios),
                "every law within 2x": "yes" if v.within_2x else "no",
                "one factor for all laws (within 1.5x)": "yes" if v.uniform else "no"} for v in verdicts]
    return values, verdict


def window_rows(records) -> list[dict]:
    return [{"t0 (s)": r.t0, "law": r.law, "Ep": r.ep, "Ev": r.ev, "Ep Table 2": r.ep_table2,
             "Ev Table 2": r.ev_table2} for r in records]


def write_tables(out: Path, starts, ranks, units, verdicts, window) -> None:
    """Every table of the two studies into ``out`` (CSV and Markdown)."""
    values, verdict = unit_rows(units, verdicts)
    for stem, rows in (("section6_starts", start_rows(starts)), ("section6_starts_ranking", rank_rows(ranks)),
                       ("section6_units", values), ("section6_units_verdict", verdict),
                       ("section5_window", window_rows(window))):
        write_table(rows, out, stem)


# -- figures -----------------------------------------------------------------------------------

def windup_figure(run, path: Path, window: float = 0.5) -> None:
    """S, mu, and the requested against the applied torque over the first ``window`` s."""
    plt = pyplot()
    fig, axes = plt.subplots(3, 2, figsize=(9, 7), sharex=True)
    mask = window_mask(run.t, None, window)
    t = run.t[mask]
    mu, applied = run.extra.get("mu"), run.extra.get("tau_applied")
    for j in range(2):
        axes[0, j].plot(t, run.S[mask, j], color="C3", linewidth=0.9)
        axes[0, j].set_ylabel(f"S$_{j + 1}$ (rad/s)")
        if mu is not None:
            axes[1, j].plot(t, mu[mask, j], color="C0", linewidth=0.9)
        axes[1, j].set_ylabel(f"$\\mu_{j + 1}$ (rad)")
        axes[2, j].plot(t, run.tau[mask, j], color="C3", linewidth=0.8, label="requested")
        if applied is not None:
            axes[2, j].plot(t, applied[mask, j], color="k", linewidth=0.9, label="applied (drive)")
        for sign in (1, -1):
            axes[2, j].axhline(sign * run.tau_max[j], color="k", linewidth=0.5, linestyle=":")
        axes[2, j].set_yscale("symlog", linthresh=run.tau_max[j], linscale=0.5)
        axes[2, j].set_ylabel(f"$\\tau_{j + 1}$ (N.m)")
        axes[2, j].set_xlabel("time (s)")
        axes[0, j].set_title(f"joint {j + 1}")
        for ax in axes[:, j]:
            ax.grid(True, linewidth=0.3)
    axes[2, 0].legend(fontsize=7)
    fig.suptitle(f"Section 6, {run.label} as printed: the first {window:g} s (windup of (19), (22))")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def window_figure(records, path: Path) -> None:
    """Ep and Ev over (t0, 20] against t0 for every law, Table 2's values dashed."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, name in ((axes[0], "ep", "Ep (rad)"), (axes[1], "ev", "Ev (rad/s)")):
        for law in dict.fromkeys(r.law for r in records):
            rows = [r for r in records if r.law == law]
            color, style = STYLE.get(law, (None, "-"))
            ax.plot([r.t0 for r in rows], [getattr(r, key) for r in rows], color=color, linestyle=style, label=law)
            paper = getattr(rows[0], f"{key}_table2")
            if paper is not None:
                ax.axhline(paper, color=color, linewidth=0.8, linestyle=(0, (4, 3)))
        ax.set_yscale("log")
        ax.set_xlabel("t0 (s): the index over t0 < t <= 20 s")
        ax.set_ylabel(name)
        ax.grid(True, linewidth=0.3, which="both")
    axes[0].legend(fontsize=7)
    fig.suptitle("Section 5: the indexes against the start of their window (dashed: Table 2)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -- prose -------------------------------------------------------------------------------------

def assumptions_section() -> str:
    """The report's readings and assumptions, from paper_data.yaml, each with its readings' ids."""
    lines = ["## Readings and assumptions the numbers rest on", "",
             "Equation numbers are the paper's; `docs/equations.md` restates them, with every reading "
             f"under its anchor (R1-R{len(READINGS)}).", ""]
    for group, items in ASSUMPTIONS.items():
        lines.append(group)
        lines += [f"- {a.text}" + (f" ({', '.join(a.readings)})" if a.readings else "") for a in items]
        lines.append("")
    return "\n".join(lines)


def mechanism_sentences(m) -> list[str]:
    """The windup, from :class:`~cosim.aftc.starts.Mechanism`."""
    times = [abs(m.request[i]) / m.limit[i] for i in range(2)]
    return [
        f"- As printed AFTC-ISM requests ({m.request[0]:.4g}, {m.request[1]:.4g}) N.m at the first sample, "
        f"{times[0]:.0f} and {times[1]:.0f} times the limits ({m.limit[0]:g}, {m.limit[1]:g}) N.m.",
        f"- S leaves 0 at once: {m.s_rate_measured[0]:.4g} and {m.s_rate_measured[1]:.4g} 1/s measured over the "
        f"first sample, against beta Sig^g2(alpha F(e(0))) = {m.s_rate_predicted[0]:.4g} and "
        f"{m.s_rate_predicted[1]:.4g} 1/s, the rate the clamped torque predicts (it cannot move the arm).",
        f"- The integrators (19) and (22) contain no torque, so they wind up: |mu| reaches {m.mu_peak:.3g} rad "
        f"by {m.mu_window:g} s (`section6_windup.png`). After e crosses zero, b(S) still points the wound-up way "
        "and the clamped relay drives the arm past the reference.",
        f"- Staying on mu' = 0 from e(0) needs a deceleration of alpha^2 r |e|^(2r-1) = {m.deceleration_needed[0]:.3g} "
        f"and {m.deceleration_needed[1]:.3g} rad/s2; the drives give about tauMax_i / M_ii(0) = "
        f"{m.acceleration_available[0]:.2g} and {m.acceleration_available[1]:.2g} rad/s2.",
    ]


def _verdict(records, law: str, reading: str) -> str | None:
    row = next((r for r in records if r.law == law and r.reading.startswith(reading)), None)
    return None if row is None else ("tracks" if row.tracks else f"does not track (Ep {_g(row.indexes['Ep'])} rad)")


def starts_sentences(starts, ranks, verdicts) -> list[str]:
    """Remedies, the blend, the ranking and Table 4's units, from the records."""
    lines = []
    for law in ("AFTC-ISM", "RFTC-ISM"):
        parts = [f"{rid} ({READINGS[rid].title}): {_verdict(starts, law, rid)}"
                 for rid in ("R25", "R26", "R27") if _verdict(starts, law, rid)]
        both = _verdict(starts, law, "R25 + R26")
        lines.append(f"- {law} from e(0) with the saturation readings: " + "; ".join(parts)
                     + (f"; all three: {both}." if both else "."))
    ablation = _verdict(starts, "AFTC-ISM", "vartheta0")
    if ablation:
        lines.append(f"- AFTC-ISM without adaptation (vartheta0 = vartheta1 = 0) {ablation}: the adaptation's "
                     "runaway follows the windup, it does not cause it.")
    blended = [r for r in starts if r.start == BLENDED]
    for tb in sorted({r.tb for r in blended}):
        rows = [r for r in blended if r.tb == tb]
        ok = [r.law for r in rows if r.tracks]
        lines.append(f"- Blended start R28, Tb = {tb:g} s: " + (", ".join(ok) if ok else "no law") + " track"
                     + ("".join(f"; {r.law} does not" for r in rows if not r.tracks)) + ".")
    for r in ranks:
        if r.tb == FEASIBLE_TB:
            lines.append(f"- Ranking under the blended start, Tb = {r.tb:g} s, {r.index}: {r.order} "
                         f"(Table 4: {r.paper}); AFTC-ISM is {r.aftc_ism}.")
    fits = [v.normalization for v in verdicts if v.within_2x and v.uniform]
    lines.append("- Table 4's magnitudes against our Tb = "
                 f"{FEASIBLE_TB:g} s runs in other units (`section6_units*`): "
                 + (f"{', '.join(fits)} brings every law within 2x by one factor." if fits else
                    "no normalization (degrees, motor side, a sum over the joints, the whole run) brings all "
                    "three laws to Table 4's values by one factor."))
    return lines


def window_sentences(records) -> list[str]:
    """Section 5: where Ep over (t0, 20] meets Table 2's value."""
    lines = []
    for law in ("AFTC-ISM", "FIBC", "ANFTSMC"):
        rows = [r for r in records if r.law == law]
        if not rows:
            continue
        at = crossing(records, law)
        first, last = rows[0], rows[-1]
        lines.append(f"- {law}: Ep over (t0, 20] is {_g(first.ep)} rad at t0 = {first.t0:g} s and {_g(last.ep)} rad "
                     f"at t0 = {last.t0:g} s; Table 2's {_g(first.ep_table2)} rad "
                     + (f"is reached near t0 = {at:.2g} s." if at is not None else "is not reached in that range."))
    lines.append("- A window that starts earlier would explain the published Ep only with a slower convergence "
                 "than ours; this suggests it but is no proof.")
    return lines


def report_section(mech, starts, ranks, verdicts, window) -> list[str]:
    """The README's section on Section 6's start and Section 5's window."""
    values, verdict = unit_rows([], verdicts)
    return (["## Section 6 as a real SCARA would be started", "",
             "Why the printed set-up diverges (AFTC-ISM as printed, the first samples):", ""]
            + mechanism_sentences(mech)
            + ["", "What was tried (`section6_starts.csv`: every law and start, ensembles where a law switches; "
               "`ranges` are the min..max over the runs):", ""]
            + starts_sentences(starts, ranks, verdicts)
            + ["", records_markdown(start_rows(starts)), "Ranking under the blended start, judged against "
               "the spread (`section6_starts_ranking.*`):", "", records_markdown(rank_rows(ranks)),
               "Table 4's normalizations tried (`section6_units.*`, verdicts `section6_units_verdict.*`):", "",
               records_markdown(verdict),
               "## Section 5: the window of the indexes", "",
               "`section5_window.csv` / `.png`: Ep and Ev over (t0, 20] for t0 from 0.5 to 3 s, every law:", ""]
            + window_sentences(window) + [""])


def figures(out: Path, printed_run, window) -> list[Path]:
    """``section6_windup.png`` and ``section5_window.png``."""
    files = [out / "section6_windup.png", out / "section5_window.png"]
    windup_figure(printed_run, files[0])
    window_figure(window, files[1])
    return files
