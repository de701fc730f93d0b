/* The integral sliding manifold (16)-(23) and the ISM law (24)-(29) shared by RFTC-ISM and
 * AFTC-ISM (python/cosim/aftc/controllers/ism.py, same operation order; math.hypot is norm2 of
 * nominal.h). Included by their model.c,
 * which define, before including it:
 *   static double bound(const ModelData *d, const double dq[2]);   k0 + k1 ||dq||^2 of (30) or (46)
 *   static void adapt(ModelData *d, const double S[2], const double dq[2]);   estimates, one sample
 *   static void estimate_outputs(ModelData *d);   the estimates used at this sample, as outputs
 *   static void reset_estimates(ModelData *d);
 * The states e_s, mu_I (and the estimates) advance by forward Euler at samplingPeriod. The
 * saturation readings R25-R27 (antiwindup, freeze_saturated, phi; off by default) read the inputs
 * tauApplied and saturated and the state tau_prev, as ism.py does. */
#ifndef AFTC_ISM_H
#define AFTC_ISM_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"
#include "nominal.h"

/* The value reference of joint i's entry (i = 0, 1) of a size-2 variable whose first entry is vr1. */
#define JOINT_VR(vr1, i) ((vr1) + (i))

/* The derived constants: K1, K2 of (16), gamma2 of (22), m0 (11), sigma (14), c (27). */
typedef struct { double K1, K2, gamma2, m0, sigma, c; } IsmConstants;

/* The constants from the parameters they depend on, computed as the Python class computes them. */
static IsmConstants derive_constants(const double key[6])
{
    const double kappa = key[0], rr = key[1], gb1 = key[2], gb2 = key[3], g0 = key[4], g1 = key[5];
    IsmConstants k;
    k.K1 = (2.0 - rr) * pow(kappa, rr - 1.0);
    k.K2 = (rr - 1.0) * pow(kappa, rr - 2.0);
    k.gamma2 = 2.0 * g1 / (g1 + 1.0);
    k.m0 = 2.0 / (gb1 + gb2);
    k.sigma = (gb2 - gb1) / (gb1 + gb2);
    k.c = (1.0 - g0) / g0;
    return k;
}

/* aux after the sample clock's two: 1 when the constants are kept, the six parameters they came
 * from, the constants (model.toml's aux = 2 + 1 + 6 + 6). */
enum { AUX_ISM_KEPT = 2, AUX_ISM_KEY = 3, AUX_ISM_CONSTANTS = 9 };

/* The derived constants, kept in aux with the parameters they came from and derived again when
 * one of those differs (K1 and K2 are two pow calls a sample otherwise). */
static IsmConstants ism_constants(ModelData *d)
{
    const double *r = d->r;
    const double key[6] = {r[VR_kappa], r[VR_r], r[VR_gb1], r[VR_gb2], r[VR_gamma0], r[VR_gamma1]};
    double *aux = d->aux;
    IsmConstants k;
    if (aux[AUX_ISM_KEPT] == 1.0 && memcmp(aux + AUX_ISM_KEY, key, sizeof key) == 0) {
        memcpy(&k, aux + AUX_ISM_CONSTANTS, sizeof k);
        return k;
    }
    k = derive_constants(key);
    memcpy(aux + AUX_ISM_KEY, key, sizeof key);
    memcpy(aux + AUX_ISM_CONSTANTS, &k, sizeof k);
    aux[AUX_ISM_KEPT] = 1.0;
    return k;
}

/* f(x) of (16) and g(x) = df/dx of (17). */
static double f_manifold(const ModelData *d, const IsmConstants *k, double x)
{
    const double ax = fabs(x);
    if (ax < d->r[VR_kappa]) return k->K1 * x + k->K2 * x * ax;
    return sig(x, d->r[VR_r]);
}

static double g_manifold(const ModelData *d, const IsmConstants *k, double x)
{
    const double ax = fabs(x);
    if (ax < d->r[VR_kappa]) return k->K1 + 2.0 * k->K2 * ax;
    return d->r[VR_r] * pow(ax, d->r[VR_r] - 1.0);
}

/* (26)-(27) with (30)/(46) solved for w = ||tau1||: Newton's method on the scalar fixed point
 * w = (k + sigma ||tau0 - c n1(w) b||)/(1 - sigma), n1(w) = ||tau0 - w b|| (ism.py); bb = ||b||^2,
 * 1 outside the boundary layer R27. */
