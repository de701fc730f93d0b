/* What the FMI 2.0 and FMI 3.0 glue share, on ModelData alone: start values, the modes, the
 * checks of every value and call, the Co-Simulation step, the continuous states and the FMU
 * state. Each function that can refuse returns false and writes one message into msg (n bytes)
 * naming the FMI function fn, the variable and the value; a refused call changes nothing. The
 * glue adds the FMI types, the instance, and the logging. */
#include <stdio.h>
#include <string.h>

#include "model.h"

#define STATE_MAGIC 0xAF7C2002UL
#define MSG_LEN 512

#define READ_MODES (MODE_INITIALIZATION | MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS | MODE_TERMINATED)
#define ALL_MODES (MODE_INSTANTIATED | READ_MODES)

/* As variables, so that a model without Booleans compiles without "always false" warnings. */
static const size_t nReals = N_REALS, nBooleans = N_BOOLEANS;

static const char *mode_name(Mode mode)
{
    switch (mode) {
    case MODE_INSTANTIATED: return "instantiated";
    case MODE_INITIALIZATION: return "initialization mode";
    case MODE_STEP_COMPLETE: return "step complete";
    case MODE_EVENT: return "event mode";
    case MODE_CONTINUOUS: return "continuous-time mode";
    case MODE_TERMINATED: return "terminated";
    }
    return "unknown mode";
}

static bool in_mode(const ModelData *d, const char *fn, int modes, char *msg, size_t n)
{
    if (d->mode & modes) return true;
    snprintf(msg, n, "%s: not allowed in %s", fn, mode_name(d->mode));
    return false;
}

static void set_start_values(ModelData *d, bool coSimulation)
{
    memset(d, 0, sizeof *d);
    d->coSimulation = coSimulation;
    d->magic = STATE_MAGIC;
    for (size_t i = 0; i < N_REALS; i++) d->r[i] = REAL_VARS[i].start;
    for (int i = 0; i < N_BOOLEANS; i++) d->b[i] = BOOL_VARS[i].start;
    d->nextEventTime = INFINITY;
    d->hNext = 0.0;
    d->stage = -1;
    d->mode = MODE_INSTANTIATED;
}

/* ---- values ------------------------------------------------------------------------- */

static bool in_interval(const RealVar *v, double x)
{
    if (!is_finite(x)) return false;
    if (v->minOpen ? !(x > v->min) : !(x >= v->min)) return false;
    if (v->maxOpen ? !(x < v->max) : !(x <= v->max)) return false;
    return true;
}

static void describe_interval(const RealVar *v, char *buf, size_t n)
{
    if (!is_finite(v->min) && !is_finite(v->max)) snprintf(buf, n, "must be finite");
    else if (!is_finite(v->max)) snprintf(buf, n, "must be %s %g", v->minOpen ? ">" : ">=", v->min);
    else if (!is_finite(v->min)) snprintf(buf, n, "must be %s %g", v->maxOpen ? "<" : "<=", v->max);
    else snprintf(buf, n, "must be in %c%g, %g%c", v->minOpen ? '(' : '[', v->min, v->max, v->maxOpen ? ')' : ']');
}

/* Whether a variable of this kind may be set in the instance's current mode. */
static bool settable(const ModelData *d, VarKind kind)
{
    const bool beforeEnd = d->mode & (MODE_INSTANTIATED | MODE_INITIALIZATION);
    switch (kind) {
    case VAR_PARAMETER:
    case VAR_STATE: return beforeEnd;
    case VAR_INPUT: return d->mode != MODE_TERMINATED;
    default: return false;
    }
}

static const char *kind_name(VarKind kind)
{
    return kind == VAR_PARAMETER ? "fixed parameter" : kind == VAR_STATE ? "start value of a state" :
           kind == VAR_INPUT ? "input" : "calculated variable";
}

