"""Randomized FMI call sequences under AddressSanitizer and UndefinedBehaviorSanitizer.

tests/fuzz/fmi_fuzz.c is linked directly with the glue and one model (plants and controllers) by `make asan`
(fmus/build/asan/fuzz_<Model>). Each fuzzer runs for a few seeds; it must exit 0 and the
sanitizers must report nothing (memory errors, undefined behaviour, leaks at exit).
"""

from __future__ import annotations

import os
import subprocess

import pytest

from conftest import MODELS, ROOT

pytestmark = pytest.mark.slow


SEEDS = (1, 2, 3, 4)
ITERATIONS = 20_000
FUZZERS = ROOT / "fmus" / "build" / "asan"
SANITIZER_MARKS = ("runtime error", "AddressSanitizer", "LeakSanitizer")


@pytest.fixture(scope="module")
def fuzzers():
    """Build (or bring up to date) the sanitizer binaries with the Makefile's `asan` target.

    ``-o .venv/.installed``: a test must not reinstall the virtual environment as a side effect.
    """
    build = subprocess.run(["make", "--no-print-directory", "-o", ".venv/.installed", "asan"],
                           cwd=ROOT, capture_output=True, text=True, timeout=600)
    if build.returncode != 0:
        pytest.fail(f"`make asan` failed:\n{build.stdout}\n{build.stderr}")
    return FUZZERS


@pytest.mark.parametrize("model", MODELS)
def test_random_fmi_call_sequences_trip_no_sanitizer(fuzzers, model):
    """fuzz_<Model> SEED ITERATIONS exits 0 with a clean stderr for every seed."""
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0",
               UBSAN_OPTIONS="print_stacktrace=1")
    for seed in SEEDS:
        run = subprocess.run([str(fuzzers / f"fuzz_{model}"), str(seed), str(ITERATIONS)],
                             capture_output=True, text=True, timeout=300, env=env)
        summary = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else ""
        print(f"{model} seed {seed}: exit {run.returncode}; {summary}")
        found = [mark for mark in SANITIZER_MARKS if mark in run.stderr]
        assert run.returncode == 0 and not found, (
            f"fuzz_{model} {seed} {ITERATIONS}: exit {run.returncode}, {found}\n"
            f"{run.stderr[-4000:]}")
        assert "contract:" not in run.stderr, run.stderr[-4000:]
