"""Campaigns whose workers die: real `cosim sweep` processes, real signals, a real Dask cluster
on 127.0.0.1.

- a worker killed with SIGKILL mid-sweep: every row is still the run's own, equal to the same
  run executed in this process, and ``--resume`` runs again a row whose failure was not the
  run's own (an older table's ``NoneType: None`` row, stored without a worker);
- a run whose Python component ends its worker process (``os._exit``): stored as failed after
  ``retries + 1`` tries, with that cause; the good runs, before or after it, are ``ok``; the
  sweep ends;
- SIGTERM while the cluster starts, and a ``--scheduler`` killed mid-sweep: one line each, the
  stored rows kept, ``--resume`` completes the campaign.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import pytest
import yaml

from conftest import ROOT, fmu_file
from cosim.verify.campaign import load_campaign
from cosim.verify.plan import plan_runs
from cosim.verify.runs import execute_run, run_scenario_document
from cosim.verify.shipping import FmuShipment, prepare_variants
from cosim.verify.store import DETERMINISTIC, CampaignTable

pytestmark = pytest.mark.slow

COSIM = ROOT / ".venv" / "bin" / "cosim"

CRASHER = '''
import os
from cosim.engine.component import StepFunction


class Crasher(StepFunction):
    """Outputs a constant torque; with crash=True ends its process at t >= 0.05 s."""
    outputs = ("y[1]", "y[2]")
    direct_feedthrough = False

    def __init__(self, crash=False):
        self.crash = crash

    def step(self, t, u):
        if self.crash and t >= 0.05:
            os._exit(1)
        return (2.0, 1.0)
'''


def chain_campaign(folder: Path, runs: int, stop: float, variants=None, retries: int = 2) -> Path:
    """A campaign over ``scenarios/chain_fmu.yaml`` (the three FMUs) fed by a Crasher: a Monte
    Carlo sample of the arm's m1 and the drive's friction; its requirement records max |q1|."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "crasher.py").write_text(CRASHER)
    base = yaml.safe_load((ROOT / "scenarios" / "chain_fmu.yaml").read_text())
    for name in ("fault", "drive", "arm"):
        base["components"][name]["fmu"] = str(fmu_file(Path(base["components"][name]["fmu"]).stem))
    base["time"]["stop"] = stop
    base["components"]["source"] = {"python": str(folder / "crasher.py") + ":Crasher",
                                    "parameters": {"crash": False}}
    base["connections"] = ["source.y -> fault.tauIn"] + base["connections"]
    (folder / "base.yaml").write_text(yaml.safe_dump(base))
    campaign = {
        "name": "chain", "base": "base.yaml", "seed": 5, "runs": runs, "retries": retries,
        "variants": variants or [{"name": "a", "set": {}}],
        "monte_carlo": {"components.arm.parameters.m1": {"relative": 0.2, "nominal": 0.5},
                        "components.arm.parameters.m2": {"distribution": "uniform", "low": 1.2, "high": 1.8}},
        "requirements": [{"name": "swing", "kind": "bound", "signal": "arm.q[1]", "max": 10.0}],
    }
    path = folder / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign))
    return path


def environment(tmp: Path) -> dict:
    tmp.mkdir(parents=True, exist_ok=True)
    return {**os.environ, "TMPDIR": str(tmp)}


def sweep(*argv, env, timeout=600) -> subprocess.CompletedProcess:
    return subprocess.run([str(COSIM), "sweep", *map(str, argv), "--no-progress"], capture_output=True,
                          text=True, env=env, timeout=timeout)


