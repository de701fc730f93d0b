"""Campaign engine: plan, Dask execution, table, determinism, worker death, resume.

The runs use a stand-in run function (below): the tracking error of a first-order loop in
closed form, e(t) = m1 exp(-k t) plus a fault bump after the onset, so each row's measured
values can be checked against the formula, independently of the engine. It also checks that
the FMU it is given is the worker's shipped copy, and logs each execution to a file so the
tests can count what ran.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

import cloudpickle
import numpy as np
import pytest
import yaml
from distributed import Client, LocalCluster

from cosim.verify.campaign import CampaignError, load_campaign
from cosim.verify.plan import plan_runs
from cosim.verify.runs import RunDigest
from cosim.verify.shipping import fmu_cache, prepare_variants
from cosim.verify.store import CampaignTable, deterministic_table
from cosim.verify.sweep import main_sweep, run_campaign

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # workers cannot import tests/

FMU_BYTES = b"PK-stand-in-FMU-" + bytes(range(256)) * 4
FAIL_ABOVE_M1 = 0.5
"""The stand-in run raises when the plant mass exceeds this (a run that fails)."""


def stand_in_error(t, m1, k, onset, effectiveness):
    """e(t) of the stand-in: m1 e^(-k t), plus (1 - effectiveness) e^(-k (t - onset)) after onset."""
    bump = np.where(t >= onset, (1.0 - effectiveness) * np.exp(-k * np.clip(t - onset, 0.0, None)), 0.0)
    return m1 * np.exp(-k * t) + 0.01 * bump


def stand_in_run(document: dict, file: Path) -> RunDigest:
    """A synthetic run: closed-form error signal, one metric, optional delay and execution log."""
    plant = document["components"]["plant"]
    fmu = Path(plant["fmu"])
    if fmu.parent.parent != fmu_cache() or fmu.read_bytes() != FMU_BYTES:
        raise RuntimeError(f"FMU not shipped: {fmu}")
    m1 = plant["parameters"]["m1"]
    fault = document["components"]["fault"]["parameters"]
    k = document["components"]["controller"]["parameters"]["k"]
    log = document.get("log")
    if log:
        with open(log, "a") as handle:
            handle.write(f"{document['tag']} {m1!r} {fault['tOnset']!r} {fault['effectiveness']!r} {k!r}\n")
    if document.get("sleep"):
        import time
        time.sleep(document["sleep"])
    if m1 > FAIL_ABOVE_M1:
        raise RuntimeError(f"diverged with m1 = {m1}")
    t = np.arange(0, 1001) * 1e-2
    e = stand_in_error(t, m1, k, fault["tOnset"], fault["effectiveness"])
    ep = float(np.sqrt(np.mean(e[t > 3.0] ** 2)))
    return RunDigest(t, {"controller.e[1]": e}, {"Ep": ep})


def write_campaign(folder: Path, runs=6, grid=(2.0, 3.0), sleep=0.0, log=None, seed=11) -> Path:
    """A base scenario (with a fake FMU) and a campaign over it; returns the campaign file."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "plant.fmu").write_bytes(FMU_BYTES)
    base = {
        "name": "standin", "tag": "a", "sleep": sleep, "log": str(log) if log else None,
        "components": {
            "plant": {"fmu": "plant.fmu", "parameters": {"m1": 0.5}},
            "fault": {"parameters": {"tOnset": 8.0, "effectiveness": 0.7}},
            "controller": {"parameters": {"k": 2.0}},
        },
        "requirements": [{"name": "e_after_3s", "kind": "bound", "signal": "controller.e[1]",
                          "max": 2e-3, "t_from": 3.0}],
    }
    (folder / "base.yaml").write_text(yaml.safe_dump(base))
    campaign = {
        "name": "standin-campaign", "base": "base.yaml", "seed": seed, "runs": runs,
        "variants": [{"name": "a", "set": {"tag": "a"}},
                     {"name": "b", "set": {"tag": "b", "components.controller.parameters.k": 1.5}}],
        "grid": {"components.fault.parameters.effectiveness": [0.5, 0.9]} if grid else {},
        "monte_carlo": {
            "components.plant.parameters.m1": {"relative": 0.2},
            "components.fault.parameters.tOnset": {"distribution": "uniform", "low": 4, "high": 8},
        },
        "requirements": [
            {"name": "Ep", "kind": "metric", "metric": "Ep", "max": 1e-3},
            {"name": "recovery", "kind": "settling", "signal": "controller.e[1]", "band": 1e-3,
             "event": "components.fault.parameters.tOnset", "max_time": 1.5},
        ],
    }
    path = folder / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def two_workers():
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    yield cluster
    cluster.close()


