/* Anftsmc: ANFTSMC (63)-(65), as the Python class cosim.aftc.controllers.Anftsmc: same parameters,
 * outputs and operation order.
 *
 *   S    = e + k1 Sig^a(e) + k2 Sig^b(de)                                           (63)
 *   tau  = ueq + uasw                                                              (64)
 *   ueq  = M0(q) [ddqRef - Sig^(2-b)(de) (1 + a k1 |e|^(a-1)) / (b k2)] + C0 dq + G0
 *   uasw = -M0(q) [Lambda S + (c0_hat + c1_hat ||q|| + c2_hat ||dq||^2 + eta) Sgn(S)]
 *   c_i_hat' of (65), forward Euler at samplingPeriod (fmus/control/sampled.h).
 * The paper's gains violate a > b of (63); they run as given and ab_condition says so. */
#include <math.h>

#include "model.h"
#include "sampled.h"
#include "nominal.h"

#define J(vr, i) ((vr) + (i))

static void law(ModelData *d, bool advance)
{
    double *r = d->r;
    const Tracking x = tracking_inputs(d);
    const Nominal model = nominal_model(d);
    const double a = r[VR_a], b = r[VR_b];
    const double c0 = r[VR_c0_hat_state], c1 = r[VR_c1_hat_state], c2 = r[VR_c2_hat_state];
    double S[2], acc[2], v[2], M[2][2], Ma[2], Mv[2], h0[2], ueq[2], uasw[2], tau[2];
    double nq, ndq2, gain, common;
    for (int i = 0; i < 2; i++) {
        const double k1 = r[J(VR_k11, i)], k2 = r[J(VR_k21, i)];
        S[i] = x.e[i] + k1 * sig(x.e[i], a) + k2 * sig(x.de[i], b);                        /* (63) */
        acc[i] = x.ddqRef[i] - sig(x.de[i], 2.0 - b) * (1.0 + a * k1 * pow(fabs(x.e[i]), a - 1.0)) / (b * k2);
    }
    nominal_M(&model, x.q, M);
    nominal_h(&model, x.q, x.dq, h0);
    mat_vec(M, acc, Ma);
    nq = norm2(x.q[0], x.q[1]);
    ndq2 = pow(x.dq[0], 2.0) + pow(x.dq[1], 2.0);
    gain = c0 + c1 * nq + c2 * ndq2 + r[VR_eta];
    for (int i = 0; i < 2; i++) v[i] = r[J(VR_Lambda1, i)] * S[i] + gain * sign(S[i]);
    mat_vec(M, v, Mv);
    for (int i = 0; i < 2; i++) {                                                          /* (64) */
        ueq[i] = Ma[i] + h0[i];
        uasw[i] = -Mv[i];
        tau[i] = ueq[i] + uasw[i];
        r[J(VR_S1, i)] = S[i];
        r[J(VR_ueq1, i)] = ueq[i];
        r[J(VR_uasw1, i)] = uasw[i];
    }
    tracking_outputs(d, &x, tau);
    r[VR_c0_hat] = c0;
    r[VR_c1_hat] = c1;
    r[VR_c2_hat] = c2;
    r[VR_ab_condition] = a > b ? 1.0 : 0.0;
    if (!advance) return;
    common = r[VR_samplingPeriod] * norm2(S[0], S[1]) * pow(norm2(x.de[0], x.de[1]), b - 1.0);
    r[VR_c0_hat_state] = c0 + r[VR_lambda0] * common;                                       /* (65) */
    r[VR_c1_hat_state] = c1 + r[VR_lambda1] * common * nq;
    r[VR_c2_hat_state] = c2 + r[VR_lambda2] * common * ndq2;
}

static void reset_states(ModelData *d)
{
    d->r[VR_c0_hat_state] = d->r[VR_c0_hat0];
    d->r[VR_c1_hat_state] = d->r[VR_c1_hat0];
    d->r[VR_c2_hat_state] = d->r[VR_c2_hat0];
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;
}

