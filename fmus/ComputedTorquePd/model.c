/* ComputedTorquePd: the computed-torque PD on the nominal model, as the Python class
 * cosim.controllers.ComputedTorquePd:
 *
 *   tau = M0(q) (ddqRef - Kp e - Kd de) + C0(q, dq) dq + G0(q)
 *
 * The class designs [Kp, Kd] with control.lqr on the double integrator e'' = v with the weights
 * diag(q_e, q_de) and r_u; this FMU takes the same weights and uses the Riccati equation's
 * closed form, Kp = sqrt(q_e/r_u), Kd = sqrt(q_de/r_u + 2 Kp) (the class's `poles` option is not
 * offered). No states: samplingPeriod only sets when the outputs are computed. */
#include <math.h>

#include "model.h"
#include "sampled.h"
#include "nominal.h"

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
    [VR_Kp1] = {"Kp[1]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_Kp2] = {"Kp[2]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_Kd1] = {"Kd[1]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_Kd2] = {"Kd[2]", VAR_LOCAL, 0.0, -INFINITY, INFINITY, false, false},
    [VR_q_e1] = {"q_e[1]", VAR_PARAMETER, 10000.0, 0.0, INFINITY, true, false},
    [VR_q_e2] = {"q_e[2]", VAR_PARAMETER, 10000.0, 0.0, INFINITY, true, false},
    [VR_q_de1] = {"q_de[1]", VAR_PARAMETER, 0.0, 0.0, INFINITY, false, false},
    [VR_q_de2] = {"q_de[2]", VAR_PARAMETER, 0.0, 0.0, INFINITY, false, false},
    [VR_r_u1] = {"r_u[1]", VAR_PARAMETER, 1.0, 0.0, INFINITY, true, false},
    [VR_r_u2] = {"r_u[2]", VAR_PARAMETER, 1.0, 0.0, INFINITY, true, false},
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
};

const fmi2ValueReference STATE_VRS[1] = {0};
const fmi2ValueReference DERIVATIVE_VRS[1] = {0};
/* END variable table */

#define J(vr, i) ((vr) + (i))

/* The LQR gains of e'' = v: with P the Riccati solution, K = [p12, p22]/r_u,
 * p12 = sqrt(q_e r_u), p22 = sqrt(r_u (2 p12 + q_de)). */
static void lqr_gains(ModelData *d)
{
    for (int i = 0; i < 2; i++) {
        const double qe = d->r[J(VR_q_e1, i)], qde = d->r[J(VR_q_de1, i)], ru = d->r[J(VR_r_u1, i)];
        const double Kp = sqrt(qe / ru);
        d->r[J(VR_Kp1, i)] = Kp;
        d->r[J(VR_Kd1, i)] = sqrt(qde / ru + 2.0 * Kp);
    }
}

static void law(ModelData *d, bool advance)
{
    const Tracking x = tracking_inputs(d);
    const Nominal model = nominal_model(d);
    double v[2], M[2][2], Mv[2], h0[2], tau[2];
    (void)advance;
    lqr_gains(d);
    for (int i = 0; i < 2; i++)
        v[i] = x.ddqRef[i] - d->r[J(VR_Kp1, i)] * x.e[i] - d->r[J(VR_Kd1, i)] * x.de[i];
    nominal_M(&model, x.q, M);
    nominal_h(&model, x.q, x.dq, h0);
    mat_vec(M, v, Mv);
    tau[0] = Mv[0] + h0[0];
    tau[1] = Mv[1] + h0[1];
    tracking_outputs(d, &x, tau);
}

static void reset_states(ModelData *d) { lqr_gains(d); }

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;
}

