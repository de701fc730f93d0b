"""The whole ``cosim run`` writing Parquet, its loop, and its FMUs alone, in one run.

Over 200 s of 1 ms steps (``--stop``), interleaved, median of ``--repeat`` rounds:

1. ``fmpy.simulate_fmu`` on the TwoLinkArm FMU alone (q and dq recorded), the reference;
2. the whole ``cosim run scenarios/section5_fmu/aftc_ism.yaml --format parquet`` (every output
   recorded, a process of its own) minus ``cosim validate`` of the same scenario (the start-up:
   imports, reading, instantiating; the median over the rounds, since a process's start-up
   varies by tens of milliseconds from one to the next); its loop alone is the ``wall_time``
   of summary.json;
3. each of the loop's FMUs stepped alone, two ways:

   - on the inputs it received in the loop (recorded by a run of the loop, replayed by
     benchmarks/replay.c: set the step's inputs, read the outputs, fmi2DoStep, in C, with no
     other FMU and no master between the calls): the same FMI calls and the same work as in
     the loop;
   - with its inputs held at their start values (what benchmarks/master_overhead.py reports);
     an FMU's cost depends on its inputs (the arm and the controller cost about twice as
     much on the closed loop's inputs as at rest), so the first is the loop's due share.

Goals: the whole run at most 0.25 times fmpy; the loop at most 1.5 times the sum of its FMUs
alone (on the loop's inputs).

Usage: ``python benchmarks/whole_run.py [--repeat 5] [--stop 200]``.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from master_overhead import AFTC_FMU, COSIM, STEP, fmpy_arm, fmus_alone, wall  # noqa: E402

from cosim.engine.fmu2 import Fmu2Component  # noqa: E402
from cosim.engine.run import prepare  # noqa: E402

HERE = Path(__file__).resolve().parent


def whole_run(stop: float) -> tuple[float, float, float]:
    """(``cosim run --format parquet``, ``cosim validate``, the run's loop) of the all-FMU
    loop, s."""
    stop_at = f"time.stop={stop:g}"
    with tempfile.TemporaryDirectory() as out:
        run = wall([COSIM, "run", AFTC_FMU, "--set", stop_at, "--out", out, "--no-progress",
                    "--format", "parquet"])
        loop = json.loads(Path(out, "summary.json").read_text())["wall_time"]
        assert Path(out, "timeseries.parquet").is_file()
    return run, wall([COSIM, "validate", AFTC_FMU, "--set", stop_at]), loop


def replay_library(folder: Path) -> ctypes.CDLL:
    """benchmarks/replay.c, compiled as the FMUs are (-O2)."""
    library = folder / "replay.so"
    subprocess.run(["cc", "-std=c99", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Werror",
                    "-o", str(library), str(HERE / "replay.c")], check=True)
    function = ctypes.CDLL(str(library)).replay
    function.restype = ctypes.c_long
    return function


def loop_inputs(stop: float) -> tuple[object, dict[str, np.ndarray]]:
    """A run of the loop, and per FMU the inputs it received at each step (rows)."""
    built = prepare(AFTC_FMU, [f"time.stop={stop:g}"])
    recording = built.master.run()
    assert recording.error is None, recording.error
    inputs = {}
    for name, component in built.fmus.items():
        sources = [built.master.links[(name, i)] for i in component.inputs if (name, i) in built.master.links]
        columns = [recording.column(f"{c}.{v}") for c, v in sources]
        inputs[name] = np.ascontiguousarray(np.column_stack(columns) if columns
                                            else np.empty((len(recording.time), 0)))
    return built, inputs


def replayed(replay, built, inputs: dict[str, np.ndarray], stop: float) -> dict[str, float]:
    """Wall time of each FMU stepped alone on its recorded inputs, s."""
    import time

    steps = round(stop / STEP)
    times = {}
    for name, component in built.fmus.items():
        alone = Fmu2Component(name, component.path, component.period)
        alone.settings = list(component.settings)
        alone.instantiate(0.0)
        try:
            connected = [i for i in component.inputs if (name, i) in built.master.links]
            in_vr = (ctypes.c_uint * max(1, len(connected)))(*[alone.vr(i) for i in connected])
            out_vr = (ctypes.c_uint * len(alone.outputs))(*[alone.vr(o) for o in alone.outputs])
            outputs = (ctypes.c_double * len(alone.outputs))()
            table = inputs[name][: steps]
            pointer = ctypes.c_void_p
            began = time.perf_counter()
            done = replay(pointer(alone.comp), ctypes.cast(alone.get_real, pointer),
                          ctypes.cast(alone.set_real, pointer), ctypes.cast(alone.do_step, pointer),
                          in_vr, ctypes.c_size_t(len(connected)), table.ctypes.data_as(pointer),
                          out_vr, ctypes.c_size_t(len(alone.outputs)), outputs,
                          ctypes.c_long(steps), ctypes.c_double(0.0), ctypes.c_double(STEP))
            times[name] = time.perf_counter() - began
            assert done == steps, f"{name}: a call failed at step {done}"
        finally:
            alone.close()
    return times


def main() -> None:
    """Measure, interleaved, and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--stop", type=float, default=200.0)
    args = parser.parse_args()
    steps = round(args.stop / STEP)
    with tempfile.TemporaryDirectory() as scratch:
        replay = replay_library(Path(scratch))
        built, inputs = loop_inputs(args.stop)
        fmpy_t, runs, starts, loops, replays, held = [], [], [], [], [], []
        for _ in range(args.repeat):
            fmpy_t.append(fmpy_arm(stop=args.stop))
            run, start, loop = whole_run(args.stop)
            runs.append(run)
            starts.append(start)
            loops.append(loop)
            replays.append(replayed(replay, built, inputs, args.stop))
            held.append(fmus_alone(AFTC_FMU, args.stop))
    start = statistics.median(starts)  # a process's start-up varies by tens of ms: its median
    report(steps, args.repeat, fmpy_t, [run - start for run in runs], loops, replays, held)


def report(steps, repeat, fmpy_t, runs, loops, replays, held) -> None:
    """The table: microseconds a step and the goals' ratios, of the medians over the rounds."""
    median = statistics.median
    us = 1e6 / steps
    fmpy_m, run_m, loop_m = median(fmpy_t), median(runs), median(loops)
    alone = {name: median(r[name] for r in replays) for name in replays[0]}
    still = {name: median(h[name] for h in held) for name in held[0]}
    total, total_held = sum(alone.values()), sum(still.values())
    whole_ratio, loop_ratio = run_m / fmpy_m, loop_m / fmpy_m
    loop_sum, loop_held = loop_m / total, loop_m / total_held
    print(f"{steps} steps of {STEP * 1e3:g} ms, median of {repeat} interleaved rounds (us a step)")
    print(f"  fmpy.simulate_fmu, arm alone (q, dq)                : {fmpy_m * us:7.2f}")
    print(f"  cosim run --format parquet, all-FMU AFTC-ISM, whole : {run_m * us:7.2f}  "
          f"{whole_ratio:.2f} x fmpy (goal <= 0.25)")
    print(f"    its loop                                          : {loop_m * us:7.2f}  "
          f"{loop_ratio:.2f} x fmpy")
    print(f"    the rest (set-up, summary, Parquet's end, exit)   : {(run_m - loop_m) * us:7.2f}")
    print("  its FMUs alone           on the loop's inputs   inputs held")
    for name in alone:
        print(f"    {name:22s}       {alone[name] * us:7.2f}         {still[name] * us:7.2f}")
    print(f"    sum                          {total * us:7.2f}         {total_held * us:7.2f}")
    print(f"  loop / sum of its FMUs alone  : {loop_sum:.2f} (goal <= 1.5); "
          f"against the FMUs with inputs held: {loop_held:.2f}")
    print(f"  the goal 0.25 x fmpy is {0.25 * fmpy_m * us:.2f} us a step; its FMUs alone on the loop's "
          f"inputs are {total / fmpy_m:.2f} x fmpy, the master's share {(loop_m - total) / fmpy_m:.2f}, "
          f"the rest {(run_m - loop_m) / fmpy_m:.2f}")


if __name__ == "__main__":
    main()