@pytest.fixture(scope="module")
def one_worker():
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0")
    client = Client(cluster)
    yield client
    client.close()
    cluster.close()


# -- the plan -------------------------------------------------------------------------------------

def test_plan_crosses_variants_grid_and_samples_with_shared_samples(tmp_path):
    campaign, file = load_campaign(write_campaign(tmp_path, runs=50))
    setups = prepare_variants(campaign, file)
    specs = plan_runs(campaign, {s.name: s.document for s in setups})
    assert len(specs) == 2 * 2 * 50
    assert len({s.run_id for s in specs}) == len(specs)
    m1 = np.array([s.values["components.plant.parameters.m1"] for s in specs])
    onset = np.array([s.values["components.fault.parameters.tOnset"] for s in specs])
    assert m1.min() >= 0.4 and m1.max() <= 0.6 and m1.max() - m1.min() > 0.15  # 0.5 +- 20 %
    assert onset.min() >= 4.0 and onset.max() <= 8.0
    by_variant = {v: [s for s in specs if s.variant == v] for v in ("a", "b")}
    assert [s.values for s in by_variant["a"]] == [s.values for s in by_variant["b"]]  # paired
    grid = [s.values["components.fault.parameters.effectiveness"] for s in by_variant["a"]]
    assert grid == [0.5] * 50 + [0.9] * 50
    again = plan_runs(campaign, {s.name: s.document for s in setups})
    assert [s.values for s in again] == [s.values for s in specs]
    other, _ = load_campaign(write_campaign(tmp_path / "other", runs=50, seed=12))
    moved = plan_runs(other, {s.name: s.document for s in prepare_variants(other, file)})
    assert moved[0].values != specs[0].values


def test_normal_is_clipped_and_choice_stays_in_its_values(tmp_path):
    path = write_campaign(tmp_path, runs=400, grid=None)
    document = yaml.safe_load(path.read_text())
    document["monte_carlo"] = {
        "components.controller.parameters.k": {"distribution": "normal", "mean": 2.0, "std": 0.5,
                                               "low": 1.5, "high": 3.0},
        "components.fault.parameters.effectiveness": {"distribution": "choice", "values": [0.5, 0.7]},
    }
    path.write_text(yaml.safe_dump(document))
    campaign, file = load_campaign(path)
    specs = plan_runs(campaign, {s.name: s.document for s in prepare_variants(campaign, file)})
    k = np.array([s.values["components.controller.parameters.k"] for s in specs])
    assert k.min() == 1.5 and k.max() <= 3.0  # P(k < 1.5) = 16 %: clipped values occur
    assert abs(np.median(k) - 2.0) < 0.1
    assert {s.values["components.fault.parameters.effectiveness"] for s in specs} == {0.5, 0.7}


def test_fmu_paths_are_rewritten_for_shipping(tmp_path):
    campaign, file = load_campaign(write_campaign(tmp_path))
    [a, _] = prepare_variants(campaign, file)
    assert a.document["components"]["plant"]["fmu"].startswith("cosim-fmu:")
    assert [blob for _, blob in a.fmus.values()] == [FMU_BYTES]


@pytest.mark.parametrize("change, where", [
    ({"runs": 0}, "runs"),
    ({"monte_carlo": {"x.y": {"distribution": "gauss", "low": 0}}}, "monte_carlo.x.y"),
    ({"monte_carlo": {"x.y": {"distribution": "uniform", "low": 2, "high": 1}}}, "monte_carlo.x.y"),
    ({"variants": [{"name": "a"}, {"name": "a"}]}, ""),
    ({"grid": {"x": []}}, ""),
    ({"sed": 3}, "sed"),
])
def test_bad_campaign_is_one_line(tmp_path, change, where):
    path = write_campaign(tmp_path)
    document = {**yaml.safe_load(path.read_text()), **change}
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    assert str(info.value).startswith(f"{path}: {where}") and "\n" not in str(info.value)


