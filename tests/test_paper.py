"""`make paper` (python -m cosim.aftc.paper): the measurements behind the report, and one full run."""

from __future__ import annotations

import csv
import math
import time

import numpy as np
import pytest

from cosim.aftc import paper
from study_helpers import make_run as _run


def test_ranking_says_whether_aftc_ism_is_best():
    runs = [_run("AFTC-ISM", indexes={"Ep": 1.0, "Ev": 1.0, "Es": 1.0, "Etau": 30.0}),
            _run("FIBC", indexes={"Ep": 2.0, "Ev": 3.0, "Etau": 20.0}),
            _run("ANFTSMC", indexes={"Ep": 3.0, "Ev": 2.0, "Es": 2.0, "Etau": 25.0})]
    rows = {r["index"]: r for r in paper.ranking(runs, "table2")}
    assert rows["Ep"]["AFTC-ISM best"] == "yes" and rows["Ep"]["ours (best first)"] == "AFTC-ISM < FIBC < ANFTSMC"
    assert rows["Ev"]["ours (best first)"] == "AFTC-ISM < ANFTSMC < FIBC"
    assert rows["Etau"]["AFTC-ISM best"] == "no"


def test_torque_split_separates_sample_rate_switching():
    """tau = c + a (-1)^k: the 10 ms average keeps c, the switching share of Etau^2 is a^2/(a^2 + c^2)
    (to 1e-3: the average is shorter at the last samples)."""
    t = np.arange(0, 20.0001, 1e-3)
    k = np.arange(len(t))
    c, a = 3.0, 4.0
    tau = np.c_[c + a * (-1.0) ** k, np.zeros(len(t))]
    row = paper.torque_split_rows([_run("AFTC-ISM", tau=tau, t=t)])[0]
    assert row["Etau (N.m)"] == pytest.approx(5.0, rel=1e-9)
    assert row["Etau of 10 ms average (N.m)"] == pytest.approx(c, rel=1e-3)
    assert row["switching share of Etau^2 (%)"] == pytest.approx(100 * a**2 / (a**2 + c**2), rel=1e-3)


CAPTURED = {}
"""What ``paper.build_report`` returned inside the ``report`` fixture's ``paper.main`` (the runs)."""


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    build_report = paper.build_report

    def capture(*args, **kwargs):
        CAPTURED["results"] = build_report(*args, **kwargs)
        return CAPTURED["results"]

    start = time.perf_counter()
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(paper, "build_report", capture)
        code = paper.main(["--out", str(out)])
    return code, out, time.perf_counter() - start


def test_make_paper_writes_every_file_in_under_two_minutes(report):
    code, out, wall = report
    assert code == 0
    assert wall < 120.0, f"make paper took {wall:.0f} s"
    for name in ("table2.csv", "table2.md", "table4.csv", "table4.md", "README.md", "section5_fault.csv",
                 "section6_fault.csv", "section6_saturation.csv", "section5_sweep.csv", "section6_ablation.csv",
                 "section5_positions.png", "section5_sliding.png", "section5_position_errors.png",
                 "section5_velocity_errors.png", "section5_torques.png", "section6_positions.png",
                 "section6_position_errors.png", "section6_torques.png"):
        assert (out / name).stat().st_size > 0, name


def test_tables_have_one_row_per_controller_next_to_the_published_values(report):
    _, out, _ = report
    for table, published in (("table2", {"AFTC-ISM": "19.78", "ANFTSMC": "32.06", "FIBC": "20.38"}),
                             ("table4", {"AFTC-ISM": "1.0151", "ANFTSMC": "2.4653", "FIBC": "3.1915"})):
        with open(out / f"{table}.csv") as handle:
            rows = {r["controller"]: r for r in csv.DictReader(handle)}
        assert set(rows) == {"AFTC-ISM", "RFTC-ISM", "ANFTSMC", "FIBC", "PD (computed torque)"}
        for label, etau in published.items():
            assert rows[label]["Etau paper"] == etau


def test_section5_every_controller_tracks(report):
    """Issue 4, point 2: in Section 5 every controller tracks, torques finite."""
    _, out, _ = report
    with open(out / "table2.csv") as handle:
        for row in csv.DictReader(handle):
            assert row["tracks"] == "yes", row["controller"]
            assert math.isfinite(float(row["Etau"]))


def test_readme_states_every_reading(report):
    _, out, _ = report
    text = (out / "README.md").read_text()
    for words in ("vartheta of (25)", "coupling: solve", "a > b", "Delta = varsigma", "phi2 read as",
                  "Reference (68) read as", "g = 0", "Coriolis", "20 s", "k0_hat(0) = k1_hat(0) = 0",
                  "forward Euler", "Table 4 states no units", "AFTC-ISM best"):
        assert words in text, words


def test_section6_runs_with_the_drive_limits_and_counts_saturation(report):
    """Issue 4, point 4: every Section 6 controller runs against the 51.2 / 16 N.m limits, and
    each saturation share is the share of samples whose request, after the fault (58), exceeds
    the limit, computed here from the recorded request and the limits."""
    _, out, _ = report
    with open(out / "section6_saturation.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 10
    assert {(r["joint"], float(r["limit (N.m)"])) for r in rows} == {("1", 51.2), ("2", 16.0)}
    runs = {(run.name, run.label): run for run in CAPTURED["results"]["section6"]}
    assert {(r["scenario"], r["controller"]) for r in rows} == set(runs)
    for r in rows:
        run, j, limit = runs[(r["scenario"], r["controller"])], int(r["joint"]) - 1, float(r["limit (N.m)"])
        t, request = run.t, run.tau[:, j]                  # the controller's recorded request
        assert len(t) == 10001 and t[-1] == pytest.approx(20.0)
        # the drive sees gamma(t) request, gamma of (58) written out: 1 before 8 s, then
        # 0.7 + 0.01 sin(10 t) on joint 1 and 0.65 on joint 2
        gamma = np.where(t < 8.0, 1.0, 0.7 + 0.01 * np.sin(10.0 * t) if j == 0 else 0.65)
        expected = 100.0 * float(np.mean(np.abs(gamma * request) > limit))
        assert float(r["saturated, all samples (%)"]) == pytest.approx(expected, abs=1e-9), r
        late = t > 3.0
        expected_late = 100.0 * float(np.mean(np.abs(gamma * request)[late] > limit))
        assert float(r["saturated, t > 3 s (%)"]) == pytest.approx(expected_late, abs=1e-9), r
        # the raw request (before the fault's gain) is over the limit at least as often
        raw = 100.0 * float(np.mean(np.abs(request) > limit))
        assert expected <= raw <= expected + 100.0 * float(np.mean(t >= 8.0))
        assert float(r["peak request (N.m)"]) == pytest.approx(float(np.max(np.abs(request))), rel=1e-12)