static double solve_coupling(const double tau0[2], const double b[2], double k, double sigma, double c,
                             double bb)
{
    const double tol = 1e-15, p = tau0[0] * b[0] + tau0[1] * b[1], gain = sigma / (1.0 - sigma);
    double w = (k + sigma * norm2(tau0[0], tau0[1])) / (1.0 - sigma);
    for (int iteration = 1; iteration <= 50; iteration++) {
        const double n1 = norm2(tau0[0] - w * b[0], tau0[1] - w * b[1]);
        const double m = norm2(tau0[0] - c * n1 * b[0], tau0[1] - c * n1 * b[1]);
        const double F = (k + sigma * m) / (1.0 - sigma);
        double w_new = F;
        if (n1 > 0.0 && m > 0.0) {
            const double dF = gain * (c * c * n1 * bb - c * p) / m * (w * bb - p) / n1;
            w_new = w - (w - F) / (1.0 - dF);
        }
        if (fabs(w_new - w) <= tol * (1.0 + fabs(w_new))) return w_new;
        w = w_new;
    }
    return w;
}

/* e_s(0) = -e(0)/alpha (20) and mu_I(0) = -mu'(0)/beta (23): mu(0) = 0 and S(0) = 0. */
static void initialize_manifold(ModelData *d, const IsmConstants *k, const Tracking *x)
{
    double *r = d->r;
    for (int i = 0; i < 2; i++) {
        const double Fe = f_manifold(d, k, x->e[i]), a = r[JOINT_VR(VR_alpha1, i)];
        r[JOINT_VR(VR_e_s1, i)] = -x->e[i] / a;
        r[JOINT_VR(VR_mu_I1, i)] = -(x->de[i] + a * Fe) / r[JOINT_VR(VR_beta1, i)];
    }
}

/* The states to the next sample: forward Euler of (19), (22) and (47), with the saturation
 * readings R25 (mu_I by the applied torque) and R26 (e_s, adaptation held) where on. */
static void advance_states(ModelData *d, const double Fe[2], const double dmu_I[2], const double tau[2],
                           const double tau2[2], const double S[2], const double dq[2], double m0)
{
    double *r = d->r;
    const double T = r[VR_samplingPeriod];
    const bool freeze = d->b[VB_freeze_saturated], antiwindup = d->b[VB_antiwindup];
    bool any = false;
    for (int i = 0; i < 2; i++) {
        const bool saturated = r[JOINT_VR(VR_saturated1, i)] != 0.0;
        double rate = Fe[i], corrected = dmu_I[i];
        if (freeze && saturated) rate = 0.0;                                  /* R26 */
        if (antiwindup && saturated)                                          /* R25 */
            corrected = dmu_I[i] - (r[JOINT_VR(VR_tauApplied1, i)] - r[JOINT_VR(VR_tau_prev1, i)])
                                   / (r[JOINT_VR(VR_beta1, i)] * m0);
        any = any || saturated;
        r[JOINT_VR(VR_tau2_prev1, i)] = tau2[i];
        r[JOINT_VR(VR_tau_prev1, i)] = tau[i];
        r[JOINT_VR(VR_e_s1, i)] += T * rate;
        r[JOINT_VR(VR_mu_I1, i)] += T * corrected;
    }
    if (!(freeze && any)) adapt(d, S, dq);
}

