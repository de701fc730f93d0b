"""Nothing written or removed outside the output folder, one kind of results per folder, and
report files written whole: real `cosim` processes on the real FMUs.

- a symbolic link planted as the lock file, a result file or the write probe is refused and
  its target left as it was; a ``--out`` that is a link is refused;
- an empty ``--out`` is refused (it would be the current folder);
- ``cosim run`` into a campaign folder, ``cosim report`` into a run's folder are refused;
  ``cosim report`` holds the folder's lock and marks a campaign with runs not yet stored;
- ``cosim report`` on a full file system leaves no cut file.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT
from support.robust_helpers import cosim, environment, one_line, tmpfs
from cosim.engine.errors import ScenarioError
from cosim.engine.outfolder import claim_folder
from cosim.verify.store import CampaignTable

pytestmark = pytest.mark.slow

CHAIN = ROOT / "scenarios" / "chain_fmu.yaml"
SHORT = ("--set", "time.stop=0.05", "--no-progress")


def precious(tmp_path: Path) -> Path:
    path = tmp_path / "precious.txt"
    path.write_text("keep me\n")
    return path


@pytest.mark.parametrize("name", [".cosim.lock", "summary.json", "timeseries.csv"])
def test_a_planted_link_is_refused_and_its_target_kept(tmp_path, name):
    target = precious(tmp_path)
    out = tmp_path / "d"
    out.mkdir()
    (out / name).symlink_to(target)
    done = cosim("run", CHAIN, "--out", out, *SHORT, env=environment(tmp_path / "tmp"))
    assert done.returncode == 2
    assert "symbolic link" in one_line(done.stderr)
    assert target.read_text() == "keep me\n" and (out / name).is_symlink()


def test_a_planted_probe_link_is_refused_and_kept(tmp_path):
    target = precious(tmp_path)
    out = tmp_path / "d"
    out.mkdir()
    (out / f".cosim-probe-{os.getpid()}").symlink_to(target)
    with pytest.raises(ScenarioError, match="cannot write into the folder"):
        claim_folder(out)
    assert target.read_text() == "keep me\n" and (out / f".cosim-probe-{os.getpid()}").is_symlink()


def test_an_out_that_is_a_link_is_refused_and_nothing_written_at_its_target(tmp_path):
    target = tmp_path / "elsewhere"
    target.mkdir()
    (target / "summary.json").write_text("{}\n")
    link = tmp_path / "link"
    link.symlink_to(target)
    done = cosim("run", CHAIN, "--out", link, *SHORT, env=environment(tmp_path / "tmp"))
    assert done.returncode == 2
    assert "is a symbolic link: give the folder it points to" in one_line(done.stderr)
    assert sorted(p.name for p in target.iterdir()) == ["summary.json"]
    assert (target / "summary.json").read_text() == "{}\n"


@pytest.mark.parametrize("command", ["run", "verify", "sweep", "compare"])
def test_an_empty_out_is_refused(tmp_path, command):
    (tmp_path / "summary.json").write_text("mine\n")
    done = subprocess.run([str(ROOT / ".venv" / "bin" / "cosim"), command, str(CHAIN), "--out", ""],
                          capture_output=True, text=True, cwd=tmp_path, env=environment(tmp_path / "tmp"))
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr and "--out: must name a folder" in done.stderr
    assert (tmp_path / "summary.json").read_text() == "mine\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json", "tmp"]


def campaign_folder(out: Path, stored: int, planned: int) -> Path:
    """A campaign table as `cosim sweep` leaves it: ``stored`` ok rows of ``planned``."""
    store = CampaignTable(out / "campaign.sqlite")
    store.set_meta("fingerprint", "f")
    store.set_meta("campaign", json.dumps({"name": "c", "seed": 1, "pass_rate_goal": 0.9}))
    store.set_meta("planned", str(planned))
    for i in range(stored):
        store.insert({"run_id": f"a/{i:05d}", "variant": "a", "index": i, "grid_index": 0, "sample": i,
                      "seed": i, "values": {"x": i}, "metrics": {}, "status": "ok", "reason": "r" * 300,
                      "warnings": [], "worker": "h:1",
                      "requirements": [{"name": "b", "kind": "bound", "value": i / 10, "limit": 1.0,
                                        "margin": 1 - i / 10, "verdict": "pass" if i < 10 else "fail",
                                        "note": ""}]})
    store.close()
    return out


def test_a_run_into_a_campaign_folder_is_refused_and_its_report_kept(tmp_path):
    out = campaign_folder(tmp_path / "c", 3, 3)
    assert cosim("report", out).returncode == 0
    report = (out / "summary.json").read_text()
    done = cosim("run", CHAIN, "--out", out, *SHORT, env=environment(tmp_path / "tmp"))
    assert done.returncode == 2
    assert "holds the results of cosim sweep and cosim report" in one_line(done.stderr)
    assert (out / "summary.json").read_text() == report and not (out / "timeseries.csv").exists()


def test_a_report_into_a_run_folder_is_refused(tmp_path):
    out = tmp_path / "r"
    assert cosim("run", CHAIN, "--out", out, *SHORT, env=environment(tmp_path / "tmp")).returncode == 0
    summary = (out / "summary.json").read_text()
    campaign_folder(out, 2, 2)   # a table copied in by mistake
    done = cosim("report", out)
    assert done.returncode == 2
    assert "holds the results of cosim run, not of cosim sweep and cosim report" in one_line(done.stderr)
    assert (out / "summary.json").read_text() == summary and not (out / "runs.csv").exists()


HOLDER = """
import sys, time
from cosim.engine.outfolder import claim_folder
with claim_folder(sys.argv[1], kind="campaign"):
    print("held", flush=True)
    time.sleep(60)
"""


def test_a_report_waits_for_no_sweep_and_marks_an_unfinished_campaign(tmp_path):
    out = campaign_folder(tmp_path / "c", 4, 10)
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(out)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        done = cosim("report", out)
        assert done.returncode == 2
        assert f"is in use by pid {holder.pid}" in one_line(done.stderr)
        assert not (out / "report.md").exists()
    finally:
        holder.kill()
        holder.wait()
    assert cosim("report", out).returncode == 0
    assert "**Unfinished campaign: 4 of 10 runs stored.**" in (out / "report.md").read_text()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["unfinished"] is True and summary["runs"] == 4 and summary["runs_planned"] == 10


def test_a_report_on_a_full_disk_leaves_no_cut_file(tmp_path):
    source = campaign_folder(tmp_path / "source", 3000, 3000)
    size = (source / "campaign.sqlite").stat().st_size
    with tmpfs(tmp_path / "small", f"{size + 400_000}") as small:
        out = small / "c"
        out.mkdir()
        (out / "campaign.sqlite").write_bytes((source / "campaign.sqlite").read_bytes())
        done = cosim("report", out)
        assert done.returncode == 2, done.stdout
        assert "No space left on device" in one_line(done.stderr)
        left = sorted(p.name for p in out.iterdir())
        assert not [n for n in left if n.endswith(".tmp")], left
        if (out / "runs.csv").exists():   # written whole, then a later file did not fit
            assert len((out / "runs.csv").read_text().splitlines()) == 3001
