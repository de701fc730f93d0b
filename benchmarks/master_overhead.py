"""Cost per step of the co-simulation master against ``fmpy.simulate_fmu``, in one run.

Three measurements on the same machine, same FMU files, 20 000 steps of 1 ms each:

1. ``fmpy.simulate_fmu`` on the TwoLinkArm FMU alone (Co-Simulation, output_interval = 1 ms,
   which is its communication step; see docs/fmi-tools.md), recording all outputs
   (its default) and recording q and dq only;
2. the master on the same FMU alone (same start values and parameters, same outputs);
3. the master on the full Section 5 loop (scenarios/section5.yaml: reference, Python
   controller, ActuatorFault, HarmonicDrive, TwoLinkArm).

Each figure is the median of ``--repeat`` interleaved runs of the whole call (extraction and
instantiation included, as ``simulate_fmu`` includes them), and of the stepping loop alone for
the master. The Section 5 controller's own ``step`` is timed alone too, to separate its cost
from the master's.
Goals (issue 3): master/fmpy <= 0.5 per FMU step for the arm alone; the full loop in under
1.5 times fmpy's time for the arm alone.

Then, over 200 s of 1 ms steps (``--long``):

4. ``fmpy.simulate_fmu`` on the arm alone, recording q and dq;
5. the whole ``cosim run`` command (a process of its own) on the all-FMU Section 5 loop with
   AFTC-ISM (scenarios/section5_fmu/aftc_ism.yaml: every step in the C kernel) and on the
   Python AFTC-ISM loop (scenarios/section5/aftc_ism.yaml), each minus ``cosim validate`` of
   the same scenario (the start-up: imports, reading, instantiating); the loop alone is the
   ``wall_time`` of summary.json, and writing the time series (its text, the write and the
   fsync of timeseries.csv, as ``cosim run`` does) is timed apart;
6. where the time of the all-FMU loop goes: each of its FMUs stepped alone in the C kernel
   (inputs held at their start values, one sample a second), and the cost of one recorded
   sample (the loop recording every step against once a second).
Goal (issue 13): the all-FMU AFTC-ISM run at most 0.25 times fmpy on the arm alone.

Usage: ``python benchmarks/master_overhead.py [--repeat 5] [--long 200]`` (``make benchmarks``;
``--long 0`` skips 4-6).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fmpy import simulate_fmu

from cosim.engine.build import build
from cosim.engine.fmu2 import Fmu2Component
from cosim.engine.master import Master
from cosim.engine.output import timeseries_chunks, write_atomic
from cosim.engine.run import prepare
from cosim.engine.scenario import load

ROOT = Path(__file__).resolve().parents[1]
ARM = ROOT / "fmus" / "dist" / "TwoLinkArm.fmu"
SECTION5 = ROOT / "scenarios" / "section5.yaml"
AFTC_FMU = ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml"
AFTC_PYTHON = ROOT / "scenarios" / "section5" / "aftc_ism.yaml"
COSIM = Path(sys.executable).with_name("cosim")
STOP, STEP = 20.0, 1e-3
STEPS = round(STOP / STEP)


STATES = ["q[1]", "q[2]", "dq[1]", "dq[2]"]


def fmpy_arm(output=STATES, stop=STOP) -> float:
    """Wall time of fmpy.simulate_fmu on the arm alone, s (``output=None``: all outputs)."""
    began = time.perf_counter()
    simulate_fmu(str(ARM), stop_time=stop, output_interval=STEP, fmi_type="CoSimulation",
                 start_values={"q[1]": 1.0, "q[2]": 1.0, "disturbance": True}, output=output)
    return time.perf_counter() - began


def master_arm(output=STATES) -> tuple[float, float]:
    """(total, loop) wall time of the master on the arm alone, s (``output=None``: all)."""
    began = time.perf_counter()
    arm = Fmu2Component("arm", ARM)
    arm.add_setting("components.arm.parameters", "disturbance", True, "parameters")
    arm.add_setting("components.arm.start", "q", [1.0, 1.0], "start")
    record = None if output is None else [f"arm.{name}" for name in output]
    master = Master([arm], [], 0.0, STOP, STEP, record=record)
    result = master.run()
    assert result.error is None, result.error
    return time.perf_counter() - began, result.wall_time


def master_section5() -> tuple[float, float]:
    """(total, loop) wall time of the master on the Section 5 loop, s."""
    began = time.perf_counter()
    built = build(load(SECTION5), SECTION5)
    result = built.master.run()
    assert result.error is None, result.error
    return time.perf_counter() - began, result.wall_time


def controller_alone() -> float:
    """Wall time of 20 000 calls of the Section 5 controller's step on typical inputs, s."""
    built = build(load(SECTION5), SECTION5)
    controller = built.master.components["controller"].function
    controller.start(0.0, STEP)
    u = [1.0, 1.0, 0.1, -0.1, 0.2, 2.0, 0.0, 0.0, 4.2, -3.0]
    step = controller.step
    began = time.perf_counter()
    for k in range(STEPS):
        step(k * STEP, u)
    return time.perf_counter() - began


