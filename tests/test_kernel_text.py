"""The time series' text (python/cosim/engine/text.c through cosim.engine.kernel.csv_rows)
against Python's own formatting: every number exactly as ``'%.17g' % x`` writes it (CPython's
correctly rounded dtoa, an implementation independent of ours), and read back as the same
double."""

from __future__ import annotations

import io
import math
import random
import struct

import numpy as np
import pytest

from cosim.engine.kernel import csv_rows
from cosim.engine.recording import Recording
from cosim.engine.output import timeseries_chunks


def formatted(values) -> list[str]:
    """Each value through the kernel, one per row."""
    data = np.array(values, dtype=np.float64).reshape(-1, 1)
    text = b"".join(csv_rows(np.zeros(len(values)), data, rows=997)).decode()
    return [line.split(",")[1] for line in text.splitlines()]


def random_doubles(n: int, seed: int) -> list[float]:
    """Doubles from random bit patterns: every exponent, subnormals, NaNs and infinities."""
    rng = random.Random(seed)
    return [struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0] for _ in range(n)]


def ties() -> list[float]:
    """Doubles whose 17-digit decimal lies exactly halfway between two: m 2^-(p+1) with m odd
    and m 5^p of 17 digits when halved, p = 16 .. 19 (round half to even decides)."""
    values = []
    for p in range(16, 20):
        low, high = math.ceil(2e16 / 5**p), math.floor(2e17 / 5**p)
        for m in range(low | 1, min(high, low + 400), 2):
            values.append(m * 2.0 ** -(p + 1))
    return values


EDGES = [0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 9.9999e-5, 1e16, 1e17, 9.999999999999999e16,
         123456789012345678.0, 5e-324, 2.2250738585072014e-308, 2.225073858507201e-308,
         1.7976931348623157e308, math.pi, 100.0, 0.5, 2.0**60, 2.0**53 + 1, 1e22, 1e23,
         math.inf, -math.inf, math.nan]


@pytest.mark.parametrize("name, values", [
    ("edges", EDGES),
    ("bit patterns", random_doubles(200_000, 1)),
    ("powers of ten and their neighbours",
     [10.0**k for k in range(-323, 309)] + [math.nextafter(10.0**k, 0) for k in range(-300, 309)]
     + [math.nextafter(10.0**k, math.inf) for k in range(-300, 308)]),
    ("short decimals", [float(f"{i}e{j}") for i in (1, 5, 25, 99999, 123456789) for j in range(-320, 300)]),
    ("signals", list(np.random.default_rng(2).standard_normal(50_000)
                     * 10.0 ** np.random.default_rng(4).integers(-9, 4, 50_000))),
    ("exact ties", ties()),
])
def test_every_number_is_written_as_percent_17g(name, values):
    expected = ["%.17g" % x for x in values]
    got = formatted(values)
    wrong = [(x, g, e) for x, g, e in zip(values, got, expected) if g != e]
    assert not wrong, f"{name}: {len(wrong)} of {len(values)}, e.g. {wrong[:3]}"
    assert all(math.isnan(x) or float(g) == x for x, g in zip(values, got))


def test_a_recording_is_the_csv_numpy_writes():
    """The whole file as np.savetxt('%.17g') wrote it before: header, rows, a NaN."""
    rng = np.random.default_rng(3)
    data = rng.standard_normal((5000, 7)) * np.exp(rng.uniform(-30, 30, (5000, 7)))
    data[17, 3] = np.nan
    time = np.arange(5000) * 1e-3
    recording = Recording(time, [f"c.x[{i}]" for i in range(7)], data)
    body = io.StringIO()
    np.savetxt(body, np.hstack([time.reshape(-1, 1), data]), delimiter=",", fmt="%.17g")
    header = "time," + ",".join(f"c.x[{i}]" for i in range(7)) + "\n"
    assert b"".join(timeseries_chunks(recording)).decode() == header + body.getvalue()


def test_an_empty_recording_is_its_header():
    recording = Recording(np.zeros(0), ["a.b"], np.zeros((0, 1)))
    assert b"".join(timeseries_chunks(recording)) == b"time,a.b\n"
