"""AFTC-ISM: adaptive fault-tolerant control with integral sliding mode, (16)-(29) with (45)-(47).

Same law as RFTC-ISM (:mod:`cosim.aftc.controllers.rftc_ism`) except that the unknown bound
coefficients k0, k1 of (15) are estimated::

    tau1    = -b(S) w1                                                    (45)
    w1      = (k0_hat + k1_hat ||dq||^2 + sigma ||tau0 + tau2||)/(1 - sigma)  (46)
    k0_hat' = vartheta0 ||S||,   k1_hat' = vartheta1 ||dq||^2 ||S||         (47)

The estimates are integrated by forward Euler at the sampling period; the outputs at t_k use
the estimates at t_k. Readings: see :mod:`cosim.aftc.controllers.ism` (``vartheta``, ``coupling``, and the saturation readings ``antiwindup``, ``freeze_saturated``,
``phi`` of R25-R27);
the initial estimates ``k0_hat0``, ``k1_hat0`` are not given in the paper (default 0).

Examples
--------
>>> c = AftcIsm()
>>> c.start(0.0, 1e-3)
>>> y = dict(zip(c.outputs, c.step(0.0, [1, 1, 0, 0, 0.2, 2.0, 0, 0, 0, 0, 0, 0, 0, 0])))
>>> y["S[1]"], y["S[2]"], y["mu[1]"], y["mu[2]"]
(0.0, 0.0, 0.0, 0.0)
"""

from __future__ import annotations

from .common import check_nonnegative, check_real
from .ism import IsmController


class AftcIsm(IsmController):
    """AFTC-ISM (45)-(47) on top of the ISM law (24)-(29).

    Parameters
    ----------
    vartheta0, vartheta1 : float
        Adaptation gains of (47); Table 1: 0.01 and 0.02, Table 3: 0.7 and 0.7.
    k0_hat0, k1_hat0 : float
        Initial estimates [not given in the paper], default 0.
    **ism
        The ISM parameters of :class:`cosim.aftc.controllers.ism.IsmController` (alpha, beta,
        kappa, r, gamma1, gb1, gb2, gamma0, vartheta, coupling, nominal model).
    """

    name = "AftcIsm"
    outputs = IsmController.base_outputs + ("k0_hat", "k1_hat")
    units = dict(IsmController.base_units, k0_hat="N.m", k1_hat="N.m.s2/rad2")

    def __init__(self, vartheta0=0.01, vartheta1=0.02, k0_hat0=0.0, k1_hat0=0.0, **ism):
        super().__init__(**ism)
        self.vartheta0 = check_nonnegative(self.name, "vartheta0", vartheta0)
        self.vartheta1 = check_nonnegative(self.name, "vartheta1", vartheta1)
        self.k0_hat0 = check_real(self.name, "k0_hat0", k0_hat0)
        self.k1_hat0 = check_real(self.name, "k1_hat0", k1_hat0)

    def reset(self) -> None:
        """Estimates back to their initial values."""
        super().reset()
        self.k0_hat, self.k1_hat = self.k0_hat0, self.k1_hat0

    def bound(self, dq) -> float:
        """k0_hat + k1_hat ||dq||^2 of (46)."""
        return self.k0_hat + self.k1_hat * (dq[0] ** 2 + dq[1] ** 2)

    def extra_outputs(self) -> tuple:
        """The estimates used at this sample."""
        return (self.k0_hat, self.k1_hat)

    def adapt(self, S, dq) -> None:
        """Forward Euler step of (47)."""
        nS = (S[0] ** 2 + S[1] ** 2) ** 0.5
        self.k0_hat += self.period * self.vartheta0 * nS
        self.k1_hat += self.period * self.vartheta1 * (dq[0] ** 2 + dq[1] ** 2) * nS
