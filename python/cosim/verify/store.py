"""The campaign's table: one SQLite row per run, written as each run arrives.

An interrupted campaign keeps what finished and ``--resume`` runs only the rest.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
import time as wallclock
from pathlib import Path

from .campaign import CampaignError
from .requirements import run_passed

FINISHED = ("ok", "failed")
"""Statuses of a run that ``--resume`` does not run again."""


SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    run_id TEXT PRIMARY KEY,
    variant TEXT NOT NULL,
    idx INTEGER NOT NULL,
    grid_index INTEGER NOT NULL,
    sample INTEGER NOT NULL,
    seed INTEGER NOT NULL,
    status TEXT NOT NULL,
    reason TEXT NOT NULL,
    passed INTEGER NOT NULL,
    values_json TEXT NOT NULL,
    metrics_json TEXT NOT NULL,
    requirements_json TEXT NOT NULL,
    warnings_json TEXT NOT NULL,
    wall_time REAL,
    cpu_time REAL,
    worker TEXT,
    finished_at REAL
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""

DETERMINISTIC = ("run_id", "variant", "index", "grid_index", "sample", "seed", "status", "reason",
                 "passed", "values", "metrics", "requirements", "warnings")
"""The columns that depend only on the campaign and its seed (not on workers or timing)."""


class CampaignTable:
    """The campaign's SQLite table: one row per run, each insert its own transaction.

    Parameters
    ----------
    path : Path
        The database file (created with its folder when missing).
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.db = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise CampaignError("--out", f"cannot create the folder {self.path.parent}: "
                                         f"{err.strerror or err}", "command line") from None
        with self._errors("open"):
            self.db = sqlite3.connect(self.path, isolation_level=None)
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=NORMAL")
            self.db.executescript(SCHEMA)

    @contextlib.contextmanager
    def _errors(self, doing: str):
        """Turn a database error (a corrupt or foreign file, a full disk) into a CampaignError
        naming the file; a store that cannot be opened is closed."""
        try:
            yield
        except sqlite3.Error as err:
            if doing == "open" and self.db is not None:
                self.db.close()
            raise CampaignError("", f"cannot {doing} the campaign table: {err}", str(self.path)) from None

    def meta(self, key: str) -> str | None:
        """A stored campaign property (``fingerprint``, ``campaign``), or None."""
        with self._errors("read"):
            row = self.db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return row[0] if row else None

    def set_meta(self, key: str, value: str) -> None:
        """Store a campaign property."""
        with self._errors("write"):
            self.db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, value))

    def finished(self) -> set[str]:
        """Run ids whose stored row is the run's own: ok, or failed with a worker named (a
        failed row without one was not returned by its run, e.g. a future lost with its worker
        in an older version, and is run again)."""
        marks = ",".join("?" * len(FINISHED))
        with self._errors("read"):
            return {r[0] for r in self.db.execute(
                f"SELECT run_id FROM runs WHERE status IN ({marks}) AND (status = 'ok' OR worker IS NOT NULL)",
                FINISHED)}

    def insert(self, row: dict) -> None:
        """Store one run's row (replacing an older row of the same run)."""
        passed = run_passed(row)
        with self._errors("write"):
            self.db.execute(
                "INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                (row["run_id"], row["variant"], row["index"], row["grid_index"], row["sample"], row["seed"],
                 row["status"], row["reason"], int(passed), json.dumps(row["values"]),
                 json.dumps(row["metrics"]), json.dumps(row["requirements"]),
                 json.dumps(row.get("warnings", [])), row.get("wall_time"), row.get("cpu_time"),
                 row.get("worker"), wallclock.time()))

    def rows(self) -> list[dict]:
        """Every stored row as a dict, in run order (variant, then index)."""
        with self._errors("read"):
            cursor = self.db.execute("SELECT * FROM runs ORDER BY variant, idx")
            names = [d[0] for d in cursor.description]
            stored = cursor.fetchall()
        out = []
        for values in stored:
            row = dict(zip(names, values))
            try:
                row["index"] = row.pop("idx")
                for key in ("values", "metrics", "requirements", "warnings"):
                    row[key] = json.loads(row.pop(f"{key}_json"))
                row["passed"] = bool(row["passed"])
            except (KeyError, TypeError, ValueError) as err:
                raise CampaignError("", f"cannot read the campaign table: run {row.get('run_id')!r} "
                                        f"is not a campaign row ({type(err).__name__}: {err})",
                                    str(self.path)) from None
            out.append(row)
        return out

    def count(self) -> int:
        """Number of stored rows."""
        with self._errors("read"):
            return self.db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]

    def close(self) -> None:
        """Close the database."""
        self.db.close()


def deterministic_table(rows: list[dict]) -> list[dict]:
    """The rows restricted to :data:`DETERMINISTIC` columns, for comparing two campaigns."""
    return [{k: row[k] for k in DETERMINISTIC} for row in rows]
