"""A non-editable install works: the wheel carries the compiled kernel and the entry points,
and `cosim run` runs from it (`pip install .` into a fresh environment)."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--no-build-isolation", "--wheel-dir", str(out), str(ROOT)],
                   check=True, capture_output=True)
    [path] = out.glob("aftc_cosim-*.whl")
    return path


def test_the_wheel_carries_the_kernel_and_the_plugins(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    assert any(n.startswith("cosim/engine/_kernel") and n.endswith(".so") for n in names)
    points = next(n for n in names if n.endswith("entry_points.txt"))
    text = zipfile.ZipFile(wheel).read(points).decode()
    assert "reference57 = cosim.aftc.references:Reference57" in text
    assert "metrics = cosim.aftc.indexes:SECTION" in text


def test_cosim_runs_from_the_installed_wheel(wheel, tmp_path):
    """Installed into a folder of its own (the dependencies from this environment), the package
    imports from there, not from the checkout, and runs the Section 5 scenario."""
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target",
                    str(target), str(wheel)], check=True, capture_output=True)
    env = dict(os.environ, PYTHONPATH=str(target))
    code = ("import sys, cosim; from cosim.cli import main; print(cosim.__file__); "
            f"sys.exit(main(['run', {str(ROOT / 'scenarios' / 'section5.yaml')!r}, '--set', "
            f"'time.stop=1', '--out', {str(tmp_path / 'out')!r}, '--no-progress']))")
    done = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[0].startswith(str(target))
    assert "Ep" in done.stdout and (tmp_path / "out" / "summary.json").is_file()
