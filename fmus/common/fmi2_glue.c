/* FMI 2.0 glue shared by every model: the state machine, argument checks, logging, FMU state
 * handling, Co-Simulation stepping and Model Exchange calls. The physics is in model.c, the
 * variable table in the generated variables.c, the Co-Simulation integrator in dp54.c.
 *
 * Errors: a call in the wrong mode, an unknown value reference, a value outside a variable's
 * valid interval, a NaN or an infinity returns fmi2Error and logs one message naming the
 * function, the variable and the value. Such an error rejects the call only: the instance keeps
 * its previous values and mode, so a master may report the error and carry on or free it. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

#define STATE_MAGIC 0xAF7C2002UL
#define MSG_LEN 512

/* As variables, so that a model without Booleans compiles without "always false" warnings. */
static const size_t nReals = N_REALS, nBooleans = N_BOOLEANS;

typedef struct {
    ModelData d;
    fmi2Type type;
    fmi2CallbackFunctions cb;
    fmi2Boolean loggingOn;
    char name[128];
} ModelInstance;

/* ---- logging and checks -------------------------------------------------------------- */

static void logf_(ModelInstance *m, fmi2Status status, const char *category, const char *fmt, ...)
{
    char msg[MSG_LEN];
    va_list ap;
    if (!m || !m->cb.logger) return;
    if (status == fmi2OK && !m->loggingOn) return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    m->cb.logger(m->cb.componentEnvironment, m->name, status, category, "%s", msg);
}

#define FAIL(m, ...) (logf_((m), fmi2Error, "logStatusError", __VA_ARGS__), fmi2Error)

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

/* Returns true when the instance may take this call now; logs the refusal otherwise. */
static bool allowed(ModelInstance *m, const char *fn, int modes)
{
    if (!m) return false;
    if (m->d.mode & modes) return true;
    logf_(m, fmi2Error, "logStatusError", "%s: not allowed in %s", fn, mode_name(m->d.mode));
    return false;
}

static bool args_ok(ModelInstance *m, const char *fn, const void *vr, size_t nvr, const void *value)
{
    if (nvr > 0 && (!vr || !value)) {
        logf_(m, fmi2Error, "logStatusError", "%s: NULL array with nvr = %zu", fn, nvr);
        return false;
    }
    return true;
}

static bool in_interval(const RealVar *v, double x)
{
    if (!isfinite(x)) return false;
    if (v->minOpen ? !(x > v->min) : !(x >= v->min)) return false;
    if (v->maxOpen ? !(x < v->max) : !(x <= v->max)) return false;
    return true;
}

static void describe_interval(const RealVar *v, char *buf, size_t n)
{
    if (isinf(v->min) && isinf(v->max)) snprintf(buf, n, "must be finite");
    else if (isinf(v->max)) snprintf(buf, n, "must be %s %g", v->minOpen ? ">" : ">=", v->min);
    else if (isinf(v->min)) snprintf(buf, n, "must be %s %g", v->maxOpen ? "<" : "<=", v->max);
    else snprintf(buf, n, "must be in %c%g, %g%c", v->minOpen ? '(' : '[', v->min, v->max, v->maxOpen ? ')' : ']');
}

/* Whether a variable of this kind may be set in the instance's current mode. */
static bool settable(const ModelInstance *m, VarKind kind)
{
    const bool beforeEnd = m->d.mode & (MODE_INSTANTIATED | MODE_INITIALIZATION);
    switch (kind) {
    case VAR_PARAMETER:
    case VAR_STATE: return beforeEnd;
    case VAR_INPUT: return m->d.mode != MODE_TERMINATED;
    default: return false;
    }
}

/* ---- start values, creation -------------------------------------------------------- */

static void set_start_values(ModelData *d, fmi2Type type)
{
    memset(d, 0, sizeof *d);
    d->coSimulation = type == fmi2CoSimulation;
    d->magic = STATE_MAGIC;
    for (size_t i = 0; i < N_REALS; i++) d->r[i] = REAL_VARS[i].start;
    for (int i = 0; i < N_BOOLEANS; i++) d->b[i] = BOOL_VARS[i].start;
    d->nextEventTime = INFINITY;
    d->hNext = 0.0;
    d->mode = MODE_INSTANTIATED;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    ModelInstance *m;
    (void)fmuResourceLocation;
    (void)visible;
    if (!functions || !functions->allocateMemory || !functions->freeMemory) return NULL;
    if (!instanceName || !*instanceName) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, "?", fmi2Error, "logStatusError",
                              "fmi2Instantiate: instanceName must be a non-empty string");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: GUID %s does not match this FMU's %s",
                              fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    if (fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: unknown fmuType %d", (int)fmuType);
        return NULL;
    }
    m = functions->allocateMemory(1, sizeof *m);
    if (!m) return NULL;
    memset(m, 0, sizeof *m);
    m->type = fmuType;
    m->cb = *functions;
    m->loggingOn = loggingOn;
    snprintf(m->name, sizeof m->name, "%s", instanceName);
    set_start_values(&m->d, fmuType);
    return m;
}

