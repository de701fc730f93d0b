"""A run's results as a table: built from a recording, written as Parquet, read back from a
run's folder in either format.

A run's folder holds ``summary.json`` and one time series, ``timeseries.csv`` (the default) or
``timeseries.parquet`` (``cosim run --format parquet``). Both have the same columns, ``time``
then the recorded variables in the recording's order, and the same float64 values: the CSV's
``%.17g`` text reads back to the very numbers the Parquet file stores.

The Parquet file's schema metadata holds the units (``cosim.units``, JSON, column -> unit),
the scenario's sha256 (``cosim.scenario_sha256``) and its name (``cosim.scenario``); each
field's own metadata holds its ``unit`` too.

Examples
--------
>>> import tempfile, numpy as np
>>> from pathlib import Path
>>> folder = Path(tempfile.mkdtemp())
>>> table = arrow_table(np.array([0.0, 0.5]), ["r.y[1]"], np.array([[1.0], [2.0]]), {"r.y[1]": "m"})
>>> write_parquet(folder / "timeseries.parquet", table)
>>> results = read_results(folder)
>>> results.names, results.column("r.y[1]").tolist(), results.units["r.y[1]"]
(['r.y[1]'], [1.0, 2.0], 'm')
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import ScenarioError

FORMATS = {"csv": "timeseries.csv", "parquet": "timeseries.parquet"}
"""Time-series formats and the file each writes in a run's folder."""

UNITS_KEY, SHA_KEY, NAME_KEY = b"cosim.units", b"cosim.scenario_sha256", b"cosim.scenario"
"""Keys of the Parquet schema metadata."""

PAGE_SIZE = 1 << 20
"""Bytes of a Parquet data page: samples of float64 written as they are (no compression, no
dictionary: they would not shrink), in large pages (fewer page headers to write and read)."""


@dataclass
class Results:
    """A run's results read back from its folder.

    Attributes
    ----------
    folder : Path
        The run's folder.
    time : ndarray
        Sample times, s.
    names : list of str
        Recorded variables, ``component.variable``.
    data : ndarray
        One row per sample, one column per name.
    units : dict of str to str
        Unit of each column that has one (``time``: ``s``).
    summary : dict
        ``summary.json`` (empty when the folder has none).
    """

    folder: Path
    time: np.ndarray
    names: list[str]
    data: np.ndarray
    units: dict = field(default_factory=dict)
    summary: dict = field(default_factory=dict)

    @property
    def label(self) -> str:
        """The run's name for a legend: the scenario's name, else the folder's."""
        return (self.summary.get("scenario") or {}).get("name") or self.folder.name

    def column(self, name: str) -> np.ndarray:
        """The samples of one recorded variable."""
        try:
            return self.data[:, self.names.index(name)]
        except ValueError:
            raise KeyError(f"'{name}' is not recorded") from None

    def to_arrow(self):
        """The table as a :class:`pyarrow.Table`, with the units in its metadata."""
        sha = (self.summary.get("scenario") or {}).get("sha256")
        return arrow_table(self.time, self.names, self.data, self.units, sha, self.label)

    def to_pandas(self):
        """The table as a :class:`pandas.DataFrame` (pandas is optional)."""
        return to_pandas(self.to_arrow())


def units_of(components: dict, names: list[str]) -> dict[str, str]:
    """The declared unit of each recorded ``component.variable`` that has one, and ``time``."""
    units = {"time": "s"}
    for name in names:
        component, _, variable = name.partition(".")
        unit = getattr(components.get(component), "units", {}).get(variable, "")
        if unit:
            units[name] = unit
    return units


