"""`make paper` (python -m cosim.aftc.paper): the measurements behind the report, and one full run."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from cosim.aftc import paper
from support.study_helpers import make_run as _run

pytestmark = pytest.mark.slow


def test_ranking_says_whether_aftc_ism_is_best():
    runs = [_run("AFTC-ISM", indexes={"Ep": 1.0, "Ev": 1.0, "Es": 1.0, "Etau": 30.0}),
            _run("FIBC", indexes={"Ep": 2.0, "Ev": 3.0, "Etau": 20.0}),
            _run("ANFTSMC", indexes={"Ep": 3.0, "Ev": 2.0, "Es": 2.0, "Etau": 25.0})]
    ranks = {r.index: r for r in paper.ranking(runs, "table2")}
    assert ranks["Ep"].aftc_best and ranks["Ep"].ours == ("AFTC-ISM", "FIBC", "ANFTSMC")
    assert ranks["Ev"].ours == ("AFTC-ISM", "ANFTSMC", "FIBC")
    assert ranks["Etau"].aftc_best is False


def test_torque_split_separates_sample_rate_switching():
    """tau = c + a (-1)^k: the 10 ms average keeps c, the switching share of Etau^2 is a^2/(a^2 + c^2)
    (to 1e-3: the average is shorter at the last samples)."""
    t = np.arange(0, 20.0001, 1e-3)
    k = np.arange(len(t))
    c, a = 3.0, 4.0
    tau = np.c_[c + a * (-1.0) ** k, np.zeros(len(t))]
    split = paper.torque_split([_run("AFTC-ISM", tau=tau, t=t)])[0]
    assert split.etau == pytest.approx(5.0, rel=1e-9)
    assert split.etau_smooth == pytest.approx(c, rel=1e-3)
    assert split.switching_share == pytest.approx(100 * a**2 / (a**2 + c**2), rel=1e-3)


MEMBERS = 2
"""Ensemble size of the test's report (make paper uses 16): the fewest that still make a median
and a min-max range of distinct runs."""


def small_map_campaign(path):
    """The map campaign reduced to AFTC-ISM at one inertia and T = 2 ms (four runs)."""
    import yaml

    from conftest import ROOT

    folder = ROOT / "scenarios" / "campaigns"
    document = yaml.safe_load((folder / "section6_map.yaml").read_text())
    document["variants"] = [dict(document["variants"][0],
                                 base=str((folder / document["variants"][0]["base"]).resolve()))]
    document["grid"]["time.step"] = [0.002]
    path.write_text(yaml.safe_dump(document))
    return path


CAPTURED = {}
"""What ``paper.build_report`` returned inside the ``report`` fixture's ``paper.main`` (the runs)."""


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    build_report = paper.build_report

    def capture(*args, **kwargs):
        CAPTURED["results"] = build_report(*args, **kwargs)
        return CAPTURED["results"]

    small_map = small_map_campaign(out.parent / "small_map.yaml")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(paper, "build_report", capture)
        code = paper.main(["--out", str(out), "--members", str(MEMBERS), "--map", str(small_map)])
    return code, out, small_map


