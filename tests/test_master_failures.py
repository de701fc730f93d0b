"""Mid-run failures: one message naming component, call and time; exit code 1; the samples
recorded so far written; summary.json with status failed and the reason."""

from __future__ import annotations

import ctypes
import json

import numpy as np
import pytest

from conftest import ROOT, fmu_file
from support.pd_for_tests import write_scenario

from cosim import cli
from cosim.engine.fmu_base import FmuComponent

TEST_COMPONENTS = ROOT / "tests" / "support" / "pd_for_tests.py"


def scenario(mode, at=0.5):
    return f"""name: failing
time: {{stop: 1.0, step: 0.001}}
components:
  src:
    python: "{TEST_COMPONENTS}:Faulty"
    parameters: {{mode: {mode}, at: {at}}}
  arm: {{fmu: "{fmu_file("TwoLinkArm")}"}}
connections: [src.y -> arm.tau]
record: {{variables: [arm.q, src.y]}}
"""


def run_failing(tmp_path, capsys, mode, at=0.5):
    """Run through the command line; return exit code, stderr lines, summary, time column."""
    path = write_scenario(tmp_path, scenario(mode, at))
    out = tmp_path / "out"
    code = cli.main(["run", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    summary = json.loads((out / "summary.json").read_text())
    lines = (out / "timeseries.csv").read_text().splitlines()
    width = len(lines[0].split(","))
    table = np.array([[float(v) for v in line.split(",")] for line in lines[1:]]).reshape(-1, width)
    return code, err, summary, table


def check_failure(code, err, summary, component, call, time):
    """The common contract of a failed run."""
    assert code == 1
    assert err[0].startswith(f"error: run failed: {component}: {call} at t = {time:g} s: ")
    assert not any("Traceback" in line for line in err)
    assert summary["status"] == "failed"
    assert summary["failure"]["component"] == component
    assert summary["failure"]["call"] == call
    assert summary["failure"]["time"] == pytest.approx(time)
    assert summary["reason"] == err[0].removeprefix("error: run failed: ")


@pytest.mark.parametrize("mode, text", [("nan", "output y[1] is nan"), ("inf", "output y[2] is inf")])
def test_non_finite_python_output_stops_the_run(tmp_path, capsys, mode, text):
    code, err, summary, table = run_failing(tmp_path, capsys, mode)
    check_failure(code, err, summary, "src", "step", 0.5)
    assert text in err[0]
    assert table[-1, 0] == pytest.approx(0.499)  # samples before the failure are kept
    assert table.shape[0] == 500


def test_exception_in_python_step_stops_the_run(tmp_path, capsys):
    code, err, summary, _ = run_failing(tmp_path, capsys, "raise", at=0.25)
    check_failure(code, err, summary, "src", "step", 0.25)
    assert "ZeroDivisionError: division by zero in the law" in err[0]


def test_wrong_number_of_outputs_stops_the_run(tmp_path, capsys):
    code, err, summary, _ = run_failing(tmp_path, capsys, "wrong", at=0.1)
    check_failure(code, err, summary, "src", "step", 0.1)
    assert "wrong number of outputs (expected 2)" in err[0]


def test_exception_in_python_start_fails_before_the_first_step(tmp_path, capsys):
    code, err, summary, table = run_failing(tmp_path, capsys, "start")
    check_failure(code, err, summary, "src", "start", 0.0)
    assert table.shape[0] == 0


def test_fmu_error_stops_the_run_with_the_fmu_message(tmp_path, capsys):
    """A finite but absurd torque: the arm's integrator reports fmi2Error from fmi2DoStep;
    its log message is part of the reason, and the sample at t = 0.5 s is recorded."""
    code, err, summary, table = run_failing(tmp_path, capsys, "huge")
    check_failure(code, err, summary, "arm", "fmi2DoStep", 0.5)
    assert "non-finite" in summary["failure"]["message"]
    assert table[-1, 0] == pytest.approx(0.5)


def test_fmu_discard_stops_the_run(tmp_path, capsys, monkeypatch):
    """fmi2DoStep returning fmi2Discard (2) is a failure like fmi2Error."""
    original = FmuComponent._bind_raw_functions

    prototype = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                 ctypes.c_int)

    def bind_with_discard(self):
        original(self)
        real = self.do_step

        def do_step(comp, t, h, flag):
            return 2 if t >= 0.3 - 1e-12 else real(ctypes.c_void_p(comp), ctypes.c_double(t),
                                                   ctypes.c_double(h), flag)
        self.do_step = prototype(do_step)  # a C function pointer, as the master's kernel calls it

    monkeypatch.setattr(FmuComponent, "_bind_raw_functions", bind_with_discard)
    code, err, summary, _ = run_failing(tmp_path, capsys, "nan", at=10.0)
    check_failure(code, err, summary, "arm", "fmi2DoStep", 0.3)
    assert "discard" in err[0]
