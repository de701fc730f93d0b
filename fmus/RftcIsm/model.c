/* RftcIsm: RFTC-ISM, the ISM law (16)-(30) with the bound coefficients k0, k1 known, as the
 * Python class cosim.controllers.RftcIsm. The law shared with AFTC-ISM is fmus/control/ism.h;
 * the sample clock fmus/control/sampled.h. */
#include <math.h>

#include "model.h"
#include "sampled.h"


/* BEGIN variable table (generated from the controller's parameter list) */
const RealVar REAL_VARS[N_REALS] = {
    [VR_q1] = {"q[1]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_q2] = {"q[2]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_dq1] = {"dq[1]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_dq2] = {"dq[2]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_qRef1] = {"qRef[1]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_qRef2] = {"qRef[2]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_dqRef1] = {"dqRef[1]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_dqRef2] = {"dqRef[2]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_ddqRef1] = {"ddqRef[1]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_ddqRef2] = {"ddqRef[2]", VAR_INPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau1] = {"tau[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau2] = {"tau[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_e1] = {"e[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_e2] = {"e[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_de1] = {"de[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_de2] = {"de[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_S1] = {"S[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_S2] = {"S[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_mu1] = {"mu[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_mu2] = {"mu[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau01] = {"tau0[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau02] = {"tau0[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau11] = {"tau1[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau12] = {"tau1[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau21] = {"tau2[1]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau22] = {"tau2[2]", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_w] = {"w", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_coupling_residual] = {"coupling_residual", VAR_OUTPUT, 0.0, -INFINITY, INFINITY, false, false},
    [VR_e_s1] = {"e_s[1]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_e_s2] = {"e_s[2]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_mu_I1] = {"mu_I[1]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_mu_I2] = {"mu_I[2]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau2_prev1] = {"tau2_prev[1]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_tau2_prev2] = {"tau2_prev[2]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_alpha1] = {"alpha[1]", VAR_PARAMETER, 3.0, 0.0, INFINITY, true, false},
    [VR_alpha2] = {"alpha[2]", VAR_PARAMETER, 3.0, 0.0, INFINITY, true, false},
    [VR_beta1] = {"beta[1]", VAR_PARAMETER, 7.0, 0.0, INFINITY, true, false},
    [VR_beta2] = {"beta[2]", VAR_PARAMETER, 7.0, 0.0, INFINITY, true, false},
    [VR_kappa] = {"kappa", VAR_PARAMETER, 0.1, 0.0, 1.0, true, true},
    [VR_r] = {"r", VAR_PARAMETER, 0.5, 0.0, 1.0, true, true},
    [VR_gamma1] = {"gamma1", VAR_PARAMETER, 0.5, 0.0, 1.0, true, true},
    [VR_gb1] = {"gb1", VAR_PARAMETER, 0.09, 0.0, INFINITY, true, false},
    [VR_gb2] = {"gb2", VAR_PARAMETER, 0.2, 0.0, INFINITY, true, false},
    [VR_gamma0] = {"gamma0", VAR_PARAMETER, 0.65, 0.0, 1.0, true, false},
    [VR_vartheta] = {"vartheta", VAR_PARAMETER, 1.0, 0.0, INFINITY, true, false},
    [VR_k0] = {"k0", VAR_PARAMETER, 10.0, 0.0, INFINITY, false, false},
    [VR_k1] = {"k1", VAR_PARAMETER, 1.0, 0.0, INFINITY, false, false},
    [VR_m1] = {"m1", VAR_PARAMETER, 0.4, 0.0, INFINITY, true, false},
    [VR_m2] = {"m2", VAR_PARAMETER, 1.2, 0.0, INFINITY, true, false},
    [VR_l1] = {"l1", VAR_PARAMETER, 1.0, 0.0, INFINITY, true, false},
    [VR_l2] = {"l2", VAR_PARAMETER, 0.8, 0.0, INFINITY, true, false},
    [VR_J1] = {"J1", VAR_PARAMETER, 5.0, 0.0, INFINITY, false, false},
    [VR_J2] = {"J2", VAR_PARAMETER, 5.0, 0.0, INFINITY, false, false},
    [VR_g] = {"g", VAR_PARAMETER, 9.8, -INFINITY, INFINITY, false, false},
    [VR_samplingPeriod] = {"samplingPeriod", VAR_PARAMETER, 0.001, 0.0, INFINITY, true, false},
};

const BoolVar BOOL_VARS[N_BOOLEANS] = {
    [VB_coriolis_as_printed] = {"coriolis_as_printed", VAR_PARAMETER, false},
    [VB_coupling_delayed] = {"coupling_delayed", VAR_PARAMETER, false},
};

const fmi2ValueReference STATE_VRS[1] = {0};
const fmi2ValueReference DERIVATIVE_VRS[1] = {0};
/* END variable table */

/* k0 + k1 ||dq||^2 of (30). */
static double bound(const ModelData *d, const double dq[2])
{
    return d->r[VR_k0] + d->r[VR_k1] * (pow(dq[0], 2.0) + pow(dq[1], 2.0));
}

static void adapt(ModelData *d, const double S[2], const double dq[2]) { (void)d; (void)S; (void)dq; }

static void estimate_outputs(ModelData *d) { (void)d; }

static void reset_estimates(ModelData *d) { (void)d; }

#include "ism.h"
