"""Run an FMU's binary for one platform through tests/driver/fmi_driver.c, built for it.

`make drivers` builds the driver three times: for this machine (dlopen), for Windows (run
under Wine, LoadLibrary) and for aarch64 Linux (run under qemu-aarch64, with the aarch64 glibc
of the Debian package libc6-arm64-cross). `trajectory` runs one model's case of
tests/fmi_ctypes_run.py (CASES) with one platform's binary from the FMU and returns the time
and the outputs after every step.
"""

from __future__ import annotations

import contextlib

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import DIST, ROOT
from support.fmi_ctypes_run import CASES
from support.fmu_helpers import model_description

DRIVERS = ROOT / "fmus" / "build" / "driver"
WINE_PREFIX = ROOT / "fmus" / "build" / "wine"
AARCH64_GLIBC = Path("/usr/aarch64-linux-gnu")
STOP, STEP = 5.0, 1e-3
FMI2_FOLDERS = {"x86_64-linux": "linux64", "x86_64-windows": "win64"}
"""FMI 3.0 platform name -> FMI 2.0 binaries/ folder, for the platforms both have."""


def _missing_tool(platform: str) -> str | None:
    if platform == "x86_64-windows" and shutil.which("wine") is None:
        return "wine is not installed (Debian packages wine, wine64)"
    if platform == "aarch64-linux":
        if shutil.which("qemu-aarch64") is None:
            return "qemu-aarch64 is not installed (Debian package qemu-user)"
        if not (AARCH64_GLIBC / "lib" / "libc.so.6").exists():
            return f"no aarch64 glibc in {AARCH64_GLIBC} (Debian package libc6-arm64-cross)"
    return None


def build_drivers(platforms) -> None:
    """Skip when a platform's runner is missing, else `make drivers` (fail if it fails)."""
    for platform in platforms:
        reason = _missing_tool(platform)
        if reason:
            pytest.skip(reason)
    build = subprocess.run(["make", "--no-print-directory", "-o", ".venv/.installed", "drivers"],
                           cwd=ROOT, capture_output=True, text=True, timeout=900)
    if build.returncode != 0:
        pytest.fail(f"`make drivers` failed:\n{build.stdout}\n{build.stderr}")


def _wine_environment() -> dict:
    return dict(os.environ, WINEPREFIX=str(WINE_PREFIX), WINEDEBUG="-all")


@contextlib.contextmanager
def persistent_wineserver():
    """One wineserver for the prefix while the block runs (``wineserver -p``), with the prefix
    booted (``wineboot``), so that each Wine start in it finds the server and its services up
    instead of starting them; ``wineserver -k`` ends them. They hold no pipe of the caller's."""
    env = _wine_environment()
    WINE_PREFIX.mkdir(parents=True, exist_ok=True)
    detached = dict(env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                    start_new_session=True, timeout=300)
    subprocess.run(["wineserver", "-p"], check=True, **detached)
    subprocess.run(["wine", "wineboot"], check=True, **detached)
    try:
        yield
    finally:
        subprocess.run(["wineserver", "-k"], **detached)


def _command(platform: str) -> tuple[list[str], dict | None]:
    if platform == "x86_64-windows":
        return ["wine", str(DRIVERS / "fmi_driver.exe")], _wine_environment()
    if platform == "aarch64-linux":
        return ["qemu-aarch64", "-L", str(AARCH64_GLIBC), str(DRIVERS / "fmi_driver-aarch64")], None
    return [str(DRIVERS / "fmi_driver")], None


def binary(name: str, platform: str, fmi3: bool, folder: Path) -> Path:
    """Extract ``name``'s binary for ``platform`` from its FMU into ``folder``."""
    fmu = DIST / "fmi3" / f"{name}.fmu" if fmi3 else DIST / f"{name}.fmu"
    directory = platform if fmi3 else FMI2_FOLDERS[platform]
    member = f"binaries/{directory}/{name}.{'dll' if 'windows' in platform else 'so'}"
    with zipfile.ZipFile(fmu) as archive:
        if member not in archive.namelist():
            pytest.fail(f"{fmu.name} has no {member}: run `make fmus`")
        return Path(archive.extract(member, folder / ("fmi3" if fmi3 else "fmi2")))


def trajectory(name: str, platform: str, fmi3: bool, folder: Path) -> np.ndarray:
    """Time and outputs after every step of ``name``'s case, run with ``platform``'s binary."""
    inputs, outputs = CASES[name]
    prefix, env = _command(platform)
    command = [*prefix, *(["--fmi3"] if fmi3 else []), str(binary(name, platform, fmi3, folder)),
               model_description(name).guid, repr(STOP), repr(STEP),
               *(f"{vr}={value!r}" for vr, value in inputs.items()), "--", *map(str, outputs)]
    run = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
    assert run.returncode == 0, f"{' '.join(command[:3])}: exit {run.returncode}\n{run.stderr[-2000:]}"
    rows = np.loadtxt(run.stdout.splitlines(), delimiter=",")
    assert rows.shape == (round(STOP / STEP), 1 + len(outputs)), rows.shape
    return rows
