"""Helpers of the robustness tests: a controllable Python component, real `cosim` processes,
small file systems.

The component ``Gate`` (written next to each scenario as gate.py) outputs a ramp and, at a
chosen time, does what the test asks: wait until released (so that a test can send a real
signal to a run in its loop, or start a second run into the same folder), raise SystemExit
or KeyboardInterrupt, or report a NaN in its summary.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import time
from pathlib import Path

import pytest

from conftest import ROOT, fmu_file

COSIM = ROOT / ".venv" / "bin" / "cosim"

GATE = '''
import os, time
from cosim.engine.component import StepFunction

if os.environ.get("GATE_SLOW_IMPORT"):
    open(os.environ["GATE_SLOW_IMPORT"], "w").close()
    time.sleep(60)


class Gate(StepFunction):
    outputs = ("y[1]", "y[2]", "a,b")
    direct_feedthrough = False

    def __init__(self, action="none", at=0.5, folder=".", report="none"):
        self.action, self.at, self.folder, self.report = action, at, folder, report

    def _wait(self):
        open(os.path.join(self.folder, "started"), "w").close()
        while not os.path.exists(os.path.join(self.folder, "release")):
            time.sleep(0.01)

    def start(self, t0, period):
        if self.action == "wait_start":
            self._wait()
        if self.action == "exit_start":
            raise SystemExit(3)

    def step(self, t, u):
        if t >= self.at:
            if self.action == "wait":
                self._wait()
                self.action = "none"
            elif self.action == "exit":
                raise SystemExit(0)
            elif self.action == "interrupt":
                raise KeyboardInterrupt
        return (t, 2.0 * t, -t)

    def summary(self):
        if self.report == "nan":
            return {"x": float("nan"), "inf": [float("inf")]}
        if self.report == "cycle":
            d = {}
            d["self"] = d
            return d
        return {}
'''


def gated_scenario(folder: Path, action="none", at=0.5, stop=2.0, report="none", fmu=None,
                   name="gated") -> Path:
    """A scenario: the ActuatorFault FMU (first, so it is extracted before the gate starts)
    fed by a Gate; returns its path."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "gate.py").write_text(GATE)
    fault = fmu or fmu_file("ActuatorFault")
    text = f"""name: {name}
time: {{start: 0.0, stop: {stop}, step: 0.001}}
components:
  fault:
    fmu: {fault}
  gate:
    python: gate.py:Gate
    parameters: {{action: {action}, at: {at}, folder: "{folder}", report: {report}}}
connections:
  - gate.y[1] -> fault.tauIn[1]
  - gate.y[2] -> fault.tauIn[2]
"""
    path = folder / "gated.yaml"
    path.write_text(text)
    return path


def environment(tmp: Path, **extra) -> dict:
    """The environment of a `cosim` process whose temporary files go to ``tmp``."""
    tmp.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "TMPDIR": str(tmp), **extra}
    env.pop("COLUMNS", None)
    return env


def cosim(*argv, env=None, timeout=300) -> subprocess.CompletedProcess:
    """Run `cosim` to the end."""
    return subprocess.run([str(COSIM), *map(str, argv)], capture_output=True, text=True, env=env,
                          timeout=timeout)


def start_cosim(*argv, env=None) -> subprocess.Popen:
    """Start `cosim` in the background."""
    return subprocess.Popen([str(COSIM), *map(str, argv)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def wait_for(path: Path, process: subprocess.Popen, timeout=120.0) -> None:
    """Wait until ``path`` exists (the gate reached its point), failing if the process ends."""
    deadline = time.monotonic() + timeout
    while not path.exists():
        if process.poll() is not None:
            out, err = process.communicate()
            pytest.fail(f"the run ended early ({process.returncode}): {err}")
        if time.monotonic() > deadline:
            process.kill()
            pytest.fail(f"{path} did not appear")
        time.sleep(0.02)


def one_line(stderr: str) -> str:
    """The only line of an error output (no traceback)."""
    lines = [l for l in stderr.splitlines() if l.strip() and not l.startswith("warning:")]
    assert "Traceback" not in stderr, stderr
    assert len(lines) == 1, stderr
    return lines[0]


def strict_json(path: Path):
    """A JSON file read strictly (NaN, Infinity refused)."""
    def refuse(name):
        raise ValueError(f"{name} is not JSON")
    return json.loads(path.read_text(), parse_constant=refuse)


def as_root() -> bool:
    return os.geteuid() == 0


@contextlib.contextmanager
def tmpfs(folder: Path, size: str, read_only=False):
    """A real small file system mounted at ``folder`` (root only; skipped elsewhere, failed in
    CI, which runs as root)."""
    folder.mkdir(parents=True, exist_ok=True)
    if not as_root():
        if os.environ.get("CI") == "true":
            pytest.fail("CI runs as root: the tmpfs probes must run there")
        pytest.skip("needs root to mount a tmpfs (CI runs it as root)")
    options = f"size={size}" + (",ro" if read_only else "")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        if os.environ.get("CI") == "true":
            pytest.fail(f"cannot mount a tmpfs in CI: {done.stderr}")
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def leftovers(tmp: Path) -> list[str]:
    """What a run left in its temporary folder (FMU extraction folders)."""
    return sorted(p.name for p in tmp.iterdir()) if tmp.exists() else []
