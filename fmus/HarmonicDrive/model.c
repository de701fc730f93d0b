/* HarmonicDrive: per joint, the torque delivered at the joint from the requested one. The
 * request is saturated at tauMax, optionally lagged (Tlag der(tauLag) = tauSat - tauLag), divided
 * by the gear ratio for the motor side, and reduced by viscous and smoothed Coulomb friction.
 * Pure physics; the FMI side is in fmus/common/fmi2_glue.c. */
#include <math.h>

#include "model.h"

/* Value references of joint i's variables: joint 2's follow joint 1's. */
#define J(vr, i) ((vr) + (i))

static double saturate(const double *r, int i)
{
    const double limit = r[J(VR_tauMax1, i)], request = r[J(VR_tauRef1, i)];
    return fmax(-limit, fmin(limit, request));
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;  /* every parameter is checked on its own when it is set */
}

/* The lag starts in steady state: tauLag(0) = tauSat(0). */
void model_initialize(ModelData *d)
{
    for (int i = 0; i < 2; i++) d->r[J(VR_tauLag1, i)] = saturate(d->r, i);
}

void model_derivatives(const ModelData *d, double t, const double *x, double *dx)
{
    (void)t;
    for (int i = 0; i < 2; i++) {
        const double T = d->r[J(VR_Tlag1, i)];
        dx[i] = T > 0.0 ? (saturate(d->r, i) - x[i]) / T : 0.0;
    }
}

void model_outputs(ModelData *d)
{
    double *r = d->r;
    double dx[2];
    const double x[2] = {r[VR_tauLag1], r[VR_tauLag2]};
    model_derivatives(d, d->time, x, dx);
    for (int i = 0; i < 2; i++) {
        const double sat = saturate(r, i);
        const double lagged = r[J(VR_Tlag1, i)] > 0.0 ? x[i] : sat;
        const double dq = r[J(VR_dq1, i)];
        const double friction = r[J(VR_fv1, i)] * dq + r[J(VR_fc1, i)] * tanh(dq / r[VR_dqSmooth]);
        r[J(VR_tau1, i)] = lagged - friction;
        r[J(VR_tauMotor1, i)] = lagged / r[J(VR_ratio1, i)];
        r[J(VR_saturated1, i)] = fabs(r[J(VR_tauRef1, i)]) > r[J(VR_tauMax1, i)] ? 1.0 : 0.0;
        r[J(VR_derTauLag1, i)] = dx[i];
    }
}

void model_event(ModelData *d) { d->nextEventTime = INFINITY; }

/* With the request held over the step the lag has the exact solution
 * tauLag(t + h) = tauSat + (tauLag(t) - tauSat) exp(-h / Tlag). */
bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    (void)msg; (void)n;
    for (int i = 0; i < 2; i++) {
        const double T = d->r[J(VR_Tlag1, i)], sat = saturate(d->r, i);
        double *x = &d->r[J(VR_tauLag1, i)];
        *x = T > 0.0 ? sat + (*x - sat) * exp(-h / T) : sat;
    }
    return true;
}
