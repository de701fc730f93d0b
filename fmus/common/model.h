/* The interface between the shared FMI glue (fmi2_glue.c, fmi3_glue.c) and one model (model.c).
 *
 * Each model folder holds model.toml (the variable table) and model.c (the equations).
 * fmus/generate writes from model.toml the config.h that this header includes (GUID, sizes,
 * the value references VR_<name> and VB_<name>), the variable table variables.c (REAL_VARS,
 * BOOL_VARS, STATE_VRS, DERIVATIVE_VRS) and modelDescription.xml. The glue owns the FMI state
 * machine, argument checks, logging and FMU state save/restore; dop853.c the embedded Runge-Kutta
 * integrator; model.c only equations. Variables live in one array per type, indexed by value
 * reference. fmus/README.md says how to add a model.
 *
 * An FMU is one translation unit (fmu2.c or fmu3.c includes variables.c, model.c, dop853.c,
 * instance.c and the glue), and
 * everything declared here is static: only the FMI functions have external linkage, so several
 * FMUs link into one program and none exports its internals. model.c defines the functions below
 * without a storage class (they stay static: C gives a later declaration the linkage of the
 * first) and keeps its own helpers static. */
#ifndef AFTC_MODEL_H
#define AFTC_MODEL_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "config.h"

#define DIM(n) ((n) > 0 ? (n) : 1)

typedef enum {
    VAR_UNUSED = 0,  /* no variable has this value reference */
    VAR_PARAMETER,   /* causality parameter, variability fixed: settable before initialization ends */
    VAR_INPUT,       /* settable at any time after instantiation */
    VAR_STATE,       /* continuous state with initial="exact": start value settable before initialization ends */
    VAR_OUTPUT,      /* calculated: read only */
    VAR_LOCAL        /* calculated local (derivatives, internal signals): read only */
} VarKind;

/* One Real variable: its name as in modelDescription.xml, its kind, its start value and the
 * interval of valid values. Every value must also be finite. */
typedef struct {
    const char *name;
    VarKind kind;
    double start;
    double min;
    double max;
    bool minOpen;  /* true: value must be > min (else >= min) */
    bool maxOpen;
} RealVar;

typedef struct {
    const char *name;
    VarKind kind;
    bool start;
} BoolVar;

typedef enum {
    MODE_INSTANTIATED = 1 << 0,
    MODE_INITIALIZATION = 1 << 1,
    MODE_STEP_COMPLETE = 1 << 2,  /* Co-Simulation after initialization */
    MODE_EVENT = 1 << 3,          /* Model Exchange */
    MODE_CONTINUOUS = 1 << 4,     /* Model Exchange */
    MODE_TERMINATED = 1 << 5
} Mode;

/* Everything that fmi2GetFMUstate saves: one flat struct, copied as a whole. */
typedef struct {
    unsigned long magic;          /* STATE_MAGIC: rejects foreign bytes in fmi2DeSerializeFMUstate */
    double r[N_REALS];
    int b[DIM(N_BOOLEANS)];         /* Booleans, 0 or 1 */
    double aux[DIM(N_AUX)];       /* model-private discrete state */
    double pending[DIM(N_DISCRETE)]; /* a sampled model's states after the sample whose outputs
                                        were computed (fmus/control/sampled.h) */
    double time;
    double startTime;
    double stopTime;
    bool stopTimeDefined;
    double tolerance;             /* fmi2SetupExperiment's tolerance; 0: none was defined */
    double hNext;                 /* the integrator's next step-size proposal */
    double stageStart;            /* the integrator's step: model_derivatives is called at */
    double stageOffset;           /*   t = stageStart + stageOffset, stageOffset = c_s h */
    int stage;                    /*   of stage s (0: the step's start), -1 outside a step */
    double nextEventTime;         /* +INFINITY: none */
    bool outputsValid;
    double outputsTime;           /* the d->time at which model_outputs computed them */
    bool coSimulation;            /* the interface this instance was created for */
    Mode mode;
} ModelData;

/* Provided by the generated variables.c ------------------------------------------------ */

static const RealVar REAL_VARS[N_REALS];
static const BoolVar BOOL_VARS[DIM(N_BOOLEANS)];
static const unsigned STATE_VRS[DIM(N_STATES)];      /* continuous states */
static const unsigned DERIVATIVE_VRS[DIM(N_STATES)]; /* their derivatives */
/* {state, parameter}: a state whose start value is a parameter (model.toml start = "q0", as
 * Modelica writes q(start = q0, fixed = true)); setting either sets both. */
static const unsigned START_LINKS[DIM(N_START_LINKS)][2];

/* Provided by model.c ------------------------------------------------------------------- */

/* Checks that involve several variables, at the end of initialization; on failure writes a
 * message naming the variables and returns false. */
static bool model_check(const ModelData *d, char *msg, size_t n);

/* Completes initialization: initial values of states that are computed, first time event. */
static void model_initialize(ModelData *d);

/* Computes every calculated variable at d->time from parameters, inputs and states, the
 * states' derivatives included (dop853.c takes them as the first stage of the next step). */
static void model_outputs(ModelData *d);

/* dx = f(t, x) with the inputs held at their current values. */
static void model_derivatives(const ModelData *d, double t, const double *x, double *dx);

/* Handles the time events due at d->time and sets d->nextEventTime. */
static void model_event(ModelData *d);

/* Co-Simulation: advances the model from d->time by h with inputs held (the glue then sets
 * d->time); returns false with a message in msg on failure. */
static bool model_do_step(ModelData *d, double h, char *msg, size_t n);

/* Provided by dop853.c ------------------------------------------------------------------ */

/* Integrates the continuous states in d->r from d->time to d->time + h with the
 * Dormand-Prince 8(5,3) method (DOP853) under error control; returns false with a message on
 * failure. (inline: a model without states does not call it, and is compiled without a warning) */
static inline bool integrate_dop853(ModelData *d, double h, double rtol, double atol, char *msg, size_t n);

/* Shared numerics --------------------------------------------------------------------- */

/* True unless x is NaN or an infinity. It tests the exponent bits rather than calling
 * isfinite, so that the check survives -ffast-math, which lets the compiler assume that no
 * value is NaN or infinite and drop isfinite and isnan. */
static inline bool is_finite(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return ((bits >> 52) & 0x7FF) != 0x7FF;
}

/* True when a and b are the same instant to within the rounding of a communication grid. */
static inline bool same_instant(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1.0, fabs(b)); }

/* True once t has reached the event time te (to within the rounding of a communication grid). */
static inline bool time_reached(double t, double te) { return t >= te || same_instant(t, te); }

#endif