def start_sweep(*argv, env) -> subprocess.Popen:
    return subprocess.Popen([str(COSIM), "sweep", *map(str, argv), "--no-progress"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def stored(out: Path) -> int:
    """Rows in the table now (0 before it exists)."""
    path = out / "campaign.sqlite"
    if not path.exists():
        return 0
    try:
        with sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=5) as db:
            return db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.Error:
        return 0


def wait_until(condition, process: subprocess.Popen, timeout=300.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if process.poll() is not None:
            pytest.fail(f"the sweep ended early ({process.returncode}): {process.communicate()[1]}")
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def worker_processes(pid: int) -> list[psutil.Process]:
    """The Dask worker processes under the process ``pid``."""
    return [p for p in psutil.Process(pid).children(recursive=True)
            if "spawn_main" in " ".join(p.cmdline())]


def local_rows(campaign_file: Path) -> dict:
    """Each run of the campaign executed in this process, by run id (the reference)."""
    campaign, campaign_file = load_campaign(campaign_file)
    setups = {s.name: s for s in prepare_variants(campaign, campaign_file)}
    specs = plan_runs(campaign, {name: s.document for name, s in setups.items()})
    FmuShipment({sha: blob for s in setups.values() for sha, blob in s.fmus.items()}).setup()
    rows = {}
    for spec in specs:
        setup = setups[spec.variant]
        rows[spec.run_id] = execute_run(spec, setup.document, str(setup.file), setup.requirements,
                                        run_scenario_document)
    return rows


def deterministic(row: dict) -> dict:
    row = {k: row[k] for k in DETERMINISTIC if k in row}
    row.pop("passed", None)
    return row


def table(out: Path) -> dict:
    store = CampaignTable(out / "campaign.sqlite")
    try:
        return {r["run_id"]: r for r in store.rows()}
    finally:
        store.close()


def last_line(stderr: str) -> str:
    lines = [l for l in stderr.splitlines() if l.strip() and not l.startswith("warning:")]
    assert "Traceback" not in stderr, stderr
    assert len(lines) == 1, stderr
    return lines[0]


# -- a worker killed mid-sweep -------------------------------------------------------------------

def test_a_killed_worker_loses_no_run_and_resume_repairs_foreign_failures(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    path = chain_campaign(tmp_path / "c", runs=20, stop=2.0)
    out, env = tmp_path / "out", environment(tmp_path / "tmp")
    process = start_sweep(path, "--out", out, "--workers", 2, env=env)
    wait_until(lambda: stored(out) >= 6, process)
    victim = worker_processes(process.pid)[0]
    victim.send_signal(signal.SIGKILL)
    stdout, stderr = process.communicate(timeout=600)
    assert process.returncode == 0, stderr
    assert "Traceback" not in stderr, stderr
    assert "20 run now (0 failed)" in stdout
    rows, reference = table(out), local_rows(path)
    assert sorted(rows) == sorted(reference)
    for run_id, row in rows.items():
        assert deterministic(row) == deterministic(reference[run_id]), run_id

    # a row an older version stored for a lost future: failed, "NoneType: None", no worker
    with sqlite3.connect(out / "campaign.sqlite") as db:
        db.execute("UPDATE runs SET status = 'failed', reason = 'NoneType: None', worker = NULL, "
                   "requirements_json = '[]' WHERE run_id = 'a/00007'")
    again = sweep(path, "--out", out, "--workers", 1, "--resume", env=env)
    assert again.returncode == 0, again.stderr
    assert "19 already done, 1 run now (0 failed)" in again.stdout
    assert deterministic(table(out)["a/00007"]) == deterministic(reference["a/00007"])


# -- a run that kills its worker ------------------------------------------------------------------

@pytest.mark.parametrize("crash_first", [True, False])
def test_a_run_that_kills_its_worker_is_failed_with_the_cause(tmp_path, crash_first):
    crash = {"name": "crash", "set": {"components.source.parameters.crash": True}}
    good = {"name": "good", "set": {}}
    path = chain_campaign(tmp_path / "c", runs=3, stop=0.5, retries=1,
                          variants=[crash, good] if crash_first else [good, crash])
    out, env = tmp_path / "out", environment(tmp_path / "tmp")
    started = time.monotonic()
    done = sweep(path, "--out", out, "--workers", 2, env=env, timeout=900)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr, done.stderr
    assert "6 run now (3 failed)" in done.stdout, (done.stdout, time.monotonic() - started)
    rows = table(out)
    for run_id, row in rows.items():
        if row["variant"] == "good":
            assert row["status"] == "ok", row
        else:
            assert row["status"] == "failed" and row["worker"], row
            assert row["reason"] == "the worker process died while running it", row
    again = sweep(path, "--out", out, "--workers", 1, "--resume", env=env)
    assert again.returncode == 0 and "6 already done" in again.stdout, again.stderr


# -- signals and a lost scheduler -----------------------------------------------------------------

def test_sigterm_while_the_cluster_starts_is_one_line_and_resume_completes(tmp_path):
    path = chain_campaign(tmp_path / "c", runs=3, stop=0.2)
    out, env = tmp_path / "out", environment(tmp_path / "tmp")
    process = start_sweep(path, "--out", out, "--workers", 2, env=env)
    wait_until(lambda: any("spawn_main" in " ".join(p.cmdline())
                           for p in psutil.Process(process.pid).children(recursive=True)), process)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 130
    assert last_line(stderr) == f"interrupted: the finished runs are stored in {out}; run again with --resume"
    again = sweep(path, "--out", out, "--workers", 1, "--resume", env=env)
    assert again.returncode == 0 and "3 runs, 0 already done, 3 run now (0 failed)" in again.stdout, again.stderr


def dask_process(*argv, env) -> subprocess.Popen:
    return subprocess.Popen([str(ROOT / ".venv" / "bin" / "dask"), *map(str, argv)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def test_a_killed_scheduler_is_one_line_the_rows_kept_and_resume_completes(tmp_path):
    path = chain_campaign(tmp_path / "c", runs=30, stop=2.0)
    out, env = tmp_path / "out", environment(tmp_path / "tmp")
    address_file = tmp_path / "scheduler.json"
    scheduler = dask_process("scheduler", "--host", "127.0.0.1", "--port", 0, "--no-dashboard",
                             "--scheduler-file", address_file, env=env)
    worker = None
    try:
        deadline = time.monotonic() + 120
        while not address_file.exists() or not address_file.read_text().strip():
            assert time.monotonic() < deadline and scheduler.poll() is None
            time.sleep(0.1)
        address = json.loads(address_file.read_text())["address"]
        worker = dask_process("worker", address, "--host", "127.0.0.1", "--nworkers", 1, "--nthreads", 1,
                              "--no-dashboard", env=env)
        process = start_sweep(path, "--out", out, "--scheduler", address, env=env)
        wait_until(lambda: stored(out) >= 3, process)
        scheduler.kill()
        _, stderr = process.communicate(timeout=300)
    finally:
        for started in (scheduler, worker):
            if started is not None:
                started.kill()
                started.wait()
    assert process.returncode == 1
    assert last_line(stderr).startswith(f"error: lost the connection to the Dask scheduler {address}; "
                                        f"the finished runs are stored in {out}: run again with --resume")
    kept = table(out)
    assert len(kept) >= 3 and all(r["status"] == "ok" for r in kept.values())
    again = sweep(path, "--out", out, "--workers", 1, "--resume", env=env)
    assert again.returncode == 0, again.stderr
    assert f"{len(kept)} already done, {30 - len(kept)} run now (0 failed)" in again.stdout
