"""VDMCheck2, the INTO-CPS formal model of the FMI 2.0 standard, finds no error in any FMI 2.0
model description: the FMUs of fmus/dist/ and the exported family of fmus/dist/exported/.

Both of its checkers judge each description: VDMCheck (the static model, fmi2-static-model/)
and VDMCheckPlus (the rule model, fmi2-rule-model/). tools/fetch_vdmcheck.sh fetches them once
from Maven Central into ~/.cache/aftc-cosim/vdmcheck2-1.1.3; they need java (and mvn for the
fetch). The checkers' own steps run once for every description together (tests/support/vdmcheck.py:
one xsd2vdm, one VDMJ per checker); a description with a known breach is in the same run, and
its report there must be the lines the checkers themselves print for it, so that neither a
silent checker nor a batch that differs from the tools can pass.
No FMI 3.0 VDMCheck is on Maven Central; tests/test_fmu_model_structure.py checks the FMI 3.0
descriptions' InitialUnknowns.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from conftest import DIST, MODELS, PLANTS, ROOT
from support import vdmcheck

pytestmark = pytest.mark.fmu_tools

CHECKERS = tuple(vdmcheck.CHECKERS)
FMUS = [DIST / f"{m}.fmu" for m in MODELS] + [DIST / "exported" / f"{m}.fmu" for m in PLANTS]
BREACH = "breach"
"""The value name of the drive's description with its first output left out of <Outputs>."""


@pytest.fixture(scope="module")
def vdmcheck_folder() -> Path:
    """The cached VDMCheck2 folder (vdmcheck2.jar and its models), fetched once."""
    for tool, package in (("java", "default-jre-headless"), ("mvn", "maven")):
        if shutil.which(tool) is None:
            pytest.skip(f"{tool} is not installed (Debian package {package})")
    run = subprocess.run([str(ROOT / "tools" / "fetch_vdmcheck.sh")], capture_output=True, text=True)
    if run.returncode != 0:
        pytest.fail(f"tools/fetch_vdmcheck.sh failed: {run.stderr.strip()}")
    return Path(run.stdout.strip())


def value_name(path: Path) -> str:
    return "md_" + "_".join(path.relative_to(DIST).with_suffix("").parts)


def breached(folder: Path) -> Path:
    """The drive's description with its first output left out of <Outputs> (FMI 2.0, 2.2.8)."""
    with zipfile.ZipFile(DIST / "HarmonicDrive.fmu") as archive:
        text = archive.read("modelDescription.xml").decode()
    outputs = text.index("<Outputs>")
    first = text.index("<Unknown", outputs)
    path = folder / BREACH / "modelDescription.xml"
    path.parent.mkdir()
    path.write_text(text[:first] + text[text.index("/>", first) + 2:])
    return path


@pytest.fixture(scope="module")
def reports(vdmcheck_folder, tmp_path_factory) -> dict[str, dict[str, list[str]]]:
    """Each checker's report on every description (by value name), from one run of each."""
    out = tmp_path_factory.mktemp("vdmcheck")
    xml = {BREACH: breached(out)}
    for path in FMUS:
        if not path.exists():
            pytest.fail(f"{path} is missing: run `make fmus`")
        with zipfile.ZipFile(path) as archive:
            names = archive.namelist()
            # VDMCheck2 checks these too when an archive has them; ours have none
            assert not {"sources/buildDescription.xml", "terminalsAndIcons/terminalsAndIcons.xml"} & set(names)
            folder = out / value_name(path)
            folder.mkdir()
            (folder / "modelDescription.xml").write_bytes(archive.read("modelDescription.xml"))
        xml[value_name(path)] = folder / "modelDescription.xml"
    values = vdmcheck.convert(vdmcheck_folder, xml, out)
    with ThreadPoolExecutor(len(CHECKERS)) as pool:
        runs = {c: pool.submit(vdmcheck.evaluate, vdmcheck_folder, c, values, out) for c in CHECKERS}
        return {c: run.result() for c, run in runs.items()}


@pytest.mark.parametrize("path", FMUS, ids=lambda p: str(p.relative_to(DIST)))
def test_vdmcheck2_finds_no_error(reports, path):
    for checker in CHECKERS:
        lines = reports[checker][value_name(path)]
        assert lines == ["No errors found."], f"{checker} {path.name}:\n" + "\n".join(lines)


def tool_report(folder: Path, checker: str, target: Path) -> tuple[int, list[str]]:
    """Exit code and the lines of the checker's own report on an .xml, notes left out."""
    run = subprocess.run(["java", "-cp", str(folder / "vdmcheck2.jar"), checker, str(target)],
                         capture_output=True, text=True, timeout=300)
    lines = [line for line in (run.stdout + run.stderr).splitlines()
             if line.strip() and not line.startswith(("FMU has no", "Checking"))]
    return run.returncode, lines


def without_file_names(lines: list[str]) -> list[str]:
    """Locations with the line only: the checker names its temporary copy of the file."""
    return [re.sub(r'at "?[^":\s]+:(\d+)"?', r"at line \1", line) for line in lines]


@pytest.mark.parametrize("checker", CHECKERS)
def test_vdmcheck2_reports_a_breach(reports, vdmcheck_folder, checker, tmp_path):
    """The checker itself refuses the breach, and the run of every description gave the
    breach the same report."""
    target = breached(tmp_path)
    code, lines = tool_report(vdmcheck_folder, checker, target)
    assert code != 0 and lines[-1] == "Errors found.", lines
    assert any("Outputs section does not match output variables" in line for line in lines), lines
    assert without_file_names(reports[checker][BREACH]) == without_file_names(lines)
