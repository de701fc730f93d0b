"""Shipped FMUs and scenarios by name (cosim.engine.shipped), in a checkout: a scenario's
``fmu:`` may name an FMU instead of giving its path, and runs the same samples as with the
path; a name outside the shipped folder, or unknown, is refused with one line."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from cosim.cli import main
from cosim.engine import shipped
from cosim.engine.errors import ScenarioError
from cosim.engine.run import prepare, run

ROOT = Path(__file__).resolve().parents[1]
SECTION5 = ROOT / "scenarios" / "section5.yaml"
SHORT = ["time.stop=0.5", "metrics.window=[0.1,0.5]"]


def test_an_fmu_named_runs_the_same_samples_as_its_path():
    dist = ROOT / "fmus" / "dist"
    paths = [f"components.{c}.fmu={dist / m}.fmu" for c, m in
             (("arm", "TwoLinkArm"), ("drive", "HarmonicDrive"), ("fault", "ActuatorFault"))]
    by_path = run(SECTION5, SHORT + paths).recording
    by_name = run(SECTION5, SHORT)
    assert by_name.built.fmus["arm"].path == dist / "TwoLinkArm.fmu"
    assert by_name.recording.names == by_path.names
    assert np.array_equal(by_name.recording.data, by_path.data)


def test_an_fmi3_name_finds_the_fmi3_twin():
    built = prepare(SECTION5, SHORT + ["components.arm.fmu=fmi3/TwoLinkArm"])
    assert built.fmus["arm"].path == ROOT / "fmus" / "dist" / "fmi3" / "TwoLinkArm.fmu"


@pytest.mark.parametrize("name", ["NoSuchArm", "../dist/TwoLinkArm", "/etc/passwd", "fmi3/../TwoLinkArm"])
def test_a_name_that_is_no_shipped_fmu_is_refused(name):
    with pytest.raises(ScenarioError) as caught:
        prepare(SECTION5, SHORT + [f"components.arm.fmu={name}"])
    assert caught.value.field == "components.arm.fmu"
    assert caught.value.message.startswith(f"no FMU named '{name}' is installed")


def test_paths_to_shipped_fmus_become_names_and_others_stay():
    chain = ROOT / "scenarios" / "chain_fmu.yaml"
    text = chain.read_text()
    named = shipped.name_fmus(text + "x: ../elsewhere/My.fmu\n", chain.parent, ROOT / "fmus" / "dist")
    assert "fmu: TwoLinkArm\n" in named and "fmu: ActuatorFault        # defaults" in named
    assert named.endswith("x: ../elsewhere/My.fmu\n")
    assert named.count("\n") == text.count("\n") + 1 and "../fmus/dist" not in named


def test_the_command_line_takes_a_shipped_scenario_by_name(capsys):
    assert "section5" in shipped.scenario_names() and "campaigns/robustness" in shipped.scenario_names()
    assert main(["validate", "section5", "--set", "time.stop=0.1"]) == 0
    assert "section5.yaml: ok" in capsys.readouterr().out
    assert main(["validate", "no_such_scenario"]) == 2
    assert "no_such_scenario" in capsys.readouterr().err


def test_the_folders_of_cosim_fmu_path_are_searched_first(tmp_path, monkeypatch):
    """A named FMU is taken from the first folder of COSIM_FMU_PATH that has it (as ``make run``
    takes the FMUs it built for this machine), else from the package's or checkout's folder."""
    empty, mine = tmp_path / "empty", tmp_path / "mine"
    empty.mkdir(), mine.mkdir()
    (mine / "TwoLinkArm.fmu").write_bytes((ROOT / "fmus" / "dist" / "TwoLinkArm.fmu").read_bytes())
    monkeypatch.setenv("COSIM_FMU_PATH", os.pathsep.join([str(empty), str(mine)]))
    built = prepare(SECTION5, SHORT)
    assert built.fmus["arm"].path == mine / "TwoLinkArm.fmu"
    assert built.fmus["drive"].path == ROOT / "fmus" / "dist" / "HarmonicDrive.fmu"


def test_a_copied_campaign_finds_the_scenarios_it_varies(tmp_path, capsys):
    from cosim.examples import main_examples
    from cosim.verify.campaign import load_campaign

    assert main_examples(["--copy", "campaigns/robustness", str(tmp_path)]) == 0
    campaign, _ = load_campaign(tmp_path / "robustness.yaml")
    bases = [Path(v.base) for v in campaign.variants]
    assert bases == [ROOT / "scenarios" / "section5" / f"{n}.yaml" for n in ("aftc_ism", "anftsmc", "fibc", "pd")]
    original = (ROOT / "scenarios" / "campaigns" / "robustness.yaml").read_text()
    assert (tmp_path / "robustness.yaml").read_text() == original.replace("../section5/", f"{ROOT}/scenarios/section5/")
