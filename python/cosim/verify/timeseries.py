"""The time series a campaign keeps (``keep_timeseries: worst | all | none``): one Parquet
dataset, ``DIR/timeseries/``, partitioned by variant (hive style)::

    timeseries/variant=aftc_ism/aftc_ism-00017.parquet

Each file is one run: a ``run_id`` column, then ``time`` and the recorded signals, with the
units in its metadata (:mod:`cosim.engine.results`). The whole dataset reads as one table::

    pyarrow.dataset.dataset("DIR/timeseries", partitioning="hive").to_table()

``all`` keeps every run's file; ``worst`` keeps those of the runs the report names as worst
(the worst case of each variant and the worst runs of each requirement), the others are
removed once the campaign's runs are in; ``none`` (the default) writes none.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from cosim.engine.results import UNITS_KEY, Results, arrow_table, write_parquet

DATASET = "timeseries"
POLICIES = ("none", "worst", "all")


def run_file(folder: Path, variant: str, run_id: str) -> Path:
    """Where a run's series lives in the dataset."""
    return Path(folder) / DATASET / f"variant={variant}" / f"{run_id.replace('/', '-')}.parquet"


def write_run_series(folder: Path, variant: str, run_id: str, time, signals: dict, units: dict) -> Path:
    """Write one run's series (whole or not at all) and return its file."""
    import pyarrow as pa

    names = list(signals)
    data = np.column_stack([signals[n] for n in names]) if names else np.empty((len(time), 0))
    table = arrow_table(time, names, data, units, scenario=run_id)
    table = table.add_column(0, pa.field("run_id", pa.string()), pa.array([run_id] * table.num_rows))
    path = run_file(folder, variant, run_id)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_parquet(path, table)
    return path


def read_run_series(folder: Path, variant: str, run_id: str) -> Results:
    """One kept run's series as :class:`~cosim.engine.results.Results` (labelled by run)."""
    import pyarrow.parquet as pq

    path = run_file(folder, variant, run_id)
    table = pq.read_table(path)
    names = [n for n in table.column_names if n not in ("run_id", "time")]
    data = np.column_stack([table.column(n).to_numpy() for n in names]) if names \
        else np.empty((table.num_rows, 0))
    units = json.loads((table.schema.metadata or {}).get(UNITS_KEY, b"{}"))
    return Results(path, table.column("time").to_numpy(), names, data, units,
                   {"scenario": {"name": run_id}})


def prune(folder: Path, keep: set[tuple[str, str]]) -> int:
    """Remove every kept series not in ``keep`` (variant, run_id); returns how many."""
    removed = 0
    for path in (Path(folder) / DATASET).glob("variant=*/*.parquet"):
        variant = path.parent.name.partition("=")[2]
        if not any(v == variant and run_file(folder, v, r) == path for v, r in keep):
            path.unlink()
            removed += 1
    return removed
