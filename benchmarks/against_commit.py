"""The stepping loops of this tree against those of an earlier commit, in one run.

Speed goals are ratios measured in one run ("the Python-controller loop does not get slower"):
this checks out REV into a temporary git worktree, builds its kernel and its FMUs there with
this tree's virtual environment (nothing is installed), then times the loop of each scenario
in both trees, in processes of their own, interleaved, ``--rounds`` times (the earlier code is
imported through PYTHONPATH). Printed: the medians, in us per step, and their ratio.

Usage: ``python benchmarks/against_commit.py REV [--rounds 5] [--stop 20]``
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ("section5.yaml", "section5/aftc_ism.yaml", "section5_fmu/aftc_ism.yaml")
"""The Python PD loop, the Python AFTC-ISM loop and the all-FMU AFTC-ISM loop."""

TIME_LOOPS = """
import json, sys
import cosim
from cosim.engine.run import prepare
root, stop = sys.argv[1], float(sys.argv[2])
times = {}
for name in sys.argv[3:]:
    result = prepare(f"{root}/scenarios/{name}", [f"time.stop={stop:g}"]).master.run()
    assert result.error is None, result.error
    times[name] = result.wall_time / result.steps * 1e6
print(json.dumps({"package": cosim.__file__, "times": times}))
"""


def build(rev: str, folder: Path) -> None:
    """A worktree of ``rev`` in ``folder`` with its kernel and FMUs built in place."""
    subprocess.run(["git", "worktree", "add", "--detach", "-q", str(folder), rev], cwd=ROOT, check=True)
    (folder / ".venv").symlink_to(ROOT / ".venv")
    python = str(ROOT / ".venv" / "bin" / "python")
    subprocess.run([python, "setup.py", "--quiet", "build_ext", "--inplace"], cwd=folder, check=True,
                   stdout=subprocess.DEVNULL)
    stamp = folder / ".venv" / ".installed"  # this tree's installation: make must not redo it
    subprocess.run(["make", "-o", str(stamp), "-o", ".venv/.installed", "fmus"], cwd=folder,
                   check=True, stdout=subprocess.DEVNULL)


def time_loops(root: Path, stop: float) -> dict:
    """Loop times of SCENARIOS with the package of ``root`` (in a process of its own)."""
    env = {**os.environ, "PYTHONPATH": str(root / "python")}
    done = subprocess.run([sys.executable, "-c", TIME_LOOPS, str(root), str(stop), *SCENARIOS],
                          capture_output=True, text=True, env=env, check=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert Path(result["package"]).is_relative_to(root), result["package"]
    return result["times"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", help="the earlier commit")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--stop", type=float, default=20.0, help="simulated seconds per loop")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="against-") as scratch:
        before = Path(scratch) / "tree"
        try:
            build(args.rev, before)
            runs = {"before": [], "after": []}
            for _ in range(args.rounds):
                runs["before"].append(time_loops(before, args.stop))
                runs["after"].append(time_loops(ROOT, args.stop))
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(before)], cwd=ROOT,
                           capture_output=True)
    print(f"loops of {args.stop:g} s, medians of {args.rounds} interleaved processes, us/step")
    for name in SCENARIOS:
        old = statistics.median(r[name] for r in runs["before"])
        new = statistics.median(r[name] for r in runs["after"])
        print(f"  {name:28s} {args.rev[:10]:>10s} {old:7.2f}   this tree {new:7.2f}   ratio {new / old:.2f}")


if __name__ == "__main__":
    main()
