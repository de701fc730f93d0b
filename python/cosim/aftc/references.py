"""The paper's desired trajectories (57) and (68) as signal sources.

They output the desired position with its first and second derivatives, ``qRef[i]``,
``dqRef[i]``, ``ddqRef[i]``, which is what the controllers read. A scenario names them as
``source: reference57`` and ``source: reference68`` (entry points ``cosim.sources``).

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
    the reading of docs/equations.md, R18; the other reading is a matter of ``amplitude`` and ``phase``.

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
        self.amplitude = as_list("amplitude", amplitude, 2)
        self.omega = as_list("omega", omega)[0]
        self.phase = as_list("phase", phase)[0]

    def step(self, t: float, u: Sequence[float]) -> tuple[float, ...]:
        """Return q_ref, dq_ref, ddq_ref of (68) at ``t``."""
        w = self.omega
        s = math.sin(w * t + self.phase)
        c = math.cos(w * t + self.phase)
        a1, a2 = self.amplitude
        return (a1 * s, a2 * s, a1 * w * c, a2 * w * c, -a1 * w * w * s, -a2 * w * w * s)
