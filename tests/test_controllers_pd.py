"""The computed-torque PD baseline: gains from python-control, closed-loop error dynamics."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from support.closed_loop import simulate
from cosim.aftc.arm import NOMINAL, ArmModel
from cosim.aftc.controllers import ComputedTorquePd, ControllerError


def test_lqr_gains_solve_the_riccati_equation():
    """K = R^-1 B' P with P from scipy's CARE on the double integrator."""
    c = ComputedTorquePd(q_e=[400.0, 1e4], q_de=[1.0, 0.0], r_u=[1.0, 2.0])
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    for i, (qe, qde, r) in enumerate([(400.0, 1.0, 1.0), (1e4, 0.0, 2.0)]):
        P = solve_continuous_are(A, B, np.diag([qe, qde]), np.array([[r]]))
        K = (B.T @ P / r).ravel()
        assert (c.Kp[i], c.Kd[i]) == pytest.approx((K[0], K[1]), rel=1e-8)


def test_pole_placement_option():
    c = ComputedTorquePd(poles=[-4.0, -6.0])
    assert c.Kp == pytest.approx((24.0, 24.0)) and c.Kd == pytest.approx((10.0, 10.0))


def test_error_follows_the_designed_second_order_dynamics():
    """On the nominal plant, no disturbance, no fault: e'' + Kd e' + Kp e = 0 (closed form)."""
    c = ComputedTorquePd(poles=[-5.0, -8.0])          # e(t) = A e^-5t + B e^-8t
    r = simulate(c, 1.0, period=1e-4, plant=ArmModel(**NOMINAL), disturbance=None, fault=None, method="rk4", substeps=1)
    t = r["t"]
    for i in range(2):
        e0, de0 = r[f"e[{i + 1}]"][0], r[f"de[{i + 1}]"][0]
        B = -(de0 + 5 * e0) / 3.0
        A = e0 - B
        exact = A * np.exp(-5 * t) + B * np.exp(-8 * t)
        assert np.max(np.abs(r[f"e[{i + 1}]"] - exact)) < 2e-3 * abs(e0)


def test_bad_poles():
    with pytest.raises(ControllerError, match="poles"):
        ComputedTorquePd(poles=[1.0, -2.0])