void fmi2FreeInstance(fmi2Component c)
{
    ModelInstance *m = c;
    if (m) m->cb.freeMemory(m);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    ModelInstance *m = c;
    (void)categories;
    if (!m) return fmi2Error;
    if (nCategories > 0 && !categories) return FAIL(m, "fmi2SetDebugLogging: NULL categories with nCategories = %zu", nCategories);
    m->loggingOn = loggingOn;
    return fmi2OK;
}

/* ---- initialization ----------------------------------------------------------------- */

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ModelInstance *m = c;
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(m, "fmi2SetupExperiment", MODE_INSTANTIATED)) return fmi2Error;
    if (!isfinite(startTime)) return FAIL(m, "fmi2SetupExperiment: startTime = %g: must be finite", startTime);
    if (stopTimeDefined && !(isfinite(stopTime) && stopTime >= startTime))
        return FAIL(m, "fmi2SetupExperiment: stopTime = %g: must be finite and >= startTime = %g", stopTime, startTime);
    m->d.startTime = m->d.time = startTime;
    m->d.stopTimeDefined = stopTimeDefined;
    m->d.stopTime = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2EnterInitializationMode", MODE_INSTANTIATED)) return fmi2Error;
    m->d.mode = MODE_INITIALIZATION;
    m->d.outputsValid = false;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2ExitInitializationMode", MODE_INITIALIZATION)) return fmi2Error;
    if (!model_check(&m->d, msg, sizeof msg)) return FAIL(m, "fmi2ExitInitializationMode: %s", msg);
    model_initialize(&m->d);
    model_event(&m->d);
    model_outputs(&m->d);
    m->d.outputsValid = true;
    m->d.mode = m->type == fmi2CoSimulation ? MODE_STEP_COMPLETE : MODE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2Terminate", MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS)) return fmi2Error;
    m->d.mode = MODE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    set_start_values(&m->d, m->type);
    return fmi2OK;
}

/* ---- get and set -------------------------------------------------------------------- */

#define READ_MODES (MODE_INITIALIZATION | MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS | MODE_TERMINATED)
#define ALL_MODES (MODE_INSTANTIATED | READ_MODES)

