"""What importers read from the FMUs besides the variables, and the checks -ffast-math must not remove.

- DefaultExperiment carries a tolerance; an importer's Model Exchange run at that default agrees
  with the project's Co-Simulation result, where at a solver's usual 1e-5 it does not.
- Co-Simulation honours fmi2SetupExperiment's tolerance: a run with toleranceDefined equals,
  bit for bit, a run with the parameter rtol set to that value.
- displayUnit deg for angles, deg/s for speeds, with their DisplayUnit definitions (factor
  180/pi).
- version (pyproject.toml), author, license, copyright, generationTool, and a reproducible
  generationDateAndTime: the last commit's date.
- Built with -ffast-math, each FMU still refuses NaN and infinities.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
import tomllib
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import numpy as np
import pytest

from conftest import MODELS, ROOT, fmu_file
from support.fmi_ctypes_run import Callbacks, _KEEP
from support.fmu_helpers import FmuDriver, model_description, run_cs, unzipped


def xml_root(name: str) -> ET.Element:
    with zipfile.ZipFile(fmu_file(name)) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


# --- tolerance ----------------------------------------------------------------------------------

ARM_START = {"tau[1]": 20.0, "tau[2]": 5.0, "q[1]": 0.5, "q[2]": 0.5}


@pytest.mark.parametrize("name", MODELS)
def test_default_experiment_has_a_tolerance(name):
    experiment = model_description(name).defaultExperiment
    assert experiment.tolerance is not None and 0 < float(experiment.tolerance) < 1e-6


def test_model_exchange_at_the_default_tolerance_agrees_with_co_simulation():
    """fmpy's CVode at the DefaultExperiment tolerance vs. the FMU's own CS step, 20 s."""
    arm = str(fmu_file("TwoLinkArm"))
    common = dict(start_values=ARM_START, output=["q[1]", "q[2]"], output_interval=1e-3, stop_time=20.0)
    cs = fmpy.simulate_fmu(arm, fmi_type="CoSimulation", **common)
    me = fmpy.simulate_fmu(arm, fmi_type="ModelExchange", **common)
    loose = fmpy.simulate_fmu(arm, fmi_type="ModelExchange", relative_tolerance=1e-5, **common)

    def deviation(r):
        return max(np.max(np.abs(r[q] - cs[q])) for q in ("q[1]", "q[2]"))

    print(f"max |q_ME - q_CS| over 20 s: default tolerance {deviation(me):.3g} rad, "
          f"1e-5 {deviation(loose):.3g} rad")
    assert deviation(me) < 1e-4
    assert deviation(loose) > 1e-3  # the comparison can tell a loose tolerance


def arm_cs(tolerance: float | None = None, rtol: float | None = None) -> np.ndarray:
    with FmuDriver("TwoLinkArm") as fmu:
        fmu.initialize({**ARM_START, **({"rtol": rtol} if rtol else {})}, tolerance=tolerance)
        return run_cs(fmu, 2.0, 0.5, ["q[1]", "q[2]", "dq[1]", "dq[2]"])  # steps that need substeps


def test_co_simulation_honours_the_experiment_tolerance():
    by_tolerance = arm_cs(tolerance=1e-5)
    assert np.array_equal(by_tolerance, arm_cs(rtol=1e-5))
    assert not np.array_equal(by_tolerance, arm_cs())


def test_co_simulation_refuses_a_tolerance_outside_0_1():
    with FmuDriver("TwoLinkArm") as fmu:
        with pytest.raises(Exception):
            fmu.fmu.setupExperiment(tolerance=0.0, startTime=0.0)
        assert "tolerance = 0: must be in (0, 1)" in fmu.text()


# --- display units, attributes ------------------------------------------------------------------

DISPLAY = {"TwoLinkArm": {"q[1]": "deg", "q[2]": "deg", "dq[1]": "deg/s", "dq[2]": "deg/s"},
           "HarmonicDrive": {"dq[1]": "deg/s", "dq[2]": "deg/s"}}


@pytest.mark.parametrize("name", sorted(DISPLAY))
def test_angles_and_speeds_display_in_degrees(name):
    root = xml_root(name)
    factors = {(u.get("name"), d.get("name")): float(d.get("factor"))
               for u in root.iter("Unit") for d in u.iter("DisplayUnit")}
    for var in root.iter("ScalarVariable"):
        if var.get("name") in DISPLAY[name]:
            real = var.find("Real")
            assert real.get("displayUnit") == DISPLAY[name][var.get("name")], var.get("name")
            assert factors[real.get("unit"), real.get("displayUnit")] == math.degrees(1.0)


def last_commit_date() -> str | None:
    """The date of the last commit that changed what the FMUs are built from (the Makefile's
    FMU_INPUTS)."""
    try:
        out = subprocess.run(["git", "log", "-1", "--format=%ct", "--", "fmus", "Makefile",
                              "pyproject.toml"], cwd=ROOT, capture_output=True,
                             text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return np.datetime_as_string(np.datetime64(int(out), "s")) + "Z"


@pytest.mark.parametrize("name", MODELS)
def test_model_description_attributes(name):
    root = xml_root(name)
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert root.get("version") == version
    for attribute in ("author", "license", "copyright", "generationTool"):
        assert root.get(attribute), attribute
    date = last_commit_date()
    if date is None:
        pytest.skip("not a git checkout: generationDateAndTime is not checked")
    assert root.get("generationDateAndTime") == date


# --- -ffast-math ----------------------------------------------------------------------------------

HOSTILE = (math.nan, math.inf, -math.inf)


@pytest.mark.parametrize("name", MODELS)
def test_fast_math_build_still_refuses_nan_and_infinity(name, tmp_path):
    sources = tmp_path / "sources"
    shutil.copytree(unzipped(name) / "sources", sources)
    library, obj = tmp_path / f"{name}.so", tmp_path / f"{name}.o"
    subprocess.run(["cc", "-std=c99", "-O2", "-ffast-math", "-fPIC", "-Wall", "-Wextra", "-Werror",
                    "-pedantic", f"-I{sources}", "-c", "-o", str(obj), str(sources / "fmu2.c")],
                   check=True)
    # Linked without -ffast-math: linking with it adds crtfastmath.o, which switches the whole
    # test process to flush-to-zero when the library is loaded.
    subprocess.run(["cc", "-shared", "-o", str(library), str(obj), "-lm"], check=True)
    lib = ctypes.CDLL(str(library))
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                    ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
    lib.fmi2SetReal.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                                ctypes.POINTER(ctypes.c_double)]
    lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double,
                                        ctypes.c_double, ctypes.c_int, ctypes.c_double]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    callbacks = Callbacks(None, _KEEP[0], _KEEP[1], None, None)
    md = model_description(name)
    c = lib.fmi2Instantiate(name.encode(), 1, md.guid.encode(), b"", ctypes.byref(callbacks), 0, 0)
    assert c
    reals = [v for v in md.modelVariables if v.type == "Real" and v.causality in ("parameter", "input")]
    for var in reals:
        vr = ctypes.c_uint(var.valueReference)
        for value in HOSTILE:
            x = ctypes.c_double(value)
            assert lib.fmi2SetReal(c, ctypes.byref(vr), 1, ctypes.byref(x)) == 3, (var.name, value)
        x = ctypes.c_double(float(var.start))
        assert lib.fmi2SetReal(c, ctypes.byref(vr), 1, ctypes.byref(x)) == 0, var.name
    for value in HOSTILE:
        assert lib.fmi2SetupExperiment(c, 0, 0.0, value, 0, 0.0) == 3, value
    lib.fmi2FreeInstance(c)
