"""Parquet output and the public API: ``cosim run --format parquet`` and ``record.format``
against the CSV of the same run read by Python's own float() (bit for bit), the units against
the FMUs' modelDescription.xml, the scenario's sha256 against hashlib; ``cosim.run``,
``to_arrow``, ``to_pandas`` and ``cosim.read_results``."""

from __future__ import annotations

import csv
import hashlib
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import ROOT, fmu_file

import cosim
from cosim import cli

SECTION5 = ROOT / "scenarios" / "section5.yaml"
SHORT = ["--set", "time.stop=4", "--no-progress"]


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    base = tmp_path_factory.mktemp("formats")
    text, table, by_scenario = base / "csv", base / "parquet", base / "record"
    assert cli.main(["run", str(SECTION5), "--out", str(text), *SHORT]) == 0
    assert cli.main(["run", str(SECTION5), "--out", str(table), "--format", "parquet", *SHORT]) == 0
    assert cli.main(["run", str(SECTION5), "--out", str(by_scenario), "--set", "record.format=parquet",
                     *SHORT]) == 0
    return text, table, by_scenario


def csv_columns(path):
    """Header and float64 columns of a CSV, each field read by float()."""
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    return rows[0], np.array([[float(x) for x in row] for row in rows[1:]])


def bits(array):
    return np.ascontiguousarray(array, dtype=np.float64).view(np.uint64)


def test_csv_is_the_default_and_parquet_has_the_same_columns_bit_for_bit(folders):
    text, table, by_scenario = folders
    assert sorted(p.name for p in text.iterdir() if not p.name.startswith(".")) == ["summary.json", "timeseries.csv"]
    header, values = csv_columns(text / "timeseries.csv")
    for folder in (table, by_scenario):
        assert not (folder / "timeseries.csv").exists()
        parquet = pq.read_table(folder / "timeseries.parquet")
        assert parquet.column_names == header
        assert all(str(parquet.schema.field(n).type) == "double" for n in header)
        for i, name in enumerate(header):
            assert np.array_equal(bits(parquet.column(name).to_numpy()), bits(values[:, i])), name


def fmu_units(model: str) -> dict:
    with zipfile.ZipFile(fmu_file(model)) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return {v.get("name"): v.find("Real").get("unit") for v in root.iter("ScalarVariable")
            if v.find("Real") is not None and v.find("Real").get("unit")}


def test_the_metadata_holds_the_units_and_the_scenarios_sha256(folders):
    import json

    schema = pq.read_schema(folders[1] / "timeseries.parquet")
    units = json.loads(schema.metadata[b"cosim.units"])
    arm, drive = fmu_units("TwoLinkArm"), fmu_units("HarmonicDrive")
    assert units["time"] == "s"
    for name in ("q[1]", "dq[2]"):
        assert units[f"arm.{name}"] == arm[name]
        assert schema.field(f"arm.{name}").metadata[b"unit"].decode() == arm[name]
    assert units["drive.tau[1]"] == drive["tau[1]"]
    assert schema.metadata[b"cosim.scenario_sha256"].decode() == hashlib.sha256(SECTION5.read_bytes()).hexdigest()


def test_read_results_reads_either_format_to_the_same_table(folders):
    text, table = cosim.read_results(folders[0]), cosim.read_results(folders[1])
    assert text.names == table.names
    assert np.array_equal(bits(text.time), bits(table.time))
    assert np.array_equal(bits(text.data), bits(table.data))
    assert text.units == table.units  # the CSV's from summary.json
    assert text.to_arrow().equals(table.to_arrow())


def test_cosim_run_returns_the_table_cosim_run_writes(folders):
    outcome = cosim.run(SECTION5, time__stop=4)
    written = pq.read_table(folders[1] / "timeseries.parquet")
    assert outcome.to_arrow().equals(written, check_metadata=True)
    frame = outcome.to_pandas()
    assert list(frame.columns) == written.column_names
    assert np.array_equal(bits(frame["arm.q[1]"].to_numpy()), bits(written.column("arm.q[1]").to_numpy()))
    dotted = cosim.run(SECTION5, **{"time.stop": 1})
    assert dotted.to_arrow().column("time").to_numpy()[-1] == 1.0


def test_to_pandas_without_pandas_is_one_line(monkeypatch):
    outcome = cosim.run({"name": "ramp", "time": {"stop": 1.0, "step": 0.5},
                         "components": {"r": {"source": "ramp"}}})
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(cosim.engine.errors.ScenarioError, match="to_pandas\\(\\) needs pandas"):
        outcome.to_pandas()


def test_a_later_run_in_another_format_replaces_the_time_series(tmp_path):
    assert cli.main(["run", str(SECTION5), "--out", str(tmp_path), "--format", "parquet", *SHORT]) == 0
    assert cli.main(["run", str(SECTION5), "--out", str(tmp_path), *SHORT]) == 0
    assert (tmp_path / "timeseries.csv").is_file() and not (tmp_path / "timeseries.parquet").exists()


def test_a_bad_format_is_one_line_and_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as raised:
        cli.main(["run", str(SECTION5), "--out", str(tmp_path / "a"), "--format", "xml"])
    assert raised.value.code == 2 and "invalid choice: 'xml'" in capsys.readouterr().err
    assert cli.main(["run", str(SECTION5), "--out", str(tmp_path / "b"), "--set", "record.format=xml"]) == 2
    err = capsys.readouterr().err
    assert "record.format" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "b").exists() or not any((tmp_path / "b").iterdir())


@pytest.mark.slow
def test_the_file_written_while_the_loop_runs_is_the_csv_bit_for_bit(tmp_path):
    """The all-FMU loop runs in C, its samples written as row groups between two calls."""
    scenario = ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml"
    fmu_file("AftcIsm")
    stop = ["--set", "time.stop=70", "--no-progress"]
    assert cli.main(["run", str(scenario), "--out", str(tmp_path / "csv"), *stop]) == 0
    assert cli.main(["run", str(scenario), "--out", str(tmp_path / "pq"), "--format", "parquet", *stop]) == 0
    header, values = csv_columns(tmp_path / "csv" / "timeseries.csv")
    written = pq.ParquetFile(tmp_path / "pq" / "timeseries.parquet")
    assert written.metadata.num_row_groups > 1
    table = written.read()
    assert table.column_names == header and table.num_rows == 70001
    for i, name in enumerate(header):
        assert np.array_equal(bits(table.column(name).to_numpy()), bits(values[:, i])), name
    assert sorted(p.name for p in (tmp_path / "pq").iterdir()) == [".cosim.lock", "summary.json",
                                                                   "timeseries.parquet"]
