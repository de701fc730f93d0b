"""FIBC (59)-(62) against the paper's statements."""

from __future__ import annotations

import math
import random

import pytest

from support.closed_loop import simulate
from cosim.aftc.arm import NOMINAL, ArmModel
from cosim.aftc.controllers import ControllerError, Fibc


def test_dphi1_is_the_time_derivative_of_phi1_away_from_the_switch():
    """(62) for |x1| >= varsigma is d/dt phi1(x1(t)) of (61) (compare with a difference)."""
    c = Fibc()
    rng = random.Random(3)
    for _ in range(50):
        x1 = (rng.choice([-1, 1]) * rng.uniform(0.06, 2), rng.choice([-1, 1]) * rng.uniform(0.06, 2))
        x2 = (rng.uniform(-1, 1), rng.uniform(-1, 1))
        h = 1e-7
        ahead = c.phi1((x1[0] + h * x2[0], x1[1] + h * x2[1]))
        back = c.phi1((x1[0] - h * x2[0], x1[1] - h * x2[1]))
        d = c.dphi1(x1, x2)
        for i in range(2):
            assert d[i] == pytest.approx((ahead[i] - back[i]) / (2 * h), rel=1e-6, abs=1e-9)


def test_dphi1_is_bounded_and_continuous_at_the_switch_with_default_delta():
    """Below varsigma (62) uses Delta (default varsigma): no singularity at x1 = 0, no jump."""
    c = Fibc()
    s = c.varsigma
    below, above = c.dphi1((s * (1 - 1e-12), 0.0), (1.0, 0.0)), c.dphi1((s, 0.0), (1.0, 0.0))
    assert below[0] == pytest.approx(above[0], rel=1e-9)
    assert abs(c.dphi1((0.0, 0.0), (1.0, 1.0))[0]) < 1e3


def test_printed_form_of_62_switches_on_x2_without_the_factor_a():
    c = Fibc(dphi1_form="printed")
    x1, x2 = (0.5, 0.01), (0.2, 0.3)       # |x2_1| >= varsigma, |x2_2| >= varsigma
    d = c.dphi1(x1, x2)
    assert d[0] == pytest.approx(-3 * 0.2 - 1 * 0.5 ** (0.8 - 1) * 0.2, rel=1e-14)
    assert d[1] == pytest.approx(-3 * 0.3 - 1 * 0.01 ** (0.8 - 1) * 0.3, rel=1e-14)
    slow = c.dphi1((0.5, 0.5), (0.01, 0.01))   # |x2| < varsigma: Delta
    assert slow[0] == pytest.approx(-3 * 0.01 - 0.05 ** (0.8 - 1) * 0.01, rel=1e-14)


def test_integral_and_adaptive_states_integrate_60():
    """varpi' = z and chi_hat' = v |z| outside the dead zone eps (60), forward Euler."""
    c = Fibc(v=0.5)
    r = simulate(c, 0.5)
    T = 1e-3
    varpi, chi = [0.0, 0.0], [2.0, 2.0]
    for n in range(len(r["t"])):
        for i in range(2):
            assert r[f"varpi[{i + 1}]"][n] == pytest.approx(varpi[i], abs=1e-12)
            assert r[f"chi_hat[{i + 1}]"][n] == pytest.approx(chi[i], abs=1e-12)
            z = r[f"z[{i + 1}]"][n]
            varpi[i] += T * z
            chi[i] += T * 0.5 * abs(z) if abs(z) > c.eps else 0.0
    assert chi[0] > 2.0


def _sig(x, a):
    """|x|^a sign(x)."""
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0


def test_z_is_x2_minus_phi1():
    """z = x2 - phi1(x1) with phi1_i = -K1_i x1_i - K4_i |x1_i|^a sign(x1_i) (61), Table 1's
    K1 = 3, K4 = 1, a = 0.8 written out here; and at the first sample (varpi = 0, chi_hat = 2)
    uN, uA of (59)-(60) with (62) above varsigma, M0, C0, G0 of cosim.aftc.arm's nominal model."""
    M0 = ArmModel(**NOMINAL)
    rng = random.Random(11)
    cases = [((1.0, 1.0), (0.3, 0.1), (0.2, 2.0), (0.0, 0.0), (0.0, 0.0))]
    for _ in range(30):
        q = (rng.uniform(-2, 2), rng.uniform(-2, 2))
        q_ref = tuple(q[i] - rng.choice([-1, 1]) * rng.uniform(0.06, 1.5) for i in range(2))
        cases.append((q, (rng.uniform(-1, 1), rng.uniform(-1, 1)), q_ref,
                      (rng.uniform(-1, 1), rng.uniform(-1, 1)), (rng.uniform(-2, 2), rng.uniform(-2, 2))))
    for q, dq, q_ref, dq_ref, ddq_ref in cases:
        c = Fibc()
        c.start(0.0, 1e-3)
        y = dict(zip(c.outputs, c.step(0.0, [*q, *dq, *q_ref, *dq_ref, *ddq_ref])))
        x1 = (q[0] - q_ref[0], q[1] - q_ref[1])
        x2 = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
        phi1 = [-3.0 * x1[i] - 1.0 * abs(x1[i]) ** 0.8 * math.copysign(1.0, x1[i]) for i in range(2)]
        z = [x2[i] - phi1[i] for i in range(2)]
        for i in range(2):
            assert y[f"z[{i + 1}]"] == pytest.approx(z[i], rel=1e-14, abs=1e-14)
        dphi1 = [-3.0 * x2[i] - 0.8 * 1.0 * abs(x1[i]) ** (0.8 - 1.0) * x2[i] for i in range(2)]   # (62)
        phi2 = [-3.0 * z[i] - 1.0 * _sig(z[i], 0.8) for i in range(2)]        # varpi(0) = 0
        acc = [dphi1[i] + phi2[i] - x1[i] + ddq_ref[i] for i in range(2)]
        (m11, m12), (m21, m22) = M0.M(q)
        h = M0.h(q, dq)                                                        # C0 dq + G0
        uN = (m11 * acc[0] + m12 * acc[1] + h[0], m21 * acc[0] + m22 * acc[1] + h[1])
        s = [math.copysign(2.0, z[i]) for i in range(2)]                     # sign(z) chi_hat(0)
        uA = (-(m11 * s[0] + m12 * s[1]), -(m21 * s[0] + m22 * s[1]))
        scale = 1.0 + max(abs(v) for v in uN)
        for i in range(2):
            assert y[f"uN[{i + 1}]"] == pytest.approx(uN[i], abs=1e-12 * scale)
            assert y[f"uA[{i + 1}]"] == pytest.approx(uA[i], abs=1e-12 * scale)
            assert y[f"tau[{i + 1}]"] == pytest.approx(uN[i] + uA[i], abs=1e-12 * scale)


@pytest.mark.parametrize("params, words", [(dict(a=1.2), "'a'"), (dict(K3=[3, 0]), "'K3[2]'"),
                                           (dict(varsigma=0), "'varsigma'"), (dict(v=-1), "'v'"),
                                           (dict(dphi1_form="x2"), "'dphi1_form'")])
def test_bad_parameters(params, words):
    with pytest.raises(ControllerError) as err:
        Fibc(**params)
    assert words in str(err.value)
