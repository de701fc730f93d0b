/* The sample clock of a sampled controller FMU (controllers, encoder), included by its model.c.
 *
 * Samples are the instants t_n = startTime + n samplingPeriod. At a sample the outputs are
 * computed from the inputs set at that instant (direct feedthrough); fmi2DoStep then takes the
 * sample: the states advance by one forward Euler step, exactly as the Python classes do after
 * computing their outputs. fmi2DoStep(t, h):
 *   - takes the sample at t if t is one, then every sample strictly inside (t, t + h) with the
 *     inputs held at their values of t (each such sample computes its outputs and advances);
 *   - ends at t + h: if t + h is a sample, the outputs are those of that sample from the held
 *     inputs, and update when new inputs are set; otherwise the outputs hold the values of the
 *     last sample taken (zero-order hold) and setting inputs does not change them.
 * Instants within the rounding of a communication grid (same_instant) count as equal.
 *
 * A sample is computed once: reading the outputs at a sample evaluates the law with the advance,
 * keeps the next sample's states in d->pending and shows this sample's states until fmi2DoStep
 * takes the sample by swapping them in, provided nothing was set in between (d->outputsValid);
 * otherwise fmi2DoStep evaluates the law again from the inputs it holds.
 *
 * The model's config.h defines VR_samplingPeriod, DISCRETE_VRS and N_AUX >= 2 (aux[AUX_SAMPLE] is n
 * of the next sample, aux[AUX_PENDING] the n whose next states d->pending holds, or -1); its model.c
 * includes this file and defines law() and reset_states() declared below. */
#ifndef AFTC_SAMPLED_H
#define AFTC_SAMPLED_H

#include <math.h>
#include <stdio.h>

#include "model.h"

enum { AUX_SAMPLE = 0, AUX_PENDING = 1 };

/* The outputs at the current sample from the inputs; with advance, then the states for the
 * next sample (one forward Euler step). */
static void law(ModelData *d, bool advance);

/* The states at the end of initialization (initial estimates from their parameters). */
static void reset_states(ModelData *d);

/* A communication step may take at most this many samples (a guard against absurd steps). */
#define MAX_SAMPLES_PER_STEP 10000000.0

static inline double next_sample_time(const ModelData *d)
{
    return d->startTime + d->aux[AUX_SAMPLE] * d->r[VR_samplingPeriod];
}

/* True when no sample has been taken yet (the controllers' first-sample initializations). */
static inline bool first_sample(const ModelData *d) { return d->aux[AUX_SAMPLE] == 0.0; }

void model_initialize(ModelData *d)
{
    d->aux[AUX_SAMPLE] = 0.0;
    d->aux[AUX_PENDING] = -1.0;
    reset_states(d);
}

/* The discrete states in d->r and those in d->pending change places. */
static inline void swap_pending(ModelData *d)
{
    static const unsigned vrs[DIM(N_DISCRETE)] = DISCRETE_VRS;
    for (int i = 0; i < N_DISCRETE; i++) {
        const double x = d->r[vrs[i]];
        d->r[vrs[i]] = d->pending[i];
        d->pending[i] = x;
    }
}

/* At a sample: the outputs, and the next sample's states kept in d->pending. */
void model_outputs(ModelData *d)
{
    static const unsigned vrs[DIM(N_DISCRETE)] = DISCRETE_VRS;
    if (!same_instant(d->time, next_sample_time(d))) return;
    for (int i = 0; i < N_DISCRETE; i++) d->pending[i] = d->r[vrs[i]];
    law(d, true);
    swap_pending(d);
    d->aux[AUX_PENDING] = d->aux[AUX_SAMPLE];
}

/* True when d->pending holds the states after the sample at d->time from the inputs set now. */
static inline bool sample_pending(const ModelData *d)
{
    return d->outputsValid && d->aux[AUX_PENDING] == d->aux[AUX_SAMPLE]
           && same_instant(d->time, next_sample_time(d));
}

void model_derivatives(const ModelData *d, double t, const double *x, double *dx)
{
    (void)d; (void)t; (void)x; (void)dx;
}

void model_event(ModelData *d) { d->nextEventTime = INFINITY; }

/* The first local variable (state) that is not finite, or -1. The first loop, branch-free
 * (vectorized), is the test; parameters and inputs are finite (the glue refuses others). */
static inline int non_finite_state(const ModelData *d)
{
    bool any = false;
    for (size_t i = 0; i < N_REALS; i++) any |= !is_finite(d->r[i]);
    if (!any) return -1;
    for (size_t i = 0; i < N_REALS; i++)
        if ((REAL_VARS[i].kind == VAR_LOCAL || REAL_VARS[i].kind == VAR_OUTPUT) && !isfinite(d->r[i])) return (int)i;
    return -1;
}

bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    const double tEnd = d->time + h;
    if (h / d->r[VR_samplingPeriod] > MAX_SAMPLES_PER_STEP) {
        snprintf(msg, n, "communicationStepSize = %g spans more than %g samples of samplingPeriod = %g",
                 h, MAX_SAMPLES_PER_STEP, d->r[VR_samplingPeriod]);
        return false;
    }
    for (;;) {
        const double tn = next_sample_time(d);
        int bad;
        if (!(tn < tEnd) || same_instant(tn, tEnd)) break;
        if (sample_pending(d)) {
            swap_pending(d);
        } else {
            if (!same_instant(tn, d->time)) d->time = tn;
            law(d, true);
        }
        d->aux[AUX_SAMPLE] += 1.0;
        if ((bad = non_finite_state(d)) >= 0) {
            snprintf(msg, n, "%s = %g at the sample t = %.17g", REAL_VARS[bad].name, d->r[bad], d->time);
            return false;
        }
    }
    d->time = tEnd;
    return true;
}

#endif
