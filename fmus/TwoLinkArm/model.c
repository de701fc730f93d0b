/* TwoLinkArm: the two-link arm of equation (1), M(q) ddq + C(q, dq) dq + G(q) = tau + d + dGen,
 * with M, C, G of (52)-(55) (fmus/common/arm.h) and the built-in disturbance (56). Pure physics;
 * the FMI side is in fmus/common/fmi2_glue.c. */
#include <math.h>

#include "arm.h"
#include "model.h"

/* W1..W6 of (55) from the parameters. */
static void coefficients(const double *r, double W[6])
{
    arm_coefficients(r[VR_m1], r[VR_m2], r[VR_l1], r[VR_l2], r[VR_J1], r[VR_J2], r[VR_g], W);
}

/* aux: the sines and cosines of (56)'s three angles at one instant (the instant, 6 values) and
 * at each stage's offset c_s h (per stage: the offset, 6 values), then the kept angles of
 * near_sincos (an angle, its sine and cosine): per joint, and per angle of (56). */
enum { AUX_INSTANT = 0, AUX_AT_INSTANT = 1, AUX_STAGES = 7, STAGE_SLOTS = 16, SLOT = 7,
       AUX_JOINTS = AUX_STAGES + STAGE_SLOTS * SLOT, AUX_KEPT_ANGLES = AUX_JOINTS + 6,
       KEPT_ANGLES = 2 + 3 /* the joints', then (56)'s, each {angle, sin, cos} from AUX_JOINTS */ };

/* How far an angle may be from its kept angle for near_sincos's series: their truncation
 * errors, |h|^9/9! and |h|^10/10!, are then below 2e-22. */
#define NEAR_ANGLE (1.0 / 64)

/* *s = sin x and *c = cos x from a kept angle xk (kept = {xk, sin xk, cos xk}) by angle addition,
 * sin(xk + h) = sin xk + (sin xk (cos h - 1) + cos xk sin h), with the Taylor series of sin h and
 * cos h - 1 for the small h = x - xk, each as two halves (Estrin's scheme, a shorter chain of
 * dependent operations than Horner's): within about an ulp of sincos at a fraction of its cost.
 * The joint angles move by milliradians between the integrator's stages, where every stage of
 * every step took two sincos calls, and (56)'s slow angles by milliradians a step. When x is
 * not near xk (the first call: xk is NaN), one sincos call, and x is kept. */
static void near_sincos(double *kept, double x, double *s, double *c)
{
    const double h = x - kept[0], h2 = h * h, h4 = h2 * h2;
    double sh, ch1;
    if (!(fabs(h) <= NEAR_ANGLE)) {
        SINCOS(x, s, c);
        kept[0] = x;
        kept[1] = *s;
        kept[2] = *c;
        return;
    }
    sh = h * ((1.0 - h2 / 6) + h4 * (1.0 / 120 - h2 / 5040));
    ch1 = h2 * ((-0.5 + h2 / 24) + h4 * (-1.0 / 720 + h2 / 40320));
    *s = kept[1] + (kept[1] * ch1 + kept[2] * sh);
    *c = kept[2] + (kept[2] * ch1 - kept[1] * sh);
}

/* sin and cos of dOmega1 t, dOmega2 t and dOmegaHF t, the angles of (56), into sc[6]. */
static void angles(const double *r, double t, double sc[6])
{
    const double w[3] = {r[VR_dOmega1], r[VR_dOmega2], r[VR_dOmegaHF]};
    for (int i = 0; i < 3; i++) SINCOS(w[i] * t, &sc[2 * i], &sc[2 * i + 1]);
}

/* The angles' sines and cosines at t (near_sincos), kept in aux for the last instant asked: the
 * instant a step ends is where model_outputs evaluates (56) and where the next step's stages
 * start. */
static const double *instant_angles(const ModelData *d, double t)
{
    const double *r = d->r, w[3] = {r[VR_dOmega1], r[VR_dOmega2], r[VR_dOmegaHF]};
    double *aux = ((ModelData *)d)->aux, *sc = aux + AUX_AT_INSTANT;
    if (!(aux[AUX_INSTANT] == t)) {
        for (int i = 0; i < 3; i++) near_sincos(aux + AUX_KEPT_ANGLES + 3 * i, w[i] * t, &sc[2 * i], &sc[2 * i + 1]);
        aux[AUX_INSTANT] = t;
    }
    return sc;
}

/* sin and cos of angle i of (56) at a stage from its values at the step's start (base) and at
 * the stage's offset (slot): sin(a + b) = sin a cos b + cos a sin b. */
static double stage_sin(const double *base, const double *slot, int i)
{
    return base[2 * i] * slot[2 + 2 * i] + base[2 * i + 1] * slot[1 + 2 * i];
}

static double stage_cos(const double *base, const double *slot, int i)
{
    return base[2 * i + 1] * slot[2 + 2 * i] - base[2 * i] * slot[1 + 2 * i];
}

/* (56) at a stage of the integrator's step (t = stageStart + stageOffset) by angle addition:
 * from the angles' sines and cosines at the step's start and at the stage's offset, which
 * repeats from step to step while the step size does (in the Section 5 loop every step is the
 * 1 ms communication step). Eleven stages a step then cost the angles at the step's start
 * (instant_angles) instead of 33 trigonometric calls. False when t is not a stage's instant. */
