"""The Section 5 all-FMU loop outside cosim: the four FMUs of scenarios/section5_fmu wired in
libcosim (through libcosimpy), an independent FMI 2.0 master.

libcosim's fixed-step algorithm, per step and per FMU: set the inputs received at the end of the
previous step, ``fmi2DoStep(t_k, h)``, read the outputs at t_(k+1), then pass every connected
output to its inputs. Three comparisons:

1. libcosim against the same call order driven through fmpy (``fmpy_loop(law, libcosim=True)``:
   libcosim's initialization and its communication times, integer nanoseconds, t_k = k 1e6 / 1e9 s and
   h = t_(k+1) - t_k in double): the loop agrees to 1e-9 at every step, for the computed-torque
   PD and for AFTC-ISM (measured: bit for bit; with t_k = k 0.001 instead, AFTC-ISM's switching
   amplifies the one-ulp difference of q that appears at step 14 into 4e-5 rad).
2. libcosim against ``cosim run --set algorithm=jacobi``. Both masters use the same order per
   step (read every output, pass the values read to the inputs, step every FMU), and cosim's
   Jacobi equals that order driven through fmpy to 1e-9. They differ in two things only, and
   do not agree to 1e-9 because of the first:
   - initialization: libcosim passes the initial outputs through the connections until they
     settle before the first step, so the arm's first two steps already receive the
     controller's torque at t_0 through the fault. cosim's Jacobi starts every input at its
     FMU's start value: the arm's first step receives tauOut = 0 and its second the
     controller's torque for zero inputs (G0(0) = 25.088, 9.408 N.m), where libcosim gives
     tau(t_0) (PD: -507.8, 458.0 N.m). From then on the loops run the same way and the
     difference decays: |q| differs by 1.6e-11 rad after 3 s with the PD, and by 4.5e-5 rad
     with AFTC-ISM, whose switching keeps what the first steps changed;
   - time: libcosim counts integer nanoseconds (t_k = k 1e6 / 1e9 s, h = t_(k+1) - t_k), cosim
     t_0 + k h (a rounding difference only).

3. The SSP archive of the scenario (``cosim export-ssp``) run by libcosim's own loader
   (``CosimExecution.from_ssp_file``) against the loop wired through libcosimpy's API: the same
   run (measured: bit for bit, PD and AFTC-ISM, 20 s).

libcosim can take the process down on misuse, so its part runs in a child process: this file as
a script (``python test_fmu_libcosim_loop.py LAW``) prints the run as JSON on stdout.
"""

from __future__ import annotations

import functools
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import ROOT  # noqa: E402

pytestmark = pytest.mark.fmu_tools


H_NS = 1_000_000           # libcosim's step, ns
H = 0.001                  # the scenario's step, s
STEPS = 20_000
WATCHED = ("arm.q[1]", "arm.q[2]", "controller.tau[1]", "controller.tau[2]", "fault.tauOut[1]")
AGREEMENT = 1e-9


def loop(law: str, overrides=()):
    """The FMU components and scalar links of scenarios/section5_fmu/<law>.yaml."""
    from cosim.engine.build import build
    from cosim.engine.scenario import load

    path = ROOT / "scenarios" / "section5_fmu" / f"{law}.yaml"
    built = build(load(path, list(overrides)), path)
    return built, built.master.components, built.master.links


def run_libcosim(law: str) -> dict:
    """Child-process side: the loop under libcosim, the watched outputs after every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    _, components, links = loop(law)
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=H_NS)
    index = {}
    for name, component in components.items():
        index[name] = execution.add_local_slave(CosimLocalSlave(fmu_path=str(component.path),
                                                                instance_name=name))
        for scalar, value in component.settings:
            variable = component.variables[scalar]
            if variable.type == "Boolean":
                assert execution.boolean_initial_value(index[name], variable.valueReference, value), scalar
            else:
                assert execution.real_initial_value(index[name], variable.valueReference, value), scalar
    for (dst, inp), (src, out) in links.items():
        assert execution.connect_real_variables(index[src], components[src].vr(out),
                                                index[dst], components[dst].vr(inp)) is not None
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    rows = []
    watched = [w.split(".", 1) for w in WATCHED]
    for k in range(STEPS):
        assert execution.step(), f"libcosim step {k} failed"
        rows.append([observer.last_real_values(index[c], [components[c].vr(v)])[0] for c, v in watched])
    return {"rows": rows, "time_ns": execution.status().current_time}


def fmpy_loop(law: str, libcosim: bool) -> np.ndarray:
    """The loop in fmpy in the order both masters use (per step: read every output, record,
    set every connected input from what was read, fmi2DoStep), with libcosim's two differences
    when ``libcosim``: before the first step the initial outputs are passed through the
    connections until they settle, and times are integer nanoseconds converted to seconds
    (t_k = k 1e6 / 1e9, h = t_(k+1) - t_k).

    Returns the watched outputs at t_0 .. t_n.
    """
    from support.fmu_helpers import FmuDriver

    _, components, links = loop(law)
    fmus = {}
    for name, component in components.items():
        fmus[name] = FmuDriver(component.path.stem, instance_name=name)
        fmus[name].initialize(dict(component.settings))
    inputs = {name: [i for i in c.inputs if (name, i) in links] for name, c in components.items()}
    values = {}

    def read_all():
        for name, c in components.items():
            values.update(((name, o), v) for o, v in zip(c.outputs, fmus[name].get(list(c.outputs))))

    def set_inputs():
        snapshot = dict(values)
        for name in components:
            if inputs[name]:
                fmus[name].set({i: snapshot[links[(name, i)]] for i in inputs[name]})

    watched = [tuple(w.split(".", 1)) for w in WATCHED]
    rows = []
    read_all()
    if libcosim:
        for _ in range(len(components)):
            set_inputs()
            read_all()
    for k in range(STEPS + 1):
        rows.append([values[w] for w in watched])
        if k == STEPS:
            break
        t, h = (k * H_NS / 1e9, (k + 1) * H_NS / 1e9 - k * H_NS / 1e9) if libcosim else (k * H, H)
        set_inputs()
        for name in components:
            fmus[name].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        read_all()
    for fmu in fmus.values():
        fmu.free()
    return np.array(rows)


@functools.lru_cache(maxsize=None)
def libcosim_rows(law: str) -> np.ndarray:
    """libcosim's run of the wired loop (once per law: three tests compare it)."""
    child = subprocess.run([sys.executable, __file__, law], capture_output=True, text=True,
                           timeout=600, cwd=ROOT)
    assert child.returncode == 0, f"libcosim run failed ({child.returncode}):\n{child.stderr}"
    result = json.loads(child.stdout.strip().splitlines()[-1])
    assert result["time_ns"] == STEPS * H_NS
    return np.array(result["rows"])


