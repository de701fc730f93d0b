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

