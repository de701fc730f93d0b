/* The two-link arm's dynamics, written once for the plant (fmus/TwoLinkArm/model.c) and the
 * controllers' nominal model (fmus/control/nominal.h): the coefficients W1..W6 of (55), the
 * inertia matrix (52), both Coriolis forms and the gravity vector (54). The expressions keep the
 * operation order of python/cosim/aftc/arm.py, so that the controller FMUs and their Python
 * classes agree to rounding. */
#ifndef AFTC_ARM_H
#define AFTC_ARM_H

#include <math.h>
#include <stdbool.h>

/* *s = sin x and *c = cos x: one sincos call where the compiler has it (GCC, clang: glibc's
 * sincos, macOS's __sincos_stret, mingw's sincos; the same values as sin and cos), else two. */
#if defined(__GNUC__)
#define SINCOS(x, s, c) __builtin_sincos((x), (s), (c))
#else
#define SINCOS(x, s, c) (*(s) = sin(x), *(c) = cos(x))
#endif

/* W1..W6 of (55), W[0] = W1. */
static inline void arm_coefficients(double m1, double m2, double l1, double l2, double J1, double J2,
                                    double g, double W[6])
{
    const double W3 = m2 * l2 * l2;
    W[0] = (m1 + m2) * l1 * l1 + W3 + J1;
    W[1] = m2 * l1 * l2;
    W[2] = W3;
    W[3] = W3 + J2;
    W[4] = (m1 + m2) * l1 * g;
    W[5] = m2 * l2 * g;
}

/* M(q) of (52), row-major, from c2 = cos q2. */
static inline void arm_mass(const double W[6], double c2, double M[2][2])
{
    M[0][0] = W[0] + 2.0 * W[1] * c2;
    M[0][1] = M[1][0] = W[2] + W[1] * c2;
    M[1][1] = W[3];
}

/* C(q, dq) from s = W2 sin q2: (53) as printed, or the passivity-consistent form
 * (docs/equations.md, R1). */
static inline void arm_coriolis(double s, const double dq[2], bool printed, double C[2][2])
{
    if (printed) {
        C[0][0] = -s * dq[0]; C[0][1] = -2.0 * s * dq[0]; C[1][0] = 0.0; C[1][1] = s * dq[1];
    } else {
        C[0][0] = -s * dq[1]; C[0][1] = -s * (dq[0] + dq[1]); C[1][0] = s * dq[0]; C[1][1] = 0.0;
    }
}

/* G(q) of (54) from c1 = cos q1 and c12 = cos(q1 + q2). */
static inline void arm_gravity(const double W[6], double c1, double c12, double G[2])
{
    G[0] = W[4] * c1 + W[5] * c12;
    G[1] = W[5] * c12;
}

#endif
