"""Gauss-Seidel ordering, the Jacobi option's delay, and the refusal of algebraic loops."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import ROOT, fmu_file
from support.pd_for_tests import Gain, write_scenario

from cosim.engine.build import build
from cosim.engine.errors import ScenarioError
from cosim.engine.fmu2 import Fmu2Component
from cosim.engine.master import Master
from cosim.engine.python_component import PythonComponent
from cosim.engine.scenario import load
from cosim.engine.sources import Step

TEST_COMPONENTS = ROOT / "tests" / "support" / "pd_for_tests.py"
DRIVE = "{tauMax: [60.0, 20.0], fv: [0.5, 0.3], fc: [0.2, 0.1]}"
FAULT = "{tOnset: [0.3, 0.3]}"
ARM = "parameters: {disturbance: true}\n    start: {q: [1.0, 1.0]}"
REFERENCE = """
  - ref.qRef -> ctl.qRef
  - ref.dqRef -> ctl.dqRef
  - ref.ddqRef -> ctl.ddqRef
  - arm.q -> ctl.q
  - arm.dq -> ctl.dq"""


def chain_scenario(order, algorithm="gauss-seidel"):
    """controller -> fault -> drive -> arm, components declared in ``order``."""
    blocks = {
        "ref": "  ref: {source: reference57}",
        "ctl": f'  ctl: {{python: "{TEST_COMPONENTS}:SimplePD"}}',
        "fault": f'  fault: {{fmu: "{fmu_file("ActuatorFault")}", parameters: {FAULT}}}',
        "drive": f'  drive: {{fmu: "{fmu_file("HarmonicDrive")}", parameters: {DRIVE}}}',
        "arm": f'  arm:\n    fmu: "{fmu_file("TwoLinkArm")}"\n    {ARM}',
    }
    return (f"name: chain\ntime: {{stop: 0.8, step: 0.001}}\nalgorithm: {algorithm}\n"
            "components:\n" + "\n".join(blocks[n] for n in order) + "\nconnections:" + REFERENCE
            + """
  - ctl.tau -> fault.tauIn
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq
  - drive.tau -> arm.tau
record: {variables: [arm.q, arm.dq, drive.tau]}
""")


def direct_scenario():
    """The arm fed by the product of the chain computed in one Python function."""
    return f"""name: direct
time: {{stop: 0.8, step: 0.001}}
components:
  ref: {{source: reference57}}
  ctl:
    python: "{TEST_COMPONENTS}:ChainInOne"
    parameters: {{onset: 0.3, tau_max: [60.0, 20.0], fv: [0.5, 0.3], fc: [0.2, 0.1]}}
  arm:
    fmu: "{fmu_file("TwoLinkArm")}"
    {ARM}
connections:{REFERENCE}
  - ctl.tau -> arm.tau