static void refresh_outputs(ModelInstance *m)
{
    if (!m->d.outputsValid) {
        model_outputs(&m->d);
        m->d.outputsValid = true;
    }
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2GetReal", READ_MODES) || !args_ok(m, "fmi2GetReal", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] >= nReals || REAL_VARS[vr[i]].kind == VAR_UNUSED)
            return FAIL(m, "fmi2GetReal: no Real variable has value reference %u", (unsigned)vr[i]);
    refresh_outputs(m);
    for (size_t i = 0; i < nvr; i++) value[i] = m->d.r[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ModelInstance *m = c;
    char why[96];
    if (!allowed(m, "fmi2SetReal", ALL_MODES) || !args_ok(m, "fmi2SetReal", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {  /* check all first: a refused call changes nothing */
        const RealVar *v;
        if (vr[i] >= nReals || REAL_VARS[vr[i]].kind == VAR_UNUSED)
            return FAIL(m, "fmi2SetReal: no Real variable has value reference %u", (unsigned)vr[i]);
        v = &REAL_VARS[vr[i]];
        if (!settable(m, v->kind))
            return FAIL(m, "fmi2SetReal: %s (%s) cannot be set in %s", v->name,
                        v->kind == VAR_PARAMETER ? "fixed parameter" : v->kind == VAR_STATE ? "start value of a state" :
                        v->kind == VAR_INPUT ? "input" : "calculated variable",
                        mode_name(m->d.mode));
        if (!in_interval(v, value[i])) {
            describe_interval(v, why, sizeof why);
            return FAIL(m, "fmi2SetReal: %s = %g: %s", v->name, value[i], why);
        }
    }
    for (size_t i = 0; i < nvr; i++) m->d.r[vr[i]] = value[i];
    if (nvr > 0) m->d.outputsValid = false;
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2GetBoolean", READ_MODES) || !args_ok(m, "fmi2GetBoolean", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= nBooleans || BOOL_VARS[vr[i]].kind == VAR_UNUSED)
            return FAIL(m, "fmi2GetBoolean: no Boolean variable has value reference %u", (unsigned)vr[i]);
    }
    for (size_t i = 0; i < nvr; i++) value[i] = m->d.b[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2SetBoolean", ALL_MODES) || !args_ok(m, "fmi2SetBoolean", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= nBooleans || BOOL_VARS[vr[i]].kind == VAR_UNUSED)
            return FAIL(m, "fmi2SetBoolean: no Boolean variable has value reference %u", (unsigned)vr[i]);
        if (!settable(m, BOOL_VARS[vr[i]].kind))
            return FAIL(m, "fmi2SetBoolean: %s (fixed parameter) cannot be set in %s", BOOL_VARS[vr[i]].name,
                        mode_name(m->d.mode));
    }
    for (size_t i = 0; i < nvr; i++) m->d.b[vr[i]] = value[i] ? fmi2True : fmi2False;
    if (nvr > 0) m->d.outputsValid = false;
    return fmi2OK;
}

/* The models have no Integer or String variables: any value reference is an error. */
static fmi2Status no_variables(ModelInstance *m, const char *fn, const char *type,
                               const fmi2ValueReference vr[], size_t nvr, const void *value)
{
    if (!allowed(m, fn, ALL_MODES) || !args_ok(m, fn, vr, nvr, value)) return fmi2Error;
    if (nvr > 0) return FAIL(m, "%s: no %s variable has value reference %u", fn, type, (unsigned)vr[0]);
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{ return no_variables(c, "fmi2GetInteger", "Integer", vr, nvr, value); }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{ return no_variables(c, "fmi2SetInteger", "Integer", vr, nvr, value); }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{ return no_variables(c, "fmi2GetString", "String", vr, nvr, value); }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{ return no_variables(c, "fmi2SetString", "String", vr, nvr, value); }

/* ---- FMU state ---------------------------------------------------------------------- */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    ModelInstance *m = c;
    ModelData *copy;
    if (!allowed(m, "fmi2GetFMUstate", ALL_MODES)) return fmi2Error;
    if (!state) return FAIL(m, "fmi2GetFMUstate: FMUstate pointer is NULL");
    copy = *state ? *state : m->cb.allocateMemory(1, sizeof *copy);
    if (!copy) return FAIL(m, "fmi2GetFMUstate: out of memory");
    *copy = m->d;
    *state = copy;
    return fmi2OK;
}

static fmi2Status restore(ModelInstance *m, const char *fn, const ModelData *d)
{
    if (d->magic != STATE_MAGIC) return FAIL(m, "%s: not a state of this FMU", fn);
    switch (d->mode) {
    case MODE_INSTANTIATED: case MODE_INITIALIZATION: case MODE_STEP_COMPLETE:
    case MODE_EVENT: case MODE_CONTINUOUS: case MODE_TERMINATED: break;
    default: return FAIL(m, "%s: not a state of this FMU (mode %d)", fn, (int)d->mode);
    }
    if ((m->type == fmi2CoSimulation) != !(d->mode & (MODE_EVENT | MODE_CONTINUOUS)))
        return FAIL(m, "%s: the state was saved by a %s instance", fn,
                    m->type == fmi2CoSimulation ? "Model Exchange" : "Co-Simulation");
    m->d = *d;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    ModelInstance *m = c;
    if (!allowed(m, "fmi2SetFMUstate", ALL_MODES)) return fmi2Error;
    if (!state) return FAIL(m, "fmi2SetFMUstate: FMUstate is NULL");
    return restore(m, "fmi2SetFMUstate", state);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    if (!state) return FAIL(m, "fmi2FreeFMUstate: FMUstate pointer is NULL");
    if (*state) m->cb.freeMemory(*state);
    *state = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    if (!state || !size) return FAIL(m, "fmi2SerializedFMUstateSize: NULL argument");
    *size = sizeof(ModelData);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    if (!state || !bytes) return FAIL(m, "fmi2SerializeFMUstate: NULL argument");
    if (size < sizeof(ModelData)) return FAIL(m, "fmi2SerializeFMUstate: size = %zu: needs %zu bytes", size, sizeof(ModelData));
    memcpy(bytes, state, sizeof(ModelData));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    ModelInstance *m = c;
    ModelData d;
    ModelData *copy;
    if (!m) return fmi2Error;
    if (!bytes || !state) return FAIL(m, "fmi2DeSerializeFMUstate: NULL argument");
    if (size != sizeof(ModelData)) return FAIL(m, "fmi2DeSerializeFMUstate: size = %zu: expected %zu bytes", size, sizeof(ModelData));
    memcpy(&d, bytes, sizeof d);
    if (d.magic != STATE_MAGIC) return FAIL(m, "fmi2DeSerializeFMUstate: the bytes are not a state of this FMU");
    copy = *state ? *state : m->cb.allocateMemory(1, sizeof *copy);
    if (!copy) return FAIL(m, "fmi2DeSerializeFMUstate: out of memory");
    *copy = d;
    *state = copy;
    return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    if (!c) return fmi2Error;
    return FAIL((ModelInstance *)c, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)");
}

/* ---- Co-Simulation ------------------------------------------------------------------ */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    if (!c) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    return FAIL((ModelInstance *)c, "fmi2SetRealInputDerivatives: inputs are held constant (canInterpolateInputs = false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    if (!c) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    return FAIL((ModelInstance *)c, "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)");
}


fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    ModelInstance *m = c;
    char err[MSG_LEN];
    ModelData saved;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi2Error;
    if (m->type != fmi2CoSimulation) return FAIL(m, "fmi2DoStep: this instance is Model Exchange");
    if (!allowed(m, "fmi2DoStep", MODE_STEP_COMPLETE)) return fmi2Error;
    if (!(isfinite(communicationStepSize) && communicationStepSize > 0))
        return FAIL(m, "fmi2DoStep: communicationStepSize = %g: must be > 0", communicationStepSize);
    if (!isfinite(currentCommunicationPoint) || !same_instant(currentCommunicationPoint, m->d.time))
        return FAIL(m, "fmi2DoStep: currentCommunicationPoint = %.17g: the FMU is at time %.17g",
                    currentCommunicationPoint, m->d.time);
    if (m->d.stopTimeDefined && currentCommunicationPoint + communicationStepSize > m->d.stopTime * (1 + 1e-12) + 1e-12)
        return FAIL(m, "fmi2DoStep: step to %.17g passes stopTime = %g", currentCommunicationPoint + communicationStepSize,
                    m->d.stopTime);
    saved = m->d;
    m->d.time = currentCommunicationPoint;
    if (!model_do_step(&m->d, communicationStepSize, err, sizeof err)) {
        m->d = saved;
        return FAIL(m, "fmi2DoStep at t = %.17g: %s", currentCommunicationPoint, err);
    }
    m->d.time = currentCommunicationPoint + communicationStepSize;
    m->d.outputsValid = false;
    refresh_outputs(m);
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    if (!c) return fmi2Error;
    return FAIL((ModelInstance *)c, "fmi2CancelStep: steps complete synchronously (canRunAsynchronuously = false)");
}