def wall(command) -> float:
    """Wall time of a command run as a process of its own, s."""
    began = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - began


def cosim_run(scenario: Path, stop: float) -> tuple[float, float, float]:
    """(``cosim run`` - ``cosim validate``, loop, time-series writing) of a scenario, s."""
    stop_at = f"time.stop={stop:g}"
    with tempfile.TemporaryDirectory() as out:
        run = wall([COSIM, "run", scenario, "--set", stop_at, "--out", out, "--no-progress"])
        loop = json.loads(Path(out, "summary.json").read_text())["wall_time"]
    start_up = wall([COSIM, "validate", scenario, "--set", stop_at])
    outcome = prepare(scenario, [stop_at])
    recording = outcome.master.run()
    with tempfile.TemporaryDirectory() as out:
        began = time.perf_counter()
        write_atomic(Path(out, "timeseries.csv"), timeseries_chunks(recording))
        return run - start_up, loop, time.perf_counter() - began


def loop_alone(scenario: Path, overrides) -> float:
    """Wall time of the stepping loop of a scenario, s."""
    result = prepare(scenario, overrides).master.run()
    assert result.error is None, result.error
    return result.wall_time


def fmus_alone(scenario: Path, stop: float) -> dict[str, float]:
    """Loop time of each FMU of a scenario stepped alone (its parameters, inputs held), s."""
    built = prepare(scenario, [f"time.stop={stop:g}"])
    times = {}
    for name, component in built.fmus.items():
        alone = Fmu2Component(name, component.path, component.period)
        alone.settings = list(component.settings)
        master = Master([alone], [], 0.0, stop, STEP, record=[f"{name}.{alone.outputs[0]}"],
                        record_every=round(1.0 / STEP))
        result = master.run()
        assert result.error is None, result.error
        times[name] = result.wall_time
    return times


def long_runs(repeat: int, stop: float) -> None:
    """Measurements 4-6 over ``stop`` seconds, printed."""
    steps = round(stop / STEP)
    fmpy_t, fmu_runs, python_runs, sample_loops, sparse_loops, alone = [], [], [], [], [], []
    for _ in range(repeat):
        fmpy_t.append(fmpy_arm(stop=stop))
        fmu_runs.append(cosim_run(AFTC_FMU, stop))
        python_runs.append(cosim_run(AFTC_PYTHON, stop))
        sample_loops.append(loop_alone(AFTC_FMU, [f"time.stop={stop:g}"]))
        sparse_loops.append(loop_alone(AFTC_FMU, [f"time.stop={stop:g}", "record.interval=1.0"]))
        alone.append(fmus_alone(AFTC_FMU, stop))
    median = statistics.median
    fmpy_m = median(fmpy_t)
    us = 1e6 / steps
    print(f"\n{steps} steps of {STEP * 1e3:g} ms, median of {repeat} runs")
    print(f"  fmpy.simulate_fmu, arm alone (q, dq)             : {fmpy_m * us:7.2f} us/step")
    print("  (goal: the all-FMU run at most 0.25 times fmpy)")
    for label, runs in (("all-FMU AFTC-ISM (C kernel)", fmu_runs),
                        ("Python AFTC-ISM (per step)", python_runs)):
        run, loop, csv = (median(r[i] for r in runs) for i in range(3))
        print(f"  {label:28s} cosim run - validate : {run * us:7.2f} us/step  "
              f"ratio to fmpy {run / fmpy_m:.2f}")
        print(f"    its loop                                       : {loop * us:7.2f} us/step  "
              f"ratio {loop / fmpy_m:.2f}")
        print(f"    its timeseries.csv alone (text, write, fsync)  : {csv * us:7.2f} us/step  "
              f"ratio {csv / fmpy_m:.2f}")
    print("  where the all-FMU loop's time goes:")
    for name in alone[0]:
        print(f"    {name:10s} stepped alone in the C kernel     : "
              f"{median(a[name] for a in alone) * us:7.2f} us/step")
    per_sample = median(sample_loops) - median(sparse_loops)
    print(f"    one recorded sample                            : {per_sample * us:7.2f} us "
          f"(loop {median(sample_loops) * us:.2f} us/step recording every step, "
          f"{median(sparse_loops) * us:.2f} once a second)")


