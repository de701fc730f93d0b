"""The compiled part of the package: the master's kernel of FMU calls and the time series' text.

``kernel.c`` and ``text.c`` are a plain C library loaded with ctypes (it has no Python API),
built by setuptools as the extension ``cosim.engine._kernel`` so that ``pip install .`` and
``pip install -e .`` both produce it. Everything else is in pyproject.toml.
"""

from setuptools import Extension, setup

setup(ext_modules=[Extension(
    "cosim.engine._kernel",
    sources=["python/cosim/engine/kernel.c", "python/cosim/engine/text.c"],
    extra_compile_args=["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"],
    libraries=["m"],
)])
