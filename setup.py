"""The compiled and built parts of the package: the kernel, and the FMUs and scenarios it ships.

``kernel.c`` and ``text.c`` are a plain C library loaded with ctypes (it has no Python API),
built by setuptools as the extension ``cosim.engine._kernel`` so that ``pip install .`` and
``pip install -e .`` both produce it. On x86-64 Linux with the ``ziglang`` package installed
it is compiled by ``zig cc`` for glibc 2.17, the baseline of the FMUs, so that a wheel is
manylinux2014 (``auditwheel show``); ``CC`` set in the environment takes precedence.

A wheel (``pip wheel .``, not an editable install) also carries the FMUs ``make fmus`` builds,
in ``cosim/data/fmus/``, and the scenarios and campaigns in ``cosim/data/scenarios/``, their
FMU paths replaced by the shipped FMUs' names (:mod:`cosim.engine.shipped`). Everything else
is in pyproject.toml.
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
GLIBC_TARGET = "x86_64-linux-gnu.2.17"
"""zig's target for the kernel: the FMUs' glibc baseline (manylinux2014)."""

BUILD_ENV_NOISE = ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "PYTHONPATH", "PYTHONNOUSERSITE", "PYTHONHOME")
"""Variables of pip's build environment (or of a calling make) that must not reach ``make fmus``."""


def zig_cc():
    """The ``zig cc`` command for the kernel, or None (not x86-64 Linux, or no ziglang)."""
    if sysconfig.get_platform() != "linux-x86_64":
        return None
    try:
        import ziglang  # noqa: F401  (only its presence matters)
    except ImportError:
        return None
    return f"{sys.executable} -m ziglang cc -target {GLIBC_TARGET}"


class BuildKernel(build_ext):
    """``build_ext`` with zig cc for the glibc baseline, unless ``CC`` is set."""

    def run(self):
        compiler = None if "CC" in os.environ else zig_cc()
        if compiler:
            os.environ["CC"] = compiler
            os.environ["LDSHARED"] = f"{compiler} -shared"
        super().run()


class BuildWithData(build_py):
    """``build_py`` that also puts the FMUs and scenarios into the package of a wheel."""

    def run(self):
        super().run()
        if not self.editable_mode:
            bundle(Path(self.build_lib) / "cosim" / "data")


def bundle(data: Path) -> None:
    """Build the FMUs with the Makefile and copy them and the scenarios into ``data``."""
    env = {k: v for k, v in os.environ.items() if k not in BUILD_ENV_NOISE}
    subprocess.run(["make", "-j2", "fmus"], cwd=ROOT, env=env, check=True)
    sys.path.insert(0, str(ROOT / "python"))
    from cosim.engine.shipped import name_fmus  # the standard library only
    shutil.rmtree(data, ignore_errors=True)
    dist = ROOT / "fmus" / "dist"
    for fmu in sorted(dist.rglob("*.fmu")):
        target = data / "fmus" / fmu.relative_to(dist)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(fmu, target)
    scenarios = ROOT / "scenarios"
    for file in sorted(p for p in scenarios.rglob("*") if p.is_file()):
        target = data / "scenarios" / file.relative_to(scenarios)
        target.parent.mkdir(parents=True, exist_ok=True)
        if file.suffix == ".yaml":
            target.write_text(name_fmus(file.read_text(encoding="utf-8"), file.parent, dist),
                              encoding="utf-8")
        else:
            shutil.copyfile(file, target)


setup(
    cmdclass={"build_ext": BuildKernel, "build_py": BuildWithData},
    ext_modules=[Extension(
        "cosim.engine._kernel",
        sources=["python/cosim/engine/kernel.c", "python/cosim/engine/text.c"],
        extra_compile_args=["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"],
        libraries=["m"],
    )],
)