static void law(ModelData *d, bool advance)
{
    double *r = d->r;
    const Tracking x = tracking_inputs(d);
    const IsmConstants k = ism_constants(d);
    const Nominal model = nominal_model(d);
    const double sigma = k.sigma, s = sqrt(k.m0) * r[VR_vartheta];
    double Fe[2], mu[2], dmu[2], dmu_I[2], S[2], b[2] = {0.0, 0.0}, h0[2], tau0[2], tau1[2], tau2[2], tau[2];
    double nS, den, bb = 1.0, w, n01, w_check, bnd;
    if (first_sample(d)) initialize_manifold(d, &k, &x);
    for (int i = 0; i < 2; i++) {
        const double a = r[JOINT_VR(VR_alpha1, i)];
        Fe[i] = f_manifold(d, &k, x.e[i]);                                   /* (19) */
        mu[i] = x.e[i] + a * r[JOINT_VR(VR_e_s1, i)];                               /* (18) */
        dmu[i] = x.de[i] + a * Fe[i];
        dmu_I[i] = sig(mu[i], r[VR_gamma1]) + sig(dmu[i], k.gamma2);         /* (22) */
        S[i] = dmu[i] + r[JOINT_VR(VR_beta1, i)] * r[JOINT_VR(VR_mu_I1, i)];              /* (21) */
    }
    nS = norm2(S[0], S[1]);
    den = nS > r[VR_phi] ? nS : r[VR_phi];                                  /* R27 */
    if (den != 0.0) {                                                        /* (29) */
        b[0] = S[0] / den; b[1] = S[1] / den;
        if (den != nS) bb = b[0] * b[0] + b[1] * b[1];
    }
    nominal_h(&model, x.q, x.dq, h0);
    for (int i = 0; i < 2; i++) {                                            /* (25) */
        const double a = r[JOINT_VR(VR_alpha1, i)], bt = r[JOINT_VR(VR_beta1, i)], Hd = g_manifold(d, &k, x.e[i]);
        tau0[i] = h0[i] + k.m0 * x.ddqRef[i] - a * k.m0 * Hd * x.de[i] - bt * k.m0 * dmu_I[i] - s * b[i];
    }
    bnd = bound(d, x.dq);
    if (d->b[VB_coupling_delayed])
        w = (bnd + sigma * norm2(tau0[0] + r[VR_tau2_prev1], tau0[1] + r[VR_tau2_prev2])) / (1.0 - sigma);
    else
        w = solve_coupling(tau0, b, bnd, sigma, k.c, bb);
    tau1[0] = -b[0] * w; tau1[1] = -b[1] * w;                                /* (26) / (45) */
    n01 = norm2(tau0[0] + tau1[0], tau0[1] + tau1[1]);
    tau2[0] = -k.c * b[0] * n01; tau2[1] = -k.c * b[1] * n01;               /* (27) */
    w_check = (bnd + sigma * norm2(tau0[0] + tau2[0], tau0[1] + tau2[1])) / (1.0 - sigma);
    tau[0] = tau0[0] + tau1[0] + tau2[0];                                    /* (24) */
    tau[1] = tau0[1] + tau1[1] + tau2[1];
    tracking_outputs(d, &x, tau);
    for (int i = 0; i < 2; i++) {
        r[JOINT_VR(VR_S1, i)] = S[i];
        r[JOINT_VR(VR_mu1, i)] = mu[i];
        r[JOINT_VR(VR_tau01, i)] = tau0[i];
        r[JOINT_VR(VR_tau11, i)] = tau1[i];
        r[JOINT_VR(VR_tau21, i)] = tau2[i];
    }
    r[VR_w] = w;
    r[VR_coupling_residual] = (w_check - w) * norm2(b[0], b[1]);
    estimate_outputs(d);
    if (!advance) return;
    advance_states(d, Fe, dmu_I, tau, tau2, S, x.dq, k.m0);
}

static void reset_states(ModelData *d)
{
    for (int i = 0; i < 2; i++)
        d->r[JOINT_VR(VR_e_s1, i)] = d->r[JOINT_VR(VR_mu_I1, i)] = d->r[JOINT_VR(VR_tau2_prev1, i)]
            = d->r[JOINT_VR(VR_tau_prev1, i)] = 0.0;
    reset_estimates(d);
}

/* gb1 < gb2, and the fixed point of the solved coupling a contraction. */
bool model_check(const ModelData *d, char *msg, size_t n)
{
    const double gb1 = d->r[VR_gb1], gb2 = d->r[VR_gb2], g0 = d->r[VR_gamma0];
    double sigma, contraction;
    if (!(gb1 < gb2)) {
        snprintf(msg, n, "gb1 = %g, gb2 = %g: the bounds (12) must satisfy gb1 < gb2", gb1, gb2);
        return false;
    }
    sigma = (gb2 - gb1) / (gb1 + gb2);
    contraction = sigma * ((1.0 - g0) / g0) / (1.0 - sigma);
    if (!d->b[VB_coupling_delayed] && !(contraction < 1.0)) {
        snprintf(msg, n, "coupling_delayed = false (coupling: solve) needs sigma c/(1 - sigma) < 1, got %.3g "
                 "(gb1 = %g, gb2 = %g, gamma0 = %g); set coupling_delayed = true", contraction, gb1, gb2, g0);
        return false;
    }
    return true;
}

#endif
