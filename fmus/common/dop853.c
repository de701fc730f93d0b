/* The Dormand-Prince 8(5,3) method (DOP853 of Hairer, Norsett and Wanner, Solving ODEs I,
 * section II.10) with error control that integrates a model's continuous states inside a
 * Co-Simulation step (model_do_step calls it), inputs held. An eighth-order step costs 11
 * derivative evaluations, and one more at its end when the next step starts there: in the
 * Section 5 loop at the arm's default tolerances (rtol 1e-10, atol 1e-12) one step spans each
 * 1 ms communication step, where the Dormand-Prince 5(4) pair took three. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dop853_tableau.h"
#include "model.h"

enum { NX = DIM(N_STATES), MAX_SUBSTEPS = 100000 };

/* Step-size control as in HNW's dop853.f: safety factor, the limits of one change (FAC1 and
 * FAC2 there); the factor follows err^(-1/8) (the estimate is of order 7 in h). */
#define DOP853_SAFETY 0.9
#define DOP853_MIN_FACTOR 0.333
#define DOP853_MAX_FACTOR 6.0

/* err^(-1/8) as three square roots and a division, within a few ulps of pow(err, -0.125) at
 * a fifth of its cost: pow was one call in twelve of the arm's step. */
static double inverse_eighth_root(double err)
{
    return 1.0 / sqrt(sqrt(sqrt(err)));
}

/* f(start + offset, x) into dx, telling the model the stage (ModelData.stage*): a model may
 * then compute a function of time from its values at the step's start and at the offset. */
static void stage_derivatives(ModelData *d, int stage, double start, double offset, const double *x, double *dx)
{
    d->stage = stage;
    d->stageStart = start;
    d->stageOffset = offset;
    model_derivatives(d, start + offset, x, dx);
    d->stage = -1;
}

static bool all_finite(const double *v)
{
    for (int i = 0; i < N_STATES; i++)
        if (!is_finite(v[i])) return false;
    return true;
}

/* sum[i] = sum over j < m of w[j] k[j][i], term by term in the order of j; the tableau's
 * zeros are skipped (about a third of its coefficients). */
static void weighted_sum(const double *w, int m, double k[DOP853_STAGES][NX], double *sum)
{
    for (int i = 0; i < N_STATES; i++) sum[i] = 0.0;
    for (int j = 0; j < m; j++) {
        if (w[j] == 0.0) continue;
        for (int i = 0; i < N_STATES; i++) sum[i] += w[j] * k[j][i];
    }
}

/* One DOP853 step of size h from (t, x) with k[0] = f(t, x) given: evaluates stages 2 to 12
 * into k, writes the eighth-order solution to xn and returns the scaled error norm
 * err5^2 / sqrt(err5^2 + 0.01 err3^2), err5 and err3 the root mean squares of the fifth- and
 * third-order estimates over atol + rtol max(|x|, |xn|) (the estimate of DOP853, as scipy's
 * solve_ivp computes it); NaN when the new state is not finite. */
static double dop853_step(ModelData *d, double t, const double *x, double h,
                          double k[DOP853_STAGES][NX], double *xn, double rtol, double atol)
{
    double xs[NX], r5[NX], r3[NX], e5 = 0.0, e3 = 0.0;
    for (int s = 1; s < DOP853_STAGES; s++) {
        weighted_sum(DOP853_A[s], s, k, xs);
        for (int i = 0; i < N_STATES; i++) xs[i] = x[i] + h * xs[i];
        stage_derivatives(d, s, t, DOP853_C[s] * h, xs, k[s]);
    }
    weighted_sum(DOP853_B, DOP853_STAGES, k, xs);
    weighted_sum(DOP853_E5, DOP853_STAGES, k, r5);
    weighted_sum(DOP853_E3, DOP853_STAGES, k, r3);
    for (int i = 0; i < N_STATES; i++) {
        double sc;
        xn[i] = x[i] + h * xs[i];
        sc = atol + rtol * fmax(fabs(x[i]), fabs(xn[i]));
        e5 += (r5[i] / sc) * (r5[i] / sc);
        e3 += (r3[i] / sc) * (r3[i] / sc);
    }
    if (!all_finite(xn)) return NAN;
    if (e5 == 0.0 && e3 == 0.0) return 0.0;
    return h * e5 / sqrt((e5 + 0.01 * e3) * N_STATES);
}

static inline bool integrate_dop853(ModelData *d, double h, double rtol, double atol, char *msg, size_t msgLen)
{
    double x[NX], xn[NX], k[DOP853_STAGES][NX];
    double t = d->time;
    const double tEnd = d->time + h;
    double step = d->hNext > 0 ? fmin(d->hNext, h) : h;
    bool rejected = false;  /* the step from this t was rejected before: do not grow it */
    int n = 0;
    if (N_STATES == 0) return true;
    for (int i = 0; i < N_STATES; i++) x[i] = d->r[STATE_VRS[i]];
    if (d->outputsValid && d->outputsTime == t)  /* model_outputs computed f(t, x): its derivatives */
        for (int i = 0; i < N_STATES; i++) k[0][i] = d->r[DERIVATIVE_VRS[i]];
    else
        stage_derivatives(d, 0, t, 0.0, x, k[0]);
    while (t < tEnd) {
        double err, factor;
        const bool last = t + step >= tEnd - 1e-12 * fmax(1.0, fabs(tEnd));
        const double hs = last ? tEnd - t : step;
        if (++n > MAX_SUBSTEPS || !(hs > 0)) {
            snprintf(msg, msgLen, "integrator needs more than %d steps (last step %g s at t = %g)", MAX_SUBSTEPS, hs, t);
            return false;
        }
        err = dop853_step(d, t, x, hs, k, xn, rtol, atol);
        /* the next step's first stage f(t + hs, xn); after the step that ends the interval, the
         * next doStep takes it from the outputs or evaluates it with its own inputs */
        if (is_finite(err) && err <= 1.0 && !last) {
            stage_derivatives(d, 0, t + hs, 0.0, xn, k[1]);
            if (!all_finite(k[1])) err = NAN;
        }
        if (!is_finite(err)) {
            if (hs < 1e-14 * fmax(1.0, fabs(t))) {
                snprintf(msg, msgLen, "the state became non-finite at t = %.17g", t);
                return false;
            }
            step = hs * 0.1;
            rejected = true;
            continue;
        }
        factor = err > 0 ? fmin(DOP853_MAX_FACTOR, fmax(DOP853_MIN_FACTOR, DOP853_SAFETY * inverse_eighth_root(err)))
                         : DOP853_MAX_FACTOR;
        if (err <= 1.0) {
            if (rejected) factor = fmin(1.0, factor);
            t = last ? tEnd : t + hs;
            memcpy(x, xn, sizeof x);
            if (!last) memcpy(k[0], k[1], sizeof k[0]);
            if (!last || hs >= step) step = hs * factor;
            rejected = false;
        } else {
            step = hs * factor;
            rejected = true;
        }
    }
    for (int i = 0; i < N_STATES; i++) d->r[STATE_VRS[i]] = x[i];
    d->hNext = step;
    return true;
}
