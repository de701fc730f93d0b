"""SIGTERM stops `cosim verify` and `cosim compare` at once: real processes, a real signal.

The first of three scenarios waits in its loop (a Gate component) until the test has sent
SIGTERM; the other two must not run, the cut-short run gets no PASS verdict, and the command
exits 1 with one line, as ``cosim run`` does.
"""

from __future__ import annotations

import signal
import time
import xml.etree.ElementTree as ET

from conftest import ROOT
from support.robust_helpers import environment, gated_scenario, one_line, start_cosim, wait_for

REQUIREMENTS = """requirements:
  - {name: ramp, kind: bound, signal: "gate.y[1]", max: 100.0}
"""


def test_sigterm_stops_verify_at_the_interrupted_scenario(tmp_path):
    files = []
    for i in range(3):
        path = gated_scenario(tmp_path / f"s{i}", action="wait" if i == 0 else "none", at=0.2, stop=0.5,
                              name=f"gated{i}")
        path.write_text(path.read_text() + REQUIREMENTS)
        files.append(path)
    out = tmp_path / "out"
    process = start_cosim("verify", *files, "--out", out, env=environment(tmp_path / "tmp"))
    wait_for(tmp_path / "s0" / "started", process)
    process.send_signal(signal.SIGTERM)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 1
    assert one_line(stderr) == ("error: gated0: master: run at t = 0.2 s: interrupted by SIGTERM; "
                                f"2 scenario(s) not run; junit.xml and report.md in {out}")
    assert "INTERRUPTED" in stdout and "PASS" not in stdout and "gated1" not in stdout
    suites = ET.parse(out / "junit.xml").getroot()
    assert [s.get("name") for s in suites] == ["gated0"]
    cases = {c.get("name"): c for c in suites[0]}
    assert list(cases) == ["run completed"] and cases["run completed"].find("failure") is not None


def test_sigterm_stops_compare_at_the_interrupted_scenario(tmp_path):
    files = [ROOT / "scenarios" / "section5" / f"{name}.yaml" for name in ("aftc_ism", "anftsmc", "fibc")]
    out = tmp_path / "out"
    process = start_cosim("compare", *files, "--out", out, "--set", "time.stop=200",
                          env=environment(tmp_path / "tmp"))
    wait_for(out / ".cosim.lock", process)
    time.sleep(3.0)   # into the first scenario's loading or loop (200 s of simulated time)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=120)
    line = one_line(stderr)
    # a loaded machine may still be loading the first scenario (130, as cosim run), else the
    # first run is cut short (1); either way nothing after it runs and nothing is written
    assert process.returncode in (1, 130), line
    assert "interrupted" in line.lower(), line
    if process.returncode == 1:
        assert "interrupted by SIGTERM" in line and "aftc" in line.lower(), line
    assert sorted(p.name for p in out.iterdir()) == [".cosim.lock"]   # no table of a cut-short study
