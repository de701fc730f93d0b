"""The encoder model: quantization to whole counts, velocity by backward difference."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.aftc.sensors import EncoderSensor, SensorError


def _run(sensor, q_of_t, period, n):
    sensor.start(0.0, period)
    return np.array([sensor.step(k * period, list(q_of_t(k * period))) for k in range(n)])


def test_resolution_is_one_count_through_the_drive():
    s = EncoderSensor(counts_per_rev=10000, ratio=[80, 50])
    assert s.resolution == pytest.approx((2 * math.pi / 800000, 2 * math.pi / 500000))


@pytest.mark.parametrize("quantizer, low, high", [("floor", 0.0, 1.0), ("round", -0.5, 0.5)])
def test_quantization_error_is_within_one_count(quantizer, low, high):
    """floor: q - q_m in [0, res); round: |q - q_m| <= res/2; q_m a whole number of counts."""
    s = EncoderSensor(counts_per_rev=1000, ratio=[3, 7], quantizer=quantizer)
    y = _run(s, lambda t: (math.sin(3 * t) + 0.1, -2 * math.cos(t)), 1e-3, 3000)
    t = np.arange(3000) * 1e-3
    q = np.c_[np.sin(3 * t) + 0.1, -2 * np.cos(t)]
    for j in range(2):
        res = s.resolution[j]
        err = (q[:, j] - y[:, j]) / res
        assert err.min() >= low - 1e-9 and err.max() <= high + 1e-9
        counts = y[:, j] / res
        assert np.allclose(counts, np.round(counts), atol=1e-6)


def test_differenced_velocity_telescopes_to_the_mean_velocity():
    """sum of backward differences * T = q_m(end) - q_m(0): the mean of dq is exact to 2 counts."""
    T, n = 2e-3, 5000
    s = EncoderSensor()
    y = _run(s, lambda t: (0.5 * math.sin(0.5 * t), -0.3 * t), T, n)
    t_end = (n - 1) * T
    for j, q_end in enumerate((0.5 * math.sin(0.5 * t_end), -0.3 * t_end)):
        mean = np.sum(y[1:, 2 + j]) * T / t_end
        assert abs(mean - q_end / t_end) <= 2 * s.resolution[j] / t_end


def test_velocity_of_a_ramp_is_the_slope_within_one_count_per_sample():
    T = 2e-3
    s = EncoderSensor()
    y = _run(s, lambda t: (0.4 * t, -1.3 * t), T, 1000)
    assert y[0, 2] == 0.0 and y[0, 3] == 0.0            # dq0 before a difference exists
    assert np.all(np.abs(y[1:, 2] - 0.4) <= s.resolution[0] / T + 1e-12)
    assert np.all(np.abs(y[1:, 3] + 1.3) <= s.resolution[1] / T + 1e-12)


def test_low_pass_follows_a_first_order_step_response():
    """With cutoff f_c, the filtered velocity of a ramp from rest approaches the slope as
    1 - (1 - a)^k, a = T/(T + 1/(2 pi f_c)), the discrete first-order response."""
    T, fc = 1e-3, 20.0
    s = EncoderSensor(counts_per_rev=1e9, ratio=1, quantizer="round", cutoff_hz=fc)
    y = _run(s, lambda t: (2.0 * t, 0.0), T, 200)
    a = T / (T + 1 / (2 * math.pi * fc))
    k = np.arange(200)
    expected = 2.0 * (1 - (1 - a) ** k)
    assert np.allclose(y[:, 2], expected, atol=1e-6)


@pytest.mark.parametrize("params, words", [(dict(ratio=[80, 0]), "'ratio'"), (dict(counts_per_rev="x"), "'counts_per_rev'"),
                                           (dict(quantizer="ceil"), "'quantizer'"), (dict(cutoff_hz=-1), "'cutoff_hz'"),
                                           (dict(dq0=[0, float("nan")]), "'dq0'")])
def test_bad_parameters(params, words):
    with pytest.raises(SensorError) as err:
        EncoderSensor(**params)
    assert words in str(err.value)


def test_call_order_and_nan_input():
    s = EncoderSensor()
    with pytest.raises(SensorError, match="before start"):
        s.step(0.0, [0.0, 0.0])
    s.start(0.0, 1e-3)
    with pytest.raises(SensorError, match="input q"):
        s.step(0.0, [float("nan"), 0.0])
