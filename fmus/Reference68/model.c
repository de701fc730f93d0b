/* Reference68: the desired trajectory (68) of Section 6, as the Python source
 * cosim.aftc.references.Reference68 (source: reference68):
 *
 *   qRef_i = amplitude_i sin(omega t + phase)                                          (68)
 *
 * with its first and second derivatives; the defaults are the reading of docs/equations.md,
 * qRef = [-(pi/4), pi/4] sin(0.5 t + pi/2), and the start blend R28 (source.h). No inputs and no states: the outputs are the exact
 * values at the FMU's time, at every communication point (no sampling period). */
#include <math.h>

#include "model.h"
#include "source.h"

void model_outputs(ModelData *d)
{
    const double *r = d->r;
    const double w = r[VR_omega], s = sin(w * d->time + r[VR_phase]), c = cos(w * d->time + r[VR_phase]);
    const double a1 = r[VR_amplitude1], a2 = r[VR_amplitude2];
    const double y[6] = {a1 * s, a2 * s, a1 * w * c, a2 * w * c, -a1 * w * w * s, -a2 * w * w * s};
    blend_outputs(d, y);
}
