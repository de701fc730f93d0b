"""The exported SSP archives run as they are in two other SSP masters, each agreeing with
``cosim run`` set to that master's initialization and clock.

For ``scenarios/chain_fmu.yaml`` and the five ``scenarios/section5_fmu/*.yaml``, ``cosim
export-ssp`` writes the archive, and then, with no edit and no value passed by hand:

- libcosim (libcosimpy ``CosimExecution.from_ssp_file``) runs it; it passes the initial outputs
  through the connections before the first step and counts time in integer nanoseconds:
  ``cosim run --set algorithm=jacobi --set initialization=propagate --set
  time.clock=nanoseconds``;
- FMPy (``fmpy.ssp.simulation.simulate_ssp``, with the archive's own parameter set as its
  ``parameter_set``, read by FMPy's ``read_ssd``) runs it; it starts every connection at 0.0
  and sums its time: ``--set algorithm=jacobi --set initialization=zero --set time.clock=sum``.

Each agrees to 1e-9 rad in the arm's angles at every step over the first STOP seconds, through
the fault's onset at 8 s (58) (measured: 0, bit for bit, for all six). Without those settings they differ (the two sliding-mode loops turn a
one-ulp difference of t into 1e-5 rad), which shows that the settings are what the masters do.

libcosim can take the process down on misuse, so it runs in a child process: this file as a
script prints the run as JSON.
"""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import ROOT  # noqa: E402

pytestmark = pytest.mark.fmu_tools

SCENARIOS = ["chain_fmu.yaml"] + [f"section5_fmu/{law}.yaml"
                                  for law in ("pd", "aftc_ism", "rftc_ism", "anftsmc", "fibc")]
WATCHED = ["arm.q[1]", "arm.q[2]"]
AGREEMENT = 1e-9
STOP = "time.stop=9.0"
"""Each run's stop: 1 s after the fault (58) sets in, in the chain and in the loops."""
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


