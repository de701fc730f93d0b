"""Two builds of the same sources give FMUs with the same sha256.

`make` builds the arm's FMI 2.0 and FMI 3.0 FMUs and its exported twin a second time, into a
temporary build and dist folder three levels deeper than the checkout's (BUILD=..., DIST=...),
and the archives must be byte for byte those of the checkout's own build (fmus/dist, made
first if it is not up to date): the binaries carry no path or time (zig, -s, the macOS install
name @rpath/<Model>.dylib), and tools/fmu_zip.py writes sorted entries with one date and fixed
permissions. The archive itself is checked against what a zip reader sees, and the tool refuses
bad arguments with exit code 2.
"""

from __future__ import annotations

import hashlib
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT

pytestmark = pytest.mark.slow

ZIP = ROOT / "tools" / "fmu_zip.py"
TARGETS = ("TwoLinkArm.fmu", "fmi3/TwoLinkArm.fmu", "exported/TwoLinkArm.fmu")


def build(folder=None) -> dict[str, str]:
    """The targets' sha256, built into ``folder``'s build and dist (None: the checkout's)."""
    dist = ROOT / "fmus" / "dist" if folder is None else folder / "dist"
    where = [] if folder is None else [f"BUILD={folder / 'build'}", f"DIST={dist}"]
    run = subprocess.run(["make", "--no-print-directory", "-o", ".venv/.installed", *where,
                          *(str(dist / t) for t in TARGETS)],
                         cwd=ROOT, capture_output=True, text=True, timeout=1200)
    assert run.returncode == 0, f"make failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    return {t: hashlib.sha256((dist / t).read_bytes()).hexdigest() for t in TARGETS}


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    deeper = tmp_path_factory.mktemp("second") / "one" / "level" / "deeper"
    deeper.mkdir(parents=True)
    return deeper, build(), build(deeper)


def test_two_builds_give_the_same_sha256(builds):
    _, first, second = builds
    for target in TARGETS:
        print(f"{target}: {first[target]}")
    assert first == second


def test_entries_are_sorted_with_one_date_and_fixed_permissions(builds):
    folder, _, _ = builds
    with zipfile.ZipFile(folder / "dist" / "fmi3" / "TwoLinkArm.fmu") as archive:
        infos = archive.infolist()
    names = [i.filename for i in infos]
    assert names == sorted(names) and "modelDescription.xml" in names
    assert len({i.date_time for i in infos}) == 1
    modes = {i.filename: i.external_attr >> 16 for i in infos}
    assert all(m == (0o40755 if n.endswith("/") else 0o100644) for n, m in modes.items()), modes


@pytest.mark.parametrize("arguments, message", [
    (["out.fmu", "no-such-folder"], "no-such-folder: not a folder"),
    (["out.fmu", ".", "--date", "yesterday"], "--date 'yesterday': expected YYYY-MM-DDTHH:MM:SSZ"),
    (["out.fmu"], "usage: fmu_zip.py"),
])
def test_bad_arguments_exit_2_with_one_line(tmp_path, arguments, message):
    run = subprocess.run([sys.executable, str(ZIP), *arguments], cwd=tmp_path, capture_output=True,
                         text=True)
    assert run.returncode == 2 and message in run.stderr and run.stderr.count("\n") == 1, run.stderr
    assert not (tmp_path / "out.fmu").exists()