def main() -> None:
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--long", type=float, default=200.0,
                        help="seconds simulated by measurements 4-6 (0: skip them)")
    args = parser.parse_args()
    fmpy_times, arm_times, loop_times, controller_times = [], [], [], []
    fmpy_all_times, arm_all_times = [], []
    for _ in range(args.repeat):
        fmpy_times.append(fmpy_arm())
        arm_times.append(master_arm())
        fmpy_all_times.append(fmpy_arm(None))
        arm_all_times.append(master_arm(None))
        loop_times.append(master_section5())
        controller_times.append(controller_alone())
    controller_t = statistics.median(controller_times)
    fmpy_all = statistics.median(fmpy_all_times)
    arm_all = statistics.median(t for t, _ in arm_all_times)
    fmpy_t = statistics.median(fmpy_times)
    arm_total = statistics.median(t for t, _ in arm_times)
    arm_loop = statistics.median(t for _, t in arm_times)
    s5_total = statistics.median(t for t, _ in loop_times)
    s5_loop = statistics.median(t for _, t in loop_times)
    us = 1e6 / STEPS
    print(f"{STEPS} steps of {STEP * 1e3:g} ms, median of {args.repeat} runs")
    print("arm alone, recording all 9 outputs:")
    print(f"  fmpy.simulate_fmu                   : {fmpy_all * us:7.2f} us/step")
    print(f"  master (whole call)                 : {arm_all * us:7.2f} us/step  "
          f"ratio {arm_all / fmpy_all:.2f}  (goal <= 0.5)")
    print(f"  Section 5 loop / fmpy arm alone     : {s5_total / fmpy_all:.2f} (whole call), "
          f"{s5_loop / fmpy_all:.2f} (loop only)  (goal < 1.5)")
    print("arm alone, recording q and dq (the Section 5 scenario records these and more):")
    print(f"  fmpy.simulate_fmu, arm alone        : {fmpy_t * us:7.2f} us/step")
    print(f"  master, arm alone  (whole call)     : {arm_total * us:7.2f} us/step  "
          f"ratio {arm_total / fmpy_t:.2f}  (goal <= 0.5)")
    print(f"  master, arm alone  (loop only)      : {arm_loop * us:7.2f} us/step  "
          f"ratio {arm_loop / fmpy_t:.2f}")
    print(f"  master, Section 5 loop (whole call) : {s5_total * us:7.2f} us/step  "
          f"ratio to fmpy arm alone {s5_total / fmpy_t:.2f}  (goal < 1.5)")
    print(f"  master, Section 5 loop (loop only)  : {s5_loop * us:7.2f} us/step  "
          f"ratio {s5_loop / fmpy_t:.2f}")
    print(f"    of which the Python controller    : {controller_t * us:7.2f} us/step  "
          f"(its step() alone, same number of calls)")
    print(f"    the master and the three FMUs     : {(s5_loop - controller_t) * us:7.2f} us/step  "
          f"ratio {(s5_loop - controller_t) / fmpy_t:.2f}")
    if args.long > 0:
        long_runs(args.repeat, args.long)


if __name__ == "__main__":
    main()
