"""The win64 DLLs, run for real under Wine, reproduce the linux64 binaries.

tests/driver/fmi_driver.c is built twice by `make drivers`: natively (dlopen) and with
mingw-w64 as a Windows program (LoadLibrary). Each FMU's case runs through the Windows driver
and its binaries/win64 DLL under Wine, and through the native driver and its binaries/linux64
library; the two trajectories must agree to 1e-12 (the arm: constant torque, 5 s at 1 ms). The
same for the FMI 3.0 twins' x86_64-windows and x86_64-linux binaries.
The DLLs export the 44 FMI functions only and import only KERNEL32 and msvcrt.

Skipped, with the reason, when the FMUs carry no win64 binary (no cross compiler when they
were built) or Wine is missing; `.ci/run` installs both.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from conftest import DIST, ROOT
from support.fmi_ctypes_run import CASES
from support.fmu_helpers import model_description, unzipped
from test_fmu_symbols import fmi2_function_names

DRIVERS = ROOT / "fmus" / "build" / "driver"
WINE_PREFIX = ROOT / "fmus" / "build" / "wine"
AGREEMENT = 1e-12
STOP, STEP = 5.0, 1e-3


def dll(name: str):
    return unzipped(name) / "binaries" / "win64" / f"{name}.dll"


@pytest.fixture(scope="module")
def drivers():
    missing = [m for m in CASES if not dll(m).exists()]
    if missing:
        pytest.skip(f"no binaries/win64 in {', '.join(missing)}: the FMUs were built without "
                    "x86_64-w64-mingw32-gcc (Debian package gcc-mingw-w64-x86-64)")
    if shutil.which("wine") is None:
        pytest.skip("wine is not installed (Debian packages wine, wine64)")
    build = subprocess.run(["make", "--no-print-directory", "-o", ".venv/.installed", "drivers"],
                           cwd=ROOT, capture_output=True, text=True, timeout=600)
    if build.returncode != 0:
        pytest.fail(f"`make drivers` failed:\n{build.stdout}\n{build.stderr}")
    return DRIVERS


def fmi3_binary(name: str, platform: str, tmp_path):
    with zipfile.ZipFile(DIST / "fmi3" / f"{name}.fmu") as archive:
        member = f"binaries/{platform}/{name}.{'dll' if 'windows' in platform else 'so'}"
        if member not in archive.namelist():
            pytest.skip(f"fmi3/{name}.fmu has no {member}")
        return archive.extract(member, tmp_path)


def arguments(name: str, library) -> list[str]:
    inputs, outputs = CASES[name]
    return [str(library), model_description(name).guid, repr(STOP), repr(STEP),
            *(f"{vr}={value!r}" for vr, value in inputs.items()), "--", *map(str, outputs)]


def trajectory(command: list[str], env=None) -> np.ndarray:
    run = subprocess.run(command, capture_output=True, text=True, timeout=300, env=env)
    assert run.returncode == 0, f"{' '.join(command[:2])}: exit {run.returncode}\n{run.stderr[-2000:]}"
    return np.loadtxt(run.stdout.splitlines(), delimiter=",")


@pytest.mark.parametrize("name", sorted(CASES))
def test_win64_dll_under_wine_reproduces_linux64(drivers, name):
    env = dict(os.environ, WINEPREFIX=str(WINE_PREFIX), WINEDEBUG="-all")
    linux = trajectory([str(drivers / "fmi_driver"),
                        *arguments(name, unzipped(name) / "binaries" / "linux64" / f"{name}.so")])
    windows = trajectory(["wine", str(drivers / "fmi_driver.exe"), *arguments(name, dll(name))], env)
    assert windows.shape == linux.shape == (round(STOP / STEP), 1 + len(CASES[name][1]))
    difference = float(np.max(np.abs(windows - linux)))
    print(f"{name}: win64 under Wine vs linux64, {len(linux)} steps: max |difference| = {difference:.3g}")
    assert difference <= AGREEMENT


@pytest.mark.parametrize("name", sorted(CASES))
def test_fmi3_x86_64_windows_under_wine_reproduces_x86_64_linux(drivers, name, tmp_path):
    env = dict(os.environ, WINEPREFIX=str(WINE_PREFIX), WINEDEBUG="-all")
    linux = trajectory([str(drivers / "fmi_driver"), "--fmi3",
                        *arguments(name, fmi3_binary(name, "x86_64-linux", tmp_path))])
    windows = trajectory(["wine", str(drivers / "fmi_driver.exe"), "--fmi3",
                          *arguments(name, fmi3_binary(name, "x86_64-windows", tmp_path))], env)
    assert windows.shape == linux.shape == (round(STOP / STEP), 1 + len(CASES[name][1]))
    difference = float(np.max(np.abs(windows - linux)))
    print(f"{name} FMI 3.0: x86_64-windows under Wine vs x86_64-linux: max |difference| = {difference:.3g}")
    assert difference <= AGREEMENT


@pytest.mark.parametrize("name", sorted(CASES))
def test_win64_dll_exports_fmi_only_and_imports_kernel32_and_msvcrt(drivers, name):
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    if objdump is None:
        pytest.skip("x86_64-w64-mingw32-objdump is not installed")
    dump = subprocess.run([objdump, "-p", str(dll(name))], capture_output=True, text=True,
                          check=True).stdout
    imports = set(re.findall(r"DLL Name: (\S+)", dump))
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = set(re.findall(r"\]\s+(\w+)", table))
    assert {i.lower() for i in imports} == {"kernel32.dll", "msvcrt.dll"}, imports
    assert exports == fmi2_function_names(), sorted(exports ^ fmi2_function_names())
