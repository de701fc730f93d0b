"""FIBC: finite-time integral backstepping control, (59)-(62).

::

    x1 = e,  x2 = de,  z = x2 - phi1(x1),  varpi' = z
    tau = uN + uA                                                                  (59)
    uN  = M0(q) [phi1'(x1) + phi2(z) - x1 + ddq_ref] + C0 dq + G0
    uA  = -M0(q) diag(sign z_i) chi_hat
    chi_i_hat' = 0 if |z_i| <= eps, v_i |z_i| otherwise                             (60)
    phi1(x1) = -K1 x1 - K4 Sig^a(x1)                                               (61)
    phi2(z)  = -K2 z - K5 Sig^a(z) - K3 varpi - K6 Sig^a(varpi)        [reading]
    phi1'_i  = -k1i x2i - a k4i |x1i|^(a-1) x2i      if |x1i| >= varsigma
               -k1i x2i - a k4i Delta_i^(a-1) x2i     if |x1i| <  varsigma         (62) [reading]

Readings (docs/equations.md, R11 and R12): phi2 is the usual integral-backstepping form (the printed one is
scrambled); (62) switches on |x1i| and carries the factor a (``dphi1_form="reading"``, the
default; ``"printed"`` switches on |x2i| and drops the factor a, as the extraction shows, and
falls back to Delta where |x1i| = 0 to avoid the division by zero); ``Delta`` is a named
parameter (default ``varsigma``, which makes phi1' continuous at the switch). varpi and
chi_hat are integrated by forward Euler at the sampling period.
"""

from __future__ import annotations

from .common import (
    TRACKING_INPUTS, TRACKING_UNITS, ControllerError, TrackingController, check_nonnegative,
    check_positive, check_real, joint_pair, mat_vec, nominal_model, sig, sign,
)


DPHI1_FORMS = ("reading", "printed")


