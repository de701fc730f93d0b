/* ActuatorFault: tauOut = Gamma(t) tauIn per joint, (58) with the default parameters.
 * Before tOnset[i] joint i is healthy (gamma = 1). From tOnset[i] on,
 * gamma = effectiveness + rippleAmplitude sin(rippleOmega t) and tauOut = gamma tauIn + bias;
 * a stuck joint holds the torque it had at onset (gamma = 0). Total failure: effectiveness 0.
 * The onset is a time event. Pure physics; the FMI side is in fmus/common/fmi2_glue.c. */
#include <math.h>
#include <stdio.h>

#include "model.h"

#define J(vr, i) ((vr) + (i))

/* aux[i]: the fault state of joint i */
enum { HEALTHY = 0, FAULTY = 1, ONSET_PENDING = 2 };

/* gamma_i must stay within [0, 1] for every t: effectiveness +- |rippleAmplitude|. */
bool model_check(const ModelData *d, char *msg, size_t n)
{
    for (int i = 0; i < 2; i++) {
        const double e = d->r[J(VR_effectiveness1, i)], a = fabs(d->r[J(VR_rippleAmplitude1, i)]);
        if (e - a < 0.0 || e + a > 1.0) {
            snprintf(msg, n, "effectiveness[%d] = %g with rippleAmplitude[%d] = %g: the effectiveness "
                     "must stay in [0, 1] (effectiveness - |rippleAmplitude| >= 0 and effectiveness + |rippleAmplitude| <= 1)",
                     i + 1, e, i + 1, d->r[J(VR_rippleAmplitude1, i)]);
            return false;
        }
    }
    return true;
}

void model_initialize(ModelData *d)
{
    d->aux[0] = d->aux[1] = HEALTHY;
}

void model_derivatives(const ModelData *d, double t, const double *x, double *dx)
{
    (void)d; (void)t; (void)x; (void)dx;
}

/* (58): Gamma(t) tau, or the generalized fault of this model. */
void model_outputs(ModelData *d)
{
    double *r = d->r;
    for (int i = 0; i < 2; i++) {
        double gamma = 1.0, out = r[J(VR_tauIn1, i)];
        if (d->aux[i] == ONSET_PENDING) r[J(VR_tauStuck1, i)] = r[J(VR_tauIn1, i)];
        if (d->aux[i] != HEALTHY) {
            if (d->b[VB_stuck1 + i]) {
                gamma = 0.0;
                out = r[J(VR_tauStuck1, i)];
            } else {
                gamma = r[J(VR_effectiveness1, i)] + r[J(VR_rippleAmplitude1, i)] * sin(r[J(VR_rippleOmega1, i)] * d->time);
                out = gamma * out + r[J(VR_bias1, i)];
            }
        }
        r[J(VR_gamma1, i)] = gamma;
        r[J(VR_tauOut1, i)] = out;
    }
}

/* A joint's fault begins at its onset; the stuck value is the input at that instant. In
 * Co-Simulation an onset on a communication point waits for the input set at that point: the
 * held value follows the input until the next step begins (ONSET_PENDING). */
void model_event(ModelData *d)
{
    d->nextEventTime = INFINITY;
    for (int i = 0; i < 2; i++) {
        const double onset = d->r[J(VR_tOnset1, i)];
        if (d->aux[i] == HEALTHY && time_reached(d->time, onset)) {
            d->aux[i] = d->coSimulation && same_instant(d->time, onset)
                      ? ONSET_PENDING : FAULTY;
            d->r[J(VR_tauStuck1, i)] = d->r[J(VR_tauIn1, i)];
        }
        if (d->aux[i] == HEALTHY) d->nextEventTime = fmin(d->nextEventTime, onset);
    }
}

/* Without states a step only moves the clock; an onset inside the step is handled at its end,
 * where the input held over the step is the input at the onset. */
bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    (void)msg; (void)n;
    for (int i = 0; i < 2; i++) {
        if (d->aux[i] != ONSET_PENDING) continue;
        d->aux[i] = FAULTY;
        d->r[J(VR_tauStuck1, i)] = d->r[J(VR_tauIn1, i)];
    }
    d->time += h;
    model_event(d);
    return true;
}
