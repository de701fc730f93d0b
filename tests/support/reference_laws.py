"""The disturbance (56) and the fault (58) in plain Python: the tests' own statement of them,
independent of the FMUs and of the Modelica models."""

from __future__ import annotations

import math


def disturbance56(t, amp=(2.0, 1.0), omega=(1.0, 2.0), amp_hf=0.5, omega_hf=200.0 * math.pi):
    """External disturbance (56): [2 sin t + 0.5 sin 200 pi t, cos 2t + 0.5 sin 200 pi t], N m.

    >>> [round(v, 12) for v in disturbance56(0.0)]
    [0.0, 1.0]
    """
    hf = amp_hf * math.sin(omega_hf * t)
    return (amp[0] * math.sin(omega[0] * t) + hf, amp[1] * math.cos(omega[1] * t) + hf)


def fault58(t, onset=8.0):
    """Actuator health (58): I before ``onset``, diag(0.7 + 0.01 sin 10t, 0.65) after.

    >>> fault58(7.9)
    (1.0, 1.0)
    """
    if t < onset:
        return (1.0, 1.0)
    return (0.7 + 0.01 * math.sin(10.0 * t), 0.65)
