/* RftcIsm: RFTC-ISM, the ISM law (16)-(30) with the bound coefficients k0, k1 known, as the
 * Python class cosim.controllers.RftcIsm. The law shared with AFTC-ISM is fmus/control/ism.h;
 * the sample clock fmus/control/sampled.h. */
#include <math.h>

#include "model.h"
#include "sampled.h"


/* k0 + k1 ||dq||^2 of (30). */
static double bound(const ModelData *d, const double dq[2])
{
    return d->r[VR_k0] + d->r[VR_k1] * (pow(dq[0], 2.0) + pow(dq[1], 2.0));
}

static void adapt(ModelData *d, const double S[2], const double dq[2]) { (void)d; (void)S; (void)dq; }

static void estimate_outputs(ModelData *d) { (void)d; }

static void reset_estimates(ModelData *d) { (void)d; }

#include "ism.h"
