"""The one table format of reports, compare and verify (cosim.engine.tables)."""

from __future__ import annotations

import csv
import io

from cosim.engine.tables import cell, markdown_table, records_csv, records_markdown, text_table


def test_markdown_table_layout():
    text = records_markdown([{"controller": "FIBC", "Ep": 0.0123456, "Es": None}])
    assert text.splitlines() == ["| controller | Ep | Es |", "|---|---|---|", "| FIBC | 0.01235 | - |"]


def test_cells_keep_four_digits_and_name_missing_and_non_finite_values():
    assert [cell(1234567.0), cell(None), cell(None, missing=""), cell(float("inf")), cell("a|b")] == \
        ["1.235e+06", "-", "", "inf", "a|b"]
    assert markdown_table(["x"], [["a|b"]]).splitlines()[-1] == "| a\\|b |"


def test_csv_keeps_full_precision_and_text_table_aligns():
    rows = [{"name": "a", "value": 0.1 + 0.2}]
    parsed = list(csv.DictReader(io.StringIO(records_csv(rows))))
    assert float(parsed[0]["value"]) == 0.1 + 0.2
    lines = text_table(["a", "long"], [["xyz", "1"]]).splitlines()
    assert [len(line.rstrip()) for line in lines[:2]] == [len("a    long"), len("---  ----")]
