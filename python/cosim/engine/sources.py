"""Generic signal sources: steps, ramps, sums of sinusoids.

Every source is a :class:`~cosim.engine.component.StepFunction` without inputs and without
direct feedthrough, so the master evaluates it first at each sample. A scenario names one by
``source: NAME``; :data:`GENERIC` are the engine's own, and other packages add theirs through
the ``cosim.sources`` entry points (:mod:`cosim.engine.plugins`).

Examples
--------
>>> ramp = Ramp(start=1.0, slope=2.0)
>>> ramp.start(0.0, 1e-3)
>>> ramp.step(2.0, ())
(2.0, 2.0)
"""

from __future__ import annotations

import math
from typing import Sequence

from .component import StepFunction


def channels(*values) -> int:
    """Number of channels of a source: the longest of its list parameters (a scalar counts 1)."""
    return max(len(v) if isinstance(v, (list, tuple)) else 1 for v in values)


def as_list(name: str, value, size: int | None = None) -> list[float]:
    """A scalar or a list of finite floats as a list; ``size`` broadcasts a scalar."""
    values = list(value) if isinstance(value, (list, tuple)) else [value] * (size or 1)
    out = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"{name}: must be a finite number, got {v!r}")
        out.append(float(v))
    if size is not None and len(out) != size:
        raise ValueError(f"{name}: must have {size} entries, got {len(out)}")
    return out


class Step(StepFunction):
    """Step y[i] = before[i] for t < time[i], after[i] from then on.

    Parameters
    ----------
    time, before, after : float or list of float
        One entry per channel (a scalar is shared); the number of channels is the longest list.
    """

    direct_feedthrough = False

    def __init__(self, time=0.0, before=0.0, after=1.0):
        n = channels(time, before, after)
        self.time = as_list("time", time, n)
        self.before = as_list("before", before, n)
        self.after = as_list("after", after, n)
        self.outputs = tuple(f"y[{i + 1}]" for i in range(n))

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return the step values at ``t``."""
        return tuple(a if t >= t0 else b for t0, b, a in zip(self.time, self.before, self.after))


class Ramp(StepFunction):
    """Ramp y[i] = offset[i] + slope[i] max(0, t - start[i]), with its derivative dy[i].

    Parameters
    ----------
    start, slope, offset : float or list of float
        One entry per channel (a scalar is shared).
    """

    direct_feedthrough = False

    def __init__(self, start=0.0, slope=1.0, offset=0.0):
        n = channels(start, slope, offset)
        self.start_time = as_list("start", start, n)
        self.slope = as_list("slope", slope, n)
        self.offset = as_list("offset", offset, n)
        self.outputs = tuple(f"y[{i + 1}]" for i in range(n)) + tuple(
            f"dy[{i + 1}]" for i in range(n)
        )

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return the ramp values and slopes at ``t``."""
        on = [t >= t0 for t0 in self.start_time]
        y = [c + k * (t - t0) if o else c
             for o, t0, k, c in zip(on, self.start_time, self.slope, self.offset)]
        dy = [k if o else 0.0 for o, k in zip(on, self.slope)]
        return tuple(y + dy)


class Sines(StepFunction):
    """Sum of sinusoids y = offset + sum_j A_j sin(omega_j t + phase_j), with dy and ddy.

    Parameters
    ----------
    amplitude, omega, phase : float or list of float
        One entry per sinusoid (a scalar is shared).
    offset : float
        Constant term.
    """

    outputs = ("y", "dy", "ddy")
    direct_feedthrough = False

    def __init__(self, amplitude=1.0, omega=1.0, phase=0.0, offset=0.0):
        n = channels(amplitude, omega, phase)
        self.amplitude = as_list("amplitude", amplitude, n)
        self.omega = as_list("omega", omega, n)
        self.phase = as_list("phase", phase, n)
        self.offset = as_list("offset", offset)[0]

    def step(self, t: float, u: Sequence[float]) -> tuple[float, float, float]:
        """Return y, dy, ddy at ``t``."""
        y, dy, ddy = self.offset, 0.0, 0.0
        for a, w, p in zip(self.amplitude, self.omega, self.phase):
            s = math.sin(w * t + p)
            c = math.cos(w * t + p)
            y += a * s
            dy += a * w * c
            ddy -= a * w * w * s
        return (y, dy, ddy)


GENERIC = {"step": Step, "ramp": Ramp, "sines": Sines}
"""The engine's own sources by the name a scenario's ``source:`` field gives."""
