"""Writing a run's results: ``timeseries.csv`` and ``summary.json``."""

from __future__ import annotations

import json
import math
import platform
from pathlib import Path

import numpy as np

from . import __version__
from .fmu import sha256_of


def write_timeseries(path: Path, result) -> None:
    """CSV: ``time`` then the recorded variables, named as in the scenario, full precision."""
    header = ",".join(["time"] + result.names)
    table = np.hstack([np.asarray(result.time).reshape(-1, 1), result.data])
    np.savetxt(path, table, delimiter=",", header=header, comments="", fmt="%.17g")


def _finite_or_none(value: float):
    """JSON has no NaN: a non-finite figure is written as null."""
    return value if math.isfinite(value) else None


def _python_summaries(built) -> dict:
    """What each Python component reports of itself (a controller: the readings it used, such
    as the tau1/tau2 coupling of (26)-(27), and its warnings)."""
    out = {}
    for name, component in built.master.components.items():
        report = getattr(getattr(component, "function", None), "summary", None)
        if component.kind == "python" and callable(report):
            out[name] = report()
    return out


def summary(built, result, metrics: dict[str, float]) -> dict:
    """The content of ``summary.json``."""
    scenario = built.scenario
    document = {
        "status": result.status,
        "scenario": {"name": scenario.name, "file": str(built.file), "sha256": sha256_of(built.file)},
        "fmus": {name: {"file": str(c.path), "sha256": c.sha256} for name, c in built.fmus.items()},
        "package": {"name": "aftc-cosim", "version": __version__},
        "python": platform.python_version(),
        "algorithm": scenario.algorithm,
        "time": {"start": scenario.time.start, "stop": scenario.time.stop,
                 "step": scenario.time.step, "steps_done": result.steps},
        "wall_time": result.wall_time,
        "metrics": {k: _finite_or_none(v) for k, v in metrics.items()},
        "metrics_window": list(built.window) if built.metrics else None,
        "components": _python_summaries(built),
    }
    if result.error is not None:
        error = result.error
        document["reason"] = str(error)
        document["failure"] = {"component": error.component, "call": error.call,
                               "time": error.time, "message": error.message}
    return document


def write(out: Path, built, result, metrics: dict[str, float]) -> None:
    """Write ``timeseries.csv`` and ``summary.json`` into ``out`` (created if needed)."""
    out.mkdir(parents=True, exist_ok=True)
    write_timeseries(out / "timeseries.csv", result)
    with open(out / "summary.json", "w") as handle:
        json.dump(summary(built, result, metrics), handle, indent=2)
        handle.write("\n")
