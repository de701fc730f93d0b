"""The integral sliding manifold (16)-(23) and the ISM control law (24)-(29) shared by
RFTC-ISM and AFTC-ISM.

The manifold::

    f(x) = K1 x + K2 sig^2(x)  if |x| < kappa,  sig^r(x) otherwise                  (16)
    g(x) = df/dx = K1 + 2 K2 |x|  if |x| < kappa,  r |x|^(r-1) otherwise            (17)
    mu = e + alpha e_s,   e_s' = F(e),   e_s(0) = -e(0)/alpha                        (18)-(20)
    S = mu' + beta mu_I,  mu_I' = Sig^g1(mu) + Sig^g2(mu'),  g2 = 2 g1/(g1 + 1)       (21)-(22)
    mu_I(0) = -mu'(0)/beta                                                           (23)

so mu(0) = 0 and S(0) = 0 at the first sample. alpha and beta are per joint (Table 3 makes
them diagonal matrices), so (18), (21) and (25) act joint by joint.

Integration rule: e_s and mu_I (and the adaptive estimates of AFTC-ISM) are integrated by
forward Euler at the controller's sampling period, as a digital controller does.

Readings (docs/equations.md, R4 and R5), each a named parameter of :class:`IsmController`:

- ``vartheta``: the positive constant of (25), not given in Table 1 (default 1.0).
- ``coupling``: ``"solve"`` (default) solves the coupled tau1/tau2 of (26)-(27) exactly as a
  scalar fixed point on the magnitude w; ``"delayed"`` uses the previous sample's tau2 in (30)
  or (46). The attribute ``coupling`` and the output ``coupling_residual`` record what a run used.

Saturation handling (R25-R27), each off by default, so that the law runs as printed:

- ``antiwindup`` (R25): while the drive of joint i saturated over the last sampling interval,
  mu_I advances by the applied torque instead of the requested one,
  ``mu_I' = Sig^g1(mu) + Sig^g2(mu') - (tau_applied,i - tau_i(t_k-1)) / (beta_i m0)``;
- ``freeze_saturated`` (R26): e_s_i holds while joint i saturated, and the adaptation (47)
  while any joint did;
- ``phi`` (R27): a boundary layer on b(S) in (25), (45) and (27): ``b = S / max(||S||, phi)``.

The inputs ``tauApplied[i]`` (the torque the drive applied over the last sampling interval) and
``saturated[i]`` (1 while it was limited) carry what they need; with the readings off they are
not used. A scenario connects them from the drive through
:class:`cosim.aftc.sensors.DriveMonitor`, which holds them for one sample (a digital controller
reads the drive at the sample, the torque of the interval that ends there).
"""

from __future__ import annotations

import math

from .common import (
    TRACKING_INPUTS, TRACKING_UNITS, ControllerError, TrackingController, check_nonnegative,
    check_open_interval, check_positive, joint_pair, nominal_model, norm, norm2, sig,
)

COUPLINGS = ("solve", "delayed")
DRIVE_INPUTS = ("tauApplied[1]", "tauApplied[2]", "saturated[1]", "saturated[2]")
"""The ISM laws' inputs after TRACKING_INPUTS: the drive as read at the sample (R25, R26)."""
DRIVE_UNITS = {"tauApplied[1]": "N.m", "tauApplied[2]": "N.m", "saturated[1]": "1", "saturated[2]": "1"}


def boundary_vector(S, phi: float) -> tuple[tuple[float, float], float]:
    """b(S) of (29) with the boundary layer R27: S / max(||S||, phi), and ||b||^2 (1 outside the
    layer, where b is the unit vector; phi = 0 is (29) as printed)."""
    n = norm(S)
    den = n if n > phi else phi
    if den == 0.0:
        return (0.0, 0.0), 1.0
    b = (S[0] / den, S[1] / den)
    return b, (1.0 if den == n else b[0] * b[0] + b[1] * b[1])


