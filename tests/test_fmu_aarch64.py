"""The FMI 3.0 aarch64-linux binaries, run under qemu-aarch64, reproduce the x86_64 ones.

tests/driver/fmi_driver.c, built for aarch64 Linux by zig (`make drivers`), loads each FMU's
binaries/aarch64-linux library under qemu-user with the aarch64 glibc of the Debian package
libc6-arm64-cross (tests/support/fmu_drivers.py). The arm (constant torque), drive and fault cases of
tests/fmi_ctypes_run.py, 5 s at 1 ms, must agree with the x86_64-linux binary run natively to
1e-12. Both are compiled with -ffp-contract=off, so aarch64's fused multiply-add does not
change the arithmetic.

Skipped, with the reason, when qemu-aarch64 or the aarch64 glibc is missing; `.ci/run`
installs both.
"""

from __future__ import annotations

import numpy as np
import pytest

from support.fmi_ctypes_run import CASES
from support.fmu_drivers import build_drivers, trajectory

pytestmark = pytest.mark.fmu_tools

AGREEMENT = 1e-12


@pytest.fixture(scope="module", autouse=True)
def drivers():
    build_drivers(["aarch64-linux"])


@pytest.mark.parametrize("name", sorted(CASES))
def test_aarch64_linux_under_qemu_reproduces_x86_64_linux(name, tmp_path):
    x86_64 = trajectory(name, "x86_64-linux", True, tmp_path)
    aarch64 = trajectory(name, "aarch64-linux", True, tmp_path)
    difference = float(np.max(np.abs(aarch64 - x86_64)))
    print(f"{name} FMI 3.0: aarch64-linux under qemu vs x86_64-linux, {len(x86_64)} steps: "
          f"max |difference| = {difference:.3g}")
    assert difference <= AGREEMENT