def exported(scenario: str, tmp_path: Path) -> Path:
    """``cosim export-ssp scenarios/SCENARIO --out TMP/x.ssp``."""
    out = tmp_path / (Path(scenario).stem + ".ssp")
    done = subprocess.run([ROOT / ".venv" / "bin" / "cosim", "export-ssp", ROOT / "scenarios" / scenario,
                           "--out", out], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return out


def ours(scenario: str, *settings) -> tuple[np.ndarray, float, float, int]:
    """Our master's arm angles at t_0 .. t_n (jacobi and ``settings``), stop, step, n."""
    from cosim.engine.build import build
    from cosim.engine.scenario import load
    path = ROOT / "scenarios" / scenario
    built = build(load(path, ["algorithm=jacobi", *settings]), path)
    recording = built.master.run()
    assert recording.error is None, recording.error
    master = built.master
    return (np.column_stack([recording.column(w) for w in WATCHED]), master.stop, master.step,
            master.n_steps)


def run_libcosim(ssp: str, steps: int) -> dict:
    """Child-process side: the archive as libcosim loads it, the arm's angles after each step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    arm = next(i.index for i in execution.slave_infos() if i.name.decode() == "arm")
    vrs = {v.name.decode(): v.reference for v in execution.slave_variables(arm)}
    refs = [vrs[w.split(".", 1)[1]] for w in WATCHED]
    rows = []
    for k in range(steps):
        assert execution.step(), f"libcosim step {k} failed"
        rows.append(list(observer.last_real_values(arm, refs)))
    return {"rows": rows, "time_ns": execution.status().current_time}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_libcosim_runs_the_archive_as_propagate_with_nanoseconds(scenario, tmp_path):
    """libcosim's angles after step k = ours at t_(k+1), to 1e-9 rad, every step."""
    ssp = exported(scenario, tmp_path)
    mine, _, step, n = ours(scenario, "initialization=propagate", "time.clock=nanoseconds", STOP)
    child = subprocess.run([sys.executable, __file__, str(ssp), str(n)], capture_output=True,
                           text=True, timeout=900, cwd=ROOT)
    assert child.returncode == 0, f"libcosim failed ({child.returncode}):\n{child.stderr[-3000:]}"
    result = json.loads(child.stdout.strip().splitlines()[-1])
    assert result["time_ns"] == n * round(step * 1e9)
    difference = np.abs(np.array(result["rows"]) - mine[1:]).max()
    print(f"{scenario}: |libcosim - cosim propagate/nanoseconds| = {difference:.1e} rad")
    assert np.ptp(mine[:, 0]) > 0.1, "the arm should move"
    assert difference <= AGREEMENT


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_fmpy_runs_the_archive_as_zero_with_summed_time(scenario, tmp_path):
    """FMPy's row at t_k (the values after the step from t_k) = ours at t_(k+1), to 1e-9 rad."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd
    ssp = exported(scenario, tmp_path)
    [binding] = read_ssd(str(ssp)).system.parameterBindings
    mine, stop, step, n = ours(scenario, "initialization=zero", "time.clock=sum", STOP)
    result = simulate_ssp(str(ssp), stop_time=stop, step_size=step, parameter_set=binding.parameterValues[0])
    assert len(result) in (n, n + 1)  # `while time < stop` over a summed time
    theirs = np.column_stack([result[w][:n] for w in WATCHED])
    difference = np.abs(theirs - mine[1:]).max()
    print(f"{scenario}: |FMPy - cosim zero/sum| = {difference:.1e} rad")
    assert difference <= AGREEMENT


def test_the_masters_differ_without_their_settings(tmp_path):
    """AFTC-ISM: each importer's initialization and clock change the run by more than 1e-9 rad
    (so the agreement above is the settings', not a loop insensitive to them)."""
    scenario = "section5_fmu/aftc_ism.yaml"
    plain = ours(scenario, STOP)[0]
    for settings in (["initialization=propagate"], ["time.clock=nanoseconds"],
                     ["initialization=zero"], ["time.clock=sum"]):
        assert np.abs(ours(scenario, *settings, STOP)[0] - plain).max() > AGREEMENT, settings


@pytest.mark.parametrize("scenario", ["chain_fmu.yaml", "section5_fmu/aftc_ism.yaml"])
def test_every_binding_has_its_connector(scenario, tmp_path):
    """Each parameter of a component's binding names one of its connectors, and each parameter
    of the system's .ssv names ``component.connector``; the chain's unconnected torque input is
    a connector of kind parameter; the arm's start: {q, dq} is bound as q0, dq0."""
    ssp = exported(scenario, tmp_path)
    with zipfile.ZipFile(ssp) as archive:
        root = ET.fromstring(archive.read("SystemStructure.ssd"))
        system = root.find(f"{SSD}System")
        connectors = {}
        for component in system.iter(f"{SSD}Component"):
            name = component.get("name")
            connectors[name] = {c.get("name"): c.get("kind") for c in component.iter(f"{SSD}Connector")}
            for parameter in component.iter(f"{SSV}Parameter"):
                assert parameter.get("name") in connectors[name], (name, parameter.get("name"))
        [binding] = system.find(f"{SSD}ParameterBindings")
        values = ET.fromstring(archive.read(binding.get("source")))
    names = [p.get("name").split(".", 1) for p in values.iter(f"{SSV}Parameter")]
    assert names and all(variable in connectors[component] for component, variable in names)
    arm = {variable for component, variable in names if component == "arm"}
    assert {"q0[1]", "q0[2]", "dq0[1]", "dq0[2]"} <= arm and not arm & {"q[1]", "dq[1]"}
    if scenario == "chain_fmu.yaml":
        assert connectors["fault"]["tauIn[1]"] == "parameter"


def test_a_binding_the_system_contradicts_is_refused(tmp_path):
    """The reader takes the system's .ssv and the components' bindings; a variable they bind to
    two values is a one-line error naming the component and both values."""
    ssp = exported("chain_fmu.yaml", tmp_path)
    edited = tmp_path / "edited.ssp"
    with zipfile.ZipFile(ssp) as source, zipfile.ZipFile(edited, "w") as out:
        for item in source.infolist():
            data = source.read(item)
            if item.filename.endswith(".ssv"):
                data = data.replace(b'name="drive.fv[1]">\n      <ssv:Real value="0.4"',
                                    b'name="drive.fv[1]">\n      <ssv:Real value="0.5"')
            out.writestr(item, data)
    done = subprocess.run([ROOT / ".venv" / "bin" / "cosim", "validate", edited], capture_output=True,
                          text=True, cwd=ROOT)
    assert done.returncode == 2
    assert "'fv[1]' is bound to 0.4 and, by the system, to 0.5" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


def test_zero_needs_jacobi():
    """``initialization: zero`` with Gauss-Seidel is a user's mistake: exit 2, one line."""
    done = subprocess.run([ROOT / ".venv" / "bin" / "cosim", "validate", ROOT / "scenarios" / "chain_fmu.yaml",
                           "--set", "initialization=zero"], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 2, done.stderr
    assert "initialization: zero needs algorithm: jacobi" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


if __name__ == "__main__":
    print(json.dumps(run_libcosim(sys.argv[1], int(sys.argv[2]))))