static bool real_vrs_ok(const char *fn, const unsigned *vr, size_t nvr, char *msg, size_t n)
{
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] >= nReals || REAL_VARS[vr[i]].kind == VAR_UNUSED) {
            snprintf(msg, n, "%s: no %s variable has value reference %u", fn,
                     strncmp(fn, "fmi3", 4) == 0 ? "Float64" : "Real", (unsigned)vr[i]);
            return false;
        }
    return true;
}

static void refresh_outputs(ModelData *d)
{
    if (!d->outputsValid) {
        model_outputs(d);
        d->outputsValid = true;
        d->outputsTime = d->time;
    }
}

/* True when one of the variables is calculated (by model_outputs); parameters, inputs and the
 * states whose start value is set are stored as they are. */
static bool any_calculated(const unsigned *vr, size_t nvr)
{
    for (size_t i = 0; i < nvr; i++)
        if (REAL_VARS[vr[i]].kind == VAR_OUTPUT || REAL_VARS[vr[i]].kind == VAR_LOCAL) return true;
    return false;
}

/* A read of stored variables alone (the arm's q and dq) computes nothing: the outputs are
 * computed once the inputs of the step are set, not also before. */
static bool get_reals(ModelData *d, const char *fn, const unsigned *vr, size_t nvr, double *value,
                      char *msg, size_t n)
{
    if (!in_mode(d, fn, READ_MODES, msg, n) || !real_vrs_ok(fn, vr, nvr, msg, n)) return false;
    if (any_calculated(vr, nvr)) refresh_outputs(d);
    for (size_t i = 0; i < nvr; i++) value[i] = d->r[vr[i]];
    return true;
}

static bool set_reals(ModelData *d, const char *fn, const unsigned *vr, size_t nvr, const double *value,
                      char *msg, size_t n)
{
    char why[96];
    if (!in_mode(d, fn, ALL_MODES, msg, n) || !real_vrs_ok(fn, vr, nvr, msg, n)) return false;
    for (size_t i = 0; i < nvr; i++) {  /* check all first: a refused call changes nothing */
        const RealVar *v = &REAL_VARS[vr[i]];
        if (!settable(d, v->kind)) {
            snprintf(msg, n, "%s: %s (%s) cannot be set in %s", fn, v->name, kind_name(v->kind), mode_name(d->mode));
            return false;
        }
        if (!in_interval(v, value[i])) {
            describe_interval(v, why, sizeof why);
            snprintf(msg, n, "%s: %s = %g: %s", fn, v->name, value[i], why);
            return false;
        }
    }
    for (size_t i = 0; i < nvr; i++) {
        d->r[vr[i]] = value[i];
        for (int k = 0; k < N_START_LINKS; k++)  /* q's start value and q0 are one value */
            if (START_LINKS[k][0] == vr[i] || START_LINKS[k][1] == vr[i])
                d->r[START_LINKS[k][0]] = d->r[START_LINKS[k][1]] = value[i];
    }
    if (nvr > 0) d->outputsValid = false;
    return true;
}

/* Boolean value references index d->b; forSet: also check that each may be set now. */
static bool bool_vrs_ok(const ModelData *d, const char *fn, const unsigned *vr, size_t nvr, bool forSet,
                        char *msg, size_t n)
{
    if (!in_mode(d, fn, forSet ? ALL_MODES : READ_MODES, msg, n)) return false;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= nBooleans || BOOL_VARS[vr[i]].kind == VAR_UNUSED) {
            snprintf(msg, n, "%s: no Boolean variable has value reference %u", fn, (unsigned)vr[i]);
            return false;
        }
        if (forSet && !settable(d, BOOL_VARS[vr[i]].kind)) {
            snprintf(msg, n, "%s: %s (fixed parameter) cannot be set in %s", fn, BOOL_VARS[vr[i]].name,
                     mode_name(d->mode));
            return false;
        }
    }
    return true;
}

/* ---- initialization and stepping ----------------------------------------------------- */

