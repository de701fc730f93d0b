"""Tables as the project prints and writes them: one cell format, text, Markdown and CSV.

Examples
--------
>>> cell(0.0123456), cell(None), cell(float("nan")), cell(3)
('0.01235', '-', 'nan', '3')
>>> print(markdown_table(["a", "b"], [[1, 2.5]]))
| a | b |
|---|---|
| 1 | 2.5 |
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from .output import write_atomic


def cell(value, missing: str = "-") -> str:
    """A number as tables show it: 4 significant digits; ``missing`` for None."""
    if value is None:
        return missing
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def text_table(header: list[str], rows: list[list[str]]) -> str:
    """A fixed-width text table."""
    widths = [max(len(str(c)) for c in column) for column in zip(header, *rows)]
    lines = ["  ".join(str(c).ljust(w) for c, w in zip(header, widths))]
    lines.append("  ".join("-" * w for w in widths))
    lines += ["  ".join(str(c).ljust(w) for c, w in zip(row, widths)) for row in rows]
    return "\n".join(lines)


def markdown_table(header: list[str], rows: list[list]) -> str:
    """A GitHub Markdown table; cells formatted by :func:`cell`."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(c).replace("|", "\\|") for c in row) + " |" for row in rows]
    return "\n".join(lines)


def records_markdown(rows: list[dict]) -> str:
    """Rows of dicts as a Markdown table (columns in the first row's order)."""
    if not rows:
        return "(no rows)\n"
    columns = list(rows[0])
    return markdown_table(columns, [[row.get(c) for c in columns] for row in rows]) + "\n"


def records_csv(rows: list[dict]) -> str:
    """Rows of dicts as CSV, floats at full precision (``repr``), None as empty."""
    columns = list(rows[0]) if rows else []
    stream = io.StringIO()
    writer = csv.DictWriter(stream, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("" if v is None else repr(v) if isinstance(v, float) else v)
                         for k, v in row.items()})
    return stream.getvalue()


def write_table(rows: list[dict], out: Path, stem: str) -> None:
    """``<stem>.csv`` (full precision) and ``<stem>.md`` in ``out``, each written whole."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / f"{stem}.csv", records_csv(rows).encode())
    write_atomic(out / f"{stem}.md", records_markdown(rows).encode())
