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

/* aux: the last value of (56) (kept, instant, dGen), then the sines and cosines of its three
 * angles at the integrator's step start (its instant, 6 values) and at each stage's offset c_s h
 * (per stage: the offset, 6 values). */
enum { AUX_KEPT = 0, AUX_TIME = 1, AUX_DGEN = 2, AUX_START = 4, AUX_BASE = 5, AUX_STAGES = 11,
       STAGE_SLOTS = 16, SLOT = 7 };

/* sin and cos of dOmega1 t, dOmega2 t and dOmegaHF t, the angles of (56), into sc[6]. */
static void angles(const double *r, double t, double sc[6])
{
    const double w[3] = {r[VR_dOmega1], r[VR_dOmega2], r[VR_dOmegaHF]};
    for (int i = 0; i < 3; i++) SINCOS(w[i] * t, &sc[2 * i], &sc[2 * i + 1]);
}

/* The angles' sines and cosines at a stage of the integrator's step (t = stageStart +
 * stageOffset) by angle addition, sin(a + b) = sin a cos b + cos a sin b: from their values at
 * the step's start, computed once a step, and at the stage's offset, which repeats from step to
 * step while the step size does (in the Section 5 loop every step is the 1 ms communication
 * step). Eleven stages a step then cost three sincos instead of 33 trigonometric calls. False
 * when t is not a stage's instant. */
static bool stage_angles(const ModelData *d, double t, double sc[6])
{
    double *aux = ((ModelData *)d)->aux, *base = aux + AUX_BASE, *slot;
    if (d->stage < 0 || d->stage >= STAGE_SLOTS || d->stageStart + d->stageOffset != t) return false;
    if (!(aux[AUX_START] == d->stageStart)) {
        angles(d->r, d->stageStart, base);
        aux[AUX_START] = d->stageStart;
    }
    slot = aux + AUX_STAGES + d->stage * SLOT;
    if (!(slot[0] == d->stageOffset)) {
        angles(d->r, d->stageOffset, slot + 1);
        slot[0] = d->stageOffset;
    }
    for (int i = 0; i < 3; i++) {
        const double s0 = base[2 * i], c0 = base[2 * i + 1], sb = slot[1 + 2 * i], cb = slot[2 + 2 * i];
        sc[2 * i] = s0 * cb + c0 * sb;
        sc[2 * i + 1] = c0 * cb - s0 * sb;
    }
    return true;
}

/* (56), zero when the disturbance is switched off. Once the parameters are fixed (after
 * initialization) what it needs is kept in aux, a cache of functions of t alone: at the
 * integrator's stages the angles' sines and cosines (stage_angles); elsewhere the last value,
 * since the outputs are computed at the instant a step ended, where the next doStep's first
 * stage is evaluated too. The cache keeps the const of model_derivatives' interface for what
 * the FMU shows. */
static void disturbance(const ModelData *d, double t, double dGen[2])
{
    const double *r = d->r;
    double *memo = ((ModelData *)d)->aux;
    const bool fixed = (d->mode & (MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS)) != 0;
    double sc[6];
    bool staged;
    if (!d->b[VB_disturbance]) {
        dGen[0] = dGen[1] = 0.0;
        return;
    }
    staged = fixed && stage_angles(d, t, sc);
    if (!staged && fixed && memo[AUX_KEPT] == 1.0 && memo[AUX_TIME] == t) {
        dGen[0] = memo[AUX_DGEN];
        dGen[1] = memo[AUX_DGEN + 1];
        return;
    }
    if (!staged) angles(r, t, sc);
    dGen[0] = r[VR_dAmp1] * sc[0] + r[VR_dAmpHF] * sc[4];
    dGen[1] = r[VR_dAmp2] * sc[3] + r[VR_dAmpHF] * sc[4];
    if (fixed && !staged) {
        memo[AUX_KEPT] = 1.0;
        memo[AUX_TIME] = t;
        memo[AUX_DGEN] = dGen[0];
        memo[AUX_DGEN + 1] = dGen[1];
    }
}

/* ddq = M(q)^-1 (tau + d + dGen - C(q, dq) dq - G(q)), from (1) with (52)-(54); also dGen (56).
 * cos(q1 + q2) is c1 c2 - s1 s2: two sincos instead of four trigonometric calls. */
static void accelerations(const ModelData *d, double t, const double *x, double ddq[2], double dGen[2])
{
    const double *r = d->r;
    const double q1 = x[0], q2 = x[1], dq[2] = {x[2], x[3]};
    double s1, c1, s2, c2, c12, W[6], M[2][2], C[2][2], G[2], b1, b2, det;
    SINCOS(q1, &s1, &c1);
    SINCOS(q2, &s2, &c2);
    c12 = c1 * c2 - s1 * s2;
    coefficients(r, W);
    arm_mass(W, c2, M);                                                  /* (52) */
    arm_coriolis(W[1] * s2, dq, d->b[VB_coriolisAsPrinted], C);          /* (53) or R1 */
    arm_gravity(W, c1, c12, G);                                          /* (54) */
    disturbance(d, t, dGen);
    b1 = r[VR_tau1] + r[VR_d1] + dGen[0] - (C[0][0] * dq[0] + C[0][1] * dq[1]) - G[0];
    b2 = r[VR_tau2] + r[VR_d2] + dGen[1] - (C[1][0] * dq[0] + C[1][1] * dq[1]) - G[1];
    det = M[0][0] * M[1][1] - M[0][1] * M[0][1];
    ddq[0] = (M[1][1] * b1 - M[0][1] * b2) / det;
    ddq[1] = (M[0][0] * b2 - M[0][1] * b1) / det;
}

bool model_check(const ModelData *d, char *msg, size_t n)
{
    (void)d; (void)msg; (void)n;
    return true;  /* every parameter is checked on its own when it is set */
}

/* Nothing kept yet: no instant equals NaN. */
void model_initialize(ModelData *d)
{
    d->aux[AUX_KEPT] = 0.0;
    d->aux[AUX_START] = NAN;
    for (int s = 0; s < STAGE_SLOTS; s++) d->aux[AUX_STAGES + s * SLOT] = NAN;
}

void model_derivatives(const ModelData *d, double t, const double *x, double *dx)
{
    double dGen[2];
    dx[0] = x[2];
    dx[1] = x[3];
    accelerations(d, t, x, dx + 2, dGen);
}

void model_outputs(ModelData *d)
{
    double *r = d->r;
    const double x[4] = {r[VR_q1], r[VR_q2], r[VR_dq1], r[VR_dq2]};
    double W[6], M[2][2], ddq[2], dGen[2];
    coefficients(r, W);
    arm_mass(W, cos(x[1]), M);
    accelerations(d, d->time, x, ddq, dGen);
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
