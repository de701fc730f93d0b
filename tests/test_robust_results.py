"""Results are whole or clearly absent: probed with real processes, real signals, a real
read-only folder and a real full disk.

Each test runs `cosim` as a user does (a subprocess) on a small scenario whose Python
component can hold the run at a chosen time, so that a second run, a signal or a kill arrives
while the first one is in its loop.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import socket

import numpy as np
import pytest

from conftest import ROOT
from support.robust_helpers import (cosim, environment, gated_scenario, leftovers, one_line, start_cosim,
                            strict_json, tmpfs, wait_for, as_root)

from cosim import cli

pytestmark = pytest.mark.slow


def rows(path):
    """The CSV's header and data rows."""
    with open(path, newline="") as handle:
        table = list(csv.reader(handle))
    return table[0], np.array(table[1:], dtype=float)


# -- 1. one run at a time in a folder -------------------------------------------------------------

def test_a_second_run_into_a_folder_in_use_is_refused_naming_the_holder(tmp_path):
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.5)
    out = tmp_path / "out"
    env = environment(tmp_path / "tmp")
    first = start_cosim("run", scenario, "--out", out, "--no-progress", env=env)
    wait_for(tmp_path / "s" / "started", first)
    second = cosim("run", scenario, "--out", out, "--set", "time.stop=1", env=env)
    assert second.returncode == 2
    line = one_line(second.stderr)
    assert line.startswith(f"error: command line: --out: {out}: is in use by pid {first.pid} on "
                           f"{socket.gethostname()} (")
    assert "cosim run" in line and str(scenario) in line
    (tmp_path / "s" / "release").touch()
    assert first.wait(timeout=120) == 0, first.stderr.read()
    header, data = rows(out / "timeseries.csv")
    summary = strict_json(out / "summary.json")
    assert summary["status"] == "ok" and summary["time"]["stop"] == 2.0 and summary["scenario"]["overrides"] == []
    assert data.shape[0] == 2001 and np.all(np.diff(data[:, 0]) > 0)   # one run's rows, in order
    np.testing.assert_allclose(data[:, header.index("gate.y[2]")], 2.0 * data[:, 0], rtol=1e-15)


@pytest.mark.parametrize("command", ["verify", "compare"])
def test_verify_and_compare_into_a_folder_held_by_a_run_are_refused(tmp_path, command):
    """Every command that writes a folder claims it: cosim verify and cosim compare too."""
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.1)
    out = tmp_path / "out"
    env = environment(tmp_path / "tmp")
    run = start_cosim("run", scenario, "--out", out, "--no-progress", env=env)
    wait_for(tmp_path / "s" / "started", run)
    requirement = 'requirements=[{name: r, kind: bound, signal: "gate.y[1]", max: 100.0}]'
    other = cosim(command, scenario, "--out", out, "--set", requirement, env=env)
    (tmp_path / "s" / "release").touch()
    assert other.returncode == 2
    assert one_line(other.stderr).startswith(f"error: command line: --out: {out}: is in use by pid {run.pid}")
    assert run.wait(timeout=120) == 0
    assert not (out / "junit.xml").exists() and not (out / "table2.csv").exists()


def test_a_sweep_into_a_folder_held_by_a_run_is_refused(tmp_path):
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.1)
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text(f"name: held\nbase: {scenario}\nruns: 1\n")
    out = tmp_path / "out"
    env = environment(tmp_path / "tmp")
    run = start_cosim("run", scenario, "--out", out, "--no-progress", env=env)
    wait_for(tmp_path / "s" / "started", run)
    sweep = cosim("sweep", campaign, "--out", out, "--workers", "1", "--no-progress", env=env)
    (tmp_path / "s" / "release").touch()
    assert sweep.returncode == 2
    assert one_line(sweep.stderr).startswith(f"error: command line: --out: {out}: is in use by pid {run.pid}")
    assert run.wait(timeout=120) == 0
    assert not (out / "campaign.sqlite").exists()


