/* What a signal source FMU (the references (57) and (68)) has in common: no inputs to check, no
 * states, no events, and a step that only moves its time on. The including model.c writes
 * model_outputs, the source's values at d->time. */
#ifndef AFTC_SOURCE_H
#define AFTC_SOURCE_H

#include <math.h>

#include "model.h"

bool model_check(const ModelData *d, char *msg, size_t n) { (void)d; (void)msg; (void)n; return true; }
void model_initialize(ModelData *d) { (void)d; }
void model_event(ModelData *d) { d->nextEventTime = INFINITY; }
void model_derivatives(const ModelData *d, double t, const double *x, double *dx) { (void)d; (void)t; (void)x; (void)dx; }

bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    (void)msg; (void)n;
    d->time += h;
    return true;
}

#endif