def manifold_gains(kappa: float, r: float) -> tuple[float, float]:
    """K1 = (2 - r) kappa^(r-1), K2 = (r - 1) kappa^(r-2) of (16)."""
    return (2.0 - r) * kappa ** (r - 1.0), (r - 1.0) * kappa ** (r - 2.0)


def f_manifold(x: float, kappa: float, r: float) -> float:
    """f(x) of (16): a quadratic blend below kappa, sig^r(x) above."""
    ax = abs(x)
    if ax < kappa:
        K1, K2 = manifold_gains(kappa, r)
        return K1 * x + K2 * x * ax
    return sig(x, r)


def g_manifold(x: float, kappa: float, r: float) -> float:
    """g(x) = df/dx of (17)."""
    ax = abs(x)
    if ax < kappa:
        K1, K2 = manifold_gains(kappa, r)
        return K1 + 2.0 * K2 * ax
    return r * ax ** (r - 1.0)


class IntegralSlidingManifold:
    """The states e_s, mu_I of (18)-(23) and the signals mu, mu', mu_I', S.

    Parameters
    ----------
    alpha, beta : tuple of 2 floats
        Per-joint gains of (18) and (21).
    kappa, r : float
        Switch point and exponent of f (16); 0 < kappa < 1, 0 < r < 1.
    gamma1 : float
        Exponent g1 of (22), 0 < g1 < 1; g2 = 2 g1/(g1 + 1).
    """

    def __init__(self, alpha, beta, kappa, r, gamma1):
        self.alpha, self.beta = alpha, beta
        self.kappa, self.r = kappa, r
        self.gamma1 = gamma1
        self.gamma2 = 2.0 * gamma1 / (gamma1 + 1.0)
        self.e_s = (0.0, 0.0)
        self.mu_I = (0.0, 0.0)

    def F(self, e) -> tuple[float, float]:
        """F(e) = [f(e1), f(e2)] of (19)."""
        return (f_manifold(e[0], self.kappa, self.r), f_manifold(e[1], self.kappa, self.r))

    def H(self, e) -> tuple[float, float]:
        """Diagonal of H(e) = diag(g(e_i)) (28)."""
        return (g_manifold(e[0], self.kappa, self.r), g_manifold(e[1], self.kappa, self.r))

    def initialize(self, e, de) -> None:
        """Initial states (20) and (23): mu(0) = 0 and S(0) = 0."""
        a, b = self.alpha, self.beta
        Fe = self.F(e)
        self.e_s = (-e[0] / a[0], -e[1] / a[1])
        self.mu_I = (-(de[0] + a[0] * Fe[0]) / b[0], -(de[1] + a[1] * Fe[1]) / b[1])

    def evaluate(self, e, de):
        """Return F(e), mu (18), mu' , mu_I' (22) and S (21) at the current states."""
        a, b = self.alpha, self.beta
        Fe = self.F(e)
        mu = (e[0] + a[0] * self.e_s[0], e[1] + a[1] * self.e_s[1])
        dmu = (de[0] + a[0] * Fe[0], de[1] + a[1] * Fe[1])
        g1, g2 = self.gamma1, self.gamma2
        dmu_I = (sig(mu[0], g1) + sig(dmu[0], g2), sig(mu[1], g1) + sig(dmu[1], g2))
        S = (dmu[0] + b[0] * self.mu_I[0], dmu[1] + b[1] * self.mu_I[1])
        return Fe, mu, dmu, dmu_I, S

    def advance(self, period: float, Fe, dmu_I) -> None:
        """Forward Euler over one sampling period: e_s' = F(e) (19), mu_I' of (22)."""
        self.e_s = (self.e_s[0] + period * Fe[0], self.e_s[1] + period * Fe[1])
        self.mu_I = (self.mu_I[0] + period * dmu_I[0], self.mu_I[1] + period * dmu_I[1])