@pytest.mark.slow
def test_a_killed_holder_leaves_the_folder_free_and_without_an_old_summary(tmp_path):
    """SIGKILL cannot be handled: the lock goes with the process, and the folder holds no
    summary.json (the older run's was removed before the first step), so no reader takes the
    leftovers for a result."""
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.5)
    out = tmp_path / "out"
    env = environment(tmp_path / "tmp")
    assert cosim("run", scenario, "--out", out, "--set", "components.gate.parameters.action=none",
                 env=env).returncode == 0
    assert strict_json(out / "summary.json")["status"] == "ok"
    victim = start_cosim("run", scenario, "--out", out, "--no-progress", env=env)
    wait_for(tmp_path / "s" / "started", victim)
    victim.send_signal(signal.SIGKILL)
    victim.wait(timeout=60)
    assert not (out / "summary.json").exists() and not (out / "timeseries.csv").exists()
    again = cosim("run", scenario, "--out", out, "--set", "components.gate.parameters.action=none", env=env)
    assert again.returncode == 0, again.stderr
    assert strict_json(out / "summary.json")["status"] == "ok"


@pytest.mark.slow
def test_a_run_replaces_an_older_finished_run_whole(tmp_path):
    """A second run into a folder holding a finished one: the older files are gone before the
    first step, so a run that then fails leaves only its own files."""
    scenario = gated_scenario(tmp_path / "s")
    out = tmp_path / "out"
    env = environment(tmp_path / "tmp")
    assert cosim("run", scenario, "--out", out, env=env).returncode == 0
    failing = cosim("run", scenario, "--out", out, "--set", "components.gate.parameters.action=exit_start",
                    env=env)
    assert failing.returncode == 1
    summary = strict_json(out / "summary.json")
    assert summary["status"] == "failed" and "SystemExit" in summary["reason"]
    assert summary["scenario"]["overrides"] == ["components.gate.parameters.action=exit_start"]
    header, data = rows(out / "timeseries.csv")
    assert data.size == 0 and header[0] == "time"
    refused = cosim("run", scenario, "--out", out, "--set", "time.step=-1", env=env)
    assert refused.returncode == 2   # a refusal runs nothing and touches nothing
    assert strict_json(out / "summary.json") == summary


# -- 2. full disk, 3. read-only folder ------------------------------------------------------------

def test_a_full_disk_leaves_no_cut_file_and_no_old_summary(tmp_path):
    scenario = gated_scenario(tmp_path / "s")
    env = environment(tmp_path / "tmp")
    with tmpfs(tmp_path / "small", "64k") as out:
        (out / "summary.json").write_text(json.dumps({"status": "ok"}))   # an older run's
        done = cosim("run", scenario, "--out", out, env=env)
        assert done.returncode == 2
        line = one_line(done.stderr)
        assert line.startswith(f"error: command line: --out: {out}: cannot write the results: No space left on device")
        assert sorted(p.name for p in out.iterdir()) == [".cosim.lock"]   # no cut CSV, no temporary file
    assert leftovers(tmp_path / "tmp") == []


def read_only_folder(tmp_path):
    """An existing folder this process cannot write: a read-only tmpfs as root, else mode 0555."""
    folder = tmp_path / "ro"
    if as_root():
        return tmpfs(folder, "1m", read_only=True)
    folder.mkdir()
    folder.chmod(0o555)
    return _Folder(folder)


class _Folder:
    def __init__(self, folder):
        self.folder = folder

    def __enter__(self):
        return self.folder

    def __exit__(self, *exc):
        self.folder.chmod(0o755)


def test_a_read_only_out_is_refused_before_the_first_step(tmp_path):
    scenario = gated_scenario(tmp_path / "s", action="wait_start")
    with read_only_folder(tmp_path) as out:
        done = cosim("run", scenario, "--out", out, env=environment(tmp_path / "tmp"), timeout=120)
        assert done.returncode == 2
        line = one_line(done.stderr)
        assert line.startswith(f"error: command line: --out: {out}: cannot write into the folder: ")
        assert "Read-only file system" in line or "Permission denied" in line
    assert not (tmp_path / "s" / "started").exists()   # nothing ran


