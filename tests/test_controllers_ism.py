"""RFTC-ISM and AFTC-ISM against the paper's own statements on (16)-(29) and (45)-(47)."""

from __future__ import annotations

import math
import random

import pytest

from support.closed_loop import simulate
from cosim.aftc.controllers import AftcIsm, ControllerError, RftcIsm
from cosim.aftc.controllers.ism import f_manifold, g_manifold, solve_coupling

TABLE3 = dict(kappa=0.01, r=0.5, alpha=[30, 10], beta=[70, 40], vartheta0=0.7, vartheta1=0.7,
              gamma1=0.5, gb1=0.09, gb2=0.2, gamma0=0.65)


@pytest.mark.parametrize("kappa, r", [(0.1, 0.5), (0.01, 0.5), (0.5, 0.2), (0.9, 0.9)])
def test_f_and_g_are_continuous_at_kappa(kappa, r):
    """(16)-(17): f and g = f' have no jump at |x| = kappa (the K1, K2 of (16) make it so)."""
    h = 1e-12
    for x in (kappa, -kappa):
        assert f_manifold(x - h, kappa, r) == pytest.approx(f_manifold(x + h, kappa, r), abs=1e-9)
        assert g_manifold(x - h, kappa, r) == pytest.approx(g_manifold(x + h, kappa, r), abs=1e-8)
    assert f_manifold(kappa, kappa, r) == pytest.approx(kappa**r, rel=1e-14)


@pytest.mark.parametrize("x", [-0.7, -0.09, -0.03, 0.0004, 0.05, 0.2, 1.5])
def test_g_is_the_derivative_of_f(x):
    """(17) is df/dx: compare with a central difference of (16)."""
    h = 1e-7
    numeric = (f_manifold(x + h, 0.1, 0.5) - f_manifold(x - h, 0.1, 0.5)) / (2 * h)
    assert g_manifold(x, 0.1, 0.5) == pytest.approx(numeric, rel=1e-6)


def _first_sample(controller, e0, de0, q=(1.0, 1.0)):
    """Outputs at t = 0 for a given initial error."""
    controller.start(0.0, 1e-3)
    u = [q[0], q[1], 0.3, -0.2, q[0] - e0[0], q[1] - e0[1], 0.3 - de0[0], -0.2 - de0[1], 0.1, -0.4,
         0.0, 0.0, 0.0, 0.0]
    return dict(zip(controller.outputs, controller.step(0.0, u)))


@pytest.mark.parametrize("cls, params", [(AftcIsm, {}), (RftcIsm, {}), (AftcIsm, TABLE3)])
def test_mu_and_S_vanish_at_the_first_sample(cls, params):
    """Remark 1: (20) and (23) give mu(0) = 0 and S(0) = 0, so there is no reaching phase."""
    rng = random.Random(4)
    for _ in range(20):
        e0 = (rng.uniform(-2, 2), rng.uniform(-2, 2))
        de0 = (rng.uniform(-3, 3), rng.uniform(-3, 3))
        y = _first_sample(cls(**params), e0, de0)
        for name in ("mu[1]", "mu[2]", "S[1]", "S[2]"):
            assert abs(y[name]) < 1e-12, (name, e0, de0)


@pytest.fixture(scope="module")
def aftc_run():
    """AFTC-ISM in the Section 5 loop for 1 s, long enough for S to leave 0 on every sample."""
    c = AftcIsm()
    return c, simulate(c, 1.0)


