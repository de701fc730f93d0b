"""ANFTSMC (63)-(65) against the paper's statements and the arm's equations."""

from __future__ import annotations

import math
import random

import pytest

from support.closed_loop import simulate
from cosim.aftc.arm import NOMINAL, ArmModel
from cosim.aftc.controllers import Anftsmc, ControllerError

pytestmark = pytest.mark.filterwarnings("ignore:Anftsmc.*violates a > b:UserWarning")


def _Sdot(c, e, de, edd):
    """Time derivative of S (63) along a motion with error acceleration edd."""
    return tuple(
        de[i] + c.k1[i] * c.a * abs(e[i]) ** (c.a - 1) * de[i] + c.k2[i] * c.b * abs(de[i]) ** (c.b - 1) * edd[i]
        for i in range(2)
    )


@pytest.mark.parametrize("params", [dict(a=2.0), dict(), dict(a=1.1, k1=[10, 30], k2=[2, 1])])
def test_equivalent_control_keeps_S_constant_on_the_nominal_plant(params):
    """With the plant equal to the nominal model, no disturbance and no fault, ueq gives S' = 0."""
    c = Anftsmc(**params)
    plant = ArmModel(**NOMINAL)
    rng = random.Random(1)
    for _ in range(100):
        q = (rng.uniform(-3, 3), rng.uniform(-3, 3))
        dq = (rng.uniform(-2, 2), rng.uniform(-2, 2))
        e = (rng.uniform(-1, 1), rng.uniform(-1, 1))
        de = (rng.uniform(-1, 1), rng.uniform(-1, 1))
        ddq_ref = (rng.uniform(-2, 2), rng.uniform(-2, 2))
        ueq = c.equivalent_control(q, dq, e, de, ddq_ref)
        ddq = plant.ddq(q, dq, ueq)
        Sd = _Sdot(c, e, de, (ddq[0] - ddq_ref[0], ddq[1] - ddq_ref[1]))
        assert abs(Sd[0]) < 1e-12 and abs(Sd[1]) < 1e-12


def test_sliding_variable_is_63():
    c = Anftsmc(a=2.0, b=1.5, k1=[1.0, 2.0], k2=[3.0, 0.5])
    S = c.sliding_variable((0.3, -0.2), (-0.4, 0.1))
    assert S[0] == pytest.approx(0.3 + 1.0 * 0.3**2 - 3.0 * 0.4**1.5, rel=1e-14)
    assert S[1] == pytest.approx(-0.2 - 2.0 * 0.2**2 + 0.5 * 0.1**1.5, rel=1e-14)


def test_adaptive_laws_integrate_65():
    """c_i_hat' of (65), forward Euler at the sampling period, from the recorded S, de, q, dq."""
    c = Anftsmc(lambda0=0.3, lambda1=0.2, lambda2=0.1)
    r = simulate(c, 0.5)
    T, c_hat = 1e-3, [0.0, 0.0, 0.0]
    for n in range(len(r["t"])):
        for i in range(3):
            assert r[f"c{i}_hat"][n] == pytest.approx(c_hat[i], rel=1e-12, abs=1e-15)
        common = T * math.hypot(r["S[1]"][n], r["S[2]"][n]) * math.hypot(r["de[1]"][n], r["de[2]"][n]) ** (c.b - 1)
        c_hat[0] += 0.3 * common
        c_hat[1] += 0.2 * common * math.hypot(*r["q"][n])
        c_hat[2] += 0.1 * common * (r["dq"][n][0] ** 2 + r["dq"][n][1] ** 2)
    assert c_hat[0] > 0.0