# -- 4. signals ------------------------------------------------------------------------------------

@pytest.mark.parametrize("sig, said", [(signal.SIGTERM, "interrupted by SIGTERM"),
                                       (signal.SIGINT, "interrupted by the user")])
def test_a_signal_in_the_loop_keeps_the_samples_and_says_failed(tmp_path, sig, said):
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.5)
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    run = start_cosim("run", scenario, "--out", out, "--no-progress", env=environment(tmp))
    wait_for(tmp_path / "s" / "started", run)
    run.send_signal(sig)
    _, err = run.communicate(timeout=120)
    assert run.returncode == 1
    assert "Traceback" not in err and err.startswith(f"error: run failed: master: run at t = 0.5 s: {said}")
    summary = strict_json(out / "summary.json")
    assert summary["status"] == "failed" and said in summary["reason"]
    assert summary["failure"]["message"] == said and summary["time"]["steps_done"] == 500
    header, data = rows(out / "timeseries.csv")
    np.testing.assert_allclose(data[:, 0], np.arange(500) * 1e-3, atol=1e-12)   # t < 0.5 s, every step
    assert leftovers(tmp) == []   # the FMU's extraction folder is gone


def test_ctrl_c_while_loading_is_one_line_and_writes_nothing(tmp_path):
    scenario = gated_scenario(tmp_path / "s")
    marker = tmp_path / "importing"
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    run = start_cosim("run", scenario, "--out", out, env=environment(tmp, GATE_SLOW_IMPORT=str(marker)))
    wait_for(marker, run)
    run.send_signal(signal.SIGINT)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 130
    assert one_line(err) == "error: interrupted by the user"
    assert not out.exists() and leftovers(tmp) == []


def test_sigterm_during_start_is_a_failed_run_with_its_summary(tmp_path):
    scenario = gated_scenario(tmp_path / "s", action="wait_start")
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    run = start_cosim("run", scenario, "--out", out, env=environment(tmp))
    wait_for(tmp_path / "s" / "started", run)
    assert leftovers(tmp) != []   # the FMU is extracted: start() runs after it
    run.send_signal(signal.SIGTERM)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 1
    assert one_line(err.splitlines()[0]) == "error: run failed: gate: start at t = 0 s: interrupted by SIGTERM"
    summary = strict_json(out / "summary.json")
    assert summary["status"] == "failed" and summary["failure"]["call"] == "start"
    assert leftovers(tmp) == []


# -- 5. BaseException from a component --------------------------------------------------------------

@pytest.mark.parametrize("action, message", [("exit", "SystemExit: 0"), ("interrupt", "KeyboardInterrupt")])
def test_a_base_exception_in_step_is_a_failed_run_with_its_results(tmp_path, action, message):
    scenario = gated_scenario(tmp_path / "s", action=action, at=0.25)
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    done = cosim("run", scenario, "--out", out, env=environment(tmp))
    assert done.returncode == 1 and "Traceback" not in done.stderr
    summary = strict_json(out / "summary.json")
    assert summary["status"] == "failed" and summary["failure"]["message"] == message
    _, data = rows(out / "timeseries.csv")
    assert data.shape[0] == 250 and data[-1, 0] == pytest.approx(0.249)
    assert leftovers(tmp) == []


# -- 6. summary.json says what ran, in strict JSON; the CSV header is quoted --------------------------