record: {{variables: [arm.q, arm.dq, ctl.tau]}}
"""


def run_text(tmp_path, text, name="scenario.yaml"):
    path = write_scenario(tmp_path, text, name)
    result = build(load(path), path).master.run()
    assert result.error is None, result.error
    return result


def states(result):
    return np.column_stack([result.column(f"arm.{v}[{i}]") for v in ("q", "dq") for i in (1, 2)])


def test_chain_gives_the_trajectory_of_the_one_function_product(tmp_path):
    """The chain through two FMUs passes the torque within the step (fault onset
    at 0.3 s, saturation and friction active): same arm trajectory as the direct product."""
    chain = run_text(tmp_path, chain_scenario(["ref", "ctl", "fault", "drive", "arm"]), "a.yaml")
    direct = run_text(tmp_path, direct_scenario(), "b.yaml")
    difference = np.max(np.abs(states(chain) - states(direct)))
    print(f"chain vs direct: max state difference {difference:.3g}")
    assert difference <= 1e-12
    np.testing.assert_allclose(chain.column("drive.tau[1]"), direct.column("ctl.tau[1]"), atol=1e-9)


def test_declaration_order_does_not_matter(tmp_path):
    """The evaluation order comes from the dependencies, not from the file."""
    forward = run_text(tmp_path, chain_scenario(["ref", "ctl", "fault", "drive", "arm"]), "a.yaml")
    backward = run_text(tmp_path, chain_scenario(["arm", "drive", "fault", "ctl", "ref"]), "b.yaml")
    assert np.array_equal(states(forward), states(backward))


def test_jacobi_differs_from_gauss_seidel(tmp_path):
    """The same closed loop stepped Jacobi-style departs from the Gauss-Seidel trajectory."""
    order = ["ref", "ctl", "fault", "drive", "arm"]
    gs = run_text(tmp_path, chain_scenario(order), "a.yaml")
    jacobi = run_text(tmp_path, chain_scenario(order, "jacobi"), "b.yaml")
    assert np.max(np.abs(states(gs) - states(jacobi))) > 1e-4


def open_loop(algorithm):
    """Step (at k = 11) -> gain -> fault -> drive -> arm at rest without gravity."""
    arm = Fmu2Component("arm", fmu_file("TwoLinkArm"))
    arm.add_setting("components.arm.parameters", "g", 0.0, "parameters")
    fault = Fmu2Component("fault", fmu_file("ActuatorFault"))
    drive = Fmu2Component("drive", fmu_file("HarmonicDrive"))
    source = PythonComponent("src", Step(time=0.0105, before=0.0, after=[1.0, 0.5]))
    gain = PythonComponent("gain", Gain(k=2.0))
    links = [("src.y[1]", "gain.u[1]"), ("src.y[2]", "gain.u[2]"),
             ("gain.y[1]", "fault.tauIn[1]"), ("gain.y[2]", "fault.tauIn[2]"),
             ("fault.tauOut[1]", "drive.tauRef[1]"), ("fault.tauOut[2]", "drive.tauRef[2]"),
             ("drive.tau[1]", "arm.tau[1]"), ("drive.tau[2]", "arm.tau[2]")]
    master = Master([arm, drive, fault, gain, source], links, 0.0, 0.05, 0.001, algorithm,
                    record=["gain.y[1]", "arm.q[1]"])
    result = master.run()
    assert result.error is None, result.error
    return result


def first_change(values):
    """Index of the first sample that differs from the first one."""
    return int(np.argmax(values != values[0]))


@pytest.mark.parametrize("algorithm, links_of_delay", [("gauss-seidel", 0), ("jacobi", 3)])
def test_delay_is_one_step_per_feedthrough_link_only_with_jacobi(algorithm, links_of_delay):
    """A torque step leaving the gain at t_k moves the arm at t_(k+1) with Gauss-Seidel; with
    Jacobi the three feedthrough links (gain -> fault -> drive -> arm) add three steps."""
    result = open_loop(algorithm)
    k_torque = first_change(result.column("gain.y[1]"))
    k_motion = first_change(result.column("arm.q[1]"))
    assert k_torque == 11
    delay = k_motion - k_torque - 1
    print(f"{algorithm}: measured delay {delay} steps")
    assert delay == links_of_delay


def test_algebraic_loop_is_refused_naming_its_variables():
    """arm.tau -> arm.ddq (feedthrough in ModelStructure) -> gain -> arm.tau is a cycle."""
    arm = Fmu2Component("arm", fmu_file("TwoLinkArm"))
    gain = PythonComponent("gain", Gain(k=-1.0))
    links = [("arm.ddq[1]", "gain.u[1]"), ("arm.ddq[2]", "gain.u[2]"),
             ("gain.y[1]", "arm.tau[1]"), ("gain.y[2]", "arm.tau[2]")]
    with pytest.raises(ScenarioError) as caught:
        Master([arm, gain], links, 0.0, 1.0, 0.001)
    message = str(caught.value)
    assert message.startswith("connections: algebraic loop")
    for variable in ("arm.ddq[", "gain.u[", "gain.y[", "arm.tau["):
        assert variable in message


def test_loop_closed_through_a_state_output_is_accepted():
    """The same gain fed from arm.q (not feedthrough) is an ordinary feedback loop."""
    arm = Fmu2Component("arm", fmu_file("TwoLinkArm"))
    gain = PythonComponent("gain", Gain(k=-1.0))
    links = [("arm.q[1]", "gain.u[1]"), ("arm.q[2]", "gain.u[2]"),
             ("gain.y[1]", "arm.tau[1]"), ("gain.y[2]", "arm.tau[2]")]
    assert Master([arm, gain], links, 0.0, 1.0, 0.001).order == ["gain", "arm"]


def test_python_only_cycle_is_refused():
    """Two feedthrough Python components feeding each other."""
    a, b = PythonComponent("a", Gain()), PythonComponent("b", Gain())
    links = [("a.y[1]", "b.u[1]"), ("a.y[2]", "b.u[2]"), ("b.y[1]", "a.u[1]"), ("b.y[2]", "a.u[2]")]
    with pytest.raises(ScenarioError, match=r"algebraic loop.*a\.y\[\d\] -> b\.u\[\d\]"):
        Master([a, b], links, 0.0, 1.0, 0.001)