def test_make_paper_writes_every_file(report):
    """The whole pipeline (ensembles of MEMBERS, a small map); `make paper`'s own time is measured by
    running it (README), not here."""
    code, out, _ = report
    assert code == 0
    for name in ("table2.csv", "table2.md", "table4.csv", "table4.md", "README.md", "section5_fault.csv",
                 "ensembles.csv", "ensemble_members_section5.csv", "section5_fault_step.csv",
                 "section6_map.csv", "section6_map.png",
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
    """In Section 5 every controller tracks, torques finite."""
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
    """Every Section 6 controller runs against the 51.2 / 16 N.m limits, and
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


def _csv(path):
    with open(path) as handle:
        return list(csv.DictReader(handle))


def _number(text):
    return float(text) if text not in ("", None) else None


def _law(variant):
    """The law (its row label) whose scenario file a variant of ensembles.csv runs."""
    faulted = {"aftc_ism_fault_0.1ms": "AFTC-ISM", "rftc_ism_fault_0.1ms": "RFTC-ISM"}
    return faulted.get(variant, "AFTC-ISM" if variant.startswith("sweep_") else variant)


def test_tables_say_which_laws_ran_as_ensembles(report):
    _, out, _ = report
    runs2 = {r["controller"]: r["runs"] for r in _csv(out / "table2.csv")}
    assert runs2["AFTC-ISM"] == runs2["RFTC-ISM"] == f"ensemble of {MEMBERS}"
    assert runs2["FIBC"] == runs2["PD (computed torque)"] == "1 (+1e-12 run)"
    decided = {(r["section"], r["variant"]): r for r in _csv(out / "ensembles.csv")}
    # the decision is the measured change: a variant that moved, and every variant of its law
    # (its scenario file: a fault-step variant is its law's, SWEEP5's are AFTC-ISM's)
    moved = {key for key, row in decided.items() if float(row["max relative change under 1e-12 rad"]) > 0.01}
    moved_laws = {(section, _law(variant)) for section, variant in moved}
    for (section, variant), row in decided.items():
        own, of_law = (section, variant) in moved, (section, _law(variant)) in moved_laws
        assert row["ensemble"].startswith("yes") == of_law, variant
        assert row["ensemble"].endswith("as its law's scenario") == (of_law and not own), variant
    for row in _csv(out / "table2.csv") + _csv(out / "table4.csv"):
        for key in ("Ep", "Etau"):
            assert float(row[f"{key} min"]) <= float(row[key]) <= float(row[f"{key} max"]), row["controller"]


def test_ensemble_members_are_recorded_and_used(report):
    """The recorded q(0) are the campaign's, and a direct run from member 0's q(0) gives the stored Ep."""
    import yaml

    from cosim.verify.store import CampaignTable

    _, out, _ = report
    members = _csv(out / "ensemble_members_section5.csv")
    assert len(members) == MEMBERS
    recorded = [[float.fromhex(m["q1(0) hex"]), float.fromhex(m["q2(0) hex"])] for m in members]
    campaign = yaml.safe_load((out / "campaigns" / "section5_ensemble.yaml").read_text())
    assert campaign["grid"]["components.arm.start.q"] == recorded
    table = CampaignTable(out / "campaigns" / "section5_ensemble" / "campaign.sqlite")
    try:
        stored = {(r["variant"], r["grid_index"]): r for r in table.rows()}
    finally:
        table.close()
    from conftest import ROOT
    q0 = recorded[0]
    direct = paper.run_scenario(ROOT / "scenarios" / "section5" / "aftc_ism.yaml",
                                [f"components.arm.start.q=[{q0[0]:.17e}, {q0[1]:.17e}]"])
    assert direct.indexes["Ep"] == pytest.approx(stored[("aftc_ism", 0)]["metrics"]["Ep"], rel=1e-12)
    ep = {r["controller"]: r for r in _csv(out / "table2.csv")}["AFTC-ISM"]
    assert float(ep["Ep min"]) <= direct.indexes["Ep"] <= float(ep["Ep max"])


def _verdict(reference_row, row, key):
    """The spread rule recomputed from the table: |difference of centres| > the larger min-max range."""
    spread = max(float(reference_row[f"{key} max"]) - float(reference_row[f"{key} min"]),
                 float(row[f"{key} max"]) - float(row[f"{key} min"]))
    return "effect" if abs(float(row[key]) - float(reference_row[key])) > spread else "within the spread"


def test_sweep_and_coriolis_state_the_difference_against_the_spread(report):
    _, out, _ = report
    rows = _csv(out / "section5_sweep.csv")
    assert rows[0]["variant"] == "Table 1 as specified"
    for row in rows[1:]:
        for key in ("Ep", "Ev", "Es", "Etau"):
            assert row[f"{key} vs spread"] == _verdict(rows[0], row, key), (row["variant"], key)
    coriolis = next(r for r in rows if r["variant"].startswith("Coriolis"))
    text = (out / "README.md").read_text()
    line = next(x for x in text.splitlines() if x.startswith("- With the Coriolis matrix (53) as printed"))
    assert ("not an effect" in line) == (coriolis["Ep vs spread"] == "within the spread")


def test_fault_step_verdicts_follow_the_spread_rule(report):
    _, out, _ = report
    rows = _csv(out / "section5_fault_step.csv")
    assert {r["controller"] for r in rows} == {"AFTC-ISM", "RFTC-ISM", "ANFTSMC", "FIBC", "PD (computed torque)"}
    for r in rows:
        held = {k: r[f"held{s}"] for k, s in (("x", " 1 ms"), ("x min", " min"), ("x max", " max"))}
        fine = {k: r[f"0.1 ms{s}"] for k, s in (("x", ""), ("x min", " min"), ("x max", " max"))}
        assert r["verdict"] == _verdict(held, fine, "x"), (r["controller"], r["index"])


def test_map_verdict_agrees_with_a_direct_run_of_each_grid_point(report):
    """Each row of section6_map.csv against the scenario run here with the row's values, Ep and the
    divergence check computed from the recorded error."""
    _, out, _ = report
    from conftest import ROOT
    rows = _csv(out / "section6_map.csv")
    assert len(rows) == 4 and {r["tracks"] for r in rows} == {"yes", "no"}
    for row in rows:
        J = float(row["J1 = J2 (kg.m2)"])
        limits = "[51.2, 16.0]" if row["torque limits"] == "on" else "[1.0e+6, 1.0e+6]"
        start = "[0.0, 0.0]" if row["start"] == "e(0) = ±pi/4" else "[-0.7853981633974483, 0.7853981633974483]"
        T = float(row["T (ms)"]) / 1e3
        run = paper.run_scenario(ROOT / "scenarios" / "section6" / "aftc_ism.yaml", [
            f"time.step={T}", "time.stop=21.0", "components.controller.period=null",
            "components.sensor.period=null", f"components.drive.parameters.tauMax={limits}",
            f"components.arm.start.q={start}", f"components.arm.parameters.J1={J}",
            f"components.arm.parameters.J2={J}", f"components.controller.parameters.nominal.J1={J}",
            f"components.controller.parameters.nominal.J2={J}"])
        inside = (run.t > 3.0 + 1e-9) & (run.t < 20.0 + 1e-9)
        ep = math.sqrt(float(np.mean(np.sum(run.e[inside] ** 2, axis=1))))
        late = np.abs(run.e[run.t > 3.0 + 1e-9])
        tracks = run.status == "ok" and ep < 1e-2 and bool(np.all(late <= 0.5))
        assert row["tracks"] == ("yes" if tracks else "no"), row
        assert float(row["Ep (rad)"]) == pytest.approx(ep, rel=1e-9)
    text = (out / "README.md").read_text()
    assert "The paper's experiment (T = 2 ms, torque limits on, e(0) = ±pi/4)" in text


def test_section6_starts_table_has_every_law_and_start_next_to_table4(report):
    """Every law with the four blends, the ISM laws with each saturation reading, Table 4 beside;
    a law that tracks from the blended start has Ep below the tracking bound, ranges around it."""
    _, out, _ = report
    rows = _csv(out / "section6_starts.csv")
    laws = {"AFTC-ISM", "RFTC-ISM", "ANFTSMC", "FIBC", "PD (computed torque)"}
    blends = {(r["law"], float(r["Tb (s)"])) for r in rows if r["reading"] == "R28"}
    assert blends == {(law, tb) for law in laws for tb in (1.0, 1.5, 2.0, 3.0)}
    for reading in ("R25", "R26", "R27"):
        assert {r["law"] for r in rows if r["reading"].startswith(reading)} == {"AFTC-ISM", "RFTC-ISM"}
    assert {r["law"] for r in rows if r["reading"] == "as printed"} == laws
    for r in rows:
        assert r["Ep Table 4"] == ({"AFTC-ISM": "0.1599", "ANFTSMC": "0.489", "FIBC": "0.382"}.get(r["law"], "")), r
        if r["tracks"] == "yes":
            assert float(r["Ep"]) < 0.5, r
    for name in ("section6_windup.png", "section5_window.png", "section6_starts_ranking.csv",
                 "section6_units.csv", "section6_units_verdict.csv"):
        assert (out / name).stat().st_size > 0, name


def test_window_study_at_three_seconds_is_table2s_window(report):
    """Ep over (3, 20] in section5_window.csv is the run's Ep of (66), as the engine computes it."""
    _, out, _ = report
    runs = {r.label: r for r in CAPTURED["results"]["section5"]}
    rows = [r for r in _csv(out / "section5_window.csv") if float(r["t0 (s)"]) == 3.0]
    assert {r["law"] for r in rows} == set(runs)
    for r in rows:
        assert float(r["Ep"]) == pytest.approx(runs[r["law"]].indexes["Ep"], rel=1e-12), r["law"]


def test_readme_explains_the_windup_with_its_numbers(report):
    _, out, _ = report
    text = (out / "README.md").read_text()
    for words in ("times the limits", "beta Sig^g2(alpha F(e(0)))", "wind up", "Blended start R28, Tb = 2 s",
                  "Ranking under the blended start", "Table 4's normalizations tried",
                  "Section 5: the window of the indexes"):
        assert words in text, words