def test_summary_is_strict_json_records_overrides_and_the_header_is_quoted(tmp_path):
    scenario = gated_scenario(tmp_path / "s", report="nan")
    out = tmp_path / "out"
    done = cosim("run", scenario, "--out", out, "--set", "time.stop=0.5", "--set",
                 "components.gate.parameters.at=0.4", env=environment(tmp_path / "tmp"))
    assert done.returncode == 0, done.stderr
    summary = strict_json(out / "summary.json")
    assert summary["components"]["gate"] == {"x": None, "inf": [None]}
    assert summary["scenario"]["overrides"] == ["time.stop=0.5", "components.gate.parameters.at=0.4"]
    header, data = rows(out / "timeseries.csv")
    assert header[-1] == "gate.a,b" and data.shape[1] == len(header)   # one column, not two
    np.testing.assert_allclose(data[:, -1], -data[:, 0], rtol=1e-15)
    assert (out / "summary.json").stat().st_mode & 0o777 == 0o666 & ~_umask()


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_a_summary_that_contains_itself_is_written_with_a_marker(tmp_path):
    scenario = gated_scenario(tmp_path / "s", report="cycle")
    out = tmp_path / "out"
    done = cosim("run", scenario, "--out", out, "--set", "time.stop=0.1", env=environment(tmp_path / "tmp"))
    assert done.returncode == 0 and "Traceback" not in done.stderr
    assert strict_json(out / "summary.json")["components"]["gate"] == {"self": "<cycle>"}


# -- 7. FMU extraction folders ---------------------------------------------------------------------

def test_extraction_folders_are_removed_on_success_and_refusal(tmp_path):
    scenario = gated_scenario(tmp_path / "s")
    tmp = tmp_path / "tmp"
    env = environment(tmp)
    assert cosim("run", scenario, "--out", tmp_path / "out", "--set", "time.stop=0.1", env=env).returncode == 0
    refused = cosim("validate", scenario, "--set", "components.fault.parameters.effectiveness=[-1, 1]", env=env)
    assert refused.returncode == 2 and "refused" in one_line(refused.stderr)
    assert leftovers(tmp) == []


def test_in_process_interrupt_during_loading_is_one_line(tmp_path, capsys, monkeypatch):
    """The same refusal through cli.main (what `cosim` runs), with KeyboardInterrupt raised
    while the scenario is read."""
    import cosim.engine.run as run_module

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(run_module, "prepare", interrupted)
    assert cli.main(["run", str(ROOT / "scenarios" / "section5.yaml"), "--out", str(tmp_path / "o")]) == 130
    assert capsys.readouterr().err == "error: interrupted by the user\n"
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_while_the_results_are_written_is_held_until_they_are(tmp_path, capsys, monkeypatch, sig):
    """A real signal sent to this process between the two files: both are written whole, then
    the command stops with one line and exit 130."""
    from cosim.engine import output
    scenario = gated_scenario(tmp_path / "s")
    out = tmp_path / "out"
    real = output.write_atomic
    sent = []

    def write_then_signal(path, data):
        real(path, data)
        if not sent:
            sent.append(path.name)
            os.kill(os.getpid(), sig)
    monkeypatch.setattr(output, "write_atomic", write_then_signal)
    assert cli.main(["run", str(scenario), "--out", str(out), "--set", "time.stop=0.2"]) == 130
    assert sent == ["timeseries.csv"]
    assert capsys.readouterr().err == f"error: interrupted after the run; its results are written to {out}\n"
    assert strict_json(out / "summary.json")["status"] == "ok"
    assert rows(out / "timeseries.csv")[1].shape[0] == 201


@pytest.mark.slow
def test_sigterm_stops_a_sweep_like_ctrl_c_and_closes_its_workers(tmp_path):
    import psutil
    scenario = gated_scenario(tmp_path / "s", action="wait", at=0.05, stop=0.1)
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text(f"name: stopped\nbase: {scenario}\nruns: 2\nretries: 0\n")
    out = tmp_path / "out"
    sweep = start_cosim("sweep", campaign, "--out", out, "--workers", "1", "--no-progress",
                        env=environment(tmp_path / "tmp"))
    wait_for(tmp_path / "s" / "started", sweep)
    children = psutil.Process(sweep.pid).children(recursive=True)
    assert children   # the local cluster's processes
    sweep.send_signal(signal.SIGTERM)
    _, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 130 and "Traceback" not in err
    assert err.splitlines()[-1] == (f"interrupted: the finished runs are stored in {out}; run again "
                                    "with --resume")
    gone, alive = psutil.wait_procs(children, timeout=60)
    assert not alive