def arrow_table(time, names, data, units: dict, sha256: str | None = None, scenario: str | None = None):
    """``time`` and one float64 column per name, the units in field and schema metadata."""
    import pyarrow as pa

    data = np.asarray(data, dtype=np.float64)
    fields = [pa.field(name, pa.float64(), nullable=False,  # required: no definition levels to write
                       metadata={"unit": units[name]} if units.get(name) else None)
              for name in ["time", *names]]
    metadata = {UNITS_KEY: json.dumps(units).encode()}
    if sha256:
        metadata[SHA_KEY] = sha256.encode()
    if scenario:
        metadata[NAME_KEY] = scenario.encode()
    columns = [np.ascontiguousarray(time, dtype=np.float64)] + [data[:, i] for i in range(len(names))]
    arrays = [pa.Array.from_buffers(pa.float64(), len(c), [None, pa.py_buffer(np.ascontiguousarray(c))])
              for c in columns]  # no copy of a contiguous column (a recording's), no pandas import
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=metadata))


def to_pandas(table):
    """A table as a pandas DataFrame, or a one-line error when pandas is not installed."""
    try:
        import pandas  # noqa: F401  (pyarrow converts; pandas must be importable)
    except ImportError:
        raise ScenarioError("", "to_pandas() needs pandas: pip install pandas (or use to_arrow())") from None
    return table.to_pandas()


WRITE_OPTIONS = dict(compression="none", use_dictionary=False, write_statistics=False,
                     data_page_size=PAGE_SIZE)
"""The Parquet writer's options (:data:`PAGE_SIZE`)."""


def write_parquet(path: Path, table) -> None:
    """Write ``table`` to ``path`` whole or not at all (temporary file, fsync, rename)."""
    import pyarrow.parquet as pq

    path = Path(path)
    handle, temporary = temporary_beside(path)
    try:
        with os.fdopen(handle, "wb") as stream:
            pq.write_table(table, stream, **WRITE_OPTIONS)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def temporary_beside(path: Path) -> tuple[int, str]:
    """A new hidden temporary file in ``path``'s folder, to be renamed to ``path`` once whole:
    its descriptor and name. Its permissions are those an ``open()`` would give, not
    mkstemp's 0600."""
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    mask = os.umask(0o022)
    os.umask(mask)
    os.fchmod(handle, 0o666 & ~mask)
    return handle, temporary


class ParquetStream:
    """A run's ``timeseries.parquet`` written while its loop runs: the samples recorded so far
    go to a temporary file as row groups, each flushed to disk, from a thread of their own
    (the loop runs in C without the GIL, so the writing takes the other core); :meth:`finish`
    writes the rest, flushes it to disk and renames the file into place, :meth:`abort` removes
    it. The file holds what :func:`write_parquet` writes of the whole table, in several row
    groups.

    Parameters
    ----------
    path : Path
        The file to write.
    names, units, sha256, scenario
        As :func:`arrow_table` takes them.
    """

    def __init__(self, path: Path, names, units: dict, sha256=None, scenario=None):
        import queue
        import threading

        self.path, self.table = Path(path), lambda t, d: arrow_table(t, names, d, units, sha256, scenario)
        self.done, self.error = 0, None
        # The handle is kept for fsync: pyarrow writes through a descriptor of its own.
        self.handle, self.temporary = temporary_beside(self.path)
        self.queue = queue.SimpleQueue()
        self.thread = threading.Thread(target=self._write, name="write Parquet", daemon=True)

    def rows(self, time, columns) -> None:
        """The next samples: ``time`` and ``columns`` (one row per recorded variable), kept
        unchanged until the file is finished. The first call (an empty piece when the loop
        starts) starts the writer thread: its import of pyarrow then runs beside the loop, not
        beside the Python work before it."""
        if len(time):
            self._put(time, columns)
        elif not self.thread.ident:
            self.thread.start()

    def _put(self, time, columns) -> None:
        """Queue one piece for the writer thread (started if it is not)."""
        if not self.thread.ident:
            self.thread.start()
        self.queue.put((time, columns.T))
        self.done += len(time)

    def _write(self) -> None:
        """The writer thread: a row group per piece, until None."""
        import pyarrow.parquet as pq

        try:
            writer = None
            while (piece := self.queue.get()) is not None:
                table = self.table(*piece)
                writer = writer or pq.ParquetWriter(self.temporary, table.schema, **WRITE_OPTIONS)
                writer.write_table(table)
                if self.queue.empty():  # to disk while the loop runs, once no piece waits
                    os.fsync(self.handle)
            writer.close()
        except BaseException as err:  # raised by finish
            self.error = err

    def finish(self, recording) -> None:
        """Write the samples of ``recording`` not yet written, then make the file durable and
        put it in place; an OSError if the writing failed (the file is then removed)."""
        try:
            if self.done == 0 or self.done < len(recording.time):  # an empty run: its schema
                self._put(recording.time[self.done:], recording.data[self.done:].T)
            self.queue.put(None)
            self.thread.join()
            if self.error is not None:
                raise self.error
            os.fsync(self.handle)
            os.close(self.handle)
            self.handle = None
            os.replace(self.temporary, self.path)
        except BaseException:
            self.abort()
            raise

    def abort(self) -> None:
        """Stop writing and remove the temporary file."""
        if self.thread.is_alive():
            self.queue.put(None)
            self.thread.join()
        if self.handle is not None:
            os.close(self.handle)
            self.handle = None
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.temporary)


