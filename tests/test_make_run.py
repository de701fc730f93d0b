"""``make run`` builds the FMUs scenarios/section5.yaml runs, and no other: the Makefile's list
(read from the scenario's text) against the files the engine opens for the scenario."""

from __future__ import annotations

import subprocess
from pathlib import Path

from cosim.engine.run import prepare

ROOT = Path(__file__).resolve().parents[1]


def make_variable(name: str, target: str) -> list[str]:
    """A variable of the Makefile as make expands it for ``target`` (nothing is built)."""
    done = subprocess.run(["make", "-s", "-p", "-n", "-q", target], cwd=ROOT, capture_output=True, text=True)
    [line] = [line for line in done.stdout.splitlines() if line.startswith(f"{name} :=")]
    return line.split(":=", 1)[1].split()


def test_make_run_builds_exactly_the_fmus_the_scenario_opens():
    built = prepare(ROOT / "scenarios" / "section5.yaml")
    opened = sorted(str(c.path.relative_to(ROOT)) for c in built.fmus.values())
    assert sorted(make_variable("RUN_FMUS", "run")) == opened and len(opened) == 3
