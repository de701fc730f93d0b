"""Reports: ``cosim verify`` tables and JUnit files, ``cosim report`` pass rates and worst runs.

The campaign report is given a table of hand-made rows whose pass rates, worst runs and metric
ranges are counted here by hand; ``cosim verify`` is driven by a stand-in run whose signals are
closed forms, so each check's verdict is known in advance.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import yaml

from cosim.verify.runs import RunDigest
from cosim.verify.store import CampaignTable
from cosim.verify.check import main_verify
from cosim.verify.junit import junit_xml
from cosim.verify.report import main_report, pass_rates, worst_runs


def row(variant, index, status="ok", e=1e-3, ep=1e-3, m1=0.5):
    """A campaign row with two requirements: e bound 2e-3 and Ep metric max 2e-3."""
    reqs = [] if status != "ok" else [
        {"name": "e", "kind": "bound", "value": e, "limit": 2e-3, "margin": 2e-3 - e,
         "verdict": "pass" if e <= 2e-3 else "fail", "note": ""},
        {"name": "Ep", "kind": "metric", "value": ep, "limit": 2e-3, "margin": 2e-3 - ep,
         "verdict": "pass" if ep <= 2e-3 else "fail", "note": ""},
    ]
    return {"run_id": f"{variant}/{index:05d}", "variant": variant, "index": index, "grid_index": 0,
            "sample": index, "seed": 100 + index, "values": {"components.arm.parameters.m1": m1},
            "metrics": {"Ep": ep} if status == "ok" else {}, "requirements": reqs, "status": status,
            "reason": "" if status == "ok" else "arm: fmi2DoStep at t = 3 s: diverged",
            "wall_time": 0.1, "worker": "w:1"}


def stored_rows(folder: Path) -> list[dict]:
    """Store a known table: variant a passes 3 of 4 on e, variant b has a failed run."""
    rows = [row("a", 0), row("a", 1, e=3e-3, m1=0.6), row("a", 2, ep=1.5e-3), row("a", 3),
            row("b", 0, ep=2.5e-3, m1=0.41), row("b", 1, status="failed", m1=0.59), row("b", 2), row("b", 3)]
    store = CampaignTable(folder / "campaign.sqlite")
    store.set_meta("campaign", '{"name": "known", "seed": 7, "pass_rate_goal": 0.75}')
    for r in rows:
        store.insert(r)
    store.close()
    return rows


def test_pass_rates_count_failed_runs_as_not_passing(tmp_path):
    rates = pass_rates(stored_rows(tmp_path))
    assert rates["a"] == {"e": 0.75, "Ep": 1.0, "all": 0.75}
    assert rates["b"] == {"e": 0.75, "Ep": 0.5, "all": 0.5}


def test_worst_runs_put_failed_runs_first_then_smallest_margin(tmp_path):
    rows = stored_rows(tmp_path)
    b = [r for r in rows if r["variant"] == "b"]
    worst = worst_runs(b, "Ep", count=2)
    assert [w[0]["run_id"] for w in worst] == ["b/00001", "b/00000"]
    a = [r for r in rows if r["variant"] == "a"]
    assert worst_runs(a, "e", count=1)[0][0]["values"]["components.arm.parameters.m1"] == 0.6


def test_campaign_report_files_and_figures(tmp_path, capsys):
    stored_rows(tmp_path)
    assert main_report([str(tmp_path)]) == 0
    report = (tmp_path / "report.md").read_text()
    assert "| e | 75.0% | 75.0% |" in report
    assert "| Ep | 100.0% | 50.0% (below goal) |" in report
    assert "Variants meeting the goal on every requirement: a." in report
    assert "components.arm.parameters.m1=0.6" in report  # the worst e of variant a
    assert "diverged" in report
    for png in ("metric_Ep.png", "requirement_e.png", "requirement_Ep.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    csv_lines = (tmp_path / "runs.csv").read_text().splitlines()
    assert len(csv_lines) == 1 + 8
    suites = ET.parse(tmp_path / "junit.xml").getroot()
    failing = {(s.get("name"), c.get("name")) for s in suites for c in s if c.find("failure") is not None}
    assert failing == {("campaign.b", "Ep")}


def test_report_of_a_folder_without_table_is_one_line(tmp_path, capsys):
    assert main_report([str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "run cosim sweep first" in err and err.count("\n") == 1


def test_junit_counts_failures_and_errors():
    root = ET.fromstring(junit_xml([("s", [("a", "pass", ""), ("b", "fail", "too big"),
                                           ("c", "error", "no sample")])]))
    suite = root.find("testsuite")
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("3", "1", "1")
    assert suite.find("testcase[@name='b']/failure").get("message") == "too big"


def decaying_run(document: dict, file: Path) -> RunOutcome:
    """Stand-in run: e(t) = a exp(-t), with a from the scenario; fails when a is negative."""
    a = document["components"]["controller"]["parameters"]["a"]
    t = np.arange(0, 501) * 1e-2
    e = a * np.exp(-t)
    if a < 0:
        return RunDigest(t[:10], {"controller.e[1]": e[:10]}, {}, "failed", "controller: step at t = 0.1 s: NaN")
    return RunDigest(t, {"controller.e[1]": e}, {"Ep": float(np.sqrt(np.mean(e[t > 3] ** 2)))})


def scenario_file(folder: Path, a: float, bound: float) -> Path:
    """A scenario whose requirement is |e| <= bound for t > 3 s (the first sample: e(3.01) = a e^-3.01)."""
    document = {"name": f"decay_{a}", "components": {"controller": {"parameters": {"a": a}}},
                "requirements": [{"name": "e_after_3s", "kind": "bound", "signal": "controller.e[1]",
                                  "max": bound, "t_from": 3.0},
                                 {"name": "Ep", "kind": "metric", "metric": "Ep", "max": 1.0}]}
    path = folder / f"decay_{a}.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


def test_verify_prints_table_writes_junit_and_exits_by_verdict(tmp_path, capsys):
    a = 1.0
    exact = a * math.exp(-3.01)  # the peak of |e| over t > 3 s, the window rule of (66)-(67)
    good = scenario_file(tmp_path, a, bound=exact * 1.01)
    assert main_verify([str(good), "--out", str(tmp_path / "v1")], run=decaying_run) == 0
    out = capsys.readouterr().out
    assert "e_after_3s" in out and "PASS" in out and f"{exact:.4g}" in out
    tight = scenario_file(tmp_path, 2.0, bound=exact * 1.01)
    assert main_verify([str(good), str(tight), "--out", str(tmp_path / "v2")], run=decaying_run) == 1
    suites = ET.parse(tmp_path / "v2" / "junit.xml").getroot()
    failed = [(s.get("name"), c.get("name")) for s in suites for c in s if c.find("failure") is not None]
    assert failed == [("decay_2.0", "e_after_3s")]
    assert "| decay_2.0 | e_after_3s | bound | t > 3 s |" in (tmp_path / "v2" / "report.md").read_text()


def test_verify_failed_run_fails_and_is_reported(tmp_path, capsys):
    broken = scenario_file(tmp_path, -1.0, bound=1.0)
    assert main_verify([str(broken), "--out", str(tmp_path / "v")], run=decaying_run) == 1
    out = capsys.readouterr().out
    assert "(run)" in out and "NaN" in out
    assert "ERROR" in out  # e after 3 s: the run stopped before, the window is empty


def test_verify_bad_input_is_one_line(tmp_path, capsys):
    path = scenario_file(tmp_path, 1.0, 1.0)
    document = yaml.safe_load(path.read_text())
    document["requirements"][0]["max"] = "small"
    path.write_text(yaml.safe_dump(document))
    assert main_verify([str(path)], run=decaying_run) == 2
    err = capsys.readouterr().err
    assert err == f"error: {path}: requirements[0].max: Input should be a valid number, unable to parse string as a number\n"
    document.pop("requirements")
    path.write_text(yaml.safe_dump(document))
    assert main_verify([str(path)], run=decaying_run) == 2
    assert "requirements: none given" in capsys.readouterr().err


# -- bad folders and tables: one line, exit 2, nothing computed lost ----------------------------

def one_error_line(capsys) -> str:
    """The single stderr line of a refused command (asserting there is just one, no traceback)."""
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err.strip()


def test_report_of_a_corrupt_table_is_one_line(tmp_path, capsys):
    (tmp_path / "campaign.sqlite").write_text("x\n")
    assert main_report([str(tmp_path)]) == 2
    assert one_error_line(capsys) == (f"error: {tmp_path / 'campaign.sqlite'}: cannot open the campaign "
                                      "table: file is not a database")
    assert (tmp_path / "campaign.sqlite").read_text() == "x\n"
    assert not (tmp_path / "report.md").exists()


def test_report_of_a_table_with_a_broken_row_or_campaign_is_one_line(tmp_path, capsys):
    stored_rows(tmp_path)
    store = CampaignTable(tmp_path / "campaign.sqlite")
    store.db.execute("UPDATE runs SET metrics_json = '{' WHERE run_id = 'a/00001'")
    store.close()
    assert main_report([str(tmp_path)]) == 2
    assert "run 'a/00001' is not a campaign row" in one_error_line(capsys)
    other = tmp_path / "other"
    other.mkdir()
    stored_rows(other)
    store = CampaignTable(other / "campaign.sqlite")
    store.set_meta("campaign", "[1, 2]")
    store.close()
    assert main_report([str(other)]) == 2
    assert "its stored campaign is not a campaign definition" in one_error_line(capsys)


def test_report_of_a_file_or_an_unwritable_folder_is_one_line(tmp_path, capsys):
    (tmp_path / "a_file").write_text("x")
    assert main_report([str(tmp_path / "a_file")]) == 2
    assert one_error_line(capsys) == f"error: {tmp_path / 'a_file'}: not a folder (give the campaign's --out folder)"
    stored_rows(tmp_path)
    (tmp_path / "report.md").mkdir()  # report.md cannot be written (even by root)
    assert main_report([str(tmp_path)]) == 2
    line = one_error_line(capsys)
    assert line.startswith(f"error: {tmp_path}: cannot write {tmp_path / 'report.md'}: ")
    assert len(CampaignTable(tmp_path / "campaign.sqlite").rows()) == 8  # the table is untouched


def counting_run(calls: list):
    """decaying_run that also counts its calls."""
    def run(document, file):
        calls.append(file)
        return decaying_run(document, file)
    return run


def test_verify_out_that_is_a_file_is_one_line_before_any_run(tmp_path, capsys):
    path = scenario_file(tmp_path, 1.0, bound=1.0)
    (tmp_path / "a_file").write_text("x")
    calls = []
    for out, fragment in ((tmp_path / "a_file", "File exists"), (tmp_path / "a_file" / "sub", "Not a directory"),
                          (Path("/proc/cosim-no-such-folder"), "/proc/cosim-no-such-folder")):
        assert main_verify([str(path), "--out", str(out)], run=counting_run(calls)) == 2
        line = one_error_line(capsys)
        assert line.startswith("error: command line: --out: cannot create the folder ") and fragment in line
    assert calls == []


def test_verify_reads_every_scenario_before_running_any(tmp_path, capsys):
    good = scenario_file(tmp_path, 1.0, bound=1.0)
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [\n")
    calls = []
    assert main_verify([str(good), str(bad), "--out", str(tmp_path / "v")], run=counting_run(calls)) == 2
    assert "not valid YAML" in one_error_line(capsys)
    assert calls == [] and not (tmp_path / "v").exists()


def test_verify_output_that_cannot_be_written_keeps_the_printed_table(tmp_path, capsys):
    path = scenario_file(tmp_path, 1.0, bound=1.0)
    (tmp_path / "v" / "junit.xml").mkdir(parents=True)
    assert main_verify([str(path), "--out", str(tmp_path / "v")], run=decaying_run) == 2
    captured = capsys.readouterr()
    assert "e_after_3s" in captured.out and "PASS" in captured.out  # the results are shown
    assert captured.err.count("\n") == 1
    assert captured.err.startswith(f"error: command line: --out: cannot write {tmp_path / 'v' / 'junit.xml'}: ")


def test_verify_run_error_is_a_failed_run_not_a_traceback(tmp_path, capsys):
    from cosim.engine.errors import RunError

    good = scenario_file(tmp_path, 1.0, bound=1.0)
    broken = scenario_file(tmp_path, 2.0, bound=1.0)

    def run(document, file):
        if file == broken:
            raise RunError("arm", "fmi2Instantiate", 0.0, "returned NULL")
        return decaying_run(document, file)

    assert main_verify([str(good), str(broken), "--out", str(tmp_path / "v")], run=run) == 1
    out = capsys.readouterr().out
    assert "decay_1.0" in out and "run failed: arm: fmi2Instantiate at t = 0 s: returned NULL" in out
    assert "run failed: arm" in (tmp_path / "v" / "report.md").read_text()


def test_verify_scenario_refused_by_its_run_keeps_the_verified_ones(tmp_path, capsys):
    from cosim.engine.errors import ScenarioError

    good = scenario_file(tmp_path, 1.0, bound=1.0)
    wrong = scenario_file(tmp_path, 2.0, bound=1.0)

    def run(document, file):
        if file == wrong:
            raise ScenarioError("time.stop", "must be > 0", str(file))
        return decaying_run(document, file)

    assert main_verify([str(good), str(wrong), "--out", str(tmp_path / "v")], run=run) == 2
    captured = capsys.readouterr()
    assert "decay_1.0" in captured.out and "e_after_3s" in captured.out
    assert captured.err == f"error: {wrong}: time.stop: must be > 0\n"
