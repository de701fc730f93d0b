/* One FMU stepped alone on the inputs it received in a co-simulation loop: each step sets
 * the step's inputs, reads the outputs and calls fmi2DoStep, as the loop calls it, with no
 * other FMU and no master between the calls. Built and called by benchmarks/whole_run.py
 * (ctypes), which instantiates the FMU and times the call. */
#include <stddef.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef fmi2Status GetReal(fmi2Component, const fmi2ValueReference[], size_t, double[]);
typedef fmi2Status SetReal(fmi2Component, const fmi2ValueReference[], size_t, const double[]);
typedef fmi2Status DoStep(fmi2Component, double, double, int);

/* Steps 0 .. steps - 1 from t0 by h; inputs: `steps` rows of n_in values. Returns the first
 * step whose call failed, or `steps`. */
long replay(fmi2Component c, GetReal *get, SetReal *set, DoStep *step,
            const fmi2ValueReference *in_vr, size_t n_in, const double *inputs,
            const fmi2ValueReference *out_vr, size_t n_out, double *outputs,
            long steps, double t0, double h)
{
    for (long k = 0; k < steps; k++) {
        if (n_in && set(c, in_vr, n_in, inputs + (size_t)k * n_in) > 1) return k;
        if (n_out && get(c, out_vr, n_out, outputs) > 1) return k;
        if (step(c, t0 + (double)k * h, h, 1) > 1) return k;
    }
    return steps;
}
