/* Fibc: FIBC (59)-(62), as the Python class cosim.controllers.Fibc: same parameters, outputs
 * and operation order (readings of phi2 and (62) as there; dphi1_printed selects the printed
 * form of (62), the class's dphi1_form = "printed").
 *
 *   x1 = e, x2 = de, z = x2 - phi1(x1), varpi' = z, tau = uN + uA                      (59)
 *   uN = M0(q) [phi1'(x1) + phi2(z) - x1 + ddqRef] + C0 dq + G0,  uA = -M0(q) Sgn(z) chi_hat
 *   chi_i_hat' = v_i |z_i| when |z_i| > eps, else 0                                   (60)
 * varpi and chi_hat advance by forward Euler at samplingPeriod (fmus/control/sampled.h). */
#include <math.h>

#include "model.h"
#include "sampled.h"
#include "nominal.h"

#define J(vr, i) ((vr) + (i))
#define K(n, i) (d->r[J(VR_K##n##1, i)])

/* phi1'(x1) of (62): the reading switches on |x1| with the factor a; printed on |x2| without. */
static double dphi1(const ModelData *d, int i, double x1, double x2)
{
    const bool printed = d->b[VB_dphi1_printed];
    const double a = d->r[VR_a], factor = printed ? 1.0 : a;
    const double turn = printed ? fabs(x2) : fabs(x1);
    const double base = turn >= d->r[VR_varsigma] && x1 != 0.0 ? fabs(x1) : d->r[J(VR_Delta1, i)];
    return -K(1, i) * x2 - factor * K(4, i) * pow(base, a - 1.0) * x2;
}

static void law(ModelData *d, bool advance)
{
    double *r = d->r;
    const Tracking x = tracking_inputs(d);
    const Nominal model = nominal_model(d);
    const double a = r[VR_a], T = r[VR_samplingPeriod];
    double z[2], acc[2], s[2], M[2][2], Ma[2], Ms[2], h0[2], uN[2], uA[2], tau[2];
    for (int i = 0; i < 2; i++) {
        const double x1 = x.e[i], x2 = x.de[i], w = r[J(VR_varpi_state1, i)];
        const double p1 = -K(1, i) * x1 - K(4, i) * sig(x1, a);                                /* (61) */
        double p2;
        z[i] = x2 - p1;
        p2 = -K(2, i) * z[i] - K(5, i) * sig(z[i], a) - K(3, i) * w - K(6, i) * sig(w, a);
        acc[i] = dphi1(d, i, x1, x2) + p2 - x1 + x.ddqRef[i];
        s[i] = sign(z[i]) * r[J(VR_chi_hat_state1, i)];
        r[J(VR_varpi1, i)] = w;
        r[J(VR_chi_hat1, i)] = r[J(VR_chi_hat_state1, i)];
    }
    nominal_M(&model, x.q, M);
    nominal_h(&model, x.q, x.dq, h0);
    mat_vec(M, acc, Ma);
    mat_vec(M, s, Ms);
    for (int i = 0; i < 2; i++) {                                                              /* (59) */
        uN[i] = Ma[i] + h0[i];
        uA[i] = -Ms[i];
        tau[i] = uN[i] + uA[i];
        r[J(VR_z1, i)] = z[i];
        r[J(VR_uN1, i)] = uN[i];
        r[J(VR_uA1, i)] = uA[i];
    }
    tracking_outputs(d, &x, tau);
    if (!advance) return;
    for (int i = 0; i < 2; i++) {
        r[J(VR_varpi_state1, i)] += T * z[i];
        r[J(VR_chi_hat_state1, i)] += fabs(z[i]) > r[VR_eps] ? T * r[J(VR_v1, i)] * fabs(z[i]) : 0.0;   /* (60) */
    }
}

static void reset_states(ModelData *d)
{
    for (int i = 0; i < 2; i++) {
        d->r[J(VR_varpi_state1, i)] = d->r[J(VR_varpi01, i)];
        d->r[J(VR_chi_hat_state1, i)] = d->r[J(VR_chi01, i)];
    }
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;
}

