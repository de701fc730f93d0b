/* What the paper's controllers share, in C: the nominal arm model (52)-(55) built from the
 * controller's own parameters (the dynamics of fmus/common/arm.h, which the plant includes too),
 * and the elementwise functions of (3)-(4). Each expression keeps
 * the operation order of the Python classes (python/cosim/aftc/arm.py, controllers/common.py), so
 * that an FMU and its class agree to rounding. Included by the controllers' model.c. */
#ifndef AFTC_NOMINAL_H
#define AFTC_NOMINAL_H

#include <math.h>

#include "arm.h"
#include "model.h"

typedef struct { double W[6]; bool printed; } Nominal;

/* W1..W6 of (55) from the parameters m1 ... g (config.h value references). */
static inline Nominal nominal_model(const ModelData *d)
{
    const double *r = d->r;
    Nominal n;
    arm_coefficients(r[VR_nominal_m1], r[VR_nominal_m2], r[VR_nominal_l1], r[VR_nominal_l2], r[VR_nominal_J1],
                     r[VR_nominal_J2], r[VR_nominal_g], n.W);
    n.printed = d->b[VB_nominal_coriolis_as_printed];
    return n;
}

/* M0(q) (52), row-major. */
static inline void nominal_M(const Nominal *n, const double q[2], double M[2][2])
{
    arm_mass(n->W, cos(q[1]), M);
}

/* C0(q, dq) dq + G0(q): the consistent Coriolis form or (53) as printed, and (54). */
static inline void nominal_h(const Nominal *n, const double q[2], const double dq[2], double h[2])
{
    double C[2][2], G[2];
    arm_coriolis(n->W[1] * sin(q[1]), dq, n->printed, C);
    arm_gravity(n->W, cos(q[0]), cos(q[0] + q[1]), G);
    h[0] = C[0][0] * dq[0] + C[0][1] * dq[1] + G[0];
    h[1] = C[1][0] * dq[0] + C[1][1] * dq[1] + G[1];
}

static inline void mat_vec(double A[2][2], const double x[2], double y[2])
{
    y[0] = A[0][0] * x[0] + A[0][1] * x[1];
    y[1] = A[1][0] * x[0] + A[1][1] * x[1];
}

/* |x|^a for x > 0: a square root for a = 1/2 (Table 1's r and gamma1), correctly rounded and
 * eight times faster than pow, which misses the rounding of x^0.5 about once in a thousand. */
static inline double power(double x, double a)
{
    return a == 0.5 ? sqrt(x) : pow(x, a);
}

/* sig^a(x) = |x|^a sign(x) (3)-(4). */
static inline double sig(double x, double a)
{
    if (x > 0.0) return power(x, a);
    if (x < 0.0) return -power(-x, a);
    return 0.0;
}

/* ||(x, y)|| as sqrt(x^2 + y^2): the classes' math.hypot to within an ulp, several times faster
 * than the C library's hypot (its care against overflow is not needed by torques and errors). */
static inline double norm2(double x, double y) { return sqrt(x * x + y * y); }

/* sign(x) with sign(0) = 0. */
static inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/* The tracking inputs: q, dq, qRef, dqRef, ddqRef, and the errors e = q - qRef, de = dq - dqRef (5). */
typedef struct { double q[2], dq[2], qRef[2], dqRef[2], ddqRef[2], e[2], de[2]; } Tracking;

static inline Tracking tracking_inputs(const ModelData *d)
{
    Tracking x;
    for (int i = 0; i < 2; i++) {
        x.q[i] = d->r[VR_q1 + i];
        x.dq[i] = d->r[VR_dq1 + i];
        x.qRef[i] = d->r[VR_qRef1 + i];
        x.dqRef[i] = d->r[VR_dqRef1 + i];
        x.ddqRef[i] = d->r[VR_ddqRef1 + i];
        x.e[i] = x.q[i] - x.qRef[i];
        x.de[i] = x.dq[i] - x.dqRef[i];
    }
    return x;
}

/* Writes tau, e and de, the outputs every tracking controller has. */
static inline void tracking_outputs(ModelData *d, const Tracking *x, const double tau[2])
{
    for (int i = 0; i < 2; i++) {
        d->r[VR_tau1 + i] = tau[i];
        d->r[VR_e1 + i] = x->e[i];
        d->r[VR_de1 + i] = x->de[i];
    }
}

#endif