def test_torque_is_ueq_plus_uasw_64():
    """tau = ueq + uasw (64) written out with Table 1's a = 1.5, b = 5/3, k1 = 1, k2 = 2,
    Lambda = 150, eta = 0.1, c_hat(0) = 0, and M0, C0, G0 of cosim.aftc.arm's nominal model."""
    a, b, k1, k2, Lam, eta = 1.5, 5.0 / 3.0, 1.0, 2.0, 150.0, 0.1
    M0 = ArmModel(**NOMINAL)
    rng = random.Random(5)
    cases = [((1.0, 1.0), (0.1, 0.0), (0.2, 2.0), (0.0, 0.0), (1.4, -3.0))]
    for _ in range(30):
        cases.append(tuple((rng.uniform(-2, 2), rng.uniform(-2, 2)) for _ in range(5)))
    sgn = lambda x: math.copysign(1.0, x) if x != 0.0 else 0.0
    for q, dq, q_ref, dq_ref, ddq_ref in cases:
        c = Anftsmc()
        c.start(0.0, 1e-3)
        y = dict(zip(c.outputs, c.step(0.0, [*q, *dq, *q_ref, *dq_ref, *ddq_ref])))
        e = [q[i] - q_ref[i] for i in range(2)]
        de = [dq[i] - dq_ref[i] for i in range(2)]
        S = [e[i] + k1 * abs(e[i]) ** a * sgn(e[i]) + k2 * abs(de[i]) ** b * sgn(de[i]) for i in range(2)]  # (63)
        v = [1.0 / (b * k2) * abs(de[i]) ** (2 - b) * (1.0 + a * k1 * abs(e[i]) ** (a - 1)) * sgn(de[i])
             for i in range(2)]
        (m11, m12), (m21, m22) = M0.M(q)
        C, G = M0.C(q, dq), M0.G(q)
        h = [C[i][0] * dq[0] + C[i][1] * dq[1] + G[i] for i in range(2)]                # C0 dq + G0
        acc = [ddq_ref[i] - v[i] for i in range(2)]
        ueq = (m11 * acc[0] + m12 * acc[1] + h[0], m21 * acc[0] + m22 * acc[1] + h[1])
        r = [Lam * S[i] + (0.0 + 0.0 * math.hypot(*q) + 0.0 * (dq[0] ** 2 + dq[1] ** 2) + eta) * sgn(S[i])
             for i in range(2)]
        uasw = (-(m11 * r[0] + m12 * r[1]), -(m21 * r[0] + m22 * r[1]))
        scale = 1.0 + max(abs(x) for x in ueq + uasw)
        for i in range(2):
            assert y[f"S[{i + 1}]"] == pytest.approx(S[i], rel=1e-13, abs=1e-14)
            assert y[f"ueq[{i + 1}]"] == pytest.approx(ueq[i], abs=1e-12 * scale)
            assert y[f"uasw[{i + 1}]"] == pytest.approx(uasw[i], abs=1e-12 * scale)
            assert y[f"tau[{i + 1}]"] == pytest.approx(ueq[i] + uasw[i], abs=1e-12 * scale)


def test_printed_gains_violate_a_gt_b_and_say_so():
    """Table 1's a = 1.5 < b = 5/3: the run goes ahead, the warning is visible."""
    with pytest.warns(UserWarning, match="a > b"):
        c = Anftsmc()
    assert c.warnings and "violates a > b" in c.warnings[0]
    c.start(0.0, 1e-3)
    assert dict(zip(c.outputs, c.step(0.0, [0.0] * 10)))["ab_condition"] == 0.0
    assert c.summary()["a_gt_b"] is False and c.summary()["warnings"] == c.warnings
    ok = Anftsmc(a=2.0)
    assert ok.warnings == [] and ok.summary()["a_gt_b"] is True


@pytest.mark.parametrize("params, words", [(dict(b=2.5), "'b'"), (dict(a=0.5), "'a'"),
                                           (dict(Lambda=[1, -1]), "'Lambda[2]'"), (dict(eta="x"), "'eta'")])
def test_bad_parameters(params, words):
    with pytest.raises(ControllerError) as err:
        Anftsmc(**params)
    assert words in str(err.value)
