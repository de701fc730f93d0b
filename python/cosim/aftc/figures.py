"""The paper-style figures of one study (Figs. 1-5 and 7-9): positions, sliding variables,
errors and torques of the :class:`cosim.aftc.runs.Run` records, PNG with units on every axis."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cosim.engine.output import write_figure

S_UNITS = {"AftcIsm": "rad/s", "RftcIsm": "rad/s", "Anftsmc": "rad"}
"""Unit of each law's sliding variable: (21) for the ISM laws, (63) for ANFTSMC."""

STYLE = {"AFTC-ISM": ("C3", "-"), "RFTC-ISM": ("C1", "-."), "ANFTSMC": ("C0", "--"),
         "FIBC": ("C2", ":"), "PD (computed torque)": ("C7", "-")}


def pyplot():
    """matplotlib's pyplot on the Agg backend (files only, no display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _legend_label(run, suffix=None) -> str:
    """The run's label, with ``suffix(run)`` appended and a mark when it lost tracking."""
    text = run.label + (f" [{suffix(run)}]" if suffix else "")
    return text if run.tracks else f"{text} (lost tracking)"


def _limits(runs, series, lo=None, hi=None, margin=1.15):
    """Symmetric y-limits from the runs that track (all runs when none does)."""
    chosen = [r for r in runs if r.tracks] or runs
    peak = 0.0
    for r in chosen:
        y = series(r)
        mask = np.ones(len(r.t), bool) if lo is None else (r.t >= lo) & (r.t <= hi)
        if mask.any():
            finite = y[mask][np.isfinite(y[mask])]
            peak = max(peak, float(np.max(np.abs(finite), initial=0.0)))
    peak = peak * margin or 1.0
    return -peak, peak


def _panel(ax, runs, series, ylabel, onset=None, zoom=None, scale_from=None, suffix=None):
    """One joint's signal for every run, with a zoomed inset over ``zoom`` = (t0, t1); the
    y-axis is scaled on t >= ``scale_from`` (all samples when None)."""
    for r in runs:
        color, style = STYLE.get(r.label, (None, "-"))
        ax.plot(r.t, series(r), color=color, linestyle=style, linewidth=0.8, label=_legend_label(r, suffix))
    stop = max(float(r.t[-1]) for r in runs)
    ax.set_ylim(*(_limits(runs, series) if scale_from is None else _limits(runs, series, scale_from, stop)))
    ax.set_ylabel(ylabel)
    ax.grid(True, linewidth=0.3)
    if onset is not None:
        ax.axvline(onset, color="k", linewidth=0.6, linestyle="--")
    if zoom is not None:
        inset = ax.inset_axes([0.55, 0.55, 0.42, 0.4])
        for r in runs:
            color, style = STYLE.get(r.label, (None, "-"))
            mask = (r.t >= zoom[0]) & (r.t <= zoom[1])
            inset.plot(r.t[mask], series(r)[mask], color=color, linestyle=style, linewidth=0.7)
        inset.set_xlim(*zoom)
        inset.set_ylim(*_limits(runs, series, *zoom))
        inset.tick_params(labelsize=6)
        inset.grid(True, linewidth=0.3)
        if onset is not None:
            inset.axvline(onset, color="k", linewidth=0.6, linestyle="--")


def _figure(runs, series_of, names, units, title, path, onset=None, zoom=None, limits=None, scale_from=None,
            suffix=None):
    """Two stacked panels (joints 1 and 2) of one signal for all runs."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j, ax in enumerate(axes):
        _panel(ax, runs, lambda r, j=j: series_of(r)[:, j], f"{names}$_{j + 1}$ ({units})", onset, zoom,
               scale_from, suffix)
        if limits is not None:
            for sign in (1, -1):
                ax.axhline(sign * limits[j], color="k", linewidth=0.6, linestyle=":")
    axes[0].set_title(title)
    axes[-1].set_xlabel("time (s)")
    axes[0].legend(loc="lower left", fontsize=7)
    fig.tight_layout()
    write_figure(fig, path)
    plt.close(fig)


def _positions_figure(run, path):
    """Fig. 1 / Fig. 7: the positions of one controller and the reference."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for j, ax in enumerate(axes):
        ax.plot(run.t, run.q_ref[:, j], "k--", linewidth=0.9, label=f"q$_{{ref,{j + 1}}}$")
        ax.plot(run.t, run.q[:, j], color="C3", linewidth=0.9, label=f"q$_{j + 1}$ ({run.label})")
        ax.set_ylabel(f"q$_{j + 1}$ (rad)")
        ax.grid(True, linewidth=0.3)
        ax.legend(loc="lower right", fontsize=7)
    axes[0].set_title(f"Joint positions, {run.label} ({run.name})")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    write_figure(fig, path)
    plt.close(fig)


def study_figures(runs, out: Path, prefix: str = "", onset: float = 8.0) -> list[Path]:
    """The paper-style figures of one study; returns the files written."""
    stop = max(float(r.t[-1]) for r in runs)
    zoom = (max(onset - 1.0, 0.0), min(onset + 4.0, stop))
    files = []
    main = next((r for r in runs if r.label == "AFTC-ISM"), runs[0])
    if main.q is not None and main.q_ref is not None:
        files.append(out / f"{prefix}positions.png")
        _positions_figure(main, files[-1])
    sliding = [r for r in runs if r.S is not None]
    if sliding:
        files.append(out / f"{prefix}sliding.png")
        units = sorted({S_UNITS.get(r.info.get("class"), "?") for r in sliding})
        _figure(sliding, lambda r: r.S, "S", " or ".join(units) + ", see legend",
                "Sliding variables (each law's own S)", files[-1], onset, zoom,
                suffix=lambda r: S_UNITS.get(r.info.get("class"), "?"))
    torque_zoom = (onset - 0.1, onset + 0.1)
    specs = [("position_errors", lambda r: r.e, "e", "rad", "Position tracking errors", zoom, None),
             ("velocity_errors", lambda r: r.de, r"$\dot e$", "rad/s", "Velocity tracking errors", zoom, None),
             ("torques", lambda r: r.tau, r"$\tau$", "N.m",
              "Requested joint torques (axes scaled on t > 1 s; inset: 0.2 s around the fault)", torque_zoom, 1.0)]
    tau_max = next((r.tau_max for r in runs if r.tau_max), None)
    for stem, series, name, unit, title, window, scale_from in specs:
        files.append(out / f"{prefix}{stem}.png")
        _figure(runs, series, name, unit, title, files[-1], onset, window,
                tau_max if stem == "torques" else None, scale_from)
    return files