def solve_coupling(tau0, b, k, sigma, c, tol=1e-15, max_iter=50, bb=1.0):
    """Solve (26)-(27) with (30)/(46): tau1 = -b w, tau2 = -c b ||tau0 + tau1||,
    w = (k + sigma ||tau0 + tau2||)/(1 - sigma).

    Both parts lie along -b (a unit vector, or shorter inside the boundary layer R27, where
    ``bb`` = ||b||^2 < 1 enters the derivative), so w solves the scalar fixed point
    ``w = F(w) = (k + sigma ||tau0 - c n1(w) b||)/(1 - sigma)``, ``n1(w) = ||tau0 - w b||``,
    a contraction with |F'| <= sigma c/(1 - sigma) < 1. Newton's method on w - F(w) (with the
    exact F') converges in a few iterations; where F' is undefined (a norm at 0) the step is a
    plain fixed-point step.

    Returns
    -------
    w : float
        The magnitude of tau1.
    iterations : int
        Iterations used.
    """
    p = tau0[0] * b[0] + tau0[1] * b[1]
    gain = sigma / (1.0 - sigma)
    w = (k + sigma * norm2(tau0[0], tau0[1])) / (1.0 - sigma)
    for iteration in range(1, max_iter + 1):
        n1 = norm2(tau0[0] - w * b[0], tau0[1] - w * b[1])
        m = norm2(tau0[0] - c * n1 * b[0], tau0[1] - c * n1 * b[1])
        F = (k + sigma * m) / (1.0 - sigma)
        if n1 > 0.0 and m > 0.0:
            dF = gain * (c * c * n1 * bb - c * p) / m * (w * bb - p) / n1
            w_new = w - (w - F) / (1.0 - dF)
        else:
            w_new = F
        if abs(w_new - w) <= tol * (1.0 + abs(w_new)):
            return w_new, iteration
        w = w_new
    return w, max_iter


