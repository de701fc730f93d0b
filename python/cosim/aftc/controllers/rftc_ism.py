"""RFTC-ISM: robust fault-tolerant control with integral sliding mode, (16)-(30).

The non-adaptive law: tau = tau0 + tau1 + tau2 (24) with tau1 = -b(S) w (26) and
``w = (k0 + k1 ||dq||^2 + sigma ||tau0 + tau2||)/(1 - sigma)`` (30), the bound coefficients k0,
k1 of (15) known. The paper gives no values for them: ``k0`` and ``k1`` are parameters
(defaults 10 N.m and 1 N.m.s2/rad2, a rough bound of the Section 5 gravity and inertia mismatch
plus the disturbance (56)). Other readings: see :mod:`cosim.aftc.controllers.ism`.
"""

from __future__ import annotations

from .common import check_nonnegative
from .ism import IsmController


class RftcIsm(IsmController):
    """RFTC-ISM (24)-(30) with known k0, k1.

    Parameters
    ----------
    k0 : float
        Constant part of the bound (15), N.m [not given in the paper].
    k1 : float
        Velocity part of the bound (15), N.m.s2/rad2 [not given in the paper].
    **ism
        The ISM parameters of :class:`cosim.aftc.controllers.ism.IsmController`.
    """

    name = "RftcIsm"
    outputs = IsmController.base_outputs
    units = IsmController.base_units

    def __init__(self, k0=10.0, k1=1.0, **ism):
        super().__init__(**ism)
        self.k0 = check_nonnegative(self.name, "k0", k0)
        self.k1 = check_nonnegative(self.name, "k1", k1)

    def bound(self, dq) -> float:
        """k0 + k1 ||dq||^2 of (30)."""
        return self.k0 + self.k1 * (dq[0] ** 2 + dq[1] ** 2)
