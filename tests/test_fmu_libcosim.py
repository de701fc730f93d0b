"""libcosim (through libcosimpy) runs the three FMUs like fmpy does: same inputs, same outputs.

libcosim is a second, independent FMI 2.0 Co-Simulation master (C++, integer nanosecond time,
its own initialization sequence). Each FMU runs under both masters with the same prescribed
step inputs: at communication point t_k the inputs u_k are set (libcosim: an override
manipulator), the FMU steps to t_(k+1), and every output is read there. The outputs must agree
to 1e-9.

libcosim can take the process down on misuse, so its part runs in a child Python process:
this file run as a script (``python test_fmu_libcosim.py MODEL``) prints the libcosim results as
JSON on stdout.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import PLANTS, fmu_file  # noqa: E402

H_NS = 1_000_000          # communication step, ns (libcosim's integer time)
H = H_NS * 1e-9
AGREEMENT = 1e-9


def arm_inputs(k: int) -> dict[str, float]:
    """Step torques near the gravity torque of q = [1, 1], changing every 50 ms."""
    j = k // 50
    return {"tau[1]": 5.7 + 2.0 * math.sin(0.9 * j), "tau[2]": -4.9 + 1.5 * math.cos(0.6 * j),
            "d[1]": 0.2 * math.sin(0.3 * j), "d[2]": 0.0}


def drive_inputs(k: int) -> dict[str, float]:
    """Requests through the torque limits and speeds through zero, a new value every step."""
    t = k * H
    return {"tauRef[1]": 70.0 * math.sin(6.0 * t), "tauRef[2]": 25.0 * math.cos(4.0 * t),
            "dq[1]": 2.0 * math.sin(3.0 * t), "dq[2]": 0.05 * math.sin(40.0 * t)}


def fault_inputs(k: int) -> dict[str, float]:
    """Smooth input torques crossing both onsets."""
    t = k * H
    return {"tauIn[1]": 10.0 * math.sin(3.0 * t) + 5.0, "tauIn[2]": -7.0 * math.cos(2.0 * t)}


# model: (Real start values, Boolean start values, inputs per step, number of steps)
CASES = {
    "TwoLinkArm": ({"q[1]": 1.0, "q[2]": 1.0, "dq[2]": 0.1}, {"disturbance": True},
                   arm_inputs, 2000),
    "HarmonicDrive": ({"Tlag[1]": 0.05, "Tlag[2]": 0.2, "fv[1]": 0.4, "fc[1]": 1.0,
                       "fc[2]": 0.3, "dqSmooth": 0.02}, {}, drive_inputs, 1000),
    "ActuatorFault": ({"tOnset[1]": 0.3, "tOnset[2]": 0.6005, "rippleAmplitude[2]": 0.1,
                       "rippleOmega[2]": 5.0, "bias[1]": 0.5}, {"stuck[2]": False},
                      fault_inputs, 1000),
}


def variables(name: str):
    """(vr by name, Real output and local vrs in order) from the model description."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu_file(name)))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    watched = [v for v in md.modelVariables
               if v.type == "Real" and v.causality in ("output", "local")]
    return vr, [v.name for v in watched]


def run_libcosim(name: str) -> dict:
    """Child-process side: the case under libcosim, outputs after every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    reals, bools, inputs, steps = CASES[name]
    vr, watched = variables(name)
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=H_NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_file(name)),
                                                      instance_name=name))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator)
    for n, value in reals.items():
        assert execution.real_initial_value(index, vr[n], value), n
    for n, value in bools.items():
        assert execution.boolean_initial_value(index, vr[n], value), n
    watched_vrs = [vr[n] for n in watched]
    rows = []
    for k in range(steps):
        u = inputs(k)
        assert manipulator.slave_real_values(index, [vr[n] for n in u], list(u.values()))
        assert execution.step(), f"libcosim step {k} failed"
        rows.append(list(observer.last_real_values(index, watched_vrs)))
    return {"watched": watched, "rows": rows, "time_ns": execution.status().current_time}


def run_fmpy(name: str) -> tuple[list[str], np.ndarray]:
    """The same case under fmpy: set u_k, doStep(t_k, h), read the outputs at t_(k+1)."""
    from support.fmu_helpers import FmuDriver

    reals, bools, inputs, steps = CASES[name]
    _, watched = variables(name)
    with FmuDriver(name) as fmu:
        fmu.initialize({**reals, **bools})
        vrs = [fmu.vr(n) for n in watched]
        rows = []
        for k in range(steps):
            fmu.set(inputs(k))
            fmu.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(fmu.fmu.getReal(vrs))
    return watched, np.array(rows)


@pytest.mark.parametrize("name", PLANTS)
def test_libcosim_and_fmpy_agree(name):
    """Every output and local variable after every step agrees to 1e-9 between the masters."""
    child = subprocess.run([sys.executable, __file__, name], capture_output=True, text=True,
                           timeout=300)
    assert child.returncode == 0, f"libcosim run failed ({child.returncode}):\n{child.stderr}"
    result = json.loads(child.stdout.strip().splitlines()[-1])
    watched, fmpy_rows = run_fmpy(name)
    assert result["watched"] == watched
    cosim_rows = np.array(result["rows"])
    assert cosim_rows.shape == fmpy_rows.shape
    assert result["time_ns"] == CASES[name][3] * H_NS
    diff = np.abs(cosim_rows - fmpy_rows)
    worst = diff.max(axis=0)
    print(f"{name}: worst |libcosim - fmpy| per variable:",
          {n: float(f"{w:.2e}") for n, w in zip(watched, worst)})
    assert np.ptp(fmpy_rows, axis=0).max() > 0.1, "the outputs should move"
    assert diff.max() < AGREEMENT, watched[int(np.argmax(worst))]


if __name__ == "__main__":
    print(json.dumps(run_libcosim(sys.argv[1])))