class Fibc(TrackingController):
    """FIBC (59)-(62).

    Parameters
    ----------
    K1, K2, K3 : float or list of 2
        Linear gains; Table 1: diag(3, 3), Table 3: diag(8, 8).
    K4, K5, K6 : float or list of 2
        Fractional-power gains; Table 1: diag(1, 1).
    a : float
        Exponent of Sig^a, 0 < a < 1; Table 1: 0.8.
    chi0 : float or list of 2
        Initial chi_hat; Table 1: 2.
    varpi0 : float or list of 2
        Initial integral state; Table 1: 0.
    eps : float
        Dead zone of (60); Table 1: 0.05.
    varsigma : float
        Switch of (62); Table 1: 0.05.
    v : float or list of 2
        Adaptation gains of (60); Table 1: 0.01.
    Delta : float or list of 2 or None
        The constant of (62) [not given]; None means ``varsigma``.
    dphi1_form : {"reading", "printed"}
        Form of (62): the reading of docs/equations.md, R12 (default) or the extraction as printed.
    nominal : mapping, optional
        The controller's nominal model (:func:`~cosim.aftc.controllers.common.nominal_model`):
        any of m1, m2, l1, l2, J1, J2, g, coriolis_as_printed; the rest as NOMINAL.
    """

    name = "Fibc"
    inputs = TRACKING_INPUTS
    outputs = (
        "tau[1]", "tau[2]", "e[1]", "e[2]", "de[1]", "de[2]", "z[1]", "z[2]",
        "varpi[1]", "varpi[2]", "chi_hat[1]", "chi_hat[2]", "uN[1]", "uN[2]", "uA[1]", "uA[2]",
    )
    units = dict(
        TRACKING_UNITS, **{"z[1]": "rad/s", "z[2]": "rad/s", "varpi[1]": "rad", "varpi[2]": "rad",
                           "chi_hat[1]": "rad/s2", "chi_hat[2]": "rad/s2", "uN[1]": "N.m",
                           "uN[2]": "N.m", "uA[1]": "N.m", "uA[2]": "N.m"}
    )

    def __init__(self, K1=3.0, K2=3.0, K3=3.0, K4=1.0, K5=1.0, K6=1.0, a=0.8, chi0=2.0, varpi0=0.0,
                 eps=0.05, varsigma=0.05, v=0.01, Delta=None, dphi1_form="reading", nominal=None):
        n = self.name
        self.K = tuple(joint_pair(n, f"K{i + 1}", k) for i, k in enumerate((K1, K2, K3, K4, K5, K6)))
        self.a = check_real(n, "a", a)
        if not 0.0 < self.a < 1.0:
            raise ControllerError(f"{n}: parameter 'a' must satisfy 0 < a < 1, got {a!r}")
        self.chi0 = joint_pair(n, "chi0", chi0, check_real)
        self.varpi0 = joint_pair(n, "varpi0", varpi0, check_real)
        self.eps = check_nonnegative(n, "eps", eps)
        self.varsigma = check_positive(n, "varsigma", varsigma)
        self.v = joint_pair(n, "v", v, check_nonnegative)
        self.Delta = joint_pair(n, "Delta", self.varsigma if Delta is None else Delta)
        if dphi1_form not in DPHI1_FORMS:
            raise ControllerError(f"{n}: parameter 'dphi1_form' must be one of {DPHI1_FORMS}, got {dphi1_form!r}")
        self.dphi1_form = dphi1_form
        self.model = nominal_model(n, nominal)

    def readings(self) -> dict:
        """Delta and the form of (62)."""
        return {"Delta": list(self.Delta), "dphi1_form": self.dphi1_form}

    def reset(self) -> None:
        """varpi and chi_hat back to their initial values."""
        self.varpi = self.varpi0
        self.chi = self.chi0

    def phi1(self, x1) -> tuple[float, float]:
        """phi1 of (61)."""
        K1, K4 = self.K[0], self.K[3]
        return tuple(-K1[i] * x1[i] - K4[i] * sig(x1[i], self.a) for i in range(2))

    def dphi1(self, x1, x2) -> tuple[float, float]:
        """Singularity-free time derivative of phi1, (62), in the form ``dphi1_form``."""
        K1, K4, a = self.K[0], self.K[3], self.a
        printed = self.dphi1_form == "printed"
        factor = 1.0 if printed else a
        out = []
        for i in range(2):
            switch = abs(x2[i]) if printed else abs(x1[i])
            base = abs(x1[i]) if switch >= self.varsigma and x1[i] != 0.0 else self.Delta[i]
            out.append(-K1[i] * x2[i] - factor * K4[i] * base ** (a - 1.0) * x2[i])
        return tuple(out)

    def phi2(self, z) -> tuple[float, float]:
        """phi2 of (61) [reading]."""
        K2, K3, K5, K6, a = self.K[1], self.K[2], self.K[4], self.K[5], self.a
        w = self.varpi
        return tuple(-K2[i] * z[i] - K5[i] * sig(z[i], a) - K3[i] * w[i] - K6[i] * sig(w[i], a) for i in range(2))

    def control(self, t, q, dq, q_ref, dq_ref, ddq_ref):
        """tau = uN + uA (59); then varpi and (60) advance by one sample."""
        x1 = (q[0] - q_ref[0], q[1] - q_ref[1])
        x2 = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
        p1 = self.phi1(x1)
        z = (x2[0] - p1[0], x2[1] - p1[1])
        d1, p2 = self.dphi1(x1, x2), self.phi2(z)
        M = self.model.M(q)
        acc = tuple(d1[i] + p2[i] - x1[i] + ddq_ref[i] for i in range(2))
        Ma, h0 = mat_vec(M, acc), self.model.h(q, dq)
        uN = (Ma[0] + h0[0], Ma[1] + h0[1])
        Ms = mat_vec(M, (sign(z[0]) * self.chi[0], sign(z[1]) * self.chi[1]))
        uA = (-Ms[0], -Ms[1])
        out = (uN[0] + uA[0], uN[1] + uA[1], x1[0], x1[1], x2[0], x2[1], z[0], z[1],
               self.varpi[0], self.varpi[1], self.chi[0], self.chi[1], uN[0], uN[1], uA[0], uA[1])
        T = self.period
        self.varpi = (self.varpi[0] + T * z[0], self.varpi[1] + T * z[1])
        self.chi = tuple(self.chi[i] + (T * self.v[i] * abs(z[i]) if abs(z[i]) > self.eps else 0.0) for i in range(2))
        return out
