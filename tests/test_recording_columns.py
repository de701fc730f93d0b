"""The recording's column store: samples gathered a block of rows at a time, then copied into
their columns. Every row of runs that cross several blocks and end in a partial one, in the C
kernel (an all-FMU run) and in Python's steps (a Python source), against closed forms: the
fault model (58)'s effectiveness, and a ramp whose value is its time."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import fmu_file

from cosim.engine.run import run


def fault_document(stop: float, interval: float | None = None) -> dict:
    record = {"variables": ["fault.gamma"]}
    if interval is not None:
        record["interval"] = interval
    return {"name": "fault", "time": {"stop": stop, "step": 0.001},
            "components": {"fault": {"fmu": str(fmu_file("ActuatorFault")),
                                     "parameters": {"tOnset": [0.3, 0.3]}}},
            "record": record}


@pytest.mark.parametrize("stop, interval", [(1.0, None), (0.7, 0.003), (0.255, None)])
def test_every_row_of_an_all_fmu_run_is_the_closed_form(stop, interval):
    outcome = run(fault_document(stop, interval), file="fault.yaml")
    assert outcome.status == "ok"
    recording = outcome.recording
    every = round((interval or 0.001) / 0.001)
    steps = round(stop / 0.001)
    expected_k = list(range(0, steps + 1, every)) + ([steps] if steps % every else [])
    assert np.array_equal(recording.time, np.array(expected_k) * 0.001)
    t = recording.time
    gamma1, gamma2 = recording.column("fault.gamma[1]"), recording.column("fault.gamma[2]")
    assert gamma1.flags.c_contiguous and gamma2.flags.c_contiguous
    before, after = t < 0.3 - 1e-9, t > 0.3 + 1e-9
    assert np.all(gamma1[before] == 1.0) and np.all(gamma2[before] == 1.0)
    np.testing.assert_allclose(gamma1[after], 0.7 + 0.01 * np.sin(10.0 * t[after]), rtol=0, atol=1e-12)
    assert np.all(gamma2[after] == 0.65)


def test_every_row_of_a_python_run_is_its_time():
    outcome = run({"name": "ramp", "time": {"stop": 0.9, "step": 0.001},
                   "components": {"r": {"source": "ramp"}}}, file="ramp.yaml")
    recording = outcome.recording
    assert len(recording.time) == 901
    np.testing.assert_allclose(recording.column("r.y[1]"), recording.time, rtol=0, atol=1e-12)
