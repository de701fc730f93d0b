"""``cosim plot`` and reading a run's folder back: the CSV read as Python's own float() reads
each field, the figure's panels, legends and marks read from the SVG matplotlib writes, the
fault onset against the fault FMU's own ``tOnset``."""

from __future__ import annotations

import csv
import re
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from conftest import ROOT, fmu_file

from cosim import cli
from cosim.engine.plotting import signal_group
from cosim.engine.results import read_results

SECTION5 = ROOT / "scenarios" / "section5.yaml"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two Section 5 runs: the scenario, and one with the fault at 5 s named otherwise."""
    base = tmp_path_factory.mktemp("runs")
    first, second = base / "nominal", base / "early"
    assert cli.main(["run", str(SECTION5), "--out", str(first), "--no-progress", "--set", "time.stop=10"]) == 0
    assert cli.main(["run", str(SECTION5), "--out", str(second), "--no-progress", "--set", "time.stop=10",
                     "--set", "components.fault.parameters.tOnset=[5.0, 6.0]", "--set", "name=early"]) == 0
    return first, second


def tonset_start() -> float:
    """The fault FMU's default onset (the earliest joint's), from its modelDescription.xml."""
    with zipfile.ZipFile(fmu_file("ActuatorFault")) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return min(float(v.find("Real").get("start")) for v in root.iter("ScalarVariable")
               if v.get("name").startswith("tOnset["))


def test_the_csv_reads_back_as_python_reads_its_text(runs):
    results = read_results(runs[0])
    with open(runs[0] / "timeseries.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    assert results.names == rows[0][1:]
    expected = np.array([[float(x) for x in row] for row in rows[1:]])
    assert np.array_equal(results.time, expected[:, 0])
    assert np.array_equal(results.data, expected[:, 1:])
    assert results.label == "section5"


def test_the_fault_onset_mark_is_the_fault_fmus_onset(runs):
    assert read_results(runs[0]).summary["marks"] == [{"label": "fault onset", "time": tonset_start()}]
    assert read_results(runs[1]).summary["marks"] == [{"label": "fault onset", "time": 5.0}]


def svg_texts(path) -> list[str]:
    """The texts of a matplotlib SVG (drawn as paths, each preceded by its text as a comment)."""
    return [t.strip() for t in re.findall(r"<!-- (.*?) -->", path.read_text())]


def test_two_runs_overlaid_one_panel_per_group_with_marks(runs, tmp_path, capsys):
    out = tmp_path / "both.svg"
    assert cli.main(["plot", str(runs[0]), str(runs[1]), "--signals", "q", "tau", "--out", str(out)]) == 0
    assert out.is_file() and f"plot written: {out}" in capsys.readouterr().out
    text = out.read_text()
    assert len(re.findall(r'<g id="axes_\d+">', text)) == 2
    texts = svg_texts(out)
    for label in ("section5: arm.q[1]", "early: reference.qRef[2]", "early: drive.tau[1]",
                  "section5: controller.tau[2]", "fault onset", "metrics window", "time (s)",
                  "q (rad)", "tau (N.m)"):
        assert label in texts, label
    assert not any("dq" in t for t in texts)


def test_signal_groups():
    assert [signal_group(n) for n in ("arm.q[2]", "reference.qRef[1]", "controller.S[1]", "drive.tau")] \
        == ["q", "q", "S", "tau"]


@pytest.mark.parametrize("argv, message", [
    (["plot", "{run}", "--out", "{tmp}/figure.pdf"], "give a .png or .svg file"),
    (["plot", "{run}", "--signals", "nothing*"], "no recorded signal matches nothing*"),
    (["plot", "{tmp}/missing"], "not a run's folder"),
    (["plot", "{tmp}"], "neither timeseries.parquet nor timeseries.csv"),
])
def test_bad_input_is_one_line_and_exit_2(runs, tmp_path, capsys, argv, message):
    argv = [a.format(run=runs[0], tmp=tmp_path) for a in argv]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
