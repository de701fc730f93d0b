"""ANFTSMC: adaptive nonsingular fast terminal sliding mode control, (63)-(65).

::

    S    = e + k1 Sig^a(e) + k2 Sig^b(de),   k1, k2 > 0,  1 < b < 2,  a > b          (63)
    tau  = ueq + uasw                                                              (64)
    ueq  = M0(q) ddq_ref + C0 dq + G0
           - M0(q) (1/(b k2)) Sig^(2-b)(de) (1 + a k1 |e|^(a-1))   (elementwise)
    uasw = -M0(q) [Lambda S + (c0_hat + c1_hat ||q|| + c2_hat ||dq||^2 + eta) Sgn(S)]
    c0_hat' = lambda0 ||S|| ||de||^(b-1),  c1_hat' = lambda1 ||S|| ||de||^(b-1) ||q||,
    c2_hat' = lambda2 ||S|| ||de||^(b-1) ||dq||^2                                  (65)

M0(q), C0, G0 are the controller's nominal arm (m1 = 0.4, m2 = 1.2 by default). ueq is what
S' = 0 gives when the nominal model equals the plant. The estimates are integrated by forward
Euler at the sampling period; the initial c_i_hat are not given in the paper (default 0).

The paper's gains violate the condition a > b of (63) (Table 1: a = 1.5 < b = 5/3; Table 3:
a = 1.1). They are run as printed; the violation is recorded in the ``warnings`` attribute
(a list of one-line messages) and in the constant output ``ab_condition`` (1 when a > b holds,
0 when it does not), so a run's summary can see it.
"""

from __future__ import annotations

import warnings as _warnings

from .common import (
    TRACKING_INPUTS, TRACKING_UNITS, ControllerError, TrackingController, check_nonnegative,
    check_real, joint_pair, mat_vec, nominal_model, norm2, sig, sign,
)


