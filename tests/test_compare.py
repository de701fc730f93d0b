"""`cosim compare`: the tables' statistics, the published values, and an end-to-end run whose
indexes agree with the independent sampled-data loop of tests/support/closed_loop.py."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from support.closed_loop import simulate
from support.study_helpers import make_run as _run
from cosim.aftc.compare import (
    PUBLISHED, fault_records, index_rows, main_compare, published_table,
    saturation_records,
)
from cosim.aftc.controllers import CONTROLLERS

ROOT = Path(__file__).resolve().parents[1]
SHORT = ["time.stop=10", "metrics.window=[3.0, 10.0]"]


def rms_over_window(t, v1, v2, start=3.0, stop=10.0):
    """(66)-(67) written out: sqrt(mean(v1^2 + v2^2)) over the samples with start < t <= stop."""
    t = np.asarray(t)
    inside = (t > start) & (t <= stop)
    assert inside.sum() == round((stop - start) / (t[1] - t[0]))
    v1, v2 = np.asarray(v1)[inside], np.asarray(v2)[inside]
    return float(np.sqrt(np.mean(v1 ** 2 + v2 ** 2)))


def test_fault_statistics_are_peak_and_rms_of_each_window():
    """A sinusoid of amplitude A has peak A and RMS A/sqrt(2) over whole periods."""
    t = np.arange(0, 20.0001, 1e-3)
    A = np.where(t <= 8.0, 0.01, 0.03)
    e = np.c_[A * np.sin(2 * np.pi * t), -A * np.sin(2 * np.pi * t)]
    joints = fault_records([_run(t=t, e=e)], onset=8.0)
    assert [f.joint for f in joints] == [1, 2]
    for f in joints:
        assert f.peak_before == pytest.approx(0.01, rel=1e-4)
        assert f.rms_before == pytest.approx(0.01 / math.sqrt(2), rel=1e-3)
        assert f.peak_after == pytest.approx(0.03, rel=1e-4)
        assert f.ratio == pytest.approx(3.0, rel=2e-3)


def test_saturation_counts_samples_and_episodes():
    """A request over the limit on 3 separate stretches covering 30 % of the samples."""
    t = np.arange(1000) * 1e-2
    flags = np.zeros((1000, 2))
    for start in (100, 400, 700):
        flags[start:start + 100, 0] = 1.0
    tau = np.where(flags > 0, 60.0, 10.0)
    joints = saturation_records([_run(t=t, tau=tau, tau_max=(51.2, 16.0), saturated=flags)])
    assert joints[0].all_samples == pytest.approx(30.0)
    assert joints[0].episodes == 3 and joints[1].episodes == 0
    assert joints[0].peak_request == 60.0


def test_index_rows_put_the_published_table_2_next_to_ours():
    run = _run(indexes={"Ep": 3.4e-3, "Ev": 5.7e-3, "Es": 1e-3, "Etau": 19.78})
    row = index_rows([run], "table2")[0]
    assert row["Ep paper"] == 1.7e-3 and row["Etau paper"] == 19.78     # Table 2 as published
    assert row["Ep ratio"] == pytest.approx(2.0)
    assert index_rows([_run(label="FIBC", indexes={"Es": 1.0})], "table2")[0]["Es paper"] is None
    assert "Ev paper" not in index_rows([run], "table4")[0]             # Table 4 publishes Ep, Etau


def test_published_values_are_the_papers():
    assert PUBLISHED["table2"]["ANFTSMC"] == {"Ep": 1.37e-2, "Ev": 2.12e-2, "Es": 1.39e-2, "Etau": 32.06}
    assert PUBLISHED["table4"]["FIBC"] == {"Ep": 0.382, "Etau": 3.1915}
    assert published_table([_run(name="section6_a"), _run(name="section6_b")]) == "table4"
    assert published_table([_run(name="section5_a"), _run(name="other")]) == "indexes"


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    files = [str(ROOT / "scenarios" / "section5" / f"{k}.yaml") for k in ("aftc_ism", "fibc")]
    argv = files + ["--out", str(out)] + [a for s in SHORT for a in ("--set", s)]
    return main_compare(argv), out


@pytest.mark.slow
def test_compare_writes_table_2_and_figures(compared):
    code, out = compared
    assert code == 0
    with open(out / "table2.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert [r["controller"] for r in rows] == ["AFTC-ISM", "FIBC"]
    assert float(rows[1]["Etau paper"]) == 20.38
    runs = json.loads((out / "runs.json").read_text())
    assert runs[0]["controller_info"]["coupling"] == "solve"              # the summary says which
    for name in ("table2.md", "fault.csv", "fault.md", "runs.json", "positions.png", "sliding.png",
                 "position_errors.png", "velocity_errors.png", "torques.png"):
        assert (out / name).stat().st_size > 0, name


@pytest.mark.slow
@pytest.mark.parametrize("key, rtol", [("fibc", {"Ep": 1e-4, "Ev": 1e-4, "Etau": 1e-4}),
                                       ("aftc_ism", {"Ep": 0.2, "Ev": 0.01, "Etau": 0.01})])
def test_co_simulated_indexes_match_the_independent_loop(compared, key, rtol):
    """The master with the C FMUs and the Python/solve_ivp loop give the same indexes. The
    switching AFTC-ISM's Ep, a few 1e-6 rad, moves by about 10 % under rounding-level changes
    (integrator tolerance, order of operations) that its switching amplifies: 20 % there."""
    _, out = compared
    with open(out / "table2.csv") as handle:
        row = next(r for r in csv.DictReader(handle) if r["scenario"] == f"section5_{key}")
    r = simulate(CONTROLLERS[key](), 10.0)
    ours = {"Ep": (r["e[1]"], r["e[2]"]), "Ev": (r["de[1]"], r["de[2]"]), "Etau": (r["tau[1]"], r["tau[2]"])}
    for index, columns in ours.items():
        value = rms_over_window(r["t"], *columns)
        assert float(row[index]) == pytest.approx(value, rel=rtol[index]), index


def test_bad_scenario_is_one_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text((ROOT / "scenarios" / "section5" / "fibc.yaml").read_text()
                   .replace("K1: [3.0, 3.0]", "K1: [3.0, -3.0]").replace("../../fmus", str(ROOT / "fmus")))
    assert main_compare([str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "K1[2]" in err and "\n" not in err


def test_section6_chain_matches_the_independent_loop():
    """Section 6 PD through arm, fault, drive (limits, friction) and encoder FMU/Python chain
    against tests/support/closed_loop.py's Python plant and drive: same Ep, Etau, and saturation."""
    from support.closed_loop import reference68
    from cosim.aftc.arm import ArmModel
    from cosim.aftc.runs import run_scenario
    from cosim.aftc.sensors import EncoderSensor

    run = run_scenario(ROOT / "scenarios" / "section6" / "pd.yaml", SHORT)
    nominal = dict(m1=4.8, m2=3.2, l1=0.4, l2=0.3, J1=5.0, J2=5.0, g=0.0)
    r = simulate(CONTROLLERS["pd"](nominal=nominal), 10.0, period=0.002,
                 plant=ArmModel(m1=6.0, m2=4.0, l1=0.4, l2=0.3, J1=5.0, J2=5.0, g=0.0),
                 reference=reference68, q0=(0.0, 0.0), disturbance=None, sensor=EncoderSensor(),
                 drive=dict(tau_max=(51.2, 16.0), fv=(1.0, 0.5), fc=(2.0, 0.8)))
    for index, columns in (("Ep", ("e[1]", "e[2]")), ("Etau", ("tau[1]", "tau[2]"))):
        value = rms_over_window(r["t"], r[columns[0]], r[columns[1]])
        assert run.indexes[index] == pytest.approx(value, rel=1e-3), index
    # the drive flags gamma*tau (after the fault's gain), the loop's count the raw request: 1 % apart
    request = np.abs(np.c_[r["tau[1]"], r["tau[2]"]]) > np.array([51.2, 16.0])
    assert run.saturated.mean(axis=0) == pytest.approx(request.mean(axis=0), abs=0.01)
