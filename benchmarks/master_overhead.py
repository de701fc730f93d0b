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

Usage: ``python benchmarks/master_overhead.py [--repeat 5]`` (``make benchmarks``).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from fmpy import simulate_fmu

from cosim.engine.build import build
from cosim.engine.fmu import FmuComponent
from cosim.engine.master import Master
from cosim.engine.scenario import load

ROOT = Path(__file__).resolve().parents[1]
ARM = ROOT / "fmus" / "dist" / "TwoLinkArm.fmu"
SECTION5 = ROOT / "scenarios" / "section5.yaml"
STOP, STEP = 20.0, 1e-3
STEPS = round(STOP / STEP)


STATES = ["q[1]", "q[2]", "dq[1]", "dq[2]"]


def fmpy_arm(output=STATES) -> float:
    """Wall time of fmpy.simulate_fmu on the arm alone, s (``output=None``: all outputs)."""
    began = time.perf_counter()
    simulate_fmu(str(ARM), stop_time=STOP, output_interval=STEP, fmi_type="CoSimulation",
                 start_values={"q[1]": 1.0, "q[2]": 1.0, "disturbance": True}, output=output)
    return time.perf_counter() - began


def master_arm(output=STATES) -> tuple[float, float]:
    """(total, loop) wall time of the master on the arm alone, s (``output=None``: all)."""
    began = time.perf_counter()
    arm = FmuComponent("arm", ARM)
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


def main() -> None:
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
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


if __name__ == "__main__":
    main()