def test_relative_without_nominal_in_the_base_is_refused(tmp_path):
    path = write_campaign(tmp_path)
    document = yaml.safe_load(path.read_text())
    document["monte_carlo"]["components.plant.parameters.m9"] = {"relative": 0.1}
    path.write_text(yaml.safe_dump(document))
    campaign, file = load_campaign(path)
    setups = prepare_variants(campaign, file)
    with pytest.raises(CampaignError, match="monte_carlo.components.plant.parameters.m9: relative"):
        plan_runs(campaign, {s.name: s.document for s in setups})


def test_sweep_command_reports_bad_input_without_traceback(tmp_path, capsys):
    assert main_sweep([str(tmp_path / "missing.yaml"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "cannot read" in err and "Traceback" not in err
    assert main_sweep([str(write_campaign(tmp_path)), "--workers", "0", "--out", str(tmp_path / "o")]) == 2
    assert "--workers: must be >= 1" in capsys.readouterr().err
    assert main_sweep([str(write_campaign(tmp_path)), "--scheduler", "nonsense://x", "--out",
                       str(tmp_path / "o2")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --scheduler: cannot reach nonsense://x") and err.count("\n") == 1


def campaign_with(tmp_path, **change) -> Path:
    """The stand-in campaign file with some top-level sections replaced."""
    path = write_campaign(tmp_path)
    document = {**yaml.safe_load(path.read_text()), **change}
    path.write_text(yaml.safe_dump(document))
    return path


M1 = "components.plant.parameters.m1"


@pytest.mark.parametrize("grid, fragment", [
    ({M1: [0.45, 0.5]}, "varied in monte_carlo too ({\"relative\": 0.2}), so the values [0.45, 0.5]"),
    ({f" {M1} ": [0.45]}, "varied in monte_carlo too"),                       # the same path, spaced
    ({"components.plant.parameters": [{"m1": 0.45}]}, f"overlaps monte_carlo.{M1}"),  # one inside the other
])
def test_a_path_in_both_grid_and_monte_carlo_is_refused(tmp_path, grid, fragment):
    path = campaign_with(tmp_path, grid=grid)
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    [where] = grid
    assert str(info.value).startswith(f"{path}: grid.{where}: ") and "\n" not in str(info.value)
    assert fragment in str(info.value) and "vary each path in one place only" in str(info.value)


@pytest.mark.parametrize("grid, monte_carlo, where, fragment", [
    ({"components.fault.parameters.effectiveness": [float("nan"), 0.5]}, None,
     "grid.components.fault.parameters.effectiveness", "value 0 is nan"),
    ({"components.fault.parameters.effectiveness": [0.5, float("-inf")]}, None,
     "grid.components.fault.parameters.effectiveness", "value 1 is -inf"),
    ({"components.fault.parameters.effectiveness": [[0.5, float("inf")]]}, None,  # inside a list value
     "grid.components.fault.parameters.effectiveness", "value 0 is [0.5, inf]"),
    ({}, {"components.controller.parameters.k": {"distribution": "choice", "values": [2.0, float("nan")]}},
     "monte_carlo.components.controller.parameters.k.values", "value 1 is nan"),
])
def test_non_finite_values_are_refused(tmp_path, grid, monte_carlo, where, fragment):
    change = {"grid": grid} if monte_carlo is None else {"grid": grid, "monte_carlo": monte_carlo}
    path = campaign_with(tmp_path, **change)
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    assert str(info.value) == f"{path}: {where}: {fragment}: the values must be finite numbers"


def test_nan_grid_with_the_same_path_in_monte_carlo_never_runs(tmp_path, capsys):
    """A grid m1 [.nan, 0.5] with monte_carlo m1 {relative: 0.2} on the same path is refused
    with exit 2 and one line naming the grid entry, and no run starts."""
    path = campaign_with(tmp_path, grid={M1: [float("nan"), 0.5]})
    assert main_sweep([str(path), "--out", str(tmp_path / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"error: {path}: grid.{M1}: ") and "[nan, 0.5]" in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("grid, where, fragment", [
    ({"components..k": [1.0]}, "grid.components..k", "PATH has an empty key"),
    ({"components.fault.parameters.effectiveness.x": [1.0]},
     "grid.components.fault.parameters.effectiveness.x",
     "cannot be set in the scenario of variant a: 'effectiveness' is not a mapping"),
])
def test_a_varied_path_that_cannot_be_set_is_refused_before_running(tmp_path, capsys, grid, where, fragment):
    path = campaign_with(tmp_path, grid=grid)
    assert main_sweep([str(path), "--out", str(tmp_path / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{where}: {fragment}" in err and "campaign.yaml" in err
    assert not (tmp_path / "o").exists()


def test_a_variant_set_with_a_bad_path_is_one_line(tmp_path):
    path = campaign_with(tmp_path, variants=[{"name": "a", "set": {"tag.x": 1}}])
    campaign, file = load_campaign(path)
    with pytest.raises(CampaignError) as info:
        prepare_variants(campaign, file)
    assert str(info.value) == f"{file}: variants[0].set: tag.x: 'tag' is not a mapping"


@pytest.mark.parametrize("make_out, fragment", [
    (lambda tmp: (tmp / "a_file").write_text("x") and tmp / "a_file", "File exists"),
    (lambda tmp: (tmp / "a_file").write_text("x") and tmp / "a_file" / "sub", "Not a directory"),
    (lambda tmp: Path("/proc/cosim-no-such-folder"), "cannot create the folder /proc/cosim-no-such-folder"),
])
def test_out_that_cannot_be_a_folder_is_one_line_before_any_run(tmp_path, capsys, make_out, fragment):
    path = write_campaign(tmp_path, log=tmp_path / "executions.log")
    out = make_out(tmp_path)
    assert main_sweep([str(path), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: command line: --out: cannot create the folder ") and fragment in err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert logged(tmp_path / "executions.log") == []  # nothing ran


@pytest.mark.parametrize("content", [b"x\n", b"SQLite format 3\x00" + b"\xff" * 200])
def test_corrupt_table_is_one_line_for_sweep_and_resume(tmp_path, capsys, content):
    path = write_campaign(tmp_path, log=tmp_path / "executions.log")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "campaign.sqlite").write_bytes(content)
    for extra in ([], ["--resume"]):
        assert main_sweep([str(path), "--out", str(tmp_path / "out"), "--no-progress"] + extra) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {tmp_path / 'out' / 'campaign.sqlite'}: cannot open the campaign table: ")
        assert err.count("\n") == 1 and "Traceback" not in err
    assert (tmp_path / "out" / "campaign.sqlite").read_bytes() == content  # left as it was
    assert logged(tmp_path / "executions.log") == []


def test_foreign_table_is_refused_when_read(tmp_path):
    import sqlite3

    db = sqlite3.connect(tmp_path / "campaign.sqlite")
    db.execute("CREATE TABLE runs (run_id TEXT, something TEXT)")
    db.commit()
    db.close()
    store = CampaignTable(tmp_path / "campaign.sqlite")
    with pytest.raises(CampaignError, match="campaign.sqlite: cannot read the campaign table: no such column"):
        store.finished()
    with pytest.raises(CampaignError, match="cannot read the campaign table"):
        store.rows()
    store.close()


# -- running --------------------------------------------------------------------------------------

def expected_row(row: dict) -> dict:
    """The requirement values the stand-in must give for a row, from its closed form."""
    values = row["values"]
    k = 2.0 if row["variant"] == "a" else 1.5
    m1 = values["components.plant.parameters.m1"]
    onset = values["components.fault.parameters.tOnset"]
    eff = values["components.fault.parameters.effectiveness"]
    t = np.arange(0, 1001) * 1e-2
    e = stand_in_error(t, m1, k, onset, eff)
    return {"e_after_3s": float(np.max(np.abs(e[t > 3.0]))),  # the one window rule: t_from < t
            "Ep": float(np.sqrt(np.mean(e[t > 3.0] ** 2)))}


def test_two_workers_give_the_same_table_as_one(tmp_path, two_workers, one_worker):
    path = write_campaign(tmp_path, runs=6, sleep=0.02)
    one = run_campaign(path, tmp_path / "one", run=stand_in_run, client=one_worker, progress=False)
    two = run_campaign(path, tmp_path / "two", run=stand_in_run,
                       scheduler=two_workers.scheduler_address, progress=False)
    assert one.executed == two.executed == 24 and one.failed == two.failed
    rows_one = CampaignTable(tmp_path / "one" / "campaign.sqlite").rows()
    rows_two = CampaignTable(tmp_path / "two" / "campaign.sqlite").rows()
    assert deterministic_table(rows_one) == deterministic_table(rows_two)
    assert len({r["worker"] for r in rows_two}) == 2  # both workers took part
    for row in rows_two:
        m1 = row["values"]["components.plant.parameters.m1"]
        if m1 > FAIL_ABOVE_M1:
            assert row["status"] == "failed" and "diverged with m1" in row["reason"]
            assert not row["passed"]
            continue
        assert row["status"] == "ok"
        measured = {r["name"]: r["value"] for r in row["requirements"]}
        for name, value in expected_row(row).items():
            assert measured[name] == pytest.approx(value, rel=1e-12)
        verdicts = {r["name"]: r["verdict"] for r in row["requirements"]}
        assert row["passed"] == all(v == "pass" for v in verdicts.values())
    assert one.failed > 0  # the seed draws some m1 above the threshold: failures are recorded


def test_out_folder_with_runs_needs_resume_and_the_same_campaign(tmp_path, one_worker, capsys):
    path = write_campaign(tmp_path, runs=2, grid=None)
    run_campaign(path, tmp_path / "out", run=stand_in_run, client=one_worker, progress=True)
    bar = capsys.readouterr().err
    assert "4/4" in bar and "done=4" in bar and "failed=" in bar and "left=0" in bar
    with pytest.raises(CampaignError, match="already holds 4 finished runs: pass --resume"):
        run_campaign(path, tmp_path / "out", run=stand_in_run, client=one_worker, progress=False)
    changed = write_campaign(tmp_path, runs=3, grid=None)
    with pytest.raises(CampaignError, match="different campaign"):
        run_campaign(changed, tmp_path / "out", run=stand_in_run, client=one_worker,
                     resume=True, progress=False)


def logged(log: Path) -> list[str]:
    """Execution log lines (one per execution of the stand-in)."""
    return log.read_text().splitlines() if log.exists() else []


def settled_log(log: Path, quiet: float = 1.0) -> list[str]:
    """The execution log once no line has been added for ``quiet`` seconds: runs that were in
    flight when a campaign stopped finish on their worker and log late."""
    lines = logged(log)
    while True:
        time.sleep(quiet)
        now = logged(log)
        if now == lines:
            return lines
        lines = now


def run_key(row: dict) -> str:
    """The log line a row's run writes."""
    tag = row["variant"]
    k = 2.0 if tag == "a" else 1.5
    v = row["values"]
    return (f"{tag} {v['components.plant.parameters.m1']!r} {v['components.fault.parameters.tOnset']!r} "
            f"{v['components.fault.parameters.effectiveness']!r} {k!r}")


def test_interrupt_then_resume_recomputes_nothing_finished(tmp_path, two_workers):
    log = tmp_path / "executions.log"
    path = write_campaign(tmp_path, runs=5, sleep=0.05, log=log)
    stored = []

    def interrupt(row, client):
        stored.append(row["run_id"])
        if len(stored) == 7:
            raise KeyboardInterrupt

    with Client(two_workers) as client:
        with pytest.raises(KeyboardInterrupt):
            run_campaign(path, tmp_path / "out", run=stand_in_run, client=client,
                         progress=False, on_row=interrupt)
        store = CampaignTable(tmp_path / "out" / "campaign.sqlite")
        finished_first = {r["run_id"]: run_key(r) for r in store.rows()}
        assert len(finished_first) == 7
        first_log = settled_log(log)
        second = run_campaign(path, tmp_path / "out", run=stand_in_run, client=client,
                              resume=True, progress=False)
        second_log = logged(log)[len(first_log):]
        assert second.skipped == 7 and second.executed == 20 - 7
        assert len(second_log) == 13
        assert not set(second_log) & set(finished_first.values())  # nothing finished ran again
        rows = store.rows()
        assert sorted(r["run_id"] for r in rows) == sorted({r["run_id"] for r in rows})
        assert {run_key(r) for r in rows} == set(finished_first.values()) | set(second_log)
        third = run_campaign(path, tmp_path / "out", run=stand_in_run, client=client,
                             resume=True, progress=False)
        assert third.executed == 0 and logged(log)[len(first_log) + 13:] == []
        store.close()


def test_killing_a_worker_mid_campaign_still_stores_every_run_once(tmp_path):
    path = write_campaign(tmp_path, runs=5, sleep=0.25)
    killed = []

    def kill_one_worker(row, client):
        if len(killed) == 0:
            pids = client.run(os.getpid)
            victim = sorted(pids.values())[0]
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    try:
        with Client(cluster) as client:
            summary = run_campaign(path, tmp_path / "out", run=stand_in_run, client=client,
                                   progress=False, on_row=kill_one_worker)
            pids_after = set(client.run(os.getpid).values())
    finally:
        cluster.close()
    assert killed and killed[0] not in pids_after  # the worker really died (and was replaced)
    rows = CampaignTable(tmp_path / "out" / "campaign.sqlite").rows()
    assert summary.executed == 20 == len(rows) == len({r["run_id"] for r in rows})
    for row in rows:
        m1 = row["values"]["components.plant.parameters.m1"]
        assert row["status"] == ("failed" if m1 > FAIL_ABOVE_M1 else "ok"), row["reason"]
        if row["status"] == "ok":
            measured = {r["name"]: r["value"] for r in row["requirements"]}
            assert measured["Ep"] == pytest.approx(expected_row(row)["Ep"], rel=1e-12)


def test_robustness_campaign_plans_the_documented_ranges():
    campaign, file = load_campaign(Path(__file__).resolve().parents[1] / "scenarios" / "campaigns" / "robustness.yaml")
    setups = prepare_variants(campaign, file)
    assert [s.name for s in setups] == ["aftc_ism", "anftsmc", "fibc", "pd"]
    controllers = {s.name: s.document["components"]["controller"]["python"] for s in setups}
    assert controllers["pd"] == "cosim.aftc.controllers:ComputedTorquePd"
    specs = plan_runs(campaign, {s.name: s.document for s in setups})
    assert len(specs) == 4 * 200
    values = {p: np.array([s.values[p] for s in specs]) for p in specs[0].values}
    m1, m2 = values["components.arm.parameters.m1"], values["components.arm.parameters.m2"]
    assert 0.4 <= m1.min() and m1.max() <= 0.6 and 1.2 <= m2.min() and m2.max() <= 1.8
    onset = values["components.fault.parameters.tOnset"]
    assert 4.0 <= onset.min() and onset.max() <= 12.0
    for joint in (1, 2):
        eff = values[f"components.fault.parameters.effectiveness[{joint}]"]
        assert 0.5 <= eff.min() and eff.max() <= 0.9
    # the campaign's ranges, all uniform: nominal 0.5, 1.5 kg +-20 %, onset [4, 12] s, effectiveness [0.5, 0.9]
    ranges = {"components.arm.parameters.m1": (0.4, 0.6), "components.arm.parameters.m2": (1.2, 1.8),
              "components.fault.parameters.tOnset": (4.0, 12.0),
              "components.fault.parameters.effectiveness[1]": (0.5, 0.9),
              "components.fault.parameters.effectiveness[2]": (0.5, 0.9)}
    assert set(values) == set(ranges)
    for path, (low, high) in ranges.items():
        v = values[path]
        assert np.ptp(v) > 0.8 * (high - low), path                     # the samples spread over the range
        quarters = np.histogram(v, bins=4, range=(low, high))[0]
        assert quarters.sum() == len(v) and np.all(quarters >= 0.10 * len(v)), (path, quarters)
        by_variant = {}                                                  # every variant sees the same 200
        for spec in specs:
            by_variant.setdefault(spec.variant, {})[spec.sample] = spec.values[path]
        first = by_variant["aftc_ism"]
        assert len(first) == 200 and len(set(first.values())) == 200, path
        assert all(samples == first for samples in by_variant.values()), path
    assert {r.kind for s in setups for r in s.requirements} >= {"bound", "metric", "settling", "torque_limit"}


def test_a_base_scenario_that_is_not_text_is_one_line(tmp_path, capsys):
    """The campaign reads its base scenario with the scenario reader: a non-UTF-8 file is
    exit 2 and one line naming the file, as `cosim validate` says it."""
    (tmp_path / "base.yaml").write_bytes(b"name: \xff\xfe broken\n")
    (tmp_path / "c.yaml").write_text("name: c\nbase: base.yaml\n")
    assert main_sweep([str(tmp_path / "c.yaml"), "--out", str(tmp_path / "out"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err == f"error: {tmp_path / 'base.yaml'}: cannot read: not UTF-8 text (byte 6)\n"
