"""Signal sources: the paper's references (57) and (68), steps, ramps, sums of sinusoids.

Every source is a :class:`~cosim.component.StepFunction` without inputs and without direct
feedthrough, so the master evaluates it first at each sample. The references output the
desired position with its first and second derivatives, ``qRef[i]``, ``dqRef[i]``,
``ddqRef[i]``, which is what the controllers read. In a scenario, ``source: reference57`` is
short for ``python: "cosim.sources:Reference57"`` (see :data:`BY_NAME`).

Examples
--------
>>> ref = Reference57()
>>> ref.start(0.0, 1e-3)
>>> [round(v, 12) for v in ref.step(0.0, ())]
[0.2, 2.0, 0.0, 0.0, 4.2, -3.0]
"""

from __future__ import annotations

import math
from typing import Sequence

from .component import StepFunction

REFERENCE_OUTPUTS = ("qRef[1]", "qRef[2]", "dqRef[1]", "dqRef[2]", "ddqRef[1]", "ddqRef[2]")
REFERENCE_UNITS = {
    **{f"qRef[{i}]": "rad" for i in (1, 2)},
    **{f"dqRef[{i}]": "rad/s" for i in (1, 2)},
    **{f"ddqRef[{i}]": "rad/s2" for i in (1, 2)},
}


def _channels(*values) -> int:
    """Number of channels of a source: the longest of its list parameters (a scalar counts 1)."""
    return max(len(v) if isinstance(v, (list, tuple)) else 1 for v in values)


def _as_list(name: str, value, size: int | None = None) -> list[float]:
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


class Reference57(StepFunction):
    """Desired trajectory (57) of Section 5 with its derivatives.

    q_ref1 = 1.25 - (7/5) e^-t + (7/20) e^-4t,   q_ref2 = 1.25 + e^-t - (1/4) e^-4t   (57)
    """

    outputs = REFERENCE_OUTPUTS
    units = REFERENCE_UNITS
    direct_feedthrough = False

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return q_ref, dq_ref, ddq_ref of (57) at ``t``."""
        a = math.exp(-t)
        b = math.exp(-4.0 * t)
        return (
            1.25 - 1.4 * a + 0.35 * b,
            1.25 + a - 0.25 * b,
            1.4 * a - 1.4 * b,
            -a + b,
            -1.4 * a + 5.6 * b,
            a - 4.0 * b,
        )


class Reference68(StepFunction):
    """Desired trajectory (68) of Section 6: q_ref_i = A_i sin(omega t + phase).

    With the defaults, q_ref = [-(pi/4) sin(0.5 t + pi/2), (pi/4) sin(0.5 t + pi/2)]  (68),
    equations.md's reading; the other reading is a matter of ``amplitude`` and ``phase``.

    Parameters
    ----------
    amplitude : list of float
        A_1, A_2, rad.
    omega : float
        Angular frequency, rad/s.
    phase : float
        Phase, rad.
    """

    outputs = REFERENCE_OUTPUTS
    units = REFERENCE_UNITS
    direct_feedthrough = False

    def __init__(self, amplitude=(-math.pi / 4.0, math.pi / 4.0), omega=0.5, phase=math.pi / 2.0):
        self.amplitude = _as_list("amplitude", amplitude, 2)
        self.omega = _as_list("omega", omega)[0]
        self.phase = _as_list("phase", phase)[0]

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return q_ref, dq_ref, ddq_ref of (68) at ``t``."""
        w = self.omega
        s = math.sin(w * t + self.phase)
        c = math.cos(w * t + self.phase)
        a1, a2 = self.amplitude
        return (a1 * s, a2 * s, a1 * w * c, a2 * w * c, -a1 * w * w * s, -a2 * w * w * s)


class Step(StepFunction):
    """Step y[i] = before[i] for t < time[i], after[i] from then on.

    Parameters
    ----------
    time, before, after : float or list of float
        One entry per channel (a scalar is shared); the number of channels is the longest list.
    """

    direct_feedthrough = False

    def __init__(self, time=0.0, before=0.0, after=1.0):
        n = _channels(time, before, after)
        self.time = _as_list("time", time, n)
        self.before = _as_list("before", before, n)
        self.after = _as_list("after", after, n)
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
        n = _channels(start, slope, offset)
        self.start_time = _as_list("start", start, n)
        self.slope = _as_list("slope", slope, n)
        self.offset = _as_list("offset", offset, n)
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
        n = _channels(amplitude, omega, phase)
        self.amplitude = _as_list("amplitude", amplitude, n)
        self.omega = _as_list("omega", omega, n)
        self.phase = _as_list("phase", phase, n)
        self.offset = _as_list("offset", offset)[0]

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


BY_NAME = {
    "reference57": Reference57,
    "reference68": Reference68,
    "step": Step,
    "ramp": Ramp,
    "sines": Sines,
}
"""The names a scenario's ``source:`` field accepts."""
