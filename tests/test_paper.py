"""`make paper` (python -m cosim.paper): the measurements behind the report, and one full run."""

from __future__ import annotations

import csv
import math
import time

import numpy as np
import pytest

from cosim import paper
from cosim.compare import Run


def _run(label, indexes=None, tau=None, t=None):
    t = np.arange(0, 20.0001, 1e-3) if t is None else t
    zeros = np.zeros((len(t), 2))
    return Run(file=None, name="section5_x", label=label, status="ok", t=t, q=zeros, q_ref=zeros, e=zeros,
               de=zeros, tau=zeros if tau is None else tau, S=None, saturated=None, tau_max=None,
               indexes=indexes or {}, info={}, window=(3.0, 20.0), wall_time=0.0)


def test_ranking_says_whether_aftc_ism_is_best():
    runs = [_run("AFTC-ISM", {"Ep": 1.0, "Ev": 1.0, "Es": 1.0, "Etau": 30.0}),
            _run("FIBC", {"Ep": 2.0, "Ev": 3.0, "Etau": 20.0}),
            _run("ANFTSMC", {"Ep": 3.0, "Ev": 2.0, "Es": 2.0, "Etau": 25.0})]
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


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    start = time.perf_counter()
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
    """Issue 4, point 4: every Section 6 controller runs against the 51.2 / 16 N.m limits."""
    _, out, _ = report
    with open(out / "section6_saturation.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 10
    assert {(r["joint"], float(r["limit (N.m)"])) for r in rows} == {("1", 51.2), ("2", 16.0)}
    for r in rows:
        assert 0.0 <= float(r["saturated, all samples (%)"]) <= 100.0
