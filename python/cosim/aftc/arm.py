"""The two-link arm's equations (1), (52)-(56) in plain Python.

This is the model the controllers use as their nominal model (with their own masses, never the
plant's) and the reference the tests integrate with scipy. The FMU ``TwoLinkArm`` and the
Modelica model ``AFTC.Robots.TwoLinkArm`` state the same equations independently, in C and in
Modelica. Everything is written with ``math`` on tuples: the per-sample path of a controller
must not pay numpy's overhead on 2-element vectors.

Examples
--------
>>> arm = ArmModel()
>>> round(arm.W[0], 6)  # W1 = (m1 + m2) l1^2 + m2 l2^2 + J1
7.96
>>> M = arm.M((0.0, 0.0))
>>> round(M[0][1], 6)   # W3 + W2 cos q2
2.16
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SECTION5 = dict(m1=0.5, m2=1.5, l1=1.0, l2=0.8, J1=5.0, J2=5.0, g=9.8)
"""Plant parameters of the paper's Section 5."""

NOMINAL = dict(SECTION5, m1=0.4, m2=1.2)
"""The controllers' nominal model of Section 5 (masses 0.4 and 1.2 kg)."""


@dataclass(frozen=True)
class ArmModel:
    """Rigid two-link arm, M(q) ddq + C(q, dq) dq + G(q) = tau + d  (1).

    Parameters
    ----------
    m1, m2 : float
        Link masses, kg.
    l1, l2 : float
        Link lengths, m.
    J1, J2 : float
        Link inertias, kg m^2.
    g : float
        Gravity, m/s^2 (0 for a horizontal SCARA).
    coriolis_as_printed : bool
        False: the passivity-consistent C (docs/equations.md, R1). True: (53) as printed.

    Attributes
    ----------
    W : tuple of float
        W1..W6 of (55), computed once.
    """

    m1: float = SECTION5["m1"]
    m2: float = SECTION5["m2"]
    l1: float = SECTION5["l1"]
    l2: float = SECTION5["l2"]
    J1: float = SECTION5["J1"]
    J2: float = SECTION5["J2"]
    g: float = SECTION5["g"]
    coriolis_as_printed: bool = False

    def __post_init__(self):
        W3 = self.m2 * self.l2 * self.l2       # the operation order of fmus/common/arm.h
        W = (
            (self.m1 + self.m2) * self.l1 * self.l1 + W3 + self.J1,
            self.m2 * self.l1 * self.l2,
            W3,
            W3 + self.J2,
            (self.m1 + self.m2) * self.l1 * self.g,
            self.m2 * self.l2 * self.g,
        )
        object.__setattr__(self, "W", W)  # computed once: the controllers read it every sample

    def M(self, q):
        """Inertia matrix (52)."""
        W1, W2, W3, W4, _, _ = self.W
        c2 = math.cos(q[1])
        return ((W1 + 2.0 * W2 * c2, W3 + W2 * c2), (W3 + W2 * c2, W4))

    def C(self, q, dq):
        """Coriolis and centrifugal matrix: consistent form, or (53) as printed."""
        W2 = self.W[1]
        s2 = W2 * math.sin(q[1])
        if self.coriolis_as_printed:
            return ((-s2 * dq[0], -2.0 * s2 * dq[0]), (0.0, s2 * dq[1]))
        return ((-s2 * dq[1], -s2 * (dq[0] + dq[1])), (s2 * dq[0], 0.0))

    def G(self, q):
        """Gravity vector (54)."""
        _, _, _, _, W5, W6 = self.W
        c12 = math.cos(q[0] + q[1])
        return (W5 * math.cos(q[0]) + W6 * c12, W6 * c12)

    def h(self, q, dq):
        """C(q, dq) dq + G(q): the velocity and gravity torques."""
        C = self.C(q, dq)
        G = self.G(q)
        return (C[0][0] * dq[0] + C[0][1] * dq[1] + G[0], C[1][0] * dq[0] + C[1][1] * dq[1] + G[1])

    def ddq(self, q, dq, tau):
        """Joint accelerations from (1): M^-1 (tau - C dq - G); ``tau`` includes any disturbance."""
        (a, b), (c, d) = self.M(q)
        h = self.h(q, dq)
        r0, r1 = tau[0] - h[0], tau[1] - h[1]
        det = a * d - b * c
        return ((d * r0 - b * r1) / det, (a * r1 - c * r0) / det)

    def kinetic_energy(self, q, dq):
        """0.5 dq' M(q) dq, J."""
        (a, b), (_, d) = self.M(q)
        return 0.5 * (a * dq[0] ** 2 + 2.0 * b * dq[0] * dq[1] + d * dq[1] ** 2)