def test_solved_tau1_tau2_satisfy_26_27(aftc_run):
    """The solved parts satisfy (26)/(45)-(46) and (27) to 1e-12 on every sample."""
    c, r = aftc_run
    checked = 0
    for n in range(len(r["t"])):
        S = (r["S[1]"][n], r["S[2]"][n])
        nS = math.hypot(*S)
        if nS == 0.0:
            continue
        b = (S[0] / nS, S[1] / nS)
        t0 = (r["tau0[1]"][n], r["tau0[2]"][n])
        t1 = (r["tau1[1]"][n], r["tau1[2]"][n])
        t2 = (r["tau2[1]"][n], r["tau2[2]"][n])
        dq2 = r["dq"][n][0] ** 2 + r["dq"][n][1] ** 2
        w1 = (r["k0_hat"][n] + r["k1_hat"][n] * dq2 + c.sigma * math.hypot(t0[0] + t2[0], t0[1] + t2[1])) / (1 - c.sigma)
        n01 = math.hypot(t0[0] + t1[0], t0[1] + t1[1])
        scale = 1.0 + math.hypot(*t0)
        for i in range(2):
            assert abs(t1[i] + b[i] * w1) <= 1e-12 * scale                              # (45)-(46)
            assert abs(t2[i] + (1 - c.gamma0) / c.gamma0 * b[i] * n01) <= 1e-12 * scale   # (27)
            assert r["tau[%d]" % (i + 1)][n] == pytest.approx(t0[i] + t1[i] + t2[i], abs=1e-12 * scale)  # (24)
        checked += 1
    assert checked > 900


def test_fixed_point_solves_the_scalar_equation_for_random_data():
    """solve_coupling returns the root of the scalar equation w = F(w) of docs/equations.md, R5."""
    rng = random.Random(7)
    for _ in range(200):
        tau0 = (rng.uniform(-50, 50), rng.uniform(-50, 50))
        a = rng.uniform(0, 2 * math.pi)
        b = (math.cos(a), math.sin(a))
        if rng.random() < 0.25:                       # b along tau0: the norms nearly cancel
            b = (tau0[0] / math.hypot(*tau0), tau0[1] / math.hypot(*tau0))
        k = rng.uniform(0, 20)
        w, iterations = solve_coupling(tau0, b, k, 0.3793, 0.5385)
        assert iterations <= 10
        n1 = math.hypot(tau0[0] - w * b[0], tau0[1] - w * b[1])
        rhs = (k + 0.3793 * math.hypot(tau0[0] - 0.5385 * n1 * b[0], tau0[1] - 0.5385 * n1 * b[1])) / (1 - 0.3793)
        assert w == pytest.approx(rhs, rel=1e-13, abs=1e-13)


def test_adaptive_law_integrates_47(aftc_run):
    """k0_hat' = vartheta0 ||S||, k1_hat' = vartheta1 ||dq||^2 ||S|| (47), forward Euler at T."""
    c, r = aftc_run
    T = 1e-3
    k0, k1 = c.k0_hat0, c.k1_hat0
    for n in range(len(r["t"])):
        assert r["k0_hat"][n] == pytest.approx(k0, rel=1e-12, abs=1e-15)
        assert r["k1_hat"][n] == pytest.approx(k1, rel=1e-12, abs=1e-15)
        nS = math.hypot(r["S[1]"][n], r["S[2]"][n])
        k0 += T * c.vartheta0 * nS
        k1 += T * c.vartheta1 * (r["dq"][n][0] ** 2 + r["dq"][n][1] ** 2) * nS
    assert r["k0_hat"][-1] > 0.0


def test_manifold_states_integrate_18_19(aftc_run):
    """mu = e + alpha e_s (18) with e_s(0) = -e(0)/alpha and e_s' = F(e) (19), forward Euler."""
    c, r = aftc_run
    T, alpha = 1e-3, c.alpha
    e_s = [-r["e[1]"][0] / alpha[0], -r["e[2]"][0] / alpha[1]]
    for n in range(len(r["t"])):
        for i in range(2):
            e = r[f"e[{i + 1}]"][n]
            assert r[f"mu[{i + 1}]"][n] == pytest.approx(e + alpha[i] * e_s[i], abs=1e-12)
            e_s[i] += T * f_manifold(e, c.kappa, c.r)