def cosim_jacobi(law: str) -> tuple[np.ndarray, np.ndarray]:
    """``cosim run --set algorithm=jacobi``: time and the watched columns."""
    built, _, _ = loop(law, ["algorithm=jacobi"])
    result = built.master.run()
    assert result.error is None, result.error
    return result.time, np.column_stack([result.column(w) for w in WATCHED])


def worst(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| over the samples, relative to each column's largest value."""
    return float((np.abs(a - b) / np.abs(b).max(axis=0)).max())


@pytest.mark.parametrize("law", ["pd", "aftc_ism"])
def test_libcosim_runs_the_all_fmu_loop_as_its_call_order_says(law):
    """libcosim = the same FMUs in libcosim's call order through fmpy, to 1e-9, for 20 s."""
    cosim = libcosim_rows(law)
    replay = fmpy_loop(law, libcosim=True)[1:]
    difference = worst(cosim, replay)
    print(f"{law}: libcosim vs its call order in fmpy: {difference:.1e}")
    assert np.abs(cosim[-1, :2] - [1.25, 1.25]).max() < 0.05, "the arm should track (57)"
    assert difference <= AGREEMENT


@pytest.mark.parametrize("law", ["pd", "aftc_ism"])
def test_cosim_jacobi_differs_from_libcosim_by_its_initialization(law):
    """cosim's Jacobi = the same call order without libcosim's two differences, to 1e-9; libcosim
    and cosim's Jacobi differ by more than 1e-9, and the arms track alike after 3 s."""
    t, jacobi = cosim_jacobi(law)
    own_order = fmpy_loop(law, libcosim=False)
    assert worst(own_order, jacobi) <= AGREEMENT
    cosim = libcosim_rows(law)
    difference = worst(cosim, jacobi[1:])
    after = np.abs(cosim[:, :2] - jacobi[1:, :2])[t[1:] > 3.0].max()
    print(f"{law}: libcosim vs cosim --set algorithm=jacobi: {difference:.1e} (relative to the "
          f"largest value), |q difference| after 3 s: {after:.1e} rad; first sample's tau: "
          f"libcosim {cosim[0, 2:4]}, cosim {jacobi[1, 2:4]}")
    assert difference > AGREEMENT
    assert after < 1e-3


@pytest.mark.parametrize("law", ["pd", "aftc_ism"])
def test_the_exported_archive_runs_in_libcosim_as_the_wired_loop(law, tmp_path):
    """``cosim export-ssp scenarios/section5_fmu/<law>.yaml``, run by libcosim's own SSP loader
    (``CosimExecution.from_ssp_file``): the same run as the loop wired through libcosimpy's API
    above, to 1e-9 at every step, so what is said of that loop holds for the archive."""
    from test_ssp import libcosim_rows as archive_rows

    ssp = tmp_path / f"{law}.ssp"
    done = subprocess.run([ROOT / ".venv" / "bin" / "cosim", "export-ssp",
                           ROOT / "scenarios" / "section5_fmu" / f"{law}.yaml", "--out", ssp],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    from_archive = archive_rows(ssp, list(WATCHED), STEPS)
    wired = libcosim_rows(law)
    difference = worst(from_archive, wired)
    print(f"{law}: libcosim from the SSP archive vs libcosim wired: {difference:.1e}")
    assert difference <= AGREEMENT


if __name__ == "__main__":
    print(json.dumps(run_libcosim(sys.argv[1])))
