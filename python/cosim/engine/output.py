"""Writing a run's folder: the time series (``timeseries.csv``, or ``timeseries.parquet``:
:mod:`cosim.engine.results`) and ``summary.json``.

Each file is written whole or not at all: into a temporary file of the same folder, flushed to
disk, then renamed into place; ``summary.json`` is written last, so a folder whose summary is
present holds the time series of the same run. ``summary.json`` is strict JSON: a non-finite
figure is written as ``null``.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from .. import __distribution__, __version__
from .fmu_archive import sha256_of
from .kernel import csv_rows
from .results import FORMATS, temporary_beside, units_of, write_parquet

FILES = ("summary.json", *FORMATS.values())
"""A run's files, in the order an older run's are removed (summary first): a folder never
holds two runs' time series, nor two formats."""


def distribution() -> dict:
    """The distribution that holds this package, as pyproject.toml names it: name and version
    (tests/test_cli.py checks them against pyproject.toml and the installed metadata)."""
    return {"name": __distribution__, "version": __version__}


def write_atomic(path: Path, data) -> None:
    """Write ``data`` (bytes, or an iterable of bytes written one after the other) to ``path``
    whole or not at all (temporary file, fsync, rename); an OSError names ``path``."""
    path = Path(path)
    handle, temporary = temporary_beside(path)
    try:
        with os.fdopen(handle, "wb") as stream:
            for piece in (data,) if isinstance(data, (bytes, bytearray)) else data:
                stream.write(piece)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException as err:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        if isinstance(err, OSError) and err.errno is not None:  # named by the file meant
            raise OSError(err.errno, err.strerror, str(path)) from None
        raise


def write_figure(figure, path: Path, dpi: int = 110) -> None:
    """Save a matplotlib figure to ``path`` whole or not at all (format from the suffix)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format=Path(path).suffix.lstrip(".") or "png", dpi=dpi)
    write_atomic(path, buffer.getvalue())


def timeseries_chunks(recording):
    """CSV, in pieces of bytes: ``time`` then the recorded variables, named as in the scenario
    (quoted where a name needs it), each number as ``"%.17g"`` writes it (full precision)."""
    header = io.StringIO()
    csv.writer(header, lineterminator="\n").writerow(["time"] + list(recording.names))
    yield header.getvalue().encode()
    time = np.ascontiguousarray(recording.time, dtype=np.float64)
    data = np.asarray(recording.data, dtype=np.float64)  # csv_rows copies a piece at a time
    yield from csv_rows(time, data)


MAX_JSON_DEPTH = 64
"""Deepest nesting kept in summary.json; deeper values (and a value that contains itself) are
written as a marker string."""


def json_safe(value, _within: tuple = ()):
    """A strict-JSON copy: numpy scalars to Python, non-finite floats to None, other objects
    to their text; a container inside itself becomes ``"<cycle>"``, nesting beyond
    :data:`MAX_JSON_DEPTH` ``"<nested too deep>"``."""
    if isinstance(value, (dict, list, tuple)):
        if id(value) in _within:
            return "<cycle>"
        if len(_within) >= MAX_JSON_DEPTH:
            return "<nested too deep>"
        within = _within + (id(value),)
        if isinstance(value, dict):
            return {str(k): json_safe(v, within) for k, v in value.items()}
        return [json_safe(v, within) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return str(value)


def json_bytes(document) -> bytes:
    """``document`` as indented strict JSON."""
    return (json.dumps(json_safe(document), indent=2, allow_nan=False) + "\n").encode()


def _python_summaries(built) -> dict:
    """What each Python component reports of itself (a controller: the readings it used and
    its warnings)."""
    out = {}
    for name, component in built.master.components.items():
        report = getattr(getattr(component, "function", None), "summary", None)
        if component.kind == "python" and callable(report):
            try:
                out[name] = report()
            except Exception as err:  # a user's component: its summary must not cost the run's
                out[name] = {"error": f"summary() raised {type(err).__name__}: {err}"}
    return out


def summary(outcome) -> dict:
    """The content of ``summary.json``."""
    built, recording = outcome.built, outcome.recording
    scenario = built.scenario
    document = {
        "status": recording.status,
        "scenario": {"name": scenario.name, "file": str(built.file), "sha256": sha256_of(built.file)
                     if built.file.is_file() else None, "overrides": list(built.overrides)},
        "fmus": {name: {"file": str(c.path), "sha256": c.sha256} for name, c in built.fmus.items()},
        "package": distribution(),
        "python": "{}.{}.{}".format(*sys.version_info[:3]),
        "algorithm": scenario.algorithm,
        "time": {"start": scenario.time.start, "stop": scenario.time.stop,
                 "step": scenario.time.step, "steps_done": recording.steps},
        "wall_time": recording.wall_time,
        **outcome.fields,
        "components": _python_summaries(built),
        "units": units_of(built.master.components, recording.names),
    }
    if recording.error is not None:
        error = recording.error
        document["reason"] = str(error)
        document["failure"] = {"component": error.component, "call": error.call,
                               "time": error.time, "message": error.message}
    return document


def write(out: Path, outcome, format: str | None = None, stream=None) -> None:
    """Write the time series then ``summary.json`` into the existing folder ``out``.

    ``format`` (``csv`` or ``parquet``) defaults to the scenario's ``record.format``. The
    summary is serialized before anything is written, so one that cannot be leaves the folder
    as it was. ``stream``: the :class:`~cosim.engine.results.ParquetStream` that took the
    samples while the loop ran, finished here (it is then the time series).
    """
    out = Path(out)
    format = format or outcome.built.scenario.record.format
    try:
        document = summary(outcome)
        document["timeseries"] = FORMATS[format]
        summary_data = json_bytes(document)
    except BaseException:
        if stream is not None:
            stream.abort()
        raise
    if stream is not None:
        stream.finish(outcome.recording)
    elif format == "parquet":
        write_parquet(out / FORMATS[format], outcome.to_arrow())
    else:
        write_atomic(out / FORMATS[format], timeseries_chunks(outcome.recording))
    write_atomic(out / "summary.json", summary_data)
