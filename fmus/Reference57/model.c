/* Reference57: the desired trajectory (57) of Section 5 with its derivatives, as the Python
 * source cosim.aftc.references.Reference57 (source: reference57):
 *
 *   qRef1 = 1.25 - (7/5) e^-t + (7/20) e^-4t,   qRef2 = 1.25 + e^-t - (1/4) e^-4t      (57)
 *
 * with the start blend R28 (source.h). No inputs and no states: the outputs are the exact values at the FMU's time, at every
 * communication point (no sampling period). */
#include <math.h>

#include "model.h"
#include "source.h"

void model_outputs(ModelData *d)
{
    const double a = exp(-d->time), b = exp(-4.0 * d->time);
    const double y[6] = {1.25 - 1.4 * a + 0.35 * b, 1.25 + a - 0.25 * b, 1.4 * a - 1.4 * b,
                         -a + b, -1.4 * a + 5.6 * b, a - 4.0 * b};
    blend_outputs(d, y);
}