static fmi2Status status_query(fmi2Component c, const char *fn, fmi2StatusKind s, const void *value)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    if (!value) return FAIL(m, "%s: value pointer is NULL", fn);
    return FAIL(m, "%s: status kind %d is not available (steps complete synchronously)", fn, (int)s);
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{ return status_query(c, "fmi2GetStatus", s, value); }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{ return status_query(c, "fmi2GetIntegerStatus", s, value); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{ return status_query(c, "fmi2GetBooleanStatus", s, value); }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{ return status_query(c, "fmi2GetStringStatus", s, value); }

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    ModelInstance *m = c;
    if (!m) return fmi2Error;
    if (!value) return FAIL(m, "fmi2GetRealStatus: value pointer is NULL");
    if (s != fmi2LastSuccessfulTime) return status_query(c, "fmi2GetRealStatus", s, value);
    *value = m->d.time;
    return fmi2OK;
}

/* ---- Model Exchange ----------------------------------------------------------------- */

static bool is_me(ModelInstance *m, const char *fn)
{
    if (!m) return false;
    if (m->type == fmi2ModelExchange) return true;
    logf_(m, fmi2Error, "logStatusError", "%s: this instance is Co-Simulation", fn);
    return false;
}

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2EnterEventMode") || !allowed(m, "fmi2EnterEventMode", MODE_EVENT | MODE_CONTINUOUS)) return fmi2Error;
    m->d.mode = MODE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2NewDiscreteStates") || !allowed(m, "fmi2NewDiscreteStates", MODE_EVENT)) return fmi2Error;
    if (!info) return FAIL(m, "fmi2NewDiscreteStates: eventInfo is NULL");
    model_event(&m->d);
    m->d.outputsValid = false;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = isfinite(m->d.nextEventTime) ? fmi2True : fmi2False;
    info->nextEventTime = isfinite(m->d.nextEventTime) ? m->d.nextEventTime : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2EnterContinuousTimeMode") || !allowed(m, "fmi2EnterContinuousTimeMode", MODE_EVENT)) return fmi2Error;
    m->d.mode = MODE_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    ModelInstance *m = c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!is_me(m, "fmi2CompletedIntegratorStep") || !allowed(m, "fmi2CompletedIntegratorStep", MODE_CONTINUOUS)) return fmi2Error;
    if (!enterEventMode || !terminateSimulation) return FAIL(m, "fmi2CompletedIntegratorStep: NULL argument");
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2SetTime") || !allowed(m, "fmi2SetTime", MODE_EVENT | MODE_CONTINUOUS)) return fmi2Error;
    if (!isfinite(time)) return FAIL(m, "fmi2SetTime: time = %g: must be finite", time);
    m->d.time = time;
    m->d.outputsValid = false;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2SetContinuousStates") || !allowed(m, "fmi2SetContinuousStates", MODE_CONTINUOUS)) return fmi2Error;
    if (nx != N_STATES) return FAIL(m, "fmi2SetContinuousStates: nx = %zu: the model has %d states", nx, N_STATES);
    if (nx > 0 && !x) return FAIL(m, "fmi2SetContinuousStates: x is NULL");
    for (size_t i = 0; i < nx; i++)
        if (!isfinite(x[i])) return FAIL(m, "fmi2SetContinuousStates: %s = %g: must be finite", REAL_VARS[STATE_VRS[i]].name, x[i]);
    for (size_t i = 0; i < nx; i++) m->d.r[STATE_VRS[i]] = x[i];
    m->d.outputsValid = false;
    return fmi2OK;
}

