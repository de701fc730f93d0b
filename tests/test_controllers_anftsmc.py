"""ANFTSMC (63)-(65) against the paper's statements and the arm's equations."""

from __future__ import annotations

import math
import random

import pytest

from closed_loop import simulate
from cosim.arm import NOMINAL, ArmModel
from cosim.controllers import Anftsmc, ControllerError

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
    c = Anftsmc()
    c.start(0.0, 1e-3)
    y = dict(zip(c.outputs, c.step(0.0, [1, 1, 0.1, 0, 0.2, 2.0, 0, 0, 1.4, -3.0])))
    for i in (1, 2):
        assert y[f"tau[{i}]"] == pytest.approx(y[f"ueq[{i}]"] + y[f"uasw[{i}]"], rel=1e-14)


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
