"""fmus/generate refuses a malformed model table with one line naming the file, the variable
and the field, and exit code 2; and generates a table written by hand the same way as the
project's own (a new model needs nothing but its folder)."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

HEAD = """[model]
identifier = "Probe"
modelName = "Probe"
guid = "{00000000-0000-0000-0000-000000000000}"
description = "a probe"
"""
GOOD = """
[[variable]]
name = "k"
vr = 0
causality = "parameter"
unit = "1"
start = 2.0
above = 0.0
description = "gain"

[[variable]]
name = "x"
size = 2
vr = 10
causality = "output"
state = true
unit = "m"
start = 0.0
description = "position {i}"

[[variable]]
name = "v"
size = 2
vr = 12
causality = "output"
der = "x"
unit = "m/s"
depends = ["x[i]", "k"]
description = "speed {i}"
"""

BAD = {
    "unit: required": GOOD.replace('unit = "1"\n', "", 1),
    "value reference 10 is also x[1]'s": GOOD.replace("vr = 12", "vr = 10"),
    "colour: unknown field": GOOD.replace('description = "gain"', 'description = "gain"\ncolour = "red"'),
    "y[1] is not a variable of the model": GOOD.replace('"x[i]"', '"y[i]"'),
    "a state needs a variable with der": GOOD.replace('der = "x"\n', ""),
    "unknown unit factor 'furlong'": GOOD.replace('unit = "m/s"', 'unit = "furlong/s"'),
    "x[1] is not a parameter of the model with the type and unit of x[1]":
        GOOD.replace('start = 0.0\ndescription = "position', 'start = "x"\ndescription = "position'),
    "k[1] is not a parameter of the model with the type and unit": GOOD.replace(
        'start = 0.0\ndescription = "position', 'start = "k"\ndescription = "position'),
    "2 values for 3 elements": GOOD.replace("size = 2\nvr = 10", "size = 3\nvr = 10").replace(
        "start = 0.0\ndescription = \"position", "start = [0.0, 1.0]\ndescription = \"position"),
}


def probe(tmp_path, body: str):
    folder = tmp_path / "fmus" / "Probe"
    folder.mkdir(parents=True)
    (folder / "model.toml").write_text(HEAD + body)
    shutil.copy(ROOT / "fmus" / "fmus.toml", tmp_path / "fmus")
    shutil.copy(ROOT / "pyproject.toml", tmp_path)
    return subprocess.run([sys.executable, "-m", "fmus.generate", "build", str(folder), str(tmp_path / "gen")],
                          capture_output=True, text=True, cwd=ROOT)


@pytest.mark.parametrize("expected", sorted(BAD))
def test_malformed_table_is_refused_in_one_line(tmp_path, expected):
    run = probe(tmp_path, BAD[expected])
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "model.toml" in lines[0], run.stderr
    assert expected in lines[0], lines[0]
    assert "Traceback" not in run.stderr


def test_a_new_table_generates_config_variables_and_both_model_descriptions(tmp_path):
    run = probe(tmp_path, GOOD)
    assert run.returncode == 0, run.stderr
    gen = tmp_path / "gen"
    config = (gen / "config.h").read_text()
    assert "VR_x1 = 10," in config and "#define N_STATES 2" in config and "#define N_REALS 14" in config
    assert '[VR_k] = {"k", VAR_PARAMETER, 2.0, 0.0, INFINITY, true, false},' in (gen / "variables.c").read_text()
    xml2 = (gen / "modelDescription.xml").read_text()
    assert 'derivative="2"' in xml2 and '<Unknown index="4" dependencies="1 2"/>' in xml2
    xml3 = (gen / "fmi3" / "modelDescription.xml").read_text()
    assert '<ContinuousStateDerivative valueReference="12" dependencies="0 10"/>' in xml3


X0 = """
[[variable]]
name = "x0"
size = 2
vr = 20
causality = "parameter"
unit = "m"
start = [0.5, 0.25]
description = "initial position {i}"
"""


def test_a_state_takes_its_start_value_from_a_parameter(tmp_path):
    """start = "x0": x's declared start is x0's, and the C table links the two."""
    body = GOOD.replace('start = 0.0\ndescription = "position', 'start = "x0"\ndescription = "position')
    run = probe(tmp_path, X0 + body)
    assert run.returncode == 0, run.stderr
    gen = tmp_path / "gen"
    assert "#define N_START_LINKS 2" in (gen / "config.h").read_text()
    assert "START_LINKS[DIM(N_START_LINKS)][2] = {{VR_x1, VR_x01}, {VR_x2, VR_x02}};" in (gen / "variables.c").read_text()
    xml2 = (gen / "modelDescription.xml").read_text()
    assert 'name="x[2]"' in xml2 and '<Real unit="m" start="0.25"/>' in xml2
