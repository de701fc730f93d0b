"""The paper's desired trajectories (57) and (68) as signal sources.

They output the desired position with its first and second derivatives, ``qRef[i]``,
``dqRef[i]``, ``ddqRef[i]``, which is what the controllers read. A scenario names them as
``source: reference57`` and ``source: reference68`` (entry points ``cosim.sources``).

Both take a start blend (docs/equations.md, R28): with ``blend_from: [q1, q2]`` (rad) and
``blend_time: Tb`` (s, > 0; 0, the default, is off), the reference starts where the arm is and
joins the paper's trajectory q_d over Tb seconds::

    q_ref = q0 + s(t/Tb) (q_d(t) - q0)  for t < Tb,   q_d(t) from then on,
    s(x)  = 10 x^3 - 15 x^4 + 6 x^5                  (s, s', s'' = 0 at x = 0; s = 1, s', s'' = 0 at 1)

with the exact first and second derivatives (:func:`blend`). The FMUs Reference57 and
Reference68 compute the same, in the same operation order (fmus/control/source.h).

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

from cosim.engine.component import StepFunction
from cosim.engine.sources import as_list

REFERENCE_OUTPUTS = ("qRef[1]", "qRef[2]", "dqRef[1]", "dqRef[2]", "ddqRef[1]", "ddqRef[2]")
REFERENCE_UNITS = {
    **{f"qRef[{i}]": "rad" for i in (1, 2)},
    **{f"dqRef[{i}]": "rad/s" for i in (1, 2)},
    **{f"ddqRef[{i}]": "rad/s2" for i in (1, 2)},
}


def blend(t: float, q0, tb: float, y) -> tuple[float, ...]:
    """The start blend R28 of the reference values ``y`` = (q_d, dq_d, ddq_d) at ``t``.

    q_ref = q0 + s (q_d - q0), dq_ref = s' / Tb (q_d - q0) + s dq_d,
    ddq_ref = s'' / Tb^2 (q_d - q0) + 2 s' / Tb dq_d + s ddq_d, with s(x) = 10x^3 - 15x^4 + 6x^5
    at x = t/Tb; ``y`` unchanged for t >= Tb (or Tb = 0).

    Examples
    --------
    >>> blend(1.0, (0.0, 0.0), 2.0, (1.0, 1.0, 0.0, 0.0, 0.0, 0.0))[:2]
    (0.5, 0.5)
    """
    if not t < tb:
        return tuple(y)
    x = t / tb
    s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x))
    ds = x * x * (30.0 + x * (-60.0 + 30.0 * x)) / tb
    dds = x * (60.0 + x * (-180.0 + 120.0 * x)) / (tb * tb)
    out = list(y)
    for i in range(2):
        gap = y[i] - q0[i]
        out[i] = q0[i] + s * gap
        out[2 + i] = ds * gap + s * y[2 + i]
        out[4 + i] = dds * gap + 2.0 * ds * y[2 + i] + s * y[4 + i]
    return tuple(out)


class BlendedReference(StepFunction):
    """A reference with the start blend R28: subclasses give q_d and its derivatives.

    Parameters
    ----------
    blend_from : list of 2 float
        q0 of the blend, rad (the arm's q(0)).
    blend_time : float
        Tb, s; 0 (default) is off.
    """

    outputs = REFERENCE_OUTPUTS
    units = REFERENCE_UNITS
    direct_feedthrough = False

    def __init__(self, blend_from=(0.0, 0.0), blend_time=0.0):
        self.blend_from = tuple(as_list("blend_from", blend_from, 2))
        self.blend_time = as_list("blend_time", blend_time)[0]
        if self.blend_time < 0.0:
            raise ValueError(f"blend_time: must be >= 0 s (0 is off), got {blend_time!r}")

    def desired(self, t: float) -> tuple[float, ...]:
        """q_d, dq_d, ddq_d at ``t`` (subclasses)."""
        raise NotImplementedError

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return q_ref, dq_ref, ddq_ref at ``t``: the blend R28 of :meth:`desired`."""
        return blend(t, self.blend_from, self.blend_time, self.desired(t))


class Reference57(BlendedReference):
    """Desired trajectory (57) of Section 5 with its derivatives.

    q_ref1 = 1.25 - (7/5) e^-t + (7/20) e^-4t,   q_ref2 = 1.25 + e^-t - (1/4) e^-4t   (57)

    Parameters: the blend's, see :class:`BlendedReference`.
    """

    def desired(self, t: float) -> tuple[float, ...]:
        """q_d, dq_d, ddq_d of (57) at ``t``."""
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


class Reference68(BlendedReference):
    """Desired trajectory (68) of Section 6: q_ref_i = A_i sin(omega t + phase).

    With the defaults, q_ref = [-(pi/4) sin(0.5 t + pi/2), (pi/4) sin(0.5 t + pi/2)]  (68),
    the reading of docs/equations.md, R18; the other reading is a matter of ``amplitude`` and ``phase``.

    Parameters
    ----------
    amplitude : list of float
        A_1, A_2, rad.
    omega : float
        Angular frequency, rad/s.
    phase : float
        Phase, rad.
    blend_from, blend_time
        The start blend R28 (:class:`BlendedReference`).
    """

    def __init__(self, amplitude=(-math.pi / 4.0, math.pi / 4.0), omega=0.5, phase=math.pi / 2.0,
                 blend_from=(0.0, 0.0), blend_time=0.0):
        super().__init__(blend_from, blend_time)
        self.amplitude = as_list("amplitude", amplitude, 2)
        self.omega = as_list("omega", omega)[0]
        self.phase = as_list("phase", phase)[0]

    def desired(self, t: float) -> tuple[float, ...]:
        """q_d, dq_d, ddq_d of (68) at ``t``."""
        w = self.omega
        s = math.sin(w * t + self.phase)
        c = math.cos(w * t + self.phase)
        a1, a2 = self.amplitude
        return (a1 * s, a2 * s, a1 * w * c, a2 * w * c, -a1 * w * w * s, -a2 * w * w * s)