class IsmController(TrackingController):
    """Integral-sliding-mode fault-tolerant control (24)-(29): the part RFTC-ISM and AFTC-ISM share.

    Subclasses give the bound ``k0 + k1 ||dq||^2`` of (30) or (46) through :meth:`bound` and
    update their estimates in :meth:`adapt`.

    Parameters
    ----------
    alpha, beta : float or list of 2
        Gains of (18) and (21); Table 1: 3 and 7, Table 3: diag(30, 10) and diag(70, 40).
    kappa, r : float
        f's switch point and exponent (16); Table 1: 0.1 and 0.5.
    gamma1 : float
        g1 of (22); Table 1: 0.5.
    gb1, gb2 : float
        Bounds (12) on ||M^-1(q)||: M0 = 2/(gb1 + gb2) I (11), sigma = (gb2 - gb1)/(gb1 + gb2) (14).
    gamma0 : float
        Lowest actuator health of (58); c = (1 - gamma0)/gamma0 in (27). Table 1: 0.65.
    vartheta : float
        The positive constant of (25) [not given in the paper], N.m.
    coupling : {"solve", "delayed"}
        How (26)-(27) are resolved (see the module docstring).
    antiwindup, freeze_saturated : bool
        The saturation readings R25 and R26 (module docstring); default False (as printed).
    phi : float
        The boundary layer R27 on b(S), rad/s; 0 (default) is (29) as printed.
    nominal : mapping, optional
        The controller's nominal model (:func:`~cosim.aftc.controllers.common.nominal_model`):
        any of m1, m2, l1, l2, J1, J2, g, coriolis_as_printed; the rest as NOMINAL.
    """

    name = "IsmController"
    base_outputs = (
        "tau[1]", "tau[2]", "e[1]", "e[2]", "de[1]", "de[2]", "S[1]", "S[2]", "mu[1]", "mu[2]",
        "tau0[1]", "tau0[2]", "tau1[1]", "tau1[2]", "tau2[1]", "tau2[2]", "w", "coupling_residual",
    )
    base_units = dict(
        TRACKING_UNITS, **DRIVE_UNITS, **{"S[1]": "rad/s", "S[2]": "rad/s", "mu[1]": "rad", "mu[2]": "rad",
                           "tau0[1]": "N.m", "tau0[2]": "N.m", "tau1[1]": "N.m", "tau1[2]": "N.m",
                           "tau2[1]": "N.m", "tau2[2]": "N.m", "w": "N.m", "coupling_residual": "N.m"}
    )
    inputs = TRACKING_INPUTS + DRIVE_INPUTS

    def __init__(self, alpha=3.0, beta=7.0, kappa=0.1, r=0.5, gamma1=0.5, gb1=0.09, gb2=0.2,
                 gamma0=0.65, vartheta=1.0, coupling="solve", nominal=None, antiwindup=False,
                 freeze_saturated=False, phi=0.0):
        n = self.name
        self.alpha = joint_pair(n, "alpha", alpha)
        self.beta = joint_pair(n, "beta", beta)
        self.kappa = check_open_interval(n, "kappa", kappa, 0.0, 1.0)
        self.r = check_open_interval(n, "r", r, 0.0, 1.0)
        self.gamma1 = check_open_interval(n, "gamma1", gamma1, 0.0, 1.0)
        self.gb1 = check_positive(n, "gb1", gb1)
        self.gb2 = check_positive(n, "gb2", gb2)
        if not self.gb1 < self.gb2:
            raise ControllerError(f"{n}: parameters must satisfy gb1 < gb2, got gb1={gb1!r}, gb2={gb2!r}")
        self.gamma0 = check_positive(n, "gamma0", gamma0)
        if self.gamma0 > 1.0:
            raise ControllerError(f"{n}: parameter 'gamma0' must satisfy 0 < gamma0 <= 1 (58), got {gamma0!r}")
        self.vartheta = check_positive(n, "vartheta", vartheta)
        if coupling not in COUPLINGS:
            raise ControllerError(f"{n}: parameter 'coupling' must be one of {COUPLINGS}, got {coupling!r}")
        self.coupling = coupling
        for flag, value in (("antiwindup", antiwindup), ("freeze_saturated", freeze_saturated)):
            if not isinstance(value, bool):
                raise ControllerError(f"{n}: parameter '{flag}' must be true or false, got {value!r}")
        self.antiwindup, self.freeze_saturated = antiwindup, freeze_saturated
        self.phi = check_nonnegative(n, "phi", phi)
        self.model = nominal_model(n, nominal)
        self.m0 = 2.0 / (self.gb1 + self.gb2)                      # (11)
        self.sigma = (self.gb2 - self.gb1) / (self.gb1 + self.gb2)  # (14)
        self.c = (1.0 - self.gamma0) / self.gamma0                  # (27)
        self.contraction = self.sigma * self.c / (1.0 - self.sigma)
        if coupling == "solve" and self.contraction >= 1.0:
            raise ControllerError(
                f"{n}: coupling='solve' needs sigma c/(1 - sigma) < 1, got {self.contraction:.3g} "
                f"(gb1={gb1!r}, gb2={gb2!r}, gamma0={gamma0!r}); use coupling='delayed'")
        self.manifold = IntegralSlidingManifold(self.alpha, self.beta, self.kappa, self.r, self.gamma1)

    def readings(self) -> dict:
        """coupling of (26)-(27), vartheta of (25), and the fixed point's contraction factor."""
        return {"coupling": self.coupling, "vartheta": self.vartheta, "contraction": self.contraction,
                "antiwindup": self.antiwindup, "freeze_saturated": self.freeze_saturated, "phi": self.phi}

    def reset(self) -> None:
        """Clear the delayed tau2 and the manifold states (set at the first sample)."""
        self._tau2_prev = (0.0, 0.0)
        self._tau_prev = (0.0, 0.0)
        self.manifold.e_s = (0.0, 0.0)
        self.manifold.mu_I = (0.0, 0.0)

    def bound(self, dq) -> float:
        """k0 + k1 ||dq||^2 (30) or its estimate (46) (subclasses)."""
        raise NotImplementedError

    def adapt(self, S, dq) -> None:
        """Advance the estimates by one sample (subclasses; nothing for RFTC-ISM)."""

    def step(self, t, u):
        """Outputs at sample ``t`` from ``u`` (TRACKING_INPUTS, then DRIVE_INPUTS)."""
        self._drive = ((u[10], u[11]), (u[12] != 0.0, u[13] != 0.0))
        return super().step(t, u)

    def advance(self, Fe, dmu_I, tau, S, dq) -> None:
        """The states to the next sample, with the saturation readings R25 and R26 where on."""
        applied, saturated = self._drive
        rates = list(Fe)
        corrected = list(dmu_I)
        for i in range(2):
            if self.freeze_saturated and saturated[i]:
                rates[i] = 0.0                                            # R26
            if self.antiwindup and saturated[i]:                          # R25
                corrected[i] = dmu_I[i] - (applied[i] - self._tau_prev[i]) / (self.beta[i] * self.m0)
        self._tau_prev = tau
        self.manifold.advance(self.period, rates, corrected)
        if not (self.freeze_saturated and (saturated[0] or saturated[1])):
            self.adapt(S, dq)

    def extra_outputs(self) -> tuple:
        """Outputs after ``base_outputs`` (subclasses)."""
        return ()

    def tau0(self, q, dq, e, de, ddq_ref, dmu_I, b):
        """tau0 of (25) with eta = -C0 dq - G0 - M0 ddq_ref (8) and M0 = m0 I (11)."""
        h0 = self.model.h(q, dq)
        m0, a, bt = self.m0, self.alpha, self.beta
        Hd = self.manifold.H(e)
        s = math.sqrt(m0) * self.vartheta
        return tuple(
            h0[i] + m0 * ddq_ref[i] - a[i] * m0 * Hd[i] * de[i] - bt[i] * m0 * dmu_I[i] - s * b[i]
            for i in range(2)
        )

    def control(self, t, q, dq, q_ref, dq_ref, ddq_ref):
        """tau = tau0 + tau1 + tau2 (24) at one sample; then the states advance."""
        e = (q[0] - q_ref[0], q[1] - q_ref[1])        # (5)
        de = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
        if self._first:
            self.manifold.initialize(e, de)            # (20), (23)
        Fe, mu, dmu, dmu_I, S = self.manifold.evaluate(e, de)
        b, bb = boundary_vector(S, self.phi)           # (29), R27
        tau0 = self.tau0(q, dq, e, de, ddq_ref, dmu_I, b)
        k = self.bound(dq)
        if self.coupling == "solve":
            w, _ = solve_coupling(tau0, b, k, self.sigma, self.c, bb=bb)
        else:
            t2p = self._tau2_prev                      # previous sample's tau2 in (30)/(46)
            w = (k + self.sigma * norm2(tau0[0] + t2p[0], tau0[1] + t2p[1])) / (1.0 - self.sigma)
        tau1 = (-b[0] * w, -b[1] * w)                  # (26) / (45)
        n01 = norm2(tau0[0] + tau1[0], tau0[1] + tau1[1])
        tau2 = (-self.c * b[0] * n01, -self.c * b[1] * n01)   # (27)
        w_check = (k + self.sigma * norm2(tau0[0] + tau2[0], tau0[1] + tau2[1])) / (1.0 - self.sigma)
        tau = (tau0[0] + tau1[0] + tau2[0], tau0[1] + tau1[1] + tau2[1])
        self._tau2_prev = tau2
        extra = self.extra_outputs()
        self.advance(Fe, dmu_I, tau, S, dq)
        return (tau[0], tau[1], e[0], e[1], de[0], de[1], S[0], S[1], mu[0], mu[1],
                tau0[0], tau0[1], tau1[0], tau1[1], tau2[0], tau2[1], w,
                (w_check - w) * norm(b)) + extra
