"""Performance indexes (66)-(67) against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.engine.recording import Recording
from cosim.aftc.indexes import compute
from cosim.engine.signals import rms_of_columns, rms_of_norms, window_mask, windowed_rms


def rms_norm(t, v, window):
    """The windowed RMS of (66)-(67) as the indexes compute it."""
    return windowed_rms(t, v, *window)


def test_constant_vector_gives_its_norm():
    """RMS of ||v|| for a constant v = [3, 4] is 5."""
    t = np.linspace(0.0, 10.0, 1001)
    v = np.tile([3.0, 4.0], (t.size, 1))
    assert rms_norm(t, v, (3.0, 10.0)) == pytest.approx(5.0, rel=1e-14)


def test_sinusoid_over_whole_periods_gives_amplitude_over_root_two():
    """RMS of A sin(w t) over whole periods is A / sqrt(2) (uniform samples)."""
    t = np.arange(0, 20001) * 1e-3
    v = (2.5 * np.sin(2 * math.pi * t))[:, None]
    assert rms_norm(t, v, (3.0, 20.0)) == pytest.approx(2.5 / math.sqrt(2.0), rel=1e-9)


def test_window_excludes_samples_up_to_its_start():
    """(66)-(67) average over t > 3 s: a large error at t <= 3 s does not count."""
    t = np.array([0.0, 3.0, 3.5, 4.0])
    v = np.array([[100.0], [100.0], [1.0], [1.0]])
    assert rms_norm(t, v, (3.0, 4.0)) == pytest.approx(1.0)


def test_empty_window_gives_nan():
    """No sample in the window: NaN, not an exception or a zero."""
    assert math.isnan(rms_norm(np.array([0.0, 1.0]), np.ones((2, 1)), (3.0, 4.0)))


def test_compute_names_the_indexes_as_the_paper():
    """e -> Ep, edot -> Ev, S -> Es, tau -> Etau, each from its own columns."""
    t = np.array([4.0, 5.0])
    names = ["c.e[1]", "c.e[2]", "c.de[1]", "c.S[1]", "c.tau[1]"]
    data = np.array([[3.0, 4.0, 1.0, 2.0, 10.0], [3.0, 4.0, 1.0, 2.0, 10.0]])
    result = Recording(t, names, data)
    indexes = compute(result, {"e": ["c.e[1]", "c.e[2]"], "edot": ["c.de[1]"], "S": ["c.S[1]"],
                               "tau": ["c.tau[1]"]}, (3.0, 5.0))
    assert indexes == pytest.approx({"Ep": 5.0, "Ev": 1.0, "Es": 2.0, "Etau": 10.0})


def test_a_scenario_without_the_section_still_writes_an_empty_metrics_field():
    """The metrics plug-in contributes ``"metrics": {}`` to every summary, in the place the
    field has always had (after ``wall_time``, before ``components``), and no window."""
    from cosim.engine.output import summary
    from cosim.engine.run import run
    outcome = run({"name": "ramp", "time": {"stop": 1.0, "step": 0.5},
                   "components": {"r": {"source": "ramp"}}}, file="inline.yaml")
    document = summary(outcome)
    assert document["metrics"] == {} and "metrics_window" not in document
    keys = list(document)
    assert keys[keys.index("wall_time") + 1] == "metrics" and keys[keys.index("metrics") + 1] == "components"


@pytest.mark.parametrize("width", [1, 2, 3, 5])
def test_rms_of_columns_is_rms_of_the_stacked_rows_bit_for_bit(width):
    """The indexes sum the columns' squares one column after the other; the stacked form sums
    each row's: the same additions in the same order, so the same number to the last bit."""
    rng = np.random.default_rng(width)
    columns = [rng.standard_normal(100_003) * 10.0 ** rng.integers(-6, 6) for _ in range(width)]
    assert rms_of_columns(columns) == rms_of_norms(np.column_stack(columns))
    assert math.isnan(rms_of_columns([c[:0] for c in columns])) and math.isnan(rms_of_columns([]))