class Anftsmc(TrackingController):
    """ANFTSMC (63)-(65).

    Parameters
    ----------
    a, b : float
        Exponents of (63); need 1 < b < 2 and a > 1 (a > b is the paper's condition, a warning).
    k1, k2 : float or list of 2
        Gains of (63); Table 1: 1 and 2, Table 3: diag(10, 30) and diag(2, 1).
    Lambda : float or list of 2
        Linear reaching gain of (64), 1/s; Table 1: 150.
    eta : float
        Switching gain of (64); Table 1: 0.1, Table 3: 50.
    lambda0, lambda1, lambda2 : float
        Adaptation gains of (65); Table 1: 0.01.
    c0_hat0, c1_hat0, c2_hat0 : float
        Initial estimates [not given], default 0.
    nominal : mapping, optional
        The controller's nominal model (:func:`~cosim.aftc.controllers.common.nominal_model`):
        any of m1, m2, l1, l2, J1, J2, g, coriolis_as_printed; the rest as NOMINAL.
    """

    name = "Anftsmc"
    inputs = TRACKING_INPUTS
    outputs = (
        "tau[1]", "tau[2]", "e[1]", "e[2]", "de[1]", "de[2]", "S[1]", "S[2]",
        "ueq[1]", "ueq[2]", "uasw[1]", "uasw[2]", "c0_hat", "c1_hat", "c2_hat", "ab_condition",
    )
    units = dict(
        TRACKING_UNITS, **{"S[1]": "rad", "S[2]": "rad", "ueq[1]": "N.m", "ueq[2]": "N.m",
                           "uasw[1]": "N.m", "uasw[2]": "N.m", "c0_hat": "rad/s2",
                           "c1_hat": "1/s2", "c2_hat": "1/rad", "ab_condition": "1"}
    )

    def __init__(self, a=1.5, b=5.0 / 3.0, k1=1.0, k2=2.0, Lambda=150.0, eta=0.1,
                 lambda0=0.01, lambda1=0.01, lambda2=0.01, c0_hat0=0.0, c1_hat0=0.0, c2_hat0=0.0, nominal=None):
        n = self.name
        self.a = check_real(n, "a", a)
        self.b = check_real(n, "b", b)
        if not 1.0 < self.b < 2.0:
            raise ControllerError(f"{n}: parameter 'b' must satisfy 1 < b < 2 (63), got {b!r}")
        if self.a < 1.0:
            raise ControllerError(f"{n}: parameter 'a' must be >= 1 (|e|^(a-1) in ueq is singular at e = 0), got {a!r}")
        self.warnings = []
        if not self.a > self.b:
            message = f"{n}: a = {self.a:g} <= b = {self.b:g} violates a > b of (63); run as given"
            self.warnings.append(message)
            _warnings.warn(message, UserWarning, stacklevel=2)
        self.k1 = joint_pair(n, "k1", k1)
        self.k2 = joint_pair(n, "k2", k2)
        self.Lambda = joint_pair(n, "Lambda", Lambda)
        self.eta = check_nonnegative(n, "eta", eta)
        self.lambdas = tuple(check_nonnegative(n, f"lambda{i}", v) for i, v in enumerate((lambda0, lambda1, lambda2)))
        self.c_hat0 = tuple(check_real(n, f"c{i}_hat0", v) for i, v in enumerate((c0_hat0, c1_hat0, c2_hat0)))
        self.model = nominal_model(n, nominal)

    def readings(self) -> dict:
        """Whether the condition a > b of (63) holds."""
        return {"a": self.a, "b": self.b, "a_gt_b": self.a > self.b}

    def reset(self) -> None:
        """Estimates back to their initial values."""
        self.c_hat = list(self.c_hat0)

    def sliding_variable(self, e, de) -> tuple[float, float]:
        """S of (63)."""
        return tuple(e[i] + self.k1[i] * sig(e[i], self.a) + self.k2[i] * sig(de[i], self.b) for i in range(2))

    def equivalent_control(self, q, dq, e, de, ddq_ref) -> tuple[float, float]:
        """ueq of (64): the torque that keeps S' = 0 on the nominal model."""
        a, b = self.a, self.b
        acc = tuple(
            ddq_ref[i] - sig(de[i], 2.0 - b) * (1.0 + a * self.k1[i] * abs(e[i]) ** (a - 1.0)) / (b * self.k2[i])
            for i in range(2)
        )
        Ma = mat_vec(self.model.M(q), acc)
        h0 = self.model.h(q, dq)
        return (Ma[0] + h0[0], Ma[1] + h0[1])

    def control(self, t, q, dq, q_ref, dq_ref, ddq_ref):
        """tau = ueq + uasw (64); then (65) advances by one sample."""
        e = (q[0] - q_ref[0], q[1] - q_ref[1])
        de = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
        S = self.sliding_variable(e, de)
        ueq = self.equivalent_control(q, dq, e, de, ddq_ref)
        nq, ndq2 = norm2(q[0], q[1]), dq[0] ** 2 + dq[1] ** 2
        c0, c1, c2 = self.c_hat
        gain = c0 + c1 * nq + c2 * ndq2 + self.eta
        v = tuple(self.Lambda[i] * S[i] + gain * sign(S[i]) for i in range(2))
        Mv = mat_vec(self.model.M(q), v)
        uasw = (-Mv[0], -Mv[1])
        common = self.period * norm2(S[0], S[1]) * norm2(de[0], de[1]) ** (self.b - 1.0)
        out = (ueq[0] + uasw[0], ueq[1] + uasw[1], e[0], e[1], de[0], de[1], S[0], S[1],
               ueq[0], ueq[1], uasw[0], uasw[1], c0, c1, c2, 0.0 if self.warnings else 1.0)
        l0, l1, l2 = self.lambdas
        self.c_hat = [c0 + l0 * common, c1 + l1 * common * nq, c2 + l2 * common * ndq2]   # (65)
        return out