def _inputs_of(r):
    """The controller's input sequence of a recorded loop: plant q, dq and (57) in closed form."""
    from support.closed_loop import reference57
    inputs = []
    for n, t in enumerate(r["t"]):
        qr, dqr, ddqr = reference57(t)
        inputs.append([r["q"][n][0], r["q"][n][1], r["dq"][n][0], r["dq"][n][1],
                       qr[0], qr[1], dqr[0], dqr[1], ddqr[0], ddqr[1], 0.0, 0.0, 0.0, 0.0])
    return inputs


def _replay(controller, inputs, period=1e-3):
    """Step ``controller`` through ``inputs`` (one sample per period); outputs by name, per sample."""
    controller.start(0.0, period)
    rows = [dict(zip(controller.outputs, controller.step(n * period, u))) for n, u in enumerate(inputs)]
    return {name: [row[name] for row in rows] for name in controller.outputs}


@pytest.fixture(scope="module")
def delayed_inputs():
    """The input sequence of AFTC-ISM with coupling='delayed' in the Section 5 loop, 0.2 s."""
    return _inputs_of(simulate(AftcIsm(coupling="delayed"), 0.2))


def _bound(y, n, u, k0k1):
    """k0 + k1 ||dq||^2: the estimates (46) when ``k0k1`` is None, else the known bound (30)."""
    dq2 = u[2] ** 2 + u[3] ** 2
    if k0k1 is None:
        return y["k0_hat"][n] + y["k1_hat"][n] * dq2
    return k0k1[0] + k0k1[1] * dq2


def _coupling_residuals(c, y, inputs, k0k1):
    """Per sample with S != 0: |w - (26)/(30) with this sample's tau2| (solved coupling) and
    |w - the same with the previous sample's tau2| (delayed coupling), and the (27) residual."""
    solved, delayed, r27 = [], [], []
    for n in range(1, len(inputs)):
        S = (y["S[1]"][n], y["S[2]"][n])
        nS = math.hypot(*S)
        if nS == 0.0:
            continue
        b = (S[0] / nS, S[1] / nS)
        t0 = (y["tau0[1]"][n], y["tau0[2]"][n])
        t1 = (y["tau1[1]"][n], y["tau1[2]"][n])
        t2 = (y["tau2[1]"][n], y["tau2[2]"][n])
        t2p = (y["tau2[1]"][n - 1], y["tau2[2]"][n - 1])
        k = _bound(y, n, inputs[n], k0k1)
        scale = 1.0 + math.hypot(*t0)
        w_now = (k + c.sigma * math.hypot(t0[0] + t2[0], t0[1] + t2[1])) / (1 - c.sigma)
        w_prev = (k + c.sigma * math.hypot(t0[0] + t2p[0], t0[1] + t2p[1])) / (1 - c.sigma)
        n01 = math.hypot(t0[0] + t1[0], t0[1] + t1[1])
        solved.append(max(abs(t1[i] + b[i] * w_now) for i in range(2)) / scale)      # (26)/(45)-(46)
        delayed.append(max(abs(t1[i] + b[i] * w_prev) for i in range(2)) / scale)
        r27.append(max(abs(t2[i] + (1 - c.gamma0) / c.gamma0 * b[i] * n01) for i in range(2)) / scale)
    return solved, delayed, r27


def test_delayed_coupling_uses_previous_tau2(delayed_inputs):
    """coupling='delayed': (46) uses the previous sample's tau2, (27) the current tau0 + tau1;
    on the same input sequence coupling='solve' gives another tau, one that satisfies (26)-(27)
    with the current tau2."""
    inputs = delayed_inputs
    late, solve = AftcIsm(coupling="delayed"), AftcIsm(coupling="solve")
    yd, ys = _replay(late, inputs), _replay(solve, inputs)
    solved, delayed, r27 = _coupling_residuals(late, yd, inputs, None)
    assert len(delayed) > 150                                  # samples with S != 0 were checked
    assert max(delayed) <= 1e-12 and max(r27) <= 1e-12          # delayed (46) and (27)
    solved_s, _, r27_s = _coupling_residuals(solve, ys, inputs, None)
    assert len(solved_s) > 150
    assert max(solved_s) <= 1e-12 and max(r27_s) <= 1e-12      # solved (45)-(46) and (27)
    dtau = max(abs(ys[f"tau[{i}]"][n] - yd[f"tau[{i}]"][n]) for i in (1, 2) for n in range(len(inputs)))
    assert dtau > 1e-6, dtau                                  # the two couplings differ
    assert max(solved) > 1e-6                                  # delayed tau does not solve (26)-(27)


