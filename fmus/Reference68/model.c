/* Reference68: the desired trajectory (68) of Section 6, as the Python source
 * cosim.aftc.references.Reference68 (source: reference68):
 *
 *   qRef_i = amplitude_i sin(omega t + phase)                                          (68)
 *
 * with its first and second derivatives; the defaults are the reading of docs/equations.md,
 * qRef = [-(pi/4), pi/4] sin(0.5 t + pi/2). No inputs and no states: the outputs are the exact
 * values at the FMU's time, at every communication point (no sampling period). */
#include <math.h>

#include "model.h"
#include "source.h"

void model_outputs(ModelData *d)
{
    double *r = d->r;
    const double w = r[VR_omega], s = sin(w * d->time + r[VR_phase]), c = cos(w * d->time + r[VR_phase]);
    const double a1 = r[VR_amplitude1], a2 = r[VR_amplitude2];
    r[VR_qRef1] = a1 * s;
    r[VR_qRef2] = a2 * s;
    r[VR_dqRef1] = a1 * w * c;
    r[VR_dqRef2] = a2 * w * c;
    r[VR_ddqRef1] = -a1 * w * w * s;
    r[VR_ddqRef2] = -a2 * w * w * s;
}
