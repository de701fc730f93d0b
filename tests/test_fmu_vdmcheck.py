"""VDMCheck2, the INTO-CPS formal model of the FMI 2.0 standard, finds no error in any FMI 2.0
model description: the FMUs of fmus/dist/ and the exported family of fmus/dist/exported/.

Both of its checkers run on each archive: VDMCheck (the static model, fmi2-static-model/) and
VDMCheckPlus (the rule model, fmi2-rule-model/). tools/fetch_vdmcheck.sh fetches them once from
Maven Central into ~/.cache/aftc-cosim/vdmcheck2-1.1.3; they need java (and mvn for the fetch).
A description with a known breach is refused, so that a silent checker cannot pass.
No FMI 3.0 VDMCheck is on Maven Central; tests/test_fmu_model_structure.py checks the FMI 3.0
descriptions' InitialUnknowns.
"""

from __future__ import annotations

import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from conftest import DIST, MODELS, PLANTS, ROOT

pytestmark = pytest.mark.fmu_tools

CHECKERS = ("VDMCheck", "VDMCheckPlus")
FMUS = [DIST / f"{m}.fmu" for m in MODELS] + [DIST / "exported" / f"{m}.fmu" for m in PLANTS]


@pytest.fixture(scope="module")
def vdmcheck() -> Path:
    """vdmcheck2.jar in its cached folder, fetched once."""
    for tool, package in (("java", "default-jre-headless"), ("mvn", "maven")):
        if shutil.which(tool) is None:
            pytest.skip(f"{tool} is not installed (Debian package {package})")
    run = subprocess.run([str(ROOT / "tools" / "fetch_vdmcheck.sh")], capture_output=True, text=True)
    if run.returncode != 0:
        pytest.fail(f"tools/fetch_vdmcheck.sh failed: {run.stderr.strip()}")
    return Path(run.stdout.strip()) / "vdmcheck2.jar"


def check(jar: Path, checker: str, target: Path) -> tuple[int, list[str]]:
    """Exit code and the lines of VDMCheck2's report on an .fmu or .xml, notes left out."""
    run = subprocess.run(["java", "-cp", str(jar), checker, str(target)],
                         capture_output=True, text=True, timeout=300)
    lines = [line for line in (run.stdout + run.stderr).splitlines()
             if line.strip() and not line.startswith(("FMU has no", "Checking"))]
    return run.returncode, lines


@pytest.mark.parametrize("path", FMUS, ids=lambda p: str(p.relative_to(DIST)))
def test_vdmcheck2_finds_no_error(vdmcheck, path):
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus`")
    for checker in CHECKERS:
        code, lines = check(vdmcheck, checker, path)
        assert code == 0 and lines == ["No errors found."], f"{checker} {path.name}:\n" + "\n".join(lines)


@pytest.mark.parametrize("checker", CHECKERS)
def test_vdmcheck2_reports_a_breach(vdmcheck, checker, tmp_path):
    """The drive's description with its first output left out of <Outputs> (FMI 2.0, 2.2.8)."""
    with zipfile.ZipFile(DIST / "HarmonicDrive.fmu") as archive:
        text = archive.read("modelDescription.xml").decode()
    outputs = text.index("<Outputs>")
    first = text.index("<Unknown", outputs)
    broken = tmp_path / "modelDescription.xml"
    broken.write_text(text[:first] + text[text.index("/>", first) + 2:])
    code, lines = check(vdmcheck, checker, broken)
    assert code != 0 and lines[-1] == "Errors found.", lines
    assert any("Outputs section does not match output variables" in line for line in lines), lines
