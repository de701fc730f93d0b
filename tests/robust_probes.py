"""The probe table of issue 9 (probe | exit | traceback | what is left), measured on the code
that `cosim` imports (this checkout, or another one put first on PYTHONPATH).

    .venv/bin/python tests/robust_probes.py /tmp/probes      # as root: it mounts two tmpfs

Not a test: the tests (test_robust_*.py) assert each of these; this prints them as one table.
"""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import robust_helpers as h  # noqa: E402
from test_robust_inputs import broken_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
S5 = ROOT / "scenarios" / "section5.yaml"
PD = ROOT / "scenarios" / "section5" / "pd.yaml"


class Table:
    """Rows of the probe table, each measured in the work folder ``work``."""

    def __init__(self, work: Path):
        self.work = work
        self.env = h.environment(work / "tmp")
        self.rows = []

    def state(self, out: Path) -> str:
        """What a run left in its output folder."""
        summary = out / "summary.json"
        if not summary.exists():
            return "no summary" + (", a csv" if (out / "timeseries.csv").exists() else "")
        try:
            status = h.strict_json(summary)["status"]
        except ValueError as err:
            return f"summary not JSON ({err})"
        lines = len((out / "timeseries.csv").read_text().splitlines()) - 1
        return f"summary {status}, {lines} rows"

    def record(self, name, process, out=None, note=""):
        """One row; the temporary folder is checked for leftovers and emptied."""
        err = process.stderr if isinstance(process.stderr, str) else process.stderr.read()
        left = len(h.leftovers(self.work / "tmp"))
        what = (self.state(out) if out else "-") + (f"; {left} temp folder(s) left" if left else "") + note
        self.rows.append((name, process.returncode, "yes" if "Traceback" in err else "no", what))
        for item in (self.work / "tmp").iterdir():
            shutil.rmtree(item, ignore_errors=True)

    def gated(self, tag, **options):
        return h.gated_scenario(self.work / tag, **options)

    def held(self, tag, *argv, signal_number=None, marker="started", env=None, **options):
        """Start a run of a gated scenario, wait for the gate, then signal it (or not)."""
        scenario = self.gated(tag, **options)
        run = h.start_cosim("run", scenario, *argv, env=env or self.env)
        h.wait_for(self.work / tag / marker if marker == "started" else marker, run)
        if signal_number is not None:
            run.send_signal(signal_number)
        return scenario, run


def mount(folder: Path, options: str) -> None:
    folder.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)], check=True)


def results(table: Table) -> None:
    """Items 1-7."""
    work, out = table.work, table.work / "o1"
    scenario, first = table.held("g1", "--out", out, "--no-progress", action="wait", at=0.5)
    second = h.start_cosim("run", scenario, "--out", out, "--set", "time.stop=1", "--set",
                           "components.gate.parameters.action=none", env=table.env)
    second.wait(timeout=300)
    (work / "g1" / "release").touch()
    first.wait(timeout=300)
    table.record("1 second run into a folder in use", second, out, f"; the first exits {first.returncode}")
    mount(work / "ro", "size=1m,ro")
    began = time.monotonic()
    done = h.cosim("run", S5, "--out", work / "ro", "--set", "time.stop=5", env=table.env)
    table.record("3 read-only --out (5 s run)", done, None, f"; {time.monotonic() - began:.1f} s to the answer")
    subprocess.run(["umount", "-l", str(work / "ro")])
    mount(work / "full", "size=64k")
    (work / "full" / "summary.json").write_text('{"status": "ok"}')
    done = h.cosim("run", table.gated("g2"), "--out", work / "full", env=table.env)
    files = sorted(p.name for p in (work / "full").iterdir())
    table.record("2 full disk, an older ok summary there", done, None, f"; the folder holds {files}")
    subprocess.run(["umount", "-l", str(work / "full")])
    _, run = table.held("g3", "--out", work / "o3", "--no-progress", signal_number=signal.SIGTERM,
                        action="wait", at=0.5)
    run.wait(timeout=60)
    table.record("4 SIGTERM at t = 0.5 s", run, work / "o3")
    marker = work / "importing"
    _, run = table.held("g4", "--out", work / "o4", signal_number=signal.SIGINT, marker=marker,
                        env=h.environment(work / "tmp", GATE_SLOW_IMPORT=str(marker)))
    run.wait(timeout=60)
    table.record("4 Ctrl-C while loading", run, work / "o4")
    _, run = table.held("g5", "--out", work / "o5", signal_number=signal.SIGTERM, action="wait_start")
    run.wait(timeout=60)
    table.record("4 SIGTERM during start()", run, work / "o5")
    done = h.cosim("run", table.gated("g6", action="exit", at=0.25), "--out", work / "o6", env=table.env)
    table.record("5 SystemExit in step at t = 0.25 s", done, work / "o6")
    done = h.cosim("run", table.gated("g7", report="nan"), "--out", work / "o7", env=table.env)
    table.record("6 NaN in a component's summary", done, work / "o7")
    done = h.cosim("run", table.gated("g8", report="cycle"), "--out", work / "o8", env=table.env)
    table.record("6 a summary that contains itself", done, work / "o8")


def inputs(table: Table) -> None:
    """Items 8, 9 and 12."""
    work = table.work
    for kind in ("absolute", "no_fmi2", "elf32"):
        fmu = broken_fmu(work, kind)
        done = h.cosim("run", S5, "--set", f"components.arm.fmu={fmu}", "--set", "time.stop=0.1",
                       "--out", work / f"o_{kind}", env=table.env)
        table.record(f"8 broken FMU ({kind}), run", done, work / f"o_{kind}")
        done = h.cosim("compare", PD, "--set", f"components.arm.fmu={fmu}", "--set", "time.stop=0.1",
                       "--out", work / f"c_{kind}", "--published", "none", env=table.env)
        table.record(f"8 broken FMU ({kind}), compare", done)
    for assignment in ("time.stop=1e308", "time.step=5.0e-324", "record.interval=1e308",
                       "components.controller.period=1e308"):
        table.record(f"9 --set {assignment}", h.cosim("run", S5, "--set", assignment, "--out", work / "o9",
                                                     env=table.env))
    done = h.cosim("run", S5, "--set", "time.start=1.0e+15", "--set", "time.stop=1000000000000001",
                   "--out", work / "o9b", env=table.env)
    table.record("9 time.start 1e15", done, work / "o9b")
    for name in ("../../x", "/abs"):
        table.record(f"12 name {name}", h.cosim("validate", S5, "--set", f"name='{name}'", env=table.env))


def main(work: Path) -> None:
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    table = Table(work)
    results(table)
    inputs(table)
    print("probe | exit | traceback | left in the folder")
    for row in table.rows:
        print(" | ".join(str(x) for x in row))


if __name__ == "__main__":
    main(Path(sys.argv[1]))
