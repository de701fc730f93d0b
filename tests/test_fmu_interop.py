"""A third importer: fmi-sim 0.7.0 (Rust, crates.io) runs the FMI 2.0 FMUs and their FMI 3.0
twins like fmpy does.

`make interop` builds fmi-sim once into a cache outside the repository
(~/.cache/aftc-cosim/fmi-sim-0.7.0, or FMI_SIM_CACHE) and runs this file with libcosim's
comparison (tests/test_fmu_libcosim.py). The regular test suite runs it when fmi-sim is there
(or FMI_SIM names it) and skips it with that message otherwise.

Each case starts from constant inputs given as start values and runs 2 s at 1 ms. Co-Simulation:
fmi-sim's `co-simulation` against fmpy's, both the FMU's own step, to 1e-10 (the two
masters compute the communication points differently, which moves the arm's error-controlled
substeps by rounding). Model Exchange:
fmi-sim has forward Euler only, so it is compared with fmpy's Euler at the same 1 ms step, to
1e-9 (the same method, two implementations of the event and output handling).
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest

from conftest import DIST

pytestmark = pytest.mark.fmu_tools


CACHE = Path(os.environ.get("FMI_SIM_CACHE", Path.home() / ".cache" / "aftc-cosim" / "fmi-sim-0.7.0"))
STOP, STEP = 2.0, 1e-3
AGREEMENT = {"co-simulation": 1e-10, "model-exchange": 1e-9}

CASES = {
    "TwoLinkArm": ({"tau[1]": 20.0, "tau[2]": 5.0, "q[1]": 0.5}, ["q[1]", "q[2]", "dq[1]", "dq[2]", "Ekin"]),
    "HarmonicDrive": ({"Tlag[2]": 0.05, "tauRef[1]": 60.0, "tauRef[2]": 5.0, "dq[1]": 0.3, "fc[1]": 0.5},
                      ["tau[1]", "tau[2]", "tauMotor[1]", "saturated[1]"]),
    "ActuatorFault": ({"tOnset[1]": 0.5, "tOnset[2]": 0.7005, "tauIn[1]": 10.0, "tauIn[2]": -4.0},
                      ["tauOut[1]", "tauOut[2]", "gamma[1]", "gamma[2]"]),
}


def fmi_sim() -> str:
    found = os.environ.get("FMI_SIM") or (str(CACHE / "bin" / "fmi-sim") if (CACHE / "bin" / "fmi-sim").exists()
                                           else shutil.which("fmi-sim"))
    if not found:
        pytest.skip(f"fmi-sim is not built ({CACHE / 'bin' / 'fmi-sim'} is missing): run `make interop`")
    return found


def run_fmi_sim(tool: str, fmu: Path, interface: str, start: dict, out: Path) -> dict[str, np.ndarray]:
    command = [tool, "--model", str(fmu), "-o", str(out), interface,
               *(a for name, value in start.items() for a in ("--init-values", f"{name}={value!r}")),
               "--step", repr(STEP), "-n", "0", "-s", "0", "-f", repr(STOP)]
    env = {k: v for k, v in os.environ.items() if k != "RUST_BACKTRACE"}
    run = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
    assert run.returncode == 0, f"{' '.join(command)}\n{run.stderr[-2000:]}"
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(x) for x in row] for row in rows[1:] if row])
    return {name: data[:, k] for k, name in enumerate(header)}


def run_fmpy(fmu: Path, interface: str, start: dict, outputs: list[str]):
    if interface == "co-simulation":
        return fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", start_values=start, output=outputs,
                                 output_interval=STEP, stop_time=STOP)
    return fmpy.simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="Euler", step_size=STEP,
                             start_values=start, output=outputs, output_interval=STEP, stop_time=STOP)


@pytest.mark.parametrize("interface", ["co-simulation", "model-exchange"])
@pytest.mark.parametrize("version", ["2.0", "3.0"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_fmi_sim_agrees_with_fmpy(name, version, interface, tmp_path):
    tool = fmi_sim()
    fmu = DIST / f"{name}.fmu" if version == "2.0" else DIST / "fmi3" / f"{name}.fmu"
    start, outputs = CASES[name]
    theirs = run_fmi_sim(tool, fmu, interface, start, tmp_path / "out.csv")
    ours = run_fmpy(fmu, interface, start, outputs)
    # compare on the 1 ms grid (either may add rows at event times between grid points; at a
    # grid time the last row is the value after the event)
    def grid(times):
        k = np.round(times / STEP)
        return {int(n): i for i, (n, on) in enumerate(zip(k, np.abs(times / STEP - k) < 1e-6)) if on}
    mine, other = grid(ours["time"]), grid(theirs["time"])
    common = [(mine[k], other[k]) for k in sorted(mine) if k in other]
    assert len(common) >= int(STOP / STEP), (len(common), len(t_ours), len(t_theirs))
    a, b = zip(*common)
    difference = max(float(np.max(np.abs(ours[o][list(a)] - theirs[o][list(b)]))) for o in outputs)
    print(f"fmi-sim 0.7.0 | FMI {version} | linux64 | {interface} | {name}: max |difference from fmpy| "
          f"= {difference:.3g} ({len(common)} samples)")
    assert difference <= AGREEMENT[interface]
