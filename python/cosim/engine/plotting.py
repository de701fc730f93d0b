"""``cosim plot``: runs' time series, one panel per signal group, runs overlaid.

A signal's group is its variable name without the element index and without a trailing
``Ref`` (``plant.x[2]`` and ``source.xRef[1]`` are both in group ``x``; ``gain.y[1]`` and
``filter.y[2]`` in group ``y``). Each panel's vertical axis names the group and its
units; each run's lines share one line style and carry the run's label in the legend. From
each run's ``summary.json``: a field ``NAME_window: [from, to]`` is shaded, and each entry
each ``{label, time}`` of ``marks`` (which a section's plug-in may write) is a dashed vertical line.
"""

from __future__ import annotations

import re
from fnmatch import fnmatchcase
from pathlib import Path

from .errors import ScenarioError

FIGURE_SUFFIXES = (".png", ".svg")
LINE_STYLES = ("-", "--", ":", "-.")
PANEL_HEIGHT, FIGURE_WIDTH = 2.2, 9.0
"""Inches."""


def signal_group(name: str) -> str:
    """The panel of a recorded signal: ``component.qRef[1]`` -> ``q``."""
    variable = name.partition(".")[2] or name
    base = re.sub(r"\[\d+\]$", "", variable)
    return base[:-3] if base.endswith("Ref") and len(base) > 3 else base


def selected(names: list[str], patterns) -> list[str]:
    """The names that match one of the shell-style patterns (all names without patterns); a
    pattern matches the whole name, the variable or the group."""
    if not patterns:
        return list(names)
    return [n for n in names if any(fnmatchcase(n, p) or fnmatchcase(n.partition(".")[2], p)
                                    or fnmatchcase(signal_group(n), p) for p in patterns)]


def groups_of(runs, patterns) -> dict[str, list[str]]:
    """Group -> signal names over all runs, in first-seen order."""
    groups: dict[str, list[str]] = {}
    for run in runs:
        for name in selected(run.names, patterns):
            members = groups.setdefault(signal_group(name), [])
            if name not in members:
                members.append(name)
    return groups


def run_labels(runs) -> list[str]:
    """A distinct legend label per run: the scenario's name, else its folder, else its path."""
    labels = [run.label for run in runs]
    if len(set(labels)) < len(labels):
        labels = [run.folder.name for run in runs]
    if len(set(labels)) < len(labels):
        labels = [str(run.folder) for run in runs]
    return labels


def marks_of(runs) -> tuple[list[tuple[str, float, float]], list[tuple[str, float]]]:
    """The windows (label, from, to) and instants (label, t) the runs' summaries name, once each."""
    windows, instants = [], []
    for run in runs:
        for key, value in run.summary.items():
            if key.endswith("_window") and isinstance(value, list) and len(value) == 2:
                item = (key.replace("_", " "), float(value[0]), float(value[1]))
                if item not in windows:
                    windows.append(item)
        for mark in run.summary.get("marks") or []:
            label, t = mark.get("label"), mark.get("time")
            if isinstance(t, (int, float)) and (label, float(t)) not in instants:
                instants.append((label, float(t)))
    return windows, instants


def axis_label(group: str, names: list[str], runs) -> str:
    """``group (unit)``, or the units listed when the group's signals differ."""
    units = []
    for run in runs:
        for name in names:
            unit = run.units.get(name)
            if unit and unit not in units:
                units.append(unit)
    return f"{group} ({', '.join(units)})" if units else group


def plot_runs(runs, out: Path, patterns=None) -> Path:
    """Write the figure of ``runs`` (:class:`~cosim.engine.results.Results`) to ``out``.

    Raises
    ------
    ScenarioError
        ``--out`` not a .png or .svg file, or no recorded signal matches ``patterns``.
    """
    out = Path(out)
    if out.suffix.lower() not in FIGURE_SUFFIXES:
        raise ScenarioError("--out", f"{out}: give a .png or .svg file")
    groups = groups_of(runs, patterns)
    if not groups:
        raise ScenarioError("--signals", f"no recorded signal matches {' '.join(patterns or [])} "
                                         f"(recorded: {', '.join(runs[0].names[:8])}...)")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                             figsize=(FIGURE_WIDTH, 1.0 + PANEL_HEIGHT * len(groups)))
    windows, instants = marks_of(runs)
    labels = run_labels(runs)
    for ax, (group, names) in zip(axes[:, 0], groups.items()):
        _panel(ax, runs, labels, names)
        _marks(ax, windows, instants, first=ax is axes[0, 0])
        ax.set_ylabel(axis_label(group, names, runs))
    axes[-1, 0].set_xlabel(f"time ({runs[0].units.get('time', 's')})")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def _panel(ax, runs, labels, names) -> None:
    """One group's signals of every run: one colour per signal, one line style per run."""
    for k, (run, label) in enumerate(zip(runs, labels)):
        style = LINE_STYLES[k % len(LINE_STYLES)]
        for j, name in enumerate(names):
            if name in run.names:
                text = name if len(runs) == 1 else f"{label}: {name}"
                ax.plot(run.time, run.column(name), style, color=f"C{j % 10}", linewidth=1.0, label=text)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize="x-small", ncol=2 if len(names) * len(runs) > 4 else 1)


def _marks(ax, windows, instants, first: bool) -> None:
    """The summaries' windows shaded and instants as dashed lines (labelled on the top panel)."""
    for label, start, stop in windows:
        ax.axvspan(start, stop, color="0.5", alpha=0.08, linewidth=0)
        if first:
            ax.annotate(label, (start, 1.0), xycoords=("data", "axes fraction"), fontsize="x-small",
                        va="bottom", color="0.35")
    for label, t in instants:
        ax.axvline(t, color="k", linestyle="--", linewidth=0.8)
        if first:
            ax.annotate(label, (t, 1.0), xycoords=("data", "axes fraction"), fontsize="x-small",
                        va="bottom", ha="left")
