"""No leaked internals: each FMU binary exports the 44 FMI 2.0 functions and nothing else.

- `nm -D` of each linux64 binary lists exactly the FMI 2.0 function names, read from the
  standard's fmi2FunctionTypes.h (the `fmi2...TYPE` typedefs) that fmpy ships.
- The three binaries loaded RTLD_GLOBAL into one process (where a leaked symbol of one FMU
  would interpose on another's) give bit-identical results to each loaded on its own.
- The three source FMUs, compiled with FMI2_FUNCTION_PREFIX=<Model>_ into one shared library,
  link without a duplicate symbol, export only prefixed FMI names, and run bit-identically to
  the binaries.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import fmpy
import pytest

from conftest import MODELS, ROOT
from support.fmi_ctypes_run import CASES, run
from support.fmu_helpers import model_description, unzipped

RUNNER = ROOT / "tests" / "support" / "fmi_ctypes_run.py"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"


def fmi2_function_names() -> set[str]:
    text = (FMI_HEADERS / "fmi2FunctionTypes.h").read_text()
    names = {m[:-len("TYPE")] for m in re.findall(r"\b(fmi2\w+TYPE)\b", text)}
    assert len(names) == 44, sorted(names)
    return names


def binary(name: str) -> str:
    return str(unzipped(name) / "binaries" / "linux64" / f"{name}.so")


def exported(library: str) -> set[str]:
    out = subprocess.run(["nm", "-D", "--defined-only", library], capture_output=True, text=True,
                         check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def runs(prefixes: dict[str, str] | None = None, library: str | None = None) -> list[list]:
    return [[m, library or binary(m), (prefixes or {}).get(m, ""), model_description(m).guid]
            for m in CASES]


@pytest.fixture(scope="module")
def alone() -> dict:
    """Each model's case, its binary loaded on its own (ctypes' default RTLD_LOCAL)."""
    return {m: run(lib, prefix, m, guid) for m, lib, prefix, guid in runs()}


@pytest.mark.parametrize("name", MODELS)
def test_binary_exports_only_the_fmi_functions(name):
    symbols = exported(binary(name))
    print(f"{name}: {len(symbols)} exported symbols")
    assert symbols == fmi2_function_names(), sorted(symbols ^ fmi2_function_names())


def test_three_fmus_loaded_rtld_global_give_unchanged_results(alone):
    proc = subprocess.run([sys.executable, str(RUNNER), "--global", json.dumps(runs())],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    together = json.loads(proc.stdout)
    for model in CASES:
        assert together[model] == alone[model], model


def test_source_fmus_with_prefixes_link_into_one_library(alone, tmp_path):
    cc = os.environ.get("CC", "cc")
    objects = []
    for model in CASES:
        sources = tmp_path / model
        shutil.copytree(unzipped(model) / "sources", sources)
        obj = tmp_path / f"{model}.o"
        subprocess.run([cc, "-std=c99", "-O2", "-fPIC", "-Wall", "-Wextra", "-Werror", "-pedantic",
                        f"-DFMI2_FUNCTION_PREFIX={model}_", f"-I{sources}", "-c",
                        str(sources / "fmu2.c"), "-o", str(obj)], check=True)
        objects.append(str(obj))
    library = str(tmp_path / "libaftc_fmus.so")
    link = subprocess.run([cc, "-shared", "-o", library, *objects, "-lm"], capture_output=True,
                          text=True)
    assert link.returncode == 0, link.stderr
    expected = {f"{m}_{f}" for m in CASES for f in fmi2_function_names()}
    assert exported(library) == expected
    prefixes = {m: f"{m}_" for m in CASES}
    for model, lib, prefix, guid in runs(prefixes, library):
        assert run(lib, prefix, model, guid) == alone[model], model
