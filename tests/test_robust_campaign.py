"""Campaigns: one sweep per folder, a private content-keyed FMU cache, FMU digests in the
table and report, a careful --resume, results released as stored, no dashboard on the
network.

The runs use the stand-in run function of test_campaign.py (closed-form rows, an execution
log, and a check that the FMU it gets is the shipped one, byte for byte).
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from distributed import Client, LocalCluster

from test_campaign import FMU_BYTES, logged, run_key, stand_in_run, write_campaign

from cosim.engine.errors import ScenarioError
from cosim.verify.campaign import CampaignError
from cosim.verify.plan import sample_seed
from cosim.verify.report import write_campaign_report
from cosim.verify.shipping import cached_fmu, fmu_cache, store_fmu
from cosim.verify.store import CampaignTable
from cosim.verify.sweep import run_campaign

pytestmark = pytest.mark.slow

SHA = hashlib.sha256(FMU_BYTES).hexdigest()
TESTS = Path(__file__).resolve().parent


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """A temporary folder of this test for the client and for workers started after it (the
    machine's shared FMU cache is left alone)."""
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    monkeypatch.setenv("TMPDIR", str(tmp))
    monkeypatch.setattr(tempfile, "tempdir", str(tmp))
    return tmp


@pytest.fixture
def workers(private_tmp):
    """A cluster of its own, whose workers start with this test's TMPDIR."""
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    yield cluster
    cluster.close()


# -- 13. the FMU cache ------------------------------------------------------------------------------

def test_a_planted_fmu_of_the_same_size_is_not_used(tmp_path, workers):
    planted = fmu_cache() / SHA / "plant.fmu"
    planted.parent.mkdir(parents=True)
    planted.write_bytes(bytes(len(FMU_BYTES)))   # same size, other content
    path = write_campaign(tmp_path, runs=2, grid=None)
    with Client(workers) as client:
        summary = run_campaign(path, tmp_path / "out", run=stand_in_run, client=client, progress=False)
    rows = CampaignTable(tmp_path / "out" / "campaign.sqlite").rows()
    assert summary.executed == 4 and not [r for r in rows if "FMU not shipped" in r["reason"]]
    assert planted.read_bytes() == FMU_BYTES


def test_the_cache_is_a_private_folder(private_tmp):
    path = store_fmu(SHA, "plant.fmu", FMU_BYTES)
    assert path == fmu_cache() / SHA / "plant.fmu" and path.read_bytes() == FMU_BYTES
    assert os.stat(fmu_cache()).st_mode & 0o777 == 0o700
    assert cached_fmu(SHA, "plant.fmu") == path
    path.write_bytes(b"x" * len(FMU_BYTES))
    assert cached_fmu(SHA, "plant.fmu") is None   # a changed file is never taken for the FMU
    with pytest.raises(RuntimeError, match="do not hash to"):
        store_fmu(SHA, "plant.fmu", b"other bytes")


def test_a_cache_folder_of_another_user_or_a_link_is_refused(private_tmp, tmp_path):
    folder = private_tmp / f"cosim-fmu-cache-{os.getuid()}"
    folder.symlink_to(tmp_path)
    with pytest.raises(ScenarioError, match="is not a private folder of this user"):
        fmu_cache()
    folder.unlink()
    if os.geteuid() != 0:
        pytest.skip("a folder owned by another user needs root to make")
    folder.mkdir(mode=0o700)
    os.chown(folder, 65534, 65534)
    with pytest.raises(ScenarioError, match="owner uid 65534"):
        fmu_cache()


def test_fmu_digests_are_in_the_table_and_the_report(tmp_path, workers):
    path = write_campaign(tmp_path, runs=1, grid=None)
    with Client(workers) as client:
        run_campaign(path, tmp_path / "out", run=stand_in_run, client=client, progress=False)
    store = CampaignTable(tmp_path / "out" / "campaign.sqlite")
    assert json.loads(store.meta("fmus")) == {"a": {"plant.fmu": SHA}, "b": {"plant.fmu": SHA}}
    store.close()
    report = write_campaign_report(tmp_path / "out").read_text()
    assert f"| a | plant.fmu | {SHA} |" in report
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["fmus"]["b"] == {"plant.fmu": SHA}


# -- 14. --resume -------------------------------------------------------------------------------

def test_resume_refuses_a_table_without_fingerprint(tmp_path):
    path = write_campaign(tmp_path, runs=1, grid=None)
    store = CampaignTable(tmp_path / "out" / "campaign.sqlite")
    store.insert({"run_id": "a/00000", "variant": "a", "index": 0, "grid_index": 0, "sample": 0, "seed": 1,
                  "values": {}, "metrics": {}, "requirements": [], "status": "ok", "reason": ""})
    store.close()
    with pytest.raises(CampaignError, match="holds 1 runs without a campaign fingerprint"):
        run_campaign(path, tmp_path / "out", run=stand_in_run, resume=True, progress=False)


def test_resume_refuses_a_row_with_bad_json(tmp_path, workers):
    path = write_campaign(tmp_path, runs=1, grid=None)
    with Client(workers) as client:
        run_campaign(path, tmp_path / "out", run=stand_in_run, client=client, progress=False)
        db = sqlite3.connect(tmp_path / "out" / "campaign.sqlite")
        db.execute("UPDATE runs SET metrics_json = '{not json' WHERE run_id = 'a/00000'")
        db.commit()
        db.close()
        with pytest.raises(CampaignError, match="run 'a/00000' is not a campaign row"):
            run_campaign(path, tmp_path / "out", run=stand_in_run, client=client, resume=True, progress=False)


# -- 15. results released as they are stored --------------------------------------------------

def test_a_lost_worker_does_not_recompute_stored_runs(tmp_path, workers):
    log = tmp_path / "executions.log"
    path = write_campaign(tmp_path, runs=5, sleep=0.1, log=log)
    stored, killed = [], []

    def kill_the_worker_of_a_stored_run(row, client):
        stored.append(row)
        if len(stored) != 6:
            return
        ids = [r["run_id"] for r in stored]
        deadline = time.monotonic() + 5.0   # the releases reach the scheduler
        while time.monotonic() < deadline and client.run_on_scheduler(
                lambda dask_scheduler: [k for k in dask_scheduler.tasks if any(f"-{i}-" in k for i in ids)]):
            time.sleep(0.05)
        victim = int(row["worker"].rsplit(":", 1)[1])
        os.kill(victim, signal.SIGKILL)
        killed.append(victim)

    with Client(workers) as client:
        summary = run_campaign(path, tmp_path / "out", run=stand_in_run, client=client,
                               progress=False, on_row=kill_the_worker_of_a_stored_run)
    assert killed and summary.executed == 20
    executions = logged(log)
    for row in stored[:6]:
        assert executions.count(run_key(row)) == 1, row["run_id"]   # stored before the kill: run once


# -- 16. the dashboard ----------------------------------------------------------------------------

PROBE_CLUSTER = """
import json, socket, sys, time, urllib.request
import psutil
from cosim.verify.cluster import close, local_cluster

if __name__ == "__main__":
    client, cluster = local_cluster(1, {dashboard})
    me = psutil.Process()
    listening = sorted({{c.laddr[:2] for p in [me] + me.children(recursive=True)
                        for c in p.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN}})
    http = []
    for host, port in listening:   # an HTTP request, and junk, to every listening port
        with socket.create_connection((host, port), timeout=5) as s:
            s.sendall(b"GET /status HTTP/1.0\\r\\n\\r\\n")
            s.settimeout(2)
            try:
                answer = s.recv(16)
            except (socket.timeout, ConnectionError):
                answer = b""
        if answer.startswith(b"HTTP/"):
            http.append(urllib.request.urlopen(f"http://{{host}}:{{port}}/status", timeout=10).status)
        with socket.create_connection((host, port), timeout=5) as s:
            s.sendall(bytes(range(256)) * 64)
    time.sleep(2)
    assert client.submit(sum, [1, 2]).result() == 3   # the cluster still works
    print(json.dumps({{"addresses": sorted({{h for h, _ in listening}}), "http": http}}))
    close(client, cluster)
"""


@pytest.mark.slow
@pytest.mark.parametrize("dashboard", [False, True])
def test_the_local_cluster_listens_on_loopback_only(private_tmp, tmp_path, dashboard):
    """In a process of its own, so that only this cluster's sockets are seen: every port on
    127.0.0.1, an HTTP server only with the dashboard, junk on the ports costs no traceback."""
    probe = tmp_path / "probe.py"
    probe.write_text(PROBE_CLUSTER.format(dashboard=dashboard))
    done = subprocess.run([sys.executable, str(probe)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    found = json.loads(done.stdout.strip().splitlines()[-1])
    assert found["addresses"] == ["127.0.0.1"], found
    assert found["http"] == ([200] if dashboard else []), found   # the dashboard only when asked for
    assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) <= 1, done.stderr


# -- 1. two sweeps into one folder --------------------------------------------------------------

HOLDER = """
import sys
sys.path.insert(0, {tests!r})
from test_campaign import stand_in_run
from cosim.verify.sweep import run_campaign
run_campaign({campaign!r}, {out!r}, run=stand_in_run, workers=1, progress=False)
"""


@pytest.mark.slow
def test_a_second_sweep_into_a_folder_in_use_is_refused(tmp_path, private_tmp):
    first = write_campaign(tmp_path / "first", runs=3, sleep=0.3, grid=None)
    second = write_campaign(tmp_path / "second", runs=2, grid=None, seed=99)
    out = tmp_path / "out"
    holder = subprocess.Popen([sys.executable, "-c", HOLDER.format(tests=str(TESTS), campaign=str(first),
                                                                  out=str(out))],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not (out / ".cosim.lock").exists() or not (out / ".cosim.lock").read_text():
        assert holder.poll() is None and time.monotonic() < deadline, holder.stderr.read() if holder.poll() is not None else ""
        time.sleep(0.05)
    with pytest.raises(CampaignError, match=f"is in use by pid {holder.pid} on "):
        run_campaign(second, out, run=stand_in_run, progress=False)
    assert holder.wait(timeout=300) == 0, holder.stderr.read()
    rows = CampaignTable(out / "campaign.sqlite").rows()
    assert len(rows) == 6 and {r["seed"] for r in rows} == {sample_seed(11, j) for j in range(3)}  # the first's
