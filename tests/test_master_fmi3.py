"""FMI 3.0 Co-Simulation FMUs in scenarios: detected from modelDescription.xml, stepped by the
kernel's fmi3GetFloat64 / fmi3SetFloat64 / fmi3DoStep ops, on the whole-step and the per-step
paths.

The FMI 3.0 twins (fmus/dist/fmi3/<Model>.fmu, built by `make fmus` from the same model.c as the
FMI 2.0 FMUs) must give the FMI 2.0 results to 1e-12: the chain fault -> drive -> arm (all in C,
single- and multi-rate, Gauss-Seidel and Jacobi, FMI 2.0 and 3.0 mixed), and the Section 5
loop with its Python controller. Failures and refused parameters name the FMI 3.0 call.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

from conftest import DIST, ROOT, fmu_file
from support.pd_for_tests import write_scenario
from test_kernel_steps import chain

from cosim import cli
from cosim.engine.fmu import Fmu2Component, Fmu3Component, open_fmu
from cosim.engine.run import prepare

PLANTS = ("TwoLinkArm", "HarmonicDrive", "ActuatorFault")
TOLERANCE = 1e-12


def fmi3_file(name: str):
    """The FMI 3.0 twin of a plant FMU (built by `make fmus` with the FMI 3.0 glue)."""
    path = DIST / "fmi3" / f"{name}.fmu"
    if not path.exists():
        pytest.skip(f"{path} is not built: the FMI 3.0 twins come with the FMI 3.0 glue "
                    "(`make fmus`)")
    return path


def as_fmi3(text: str, models=PLANTS) -> str:
    """A scenario text with the named plant FMUs replaced by their FMI 3.0 twins."""
    for model in models:
        text = text.replace(str(fmu_file(model)), str(fmi3_file(model)))
    return text


def run_text(tmp_path, text, name):
    result = prepare(write_scenario(tmp_path, text, name)).master.run()
    assert result.error is None, result.error
    return result


def test_the_version_is_read_from_the_model_description():
    assert type(open_fmu("arm", fmi3_file("TwoLinkArm"))) is Fmu3Component
    assert type(open_fmu("arm", fmu_file("TwoLinkArm"))) is Fmu2Component


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("periods", [(1, 1, 1), (3, 2, 1)])
@pytest.mark.parametrize("fmi3_models", [PLANTS, ("TwoLinkArm",)])
def test_fmi3_chain_gives_the_fmi2_result(tmp_path, algorithm, periods, fmi3_models):
    """Every step in the C kernel, with FMI 3.0 ops alone or mixed with FMI 2.0 ones."""
    text = chain(algorithm, periods)
    fmi2 = run_text(tmp_path, text, "fmi2.yaml")
    fmi3 = run_text(tmp_path, as_fmi3(text, fmi3_models), "fmi3.yaml")
    assert fmi3.names == fmi2.names and fmi3.data.shape == fmi2.data.shape
    difference = np.max(np.abs(fmi3.data - fmi2.data))
    print(f"{algorithm} {periods} {fmi3_models}: max difference {difference:.3g}")
    assert difference <= TOLERANCE
    assert np.ptp(fmi3.data[:, fmi3.names.index("arm.q[1]")]) > 1e-3


def test_section5_loop_with_fmi3_plant_gives_the_fmi2_metrics():
    """The per-step path (a Python controller) with the FMI 3.0 arm, drive and fault."""
    scenario = ROOT / "scenarios" / "section5.yaml"
    overrides = [f"components.{c}.fmu={fmi3_file(m)}" for c, m in
                 (("arm", "TwoLinkArm"), ("drive", "HarmonicDrive"), ("fault", "ActuatorFault"))]
    fmi2 = prepare(scenario).master.run()
    fmi3 = prepare(scenario, overrides).master.run()
    assert fmi2.error is None and fmi3.error is None
    assert all(type(c) is Fmu3Component
               for c in prepare(scenario, overrides).fmus.values())
    assert np.max(np.abs(fmi3.data - fmi2.data)) <= TOLERANCE


def test_fmi3_do_step_failure_names_the_call(tmp_path, capsys):
    """A torque the arm's integrator cannot take: fmi3DoStep's error, at its time, in one line."""
    text = f"""name: failing
time: {{stop: 1.0, step: 0.001}}
components:
  src: {{python: "{ROOT / 'tests' / 'support' / 'pd_for_tests.py'}:Faulty", parameters: {{mode: huge, at: 0.5}}}}
  arm: {{fmu: "{fmi3_file("TwoLinkArm")}"}}
connections: [src.y -> arm.tau]
"""
    path = write_scenario(tmp_path, text)
    code = cli.main(["run", str(path), "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert err[0].startswith("error: run failed: arm: fmi3DoStep at t = 0.5 s: ")
    assert "non-finite" in err[0]  # the FMU's own message
    assert not any("Traceback" in line for line in err)


def test_fmi3_parameter_refusal_is_one_line(tmp_path, capsys):
    text = chain().replace('start: {q: [1.0, 0.5]}', 'start: {q: [1.0, 0.5]}\n    parameters: {m1: -1.0}')
    path = write_scenario(tmp_path, as_fmi3(text))
    code = cli.main(["validate", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert "components.arm.parameters.m1: refused by the FMU:" in err[0]
    assert "m1" in err[0].split("refused by the FMU:")[1]


def test_fmi3_do_step_asking_to_terminate_ends_the_run(tmp_path, monkeypatch):
    """fmi3DoStep returning fmi3OK with terminateSimulation set is a failure at its time."""
    prototype = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                 ctypes.c_bool, *[ctypes.POINTER(ctypes.c_bool)] * 3,
                                 ctypes.POINTER(ctypes.c_double))
    original = Fmu3Component._bind_raw_functions

    def bind(self):
        original(self)
        real = self.do_step

        def do_step(instance, t, h, no_set, event, terminate, early, reached):
            status = real(ctypes.c_void_p(instance), ctypes.c_double(t), ctypes.c_double(h),
                          ctypes.c_bool(no_set), event, terminate, early, reached)
            if self.name == "drive" and t >= 0.2 - 1e-12:
                terminate[0] = True
            return status
        self.do_step = prototype(do_step)

    monkeypatch.setattr(Fmu3Component, "_bind_raw_functions", bind)
    result = prepare(write_scenario(tmp_path, as_fmi3(chain()))).master.run()
    error = result.error
    assert (error.component, error.call) == ("drive", "fmi3DoStep")
    assert error.time == pytest.approx(0.2, abs=1e-12)
    assert "terminate" in error.message
    assert result.time[-1] == pytest.approx(0.2, abs=1e-12)  # the sample at 0.2 s is kept


def test_all_fmu_section5_loop_in_fmi3_gives_the_fmi2_samples():
    """scenarios/section5_fmu/aftc_ism.yaml with every FMU replaced by its FMI 3.0 twin (the
    controller and the reference too): the same samples, all steps in the C kernel."""
    scenario = ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml"
    fmi2 = prepare(scenario, ["time.stop=5"])
    overrides = ["time.stop=5"] + [f"components.{name}.fmu={fmi3_file(c.path.stem)}"
                                   for name, c in fmi2.fmus.items()]
    fmi3 = prepare(scenario, overrides)
    assert all(type(c) is Fmu3Component for c in fmi3.fmus.values())
    a, b = fmi2.master.run(), fmi3.master.run()
    assert a.error is None and b.error is None
    assert np.max(np.abs(a.data - b.data)) <= TOLERANCE