static bool stage_disturbance(const ModelData *d, double t, double dGen[2])
{
    const double *r = d->r, *base;
    double *slot;
    if (d->stage < 0 || d->stage >= STAGE_SLOTS || d->stageStart + d->stageOffset != t) return false;
    base = instant_angles(d, d->stageStart);
    slot = ((ModelData *)d)->aux + AUX_STAGES + d->stage * SLOT;
    if (!(slot[0] == d->stageOffset)) {
        angles(r, d->stageOffset, slot + 1);
        slot[0] = d->stageOffset;
    }
    dGen[0] = r[VR_dAmp1] * stage_sin(base, slot, 0) + r[VR_dAmpHF] * stage_sin(base, slot, 2);
    dGen[1] = r[VR_dAmp2] * stage_cos(base, slot, 1) + r[VR_dAmpHF] * stage_sin(base, slot, 2);
    return true;
}

/* (56), zero when the disturbance is switched off. Once the parameters are fixed (after
 * initialization) the angles' sines and cosines are kept in aux, a cache of functions of t
 * alone: at the integrator's stages (stage_disturbance), elsewhere at the last instant
 * (instant_angles). The cache keeps the const of model_derivatives' interface for what the FMU
 * shows. */
static void disturbance(const ModelData *d, double t, double dGen[2])
{
    const double *r = d->r, *sc;
    const bool fixed = (d->mode & (MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS)) != 0;
    double computed[6];
    if (!d->b[VB_disturbance]) {
        dGen[0] = dGen[1] = 0.0;
        return;
    }
    if (fixed && stage_disturbance(d, t, dGen)) return;
    if (fixed) {
        sc = instant_angles(d, t);
    } else {
        angles(r, t, computed);
        sc = computed;
    }
    dGen[0] = r[VR_dAmp1] * sc[0] + r[VR_dAmpHF] * sc[4];
    dGen[1] = r[VR_dAmp2] * sc[3] + r[VR_dAmpHF] * sc[4];
}

/* ddq = M(q)^-1 (tau + d + dGen - C(q, dq) dq - G(q)), from (1) with (52)-(54); also dGen (56)
 * and M. cos(q1 + q2) is c1 c2 - s1 s2: the joint angles' sines and cosines alone. */
static void accelerations(const ModelData *d, double t, const double *x, double ddq[2], double dGen[2],
                          double M[2][2])
{
    const double *r = d->r;
    double *joints = ((ModelData *)d)->aux + AUX_JOINTS;
    const double dq[2] = {x[2], x[3]};
    double s1, c1, s2, c2, c12, W[6], C[2][2], G[2], b1, b2, inverse;
    near_sincos(joints, x[0], &s1, &c1);
    near_sincos(joints + 3, x[1], &s2, &c2);
    c12 = c1 * c2 - s1 * s2;
    coefficients(r, W);
    arm_mass(W, c2, M);                                                  /* (52) */
    arm_coriolis(W[1] * s2, dq, d->b[VB_coriolisAsPrinted], C);          /* (53) or R1 */
    arm_gravity(W, c1, c12, G);                                          /* (54) */
    disturbance(d, t, dGen);
    b1 = r[VR_tau1] + r[VR_d1] + dGen[0] - (C[0][0] * dq[0] + C[0][1] * dq[1]) - G[0];
    b2 = r[VR_tau2] + r[VR_d2] + dGen[1] - (C[1][0] * dq[0] + C[1][1] * dq[1]) - G[1];
    inverse = 1.0 / (M[0][0] * M[1][1] - M[0][1] * M[0][1]);  /* one division: 1/det(M) */
    ddq[0] = (M[1][1] * b1 - M[0][1] * b2) * inverse;
    ddq[1] = (M[0][0] * b2 - M[0][1] * b1) * inverse;
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;  /* every parameter is checked on its own when it is set */
}

/* Nothing kept yet: no instant equals NaN. */
void model_initialize(ModelData *d)
{
    d->aux[AUX_INSTANT] = NAN;
    for (int i = 0; i < KEPT_ANGLES; i++) d->aux[AUX_JOINTS + 3 * i] = NAN;
    for (int s = 0; s < STAGE_SLOTS; s++) d->aux[AUX_STAGES + s * SLOT] = NAN;
}

void model_derivatives(const ModelData *d, double t, const double *x, double *dx)
{
    double dGen[2], M[2][2];
    dx[0] = x[2];
    dx[1] = x[3];
    accelerations(d, t, x, dx + 2, dGen, M);
}

void model_outputs(ModelData *d)
{
    double *r = d->r;
    const double x[4] = {r[VR_q1], r[VR_q2], r[VR_dq1], r[VR_dq2]};
    double M[2][2], ddq[2], dGen[2];
    accelerations(d, d->time, x, ddq, dGen, M);
    r[VR_ddq1] = ddq[0];
    r[VR_ddq2] = ddq[1];
    r[VR_Ekin] = 0.5 * (M[0][0] * x[2] * x[2] + 2.0 * M[0][1] * x[2] * x[3] + M[1][1] * x[3] * x[3]);
    r[VR_dGen1] = dGen[0];
    r[VR_dGen2] = dGen[1];
}

void model_event(ModelData *d) { d->nextEventTime = INFINITY; }

/* The relative tolerance is the one the importer passed to fmi2SetupExperiment, if it defined
 * one, else the parameter rtol; the absolute tolerance is always atol. */
bool model_do_step(ModelData *d, double h, char *msg, size_t n)
{
    const double rtol = d->tolerance > 0 ? d->tolerance : d->r[VR_rtol];
    return integrate_dop853(d, h, rtol, d->r[VR_atol], msg, n);
}