@pytest.mark.parametrize("coupling", ["solve", "delayed"])
@pytest.mark.parametrize("cls, params, k0k1", [(AftcIsm, {}, None), (RftcIsm, dict(k0=4.0, k1=0.5), (4.0, 0.5))],
                         ids=["aftc", "rftc"])
def test_summary_records_the_coupling_used(delayed_inputs, coupling, cls, params, k0k1):
    """summary()['coupling'] names the coupling the torques were computed with: on a fixed input
    sequence, tau1 satisfies (26)/(46) with this sample's tau2 for 'solve' and with the previous
    sample's for 'delayed', and not the other one."""
    c = cls(coupling=coupling, **params)
    y = _replay(c, delayed_inputs)
    used = c.summary()["coupling"]
    assert used == coupling
    solved, delayed, r27 = _coupling_residuals(c, y, delayed_inputs, k0k1)
    assert len(solved) > 150 and max(r27) <= 1e-12
    match, other = (solved, delayed) if used == "solve" else (delayed, solved)
    assert max(match) <= 1e-12 and max(other) > 1e-6


def test_rftc_uses_known_bound_30():
    """RFTC-ISM's w is (30) with the constant k0, k1 given as parameters."""
    c = RftcIsm(k0=4.0, k1=0.5)
    r = simulate(c, 0.2)
    n = len(r["t"]) - 1
    t0 = (r["tau0[1]"][n], r["tau0[2]"][n])
    t2 = (r["tau2[1]"][n], r["tau2[2]"][n])
    dq2 = r["dq"][n][0] ** 2 + r["dq"][n][1] ** 2
    w30 = (4.0 + 0.5 * dq2 + c.sigma * math.hypot(t0[0] + t2[0], t0[1] + t2[1])) / (1 - c.sigma)
    assert r["w"][n] == pytest.approx(w30, rel=1e-12)


def test_nominal_constants_11_14():
    """M0 = 2/(gb1 + gb2) (11) and sigma = (gb2 - gb1)/(gb1 + gb2) (14) from Table 1."""
    c = AftcIsm()
    assert c.m0 == pytest.approx(6.8966, rel=1e-4)
    assert c.sigma == pytest.approx(0.3793, rel=1e-4)


@pytest.mark.parametrize("params, words", [
    (dict(r=1.5), "'r'"), (dict(kappa=0.0), "'kappa'"), (dict(gb1=0.3), "gb1 < gb2"),
    (dict(alpha=[1, 2, 3]), "'alpha'"), (dict(vartheta=float("nan")), "'vartheta'"),
    (dict(coupling="iterate"), "'coupling'"), (dict(nominal={"m1": -1}), "'nominal.m1'"), (dict(gamma0=0.1), "coupling='delayed'"),
])
def test_bad_parameters_give_one_line_errors(params, words):
    with pytest.raises(ControllerError) as err:
        AftcIsm(**params)
    assert words in str(err.value) and "\n" not in str(err.value)


def test_nan_input_and_call_order_are_reported():
    c = AftcIsm()
    with pytest.raises(ControllerError, match="before start"):
        c.step(0.0, [0.0] * 14)
    c.start(0.0, 1e-3)
    with pytest.raises(ControllerError, match=r"input dq\[2\] is nan"):
        c.step(0.0, [0, 0, 0, float("nan"), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
