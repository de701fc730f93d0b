"""What the exported FMUs (fmus/exported/, `make export`) carry besides their equations.

- A stable identity: the modelIdentifier is the model's name in every description and build
  description, and one GUID (the description's) is the one model.c checks at instantiation.
- Sources that compile alone: sources/ with nothing else (no include path, only the C
  library) builds a shared library with the FMI functions of the description, unprefixed.
- The DefaultExperiment and the display units of the hand-written FMU (fmus/*/model.toml),
  for every variable both FMUs have.
- The arm's initial state as the parameters q0 and dq0: started through them, the exported
  arm moves as the hand-written one started through its start values, to 1e-9 rad.
"""

from __future__ import annotations

import ctypes
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import DIST, PLANTS as MODELS, ROOT  # noqa: E402
from support.exported_helpers import FMI_VERSIONS, Instance, exported_file, run_cs  # noqa: E402
from support.fmu_helpers import FmuDriver, run_cs as run_hand  # noqa: E402

EXPORTED = ROOT / "fmus" / "exported"
CASES = [(name, fmi) for name in MODELS for fmi in FMI_VERSIONS]
FUNCTIONS = {"fmi2": ("fmi2Instantiate", "fmi2DoStep", "fmi2GetReal", "fmi2SetReal"),
             "fmi3": ("fmi3InstantiateCoSimulation", "fmi3DoStep", "fmi3GetFloat64",
                      "fmi3SetFloat64")}


def description(folder: Path) -> ElementTree.Element:
    return ElementTree.parse(folder / "modelDescription.xml").getroot()


@pytest.mark.parametrize("name, fmi", CASES)
def test_the_model_identifier_is_the_model_name_and_the_guid_is_checked(name, fmi):
    folder = EXPORTED / fmi / name
    root = description(folder)
    identifiers = {e.get("modelIdentifier") for e in root if e.tag in ("ModelExchange", "CoSimulation")}
    assert identifiers == {name}
    if fmi == "fmi3":
        build = ElementTree.parse(folder / "sources" / "buildDescription.xml").getroot()
        assert {c.get("modelIdentifier") for c in build.iter("BuildConfiguration")} == {name}
    token = root.get("guid") or root.get("instantiationToken")
    model_c = (folder / "sources" / "model.c").read_text()
    assert f'"{token}"' in model_c
    for path in folder.rglob("*"):
        if path.is_file():
            assert "Rumoca_" not in path.read_text(), path


@pytest.mark.parametrize("name, fmi", CASES)
def test_the_sources_compile_alone(name, fmi, tmp_path):
    """sources/ copied alone, compiled with -std=c99 and the preprocessor definitions of the
    build description only, gives a library exporting the unprefixed FMI functions."""
    if shutil.which("cc") is None:
        pytest.skip("no C compiler (cc)")
    sources = shutil.copytree(EXPORTED / fmi / name / "sources", tmp_path / "sources")
    defines = []
    if fmi == "fmi3":
        build = ElementTree.parse(sources / "buildDescription.xml").getroot()
        defines = [f"-D{d.get('name')}={d.get('value')}" for d in build.iter("PreprocessorDefinition")]
    library = tmp_path / f"{name}.so"
    run = subprocess.run(["cc", "-std=c99", "-O0", "-fPIC", "-shared", *defines, "-o", str(library),
                          *sorted(str(p) for p in sources.glob("*.c")), "-lm"],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    loaded = ctypes.CDLL(str(library))
    for function in FUNCTIONS[fmi]:
        assert hasattr(loaded, function), function


def hand_description(name: str, fmi: str) -> ElementTree.Element:
    path = DIST / (f"{name}.fmu" if fmi == "fmi2" else f"fmi3/{name}.fmu")
    with zipfile.ZipFile(path) as archive:
        return ElementTree.fromstring(archive.read("modelDescription.xml"))


def display_units(root: ElementTree.Element) -> dict[str, str | None]:
    """Array or scalar base name -> display unit, FMI 2.0 or 3.0 (own or declared type's)."""
    if root.get("fmiVersion").startswith("2"):
        return {sv.get("name").split("[")[0]: sv.find("Real").get("displayUnit")
                for sv in root.iter("ScalarVariable") if sv.find("Real") is not None}
    types = {t.get("name"): t.get("displayUnit") for t in root.iter("Float64Type")}
    return {v.get("name").split("[")[0]: v.get("displayUnit") or types.get(v.get("declaredType"))
            for v in root.find("ModelVariables").iter("Float64")}


@pytest.mark.parametrize("name, fmi", CASES)
def test_default_experiment_and_display_units_are_the_hand_written_ones(name, fmi):
    exported, hand = description(EXPORTED / fmi / name), hand_description(name, fmi)
    mine = exported.find("DefaultExperiment").attrib
    theirs = hand.find("DefaultExperiment").attrib
    for key in ("startTime", "stopTime", "stepSize", "tolerance"):
        assert float(mine.get(key, 0.0)) == float(theirs.get(key, 0.0)), key
    shown, expected = display_units(exported), display_units(hand)
    common = shown.keys() & expected.keys()
    assert {"q", "dq"} <= common or name != "TwoLinkArm"
    for variable in common:
        assert shown[variable] == expected[variable], f"{name}.{variable} ({fmi})"


X0 = {"q[1]": -1.1, "q[2]": 0.3, "dq[1]": 0.2, "dq[2]": -0.1}
BY_PARAMETERS = {f"{k[:k.index('[')]}0{k[k.index('['):]}": v for k, v in X0.items()}
OUTPUTS = ["q[1]", "q[2]", "dq[1]", "dq[2]"]
TORQUE = {"tau[1]": 11.8, "tau[2]": 0.4, "disturbance": True}


@pytest.mark.parametrize("fmi", FMI_VERSIONS)
def test_the_exported_arm_starts_from_q0_dq0(fmi):
    """Exported arm from q0/dq0 (parameters) and from the start values of q and dq, against
    the hand-written arm from its start values: 2 s of constant torque, to 1e-9 rad."""
    with FmuDriver("TwoLinkArm") as hand:
        hand.initialize({**X0, **TORQUE, "rtol": 1e-12, "atol": 1e-14})
        reference = run_hand(hand, 2.0, 1e-3, OUTPUTS)
    for start in (BY_PARAMETERS, X0):
        with Instance(exported_file("TwoLinkArm", fmi)) as fmu:
            fmu.initialize({**start, **TORQUE}, tolerance=1e-12)
            out = run_cs(fmu, 2.0, 1e-3, OUTPUTS)
        assert abs(out[:, 1:] - reference[:, 1:]).max() < 1e-9, sorted(start)
