"""Computed-torque PD baseline on the nominal model, gains from python-control.

::

    tau = M0(q) (ddq_ref - Kp e - Kd de) + C0(q, dq) dq + G0(q)

On the nominal model this leaves, per joint, the error dynamics e'' = v with v = -Kp e - Kd de:
a double integrator, A = [[0, 1], [0, 0]], B = [[0], [1]]. The gains [Kp, Kd] are designed once
in ``__init__`` with ``control.lqr(A, B, diag(q_e, q_de), r_u)`` (default) or, when ``poles`` is
given, ``control.place(A, B, poles)``. This is the baseline an engineer would try first: no
fault tolerance and no integral action.
"""

from __future__ import annotations

from .common import (
    TRACKING_INPUTS, TRACKING_UNITS, ControllerError, TrackingController, check_nonnegative,
    check_real, joint_pair, mat_vec, nominal_model,
)


def design_gains(q_e: float, q_de: float, r_u: float, poles=None) -> tuple[float, float]:
    """[Kp, Kd] of the double integrator e'' = v by LQR (or pole placement when ``poles``)."""
    import control
    import numpy as np

    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    if poles is not None:
        K = control.place(A, B, poles)
    else:
        K, _, _ = control.lqr(A, B, np.diag([q_e, q_de]), np.array([[r_u]]))
    K = np.asarray(K, dtype=float).ravel()
    return float(K[0]), float(K[1])


class ComputedTorquePd(TrackingController):
    """Computed-torque PD on the nominal model.

    Parameters
    ----------
    q_e, q_de : float or list of 2
        LQR weights on e and de, per joint (defaults 1e4 and 0: Kp = 100 1/s2, Kd = 14.1 1/s).
    r_u : float or list of 2
        LQR weight on the commanded acceleration v (default 1).
    poles : list of 2 floats, or list of 2 such lists (per joint), or None
        Closed-loop poles of the error dynamics, 1/s (real, negative); replaces the LQR design.
    nominal : mapping, optional
        The controller's nominal model (:func:`~cosim.aftc.controllers.common.nominal_model`):
        any of m1, m2, l1, l2, J1, J2, g, coriolis_as_printed; the rest as NOMINAL.
    """

    name = "ComputedTorquePd"
    inputs = TRACKING_INPUTS
    outputs = ("tau[1]", "tau[2]", "e[1]", "e[2]", "de[1]", "de[2]")
    units = TRACKING_UNITS

    def __init__(self, q_e=1.0e4, q_de=0.0, r_u=1.0, poles=None, nominal=None):
        n = self.name
        q_e = joint_pair(n, "q_e", q_e)
        q_de = joint_pair(n, "q_de", q_de, check_nonnegative)
        r_u = joint_pair(n, "r_u", r_u)
        joint_poles = self._joint_poles(poles)
        gains = [design_gains(q_e[i], q_de[i], r_u[i], joint_poles[i]) for i in range(2)]
        self.Kp = (gains[0][0], gains[1][0])
        self.Kd = (gains[0][1], gains[1][1])
        self.model = nominal_model(n, nominal)

    def readings(self) -> dict:
        """The designed gains."""
        return {"Kp": list(self.Kp), "Kd": list(self.Kd)}

    def _joint_poles(self, poles):
        """Per-joint pole pairs from the ``poles`` parameter."""
        if poles is None:
            return (None, None)
        if not isinstance(poles, (list, tuple)) or len(poles) != 2:
            raise ControllerError(f"{self.name}: parameter 'poles' must be 2 poles or 2 pairs of poles, got {poles!r}")
        pairs = poles if all(isinstance(p, (list, tuple)) for p in poles) else (poles, poles)
        out = []
        for j, pair in enumerate(pairs):
            values = [check_real(self.name, f"poles[{j + 1}]", p) for p in pair]
            if len(values) != 2 or any(p >= 0.0 for p in values):
                raise ControllerError(f"{self.name}: parameter 'poles' needs 2 negative real poles per joint, got {pair!r}")
            out.append(values)
        return out

    def control(self, t, q, dq, q_ref, dq_ref, ddq_ref):
        """The computed-torque law at one sample."""
        e = (q[0] - q_ref[0], q[1] - q_ref[1])
        de = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
        v = tuple(ddq_ref[i] - self.Kp[i] * e[i] - self.Kd[i] * de[i] for i in range(2))
        Mv, h0 = mat_vec(self.model.M(q), v), self.model.h(q, dq)
        return (Mv[0] + h0[0], Mv[1] + h0[1], e[0], e[1], de[0], de[1])
