"""The Windows DLLs, run for real under Wine, reproduce the Linux binaries.

tests/driver/fmi_driver.c is built natively (dlopen) and as a Windows program (LoadLibrary) by
`make drivers` (tests/support/fmu_drivers.py). Each FMU's case runs through the Windows driver and its
binaries/win64 DLL under Wine, and through the native driver and its binaries/linux64
library; the two trajectories must agree to 1e-12 (the arm: constant torque, 5 s at 1 ms). The
same for the FMI 3.0 twins' x86_64-windows and x86_64-linux binaries. What the DLLs export and
import is checked in tests/test_fmu_platforms.py.

Skipped, with the reason, when Wine is missing; `.ci/run` installs it.
"""

from __future__ import annotations

import numpy as np
import pytest

from support.fmi_ctypes_run import CASES
from support.fmu_drivers import build_drivers, persistent_wineserver, trajectory

pytestmark = pytest.mark.fmu_tools

AGREEMENT = 1e-12


@pytest.fixture(scope="module", autouse=True)
def drivers():
    """The drivers built, and one wineserver for the module's runs."""
    build_drivers(["x86_64-windows"])
    with persistent_wineserver():
        yield


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_windows_dll_under_wine_reproduces_linux(name, fmi3, tmp_path):
    linux = trajectory(name, "x86_64-linux", fmi3, tmp_path)
    windows = trajectory(name, "x86_64-windows", fmi3, tmp_path)
    difference = float(np.max(np.abs(windows - linux)))
    print(f"{name} FMI {'3.0' if fmi3 else '2.0'}: x86_64-windows under Wine vs x86_64-linux, "
          f"{len(linux)} steps: max |difference| = {difference:.3g}")
    assert difference <= AGREEMENT
