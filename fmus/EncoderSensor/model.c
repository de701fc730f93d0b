/* EncoderSensor: the joint encoders of the Section 6 SCARA, as the Python class
 * cosim.sensors.EncoderSensor: an incremental encoder on each motor shaft read through the
 * drive (joint resolution 2 pi/(counts_per_rev ratio)), the position quantized (floor, or to the
 * nearest count with quantizer_round), the velocity the backward difference of two quantized
 * samples through an optional first-order low-pass (cutoff_hz). The input is named qIn (the
 * class's input q: an FMU cannot have an input and an output of the same name). Sample clock:
 * fmus/control/sampled.h. */
#include <math.h>

#include "model.h"
#include "sampled.h"

#define J(vr, i) ((vr) + (i))
#define M_PI_VALUE 3.14159265358979323846

static double quantize(const ModelData *d, int i, double q)
{
    const double res = 2.0 * M_PI_VALUE / (d->r[J(VR_counts_per_rev1, i)] * d->r[J(VR_ratio1, i)]);
    const double counts = q / res;
    return (d->b[VB_quantizer_round] ? nearbyint(counts) : floor(counts)) * res;
}

static void law(ModelData *d, bool advance)
{
    double *r = d->r;
    const double T = r[VR_samplingPeriod], cutoff = r[VR_cutoff_hz];
    const double tau_f = cutoff > 0.0 ? 1.0 / (2.0 * M_PI_VALUE * cutoff) : 0.0, gain = T / (T + tau_f);
    for (int i = 0; i < 2; i++) {
        const double qm = quantize(d, i, r[J(VR_qIn1, i)]);
        double dq = r[J(VR_dqPrev1, i)];
        if (!first_sample(d)) dq = dq + gain * ((qm - r[J(VR_qPrev1, i)]) / T - dq);
        r[J(VR_q1, i)] = qm;
        r[J(VR_dq1, i)] = dq;
    }
    if (!advance) return;
    for (int i = 0; i < 2; i++) {
        r[J(VR_qPrev1, i)] = r[J(VR_q1, i)];
        r[J(VR_dqPrev1, i)] = r[J(VR_dq1, i)];
    }
}

static void reset_states(ModelData *d)
{
    for (int i = 0; i < 2; i++) {
        d->r[J(VR_qPrev1, i)] = 0.0;
        d->r[J(VR_dqPrev1, i)] = d->r[J(VR_dq01, i)];
    }
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;
}