/* startTime, stopTime and tolerance of the experiment; tolerance 0 when none is defined. */
static bool setup_experiment(ModelData *d, const char *fn, bool toleranceDefined, double tolerance,
                             double startTime, bool stopTimeDefined, double stopTime, char *msg, size_t n)
{
    if (toleranceDefined && !(is_finite(tolerance) && tolerance > 0 && tolerance < 1)) {
        snprintf(msg, n, "%s: tolerance = %g: must be in (0, 1)", fn, tolerance);
        return false;
    }
    if (!is_finite(startTime)) {
        snprintf(msg, n, "%s: startTime = %g: must be finite", fn, startTime);
        return false;
    }
    if (stopTimeDefined && !(is_finite(stopTime) && stopTime >= startTime)) {
        snprintf(msg, n, "%s: stopTime = %g: must be finite and >= startTime = %g", fn, stopTime, startTime);
        return false;
    }
    d->startTime = d->time = startTime;
    d->stopTimeDefined = stopTimeDefined;
    d->stopTime = stopTime;
    d->tolerance = toleranceDefined ? tolerance : 0.0;
    return true;
}

/* Leaves initialization mode for `next` (step mode in Co-Simulation, event mode in ME). */
static bool exit_initialization(ModelData *d, const char *fn, Mode next, char *msg, size_t n)
{
    char why[MSG_LEN / 2];
    if (!in_mode(d, fn, MODE_INITIALIZATION, msg, n)) return false;
    if (!model_check(d, why, sizeof why)) {
        snprintf(msg, n, "%s: %s", fn, why);
        return false;
    }
    model_initialize(d);
    model_event(d);
    model_outputs(d);
    d->outputsValid = true;
    d->outputsTime = d->time;
    d->mode = next;
    return true;
}

/* One Co-Simulation step from t by h, inputs held; on failure the instance is unchanged. */
static bool do_step(ModelData *d, const char *fn, double t, double h, char *msg, size_t n)
{
    char err[MSG_LEN / 2];
    ModelData saved;
    if (!d->coSimulation) {
        snprintf(msg, n, "%s: this instance is Model Exchange", fn);
        return false;
    }
    if (!in_mode(d, fn, MODE_STEP_COMPLETE, msg, n)) return false;
    if (!(is_finite(h) && h > 0)) {
        snprintf(msg, n, "%s: communicationStepSize = %g: must be > 0", fn, h);
        return false;
    }
    if (!is_finite(t) || !same_instant(t, d->time)) {
        snprintf(msg, n, "%s: currentCommunicationPoint = %.17g: the FMU is at time %.17g", fn, t, d->time);
        return false;
    }
    if (d->stopTimeDefined && t + h > d->stopTime * (1 + 1e-12) + 1e-12) {
        snprintf(msg, n, "%s: step to %.17g passes stopTime = %g", fn, t + h, d->stopTime);
        return false;
    }
    saved = *d;
    d->time = t;
    if (!model_do_step(d, h, err, sizeof err)) {
        *d = saved;
        snprintf(msg, n, "%s at t = %.17g: %s", fn, t, err);
        return false;
    }
    d->time = t + h;
    d->outputsValid = false;  /* computed when next read */
    return true;
}

/* ---- Model Exchange ----------------------------------------------------------------- */

static bool is_me(const ModelData *d, const char *fn, char *msg, size_t n)
{
    if (!d->coSimulation) return true;
    snprintf(msg, n, "%s: this instance is Co-Simulation", fn);
    return false;
}

static bool count_ok(const char *fn, const char *what, size_t got, size_t expected, char *msg, size_t n)
{
    if (got == expected) return true;
    snprintf(msg, n, "%s: %s = %zu: the model has %zu", fn, what, got, expected);
    return false;
}

static bool set_time(ModelData *d, const char *fn, double time, char *msg, size_t n)
{
    if (!is_finite(time)) {
        snprintf(msg, n, "%s: time = %g: must be finite", fn, time);
        return false;
    }
    d->time = time;
    d->outputsValid = false;
    return true;
}

