/* The embedded Dormand-Prince 5(4) pair with error control that integrates a model's
 * continuous states inside a Co-Simulation step (model_do_step calls it), inputs held. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

/* Dormand-Prince 5(4) coefficients (Hairer, Norsett, Wanner, Solving ODEs I, table 5.2). */
static const double A[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
static const double CN[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
/* fifth-order weights minus embedded fourth-order weights */
static const double E[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};

enum { NX = DIM(N_STATES), MAX_SUBSTEPS = 100000 };

/* One Dormand-Prince step of size h from (t, x) with k[0] = f(t, x) given; writes the
 * fifth-order solution to xn, k[6] = f(t + h, xn), and returns the scaled error norm. */
static double dp54_step(const ModelData *d, double t, const double *x, double h, double k[7][NX],
                        double *xn, double rtol, double atol)
{
    double xs[NX], err = 0.0;
    for (int s = 1; s < 7; s++) {
        for (int i = 0; i < N_STATES; i++) {
            double acc = x[i];
            for (int j = 0; j < s; j++) acc += h * A[s][j] * k[j][i];
            xs[i] = acc;
        }
        model_derivatives(d, t + CN[s] * h, xs, k[s]);
    }
    for (int i = 0; i < N_STATES; i++) {
        double e = 0.0, sc;
        xn[i] = xs[i];  /* stage 7 is evaluated at the fifth-order solution (FSAL) */
        for (int j = 0; j < 7; j++) e += E[j] * k[j][i];
        sc = atol + rtol * fmax(fabs(x[i]), fabs(xn[i]));
        err += (h * e / sc) * (h * e / sc);
    }
    return N_STATES > 0 ? sqrt(err / N_STATES) : 0.0;
}

static inline bool integrate_dp54(ModelData *d, double h, double rtol, double atol, char *msg, size_t msgLen)
{
    double x[NX], xn[NX], k[7][NX];
    double t = d->time;
    const double tEnd = d->time + h;
    double step = d->hNext > 0 ? fmin(d->hNext, h) : h;
    int n = 0;
    if (N_STATES == 0) return true;
    for (int i = 0; i < N_STATES; i++) x[i] = d->r[STATE_VRS[i]];
    if (d->outputsValid && d->outputsTime == t)  /* model_outputs computed f(t, x): its derivatives */
        for (int i = 0; i < N_STATES; i++) k[0][i] = d->r[DERIVATIVE_VRS[i]];
    else
        model_derivatives(d, t, x, k[0]);
    while (t < tEnd) {
        double err, factor;
        const bool last = t + step >= tEnd - 1e-12 * fmax(1.0, fabs(tEnd));
        const double hs = last ? tEnd - t : step;
        if (++n > MAX_SUBSTEPS || !(hs > 0)) {
            snprintf(msg, msgLen, "integrator needs more than %d steps (last step %g s at t = %g)", MAX_SUBSTEPS, hs, t);
            return false;
        }
        err = dp54_step(d, t, x, hs, k, xn, rtol, atol);
        if (!is_finite(err)) {
            if (hs < 1e-14 * fmax(1.0, fabs(t))) {
                snprintf(msg, msgLen, "the state became non-finite at t = %.17g", t);
                return false;
            }
            step = hs * 0.1;
            continue;
        }
        factor = err > 0 ? fmin(5.0, fmax(0.2, 0.9 * pow(err, -0.2))) : 5.0;
        if (err <= 1.0) {
            t = last ? tEnd : t + hs;
            memcpy(x, xn, sizeof x);
            memcpy(k[0], k[6], sizeof k[0]);
            if (!last || hs >= step) step = hs * factor;
        } else {
            step = hs * fmax(0.2, factor);
        }
    }
    for (int i = 0; i < N_STATES; i++) d->r[STATE_VRS[i]] = x[i];
    d->hNext = step;
    return true;
}
