/* AftcIsm: AFTC-ISM, the ISM law (16)-(29) with the adaptive bound (45)-(47), as the Python class
 * cosim.aftc.controllers.AftcIsm: same parameters, outputs and operation order. The law shared with
 * RFTC-ISM is fmus/control/ism.h; the sample clock fmus/control/sampled.h. */
#include <math.h>

#include "model.h"
#include "sampled.h"


/* k0_hat + k1_hat ||dq||^2 of (46). */
static double bound(const ModelData *d, const double dq[2])
{
    return d->r[VR_k0_hat_state] + d->r[VR_k1_hat_state] * (pow(dq[0], 2.0) + pow(dq[1], 2.0));
}

/* Forward Euler step of (47): k0_hat' = vartheta0 ||S||, k1_hat' = vartheta1 ||dq||^2 ||S||. */
static void adapt(ModelData *d, const double S[2], const double dq[2])
{
    double *r = d->r;
    const double T = r[VR_samplingPeriod], nS = sqrt(pow(S[0], 2.0) + pow(S[1], 2.0));  /* = x^0.5 */
    r[VR_k0_hat_state] += T * r[VR_vartheta0] * nS;
    r[VR_k1_hat_state] += T * r[VR_vartheta1] * (pow(dq[0], 2.0) + pow(dq[1], 2.0)) * nS;
}

/* The outputs k0_hat, k1_hat: the estimates used at this sample. */
static void estimate_outputs(ModelData *d)
{
    d->r[VR_k0_hat] = d->r[VR_k0_hat_state];
    d->r[VR_k1_hat] = d->r[VR_k1_hat_state];
}

static void reset_estimates(ModelData *d)
{
    d->r[VR_k0_hat_state] = d->r[VR_k0_hat0];
    d->r[VR_k1_hat_state] = d->r[VR_k1_hat0];
}

#include "ism.h"
