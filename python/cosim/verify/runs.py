"""One run of a campaign, where Dask schedules it: the scenario run and its requirements
evaluated, reduced to one table row."""

from __future__ import annotations

import copy
import os
import socket
import time as wallclock
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from cosim.engine.errors import Interrupted
from cosim.engine.output import json_safe
from cosim.engine.keypaths import set_path
from cosim.engine.run import figures

from .plan import RunSpec
from .requirements import evaluate_all
from .shipping import unpack_fmus
from .timeseries import write_run_series


@dataclass
class RunDigest:
    """What a run function returns.

    Attributes
    ----------
    time : ndarray
        Sample times, s.
    signals : dict of str to ndarray
        Recorded signals by name (``controller.e[1]``).
    metrics : dict of str to float
        The figures the run's sections computed (:func:`~cosim.verify.requirements.figures`).
    status : str
        ``"ok"`` or ``"failed"``.
    reason : str
        Why it failed, else empty.
    units : dict of str to str
        The signals' units (``time`` included), for a kept time series.
    interrupted : bool
        Stopped by Ctrl-C or SIGTERM (its status is then ``"failed"``).
    """

    time: np.ndarray
    signals: dict
    metrics: dict
    status: str = "ok"
    reason: str = ""
    units: dict = field(default_factory=dict)
    interrupted: bool = False


RunFunction = Callable[[dict, Path], RunDigest]
"""``run(document, file) -> RunDigest``: runs a scenario document read from ``file``."""


def execute_run(spec: RunSpec, document: dict, file: str, requirements: list, run: RunFunction,
                topic: str | None = None, keep: str | None = None) -> dict:
    """Run one campaign run where it is scheduled and return its table row.

    Every exception of the run function becomes a failed row with the reason, and its warnings
    (e.g. a controller's gain condition not met) are kept in the row; the recorded signals
    stay on the worker, only the metrics and the requirements' outcomes travel back. The row's
    ``worker`` (``host:pid``) marks it as the run's own result. With ``topic``, the Dask worker
    logs a ``start`` and an ``end`` event under it, so that the client can tell a run that
    was running when its worker died from one that never started. With
    ``keep`` (the campaign's folder, which the worker must see), the worker writes the run's
    time series into its dataset (:mod:`cosim.verify.timeseries`).
    """
    started, cpu_started = wallclock.perf_counter(), wallclock.process_time()
    where = f"{socket.gethostname()}:{os.getpid()}"
    announce(topic, spec.run_id, where, "start")
    row = {"run_id": spec.run_id, "variant": spec.variant, "index": spec.index,
           "grid_index": spec.grid_index, "sample": spec.sample, "seed": spec.seed,
           "values": json_safe(spec.values), "metrics": {}, "requirements": [],
           "status": "failed", "reason": "", "warnings": []}
    try:
        scenario = copy.deepcopy(document)
        for path, value in spec.values.items():
            set_path(scenario, path, value)
        scenario = unpack_fmus(scenario)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            outcome = run(scenario, Path(file))
        row["warnings"] = sorted({str(w.message) for w in caught})
        evaluations = evaluate_all(requirements, outcome.signals, outcome.time, outcome.metrics, scenario)
        row.update(metrics=json_safe(outcome.metrics), status=outcome.status, reason=outcome.reason,
                   requirements=[e.as_dict() for e in evaluations])
        if keep is not None:
            _keep_series(Path(keep), spec, outcome, row)
    except Exception as err:  # a run's failure is data: recorded with its reason, not raised
        row["reason"] = f"{type(err).__name__}: {err}".splitlines()[0]
    row["wall_time"] = wallclock.perf_counter() - started
    row["cpu_time"] = wallclock.process_time() - cpu_started
    row["worker"] = where
    announce(topic, spec.run_id, where, "end")
    return row


def _keep_series(folder: Path, spec: RunSpec, outcome: RunDigest, row: dict) -> None:
    """Write the run's time series into the campaign's dataset; a write that fails is a warning
    of the row, not a failed run."""
    try:
        write_run_series(folder, spec.variant, spec.run_id, outcome.time, outcome.signals, outcome.units)
    except OSError as err:
        row["warnings"].append(f"time series not kept: {err.strerror or err}")


def announce(topic: str | None, run_id: str, where: str, event: str) -> None:
    """Log ``event`` (``start`` or ``end``) of a run on the Dask worker running it (nothing
    outside a worker or without a topic)."""
    if topic is None:
        return
    from distributed import get_worker

    try:
        worker = get_worker()
    except ValueError:  # not on a worker (a run executed in the client's process)
        return
    worker.log_event(topic, {"run": run_id, "process": where, "event": event})


def run_scenario_document(document: dict, file: Path) -> RunDigest:
    """The project's run function: validate, build and run a scenario document with the master.

    The scenario's ``requirements`` are left to the campaign (they are evaluated where the run
    ran); the figures are those of the sections (:func:`~cosim.verify.requirements.figures`).
    """
    from cosim.engine.results import units_of
    from cosim.engine.run import run

    document = {k: v for k, v in document.items() if k != "requirements"}
    outcome = run(document, file=file)
    reason = "" if outcome.error is None else str(outcome.error)
    units = units_of(outcome.built.master.components, outcome.recording.names)
    return RunDigest(outcome.recording.time, outcome.signals(), figures(outcome.fields), outcome.status,
                     reason, units, isinstance(outcome.error, Interrupted))


def check_scenario_document(document: dict, file: Path) -> None:
    """Every check of ``cosim validate`` on a variant's scenario, on the client before a
    campaign runs: a broken FMU (an entry outside its folder, a binary that does not load) is
    one line naming the component and the file, not a failed row per run."""
    from cosim.engine.run import check_settings, prepare

    document = {k: v for k, v in document.items() if k != "requirements"}
    check_settings(prepare(document, file=file))