static void current_states(const ModelData *d, double *x)
{
    for (int i = 0; i < N_STATES; i++) x[i] = d->r[STATE_VRS[i]];
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    ModelInstance *m = c;
    double x[DIM(N_STATES)];
    if (!is_me(m, "fmi2GetDerivatives") || !allowed(m, "fmi2GetDerivatives", READ_MODES)) return fmi2Error;
    if (nx != N_STATES) return FAIL(m, "fmi2GetDerivatives: nx = %zu: the model has %d states", nx, N_STATES);
    if (nx == 0) return fmi2OK;
    if (!derivatives) return FAIL(m, "fmi2GetDerivatives: derivatives is NULL");
    current_states(&m->d, x);
    model_derivatives(&m->d, m->d.time, x, derivatives);
    for (size_t i = 0; i < nx; i++)
        if (!isfinite(derivatives[i]))
            return FAIL(m, "fmi2GetDerivatives: %s = %g at t = %g", REAL_VARS[DERIVATIVE_VRS[i]].name, derivatives[i], m->d.time);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    ModelInstance *m = c;
    (void)eventIndicators;
    if (!is_me(m, "fmi2GetEventIndicators") || !allowed(m, "fmi2GetEventIndicators", READ_MODES)) return fmi2Error;
    if (ni != N_EVENT_INDICATORS) return FAIL(m, "fmi2GetEventIndicators: ni = %zu: the model has %d", ni, N_EVENT_INDICATORS);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2GetContinuousStates") || !allowed(m, "fmi2GetContinuousStates", READ_MODES)) return fmi2Error;
    if (nx != N_STATES) return FAIL(m, "fmi2GetContinuousStates: nx = %zu: the model has %d states", nx, N_STATES);
    if (nx > 0 && !x) return FAIL(m, "fmi2GetContinuousStates: x is NULL");
    current_states(&m->d, x);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    ModelInstance *m = c;
    if (!is_me(m, "fmi2GetNominalsOfContinuousStates") || !allowed(m, "fmi2GetNominalsOfContinuousStates", ALL_MODES)) return fmi2Error;
    if (nx != N_STATES) return FAIL(m, "fmi2GetNominalsOfContinuousStates: nx = %zu: the model has %d states", nx, N_STATES);
    if (nx > 0 && !x_nominal) return FAIL(m, "fmi2GetNominalsOfContinuousStates: x_nominal is NULL");
    for (size_t i = 0; i < nx; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}
