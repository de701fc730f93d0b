/* What a signal source FMU (the references (57) and (68)) has in common: no inputs to check, no
 * states, no events, a step that only moves its time on, and the start blend R28 of
 * docs/equations.md (python/cosim/aftc/references.py, same operation order). The including
 * model.c writes model_outputs, the source's values at d->time, through blend_outputs; its
 * model.toml declares blend_from[2] and blend_time. */
#ifndef AFTC_SOURCE_H
#define AFTC_SOURCE_H

#include <math.h>
#include <stdio.h>

#include "model.h"

bool model_check(const ModelData *d, char *msg, size_t n)
{
    if (!(d->r[VR_blend_time] >= 0.0)) {
        snprintf(msg, n, "blend_time = %g: must be >= 0 s (0 is off)", d->r[VR_blend_time]);
        return false;
    }
    return true;
}
void model_initialize(ModelData *d) { (void)d; }
void model_event(ModelData *d) { d->nextEventTime = INFINITY; }
void model_derivatives(const ModelData *d, double t, const double *x, double *dx) { (void)d; (void)t; (void)x; (void)dx; }

/* The outputs qRef, dqRef, ddqRef from y = (q_d, dq_d, ddq_d) at d->time: q0 + s(t/Tb) (q_d - q0)
 * for t < Tb, s(x) = 10x^3 - 15x^4 + 6x^5, with the exact derivatives; y itself from Tb on. */
static void blend_outputs(ModelData *d, const double y[6])
{
    double *r = d->r, out[6];
    const double tb = r[VR_blend_time], t = d->time;
    for (int i = 0; i < 6; i++) out[i] = y[i];
    if (t < tb) {
        const double x = t / tb;
        const double s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
        const double ds = x * x * (30.0 + x * (-60.0 + 30.0 * x)) / tb;
        const double dds = x * (60.0 + x * (-180.0 + 120.0 * x)) / (tb * tb);
        for (int i = 0; i < 2; i++) {
            const double q0 = r[VR_blend_from1 + i], gap = y[i] - q0;
            out[i] = q0 + s * gap;
            out[2 + i] = ds * gap + s * y[2 + i];
            out[4 + i] = dds * gap + 2.0 * ds * y[2 + i] + s * y[4 + i];
        }
    }
    r[VR_qRef1] = out[0];
    r[VR_qRef2] = out[1];
    r[VR_dqRef1] = out[2];
    r[VR_dqRef2] = out[3];
    r[VR_ddqRef1] = out[4];
    r[VR_ddqRef2] = out[5];
}

bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    (void)msg; (void)n;
    d->time += h;
    return true;
}

#endif