def read_results(folder) -> Results:
    """A run's folder read back: its time series (Parquet or CSV) and ``summary.json``.

    Raises
    ------
    ScenarioError
        One line naming the folder when it is not a run's folder or a file cannot be read.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ScenarioError("", "not a run's folder (no such folder)", str(folder))
    summary = _read_summary(folder)
    parquet, text = folder / FORMATS["parquet"], folder / FORMATS["csv"]
    if parquet.is_file():
        time, names, data, units = _read_parquet(parquet)
    elif text.is_file():
        time, names, data = _read_csv(text)
        units = {"time": "s", **(summary.get("units") or {})}
    else:
        raise ScenarioError("", f"not a run's folder: neither {FORMATS['parquet']} nor "
                                f"{FORMATS['csv']} in it", str(folder))
    return Results(folder, time, names, data, units, summary)


def _read_summary(folder: Path) -> dict:
    """``summary.json`` of a run's folder, or {} when there is none."""
    path = folder / "summary.json"
    if not path.is_file():
        return {}
    try:
        summary = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise ScenarioError("", f"cannot read summary.json: {err}", str(path)) from None
    return summary if isinstance(summary, dict) else {}


def _read_parquet(path: Path):
    """time, names, data and units of a ``timeseries.parquet``."""
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except Exception as err:  # pyarrow raises ArrowInvalid and OSError subclasses
        raise ScenarioError("", f"not a readable Parquet file: {err}".splitlines()[0], str(path)) from None
    names = table.column_names
    if not names or names[0] != "time":
        raise ScenarioError("", "its first column is not 'time'", str(path))
    units = json.loads((table.schema.metadata or {}).get(UNITS_KEY, b"{}"))
    data = np.column_stack([table.column(n).to_numpy() for n in names[1:]]) if len(names) > 1 \
        else np.empty((table.num_rows, 0))
    return table.column("time").to_numpy(), names[1:], data, units


def _read_csv(path: Path):
    """time, names and data of a ``timeseries.csv``."""
    try:
        with open(path, newline="") as handle:
            header = next(csv.reader(handle), None)
            if not header or header[0] != "time":
                raise ScenarioError("", "its first column is not 'time'", str(path))
            values = np.loadtxt(handle, delimiter=",", dtype=np.float64, ndmin=2)
    except (OSError, ValueError) as err:
        raise ScenarioError("", f"cannot read the time series: {err}".splitlines()[0], str(path)) from None
    if values.size == 0:
        values = np.empty((0, len(header)))
    return values[:, 0].copy(), header[1:], values[:, 1:]