static bool set_states(ModelData *d, const char *fn, const double *x, size_t nx, char *msg, size_t n)
{
    if (!count_ok(fn, "nx", nx, N_STATES, msg, n)) return false;
    if (nx > 0 && !x) {
        snprintf(msg, n, "%s: x is NULL", fn);
        return false;
    }
    for (size_t i = 0; i < nx; i++)
        if (!is_finite(x[i])) {
            snprintf(msg, n, "%s: %s = %g: must be finite", fn, REAL_VARS[STATE_VRS[i]].name, x[i]);
            return false;
        }
    for (size_t i = 0; i < nx; i++) d->r[STATE_VRS[i]] = x[i];
    d->outputsValid = false;
    return true;
}

static void current_states(const ModelData *d, double *x)
{
    for (int i = 0; i < N_STATES; i++) x[i] = d->r[STATE_VRS[i]];
}

static bool get_states(const ModelData *d, const char *fn, double *x, size_t nx, char *msg, size_t n)
{
    if (!count_ok(fn, "nx", nx, N_STATES, msg, n)) return false;
    if (nx > 0 && !x) {
        snprintf(msg, n, "%s: x is NULL", fn);
        return false;
    }
    current_states(d, x);
    return true;
}

static bool get_derivatives(const ModelData *d, const char *fn, double *dx, size_t nx, char *msg, size_t n)
{
    double x[DIM(N_STATES)];
    if (!count_ok(fn, "nx", nx, N_STATES, msg, n)) return false;
    if (nx == 0) return true;
    if (!dx) {
        snprintf(msg, n, "%s: derivatives is NULL", fn);
        return false;
    }
    current_states(d, x);
    model_derivatives(d, d->time, x, dx);
    for (size_t i = 0; i < nx; i++)
        if (!is_finite(dx[i])) {
            snprintf(msg, n, "%s: %s = %g at t = %g", fn, REAL_VARS[DERIVATIVE_VRS[i]].name, dx[i], d->time);
            return false;
        }
    return true;
}

static bool get_nominals(const char *fn, double *x, size_t nx, char *msg, size_t n)
{
    if (!count_ok(fn, "nx", nx, N_STATES, msg, n)) return false;
    if (nx > 0 && !x) {
        snprintf(msg, n, "%s: x_nominal is NULL", fn);
        return false;
    }
    for (size_t i = 0; i < nx; i++) x[i] = 1.0;
    return true;
}

/* ---- FMU state ---------------------------------------------------------------------- */

/* Whether `saved` (from GetFMUstate or deserialized bytes) may replace the instance's data. */
static bool restorable(const ModelData *current, const ModelData *saved, const char *fn, char *msg, size_t n)
{
    if (saved->magic != STATE_MAGIC) {
        snprintf(msg, n, "%s: not a state of this FMU", fn);
        return false;
    }
    switch (saved->mode) {
    case MODE_INSTANTIATED: case MODE_INITIALIZATION: case MODE_STEP_COMPLETE:
    case MODE_EVENT: case MODE_CONTINUOUS: case MODE_TERMINATED: break;
    default:
        snprintf(msg, n, "%s: not a state of this FMU (mode %d)", fn, (int)saved->mode);
        return false;
    }
    if (current->coSimulation != saved->coSimulation) {
        snprintf(msg, n, "%s: the state was saved by a %s instance", fn,
                 current->coSimulation ? "Model Exchange" : "Co-Simulation");
        return false;
    }
    return true;
}

/* Reads serialized bytes into out after checking their size and magic number. */
static bool deserialize(const unsigned char *bytes, size_t size, const char *fn, ModelData *out, char *msg, size_t n)
{
    if (size != sizeof(ModelData)) {
        snprintf(msg, n, "%s: size = %zu: expected %zu bytes", fn, size, sizeof(ModelData));
        return false;
    }
    memcpy(out, bytes, sizeof *out);
    if (out->magic != STATE_MAGIC) {
        snprintf(msg, n, "%s: the bytes are not a state of this FMU", fn);
        return false;
    }
    return true;
}
