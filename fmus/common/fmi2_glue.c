/* FMI 2.0 glue shared by every model: the state machine, argument checks, logging, FMU state
 * handling, Co-Simulation stepping and Model Exchange calls, in FMI 2.0's types over the
 * version-independent checks of instance.c. The physics is in model.c, the variable table in
 * the generated variables.c, the Co-Simulation integrator in dop853.c.
 *
 * Errors: a call in the wrong mode, an unknown value reference, a value outside a variable's
 * valid interval, a NaN or an infinity returns fmi2Error and logs one message naming the
 * function, the variable and the value. Such an error rejects the call only: the instance keeps
 * its previous values and mode, so a master may report the error and carry on or free it. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model.h"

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

/* The result of a check of instance.c: fmi2OK, or the refusal logged as fmi2Error. */
static fmi2Status result(ModelInstance *m, bool ok, const char *msg)
{
    return ok ? fmi2OK : FAIL(m, "%s", msg);
}

/* Returns true when the instance may take this call now; logs the refusal otherwise. */
static bool allowed(ModelInstance *m, const char *fn, int modes)
{
    char msg[MSG_LEN];
    if (!m) return false;
    if (in_mode(&m->d, fn, modes, msg, sizeof msg)) return true;
    logf_(m, fmi2Error, "logStatusError", "%s", msg);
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

/* ---- creation ----------------------------------------------------------------------- */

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
    set_start_values(&m->d, fmuType == fmi2CoSimulation);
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
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2SetupExperiment", MODE_INSTANTIATED)) return fmi2Error;
    return result(m, setup_experiment(&m->d, "fmi2SetupExperiment", toleranceDefined, tolerance, startTime,
                                      stopTimeDefined, stopTime, msg, sizeof msg), msg);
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
    if (!m) return fmi2Error;
    return result(m, exit_initialization(&m->d, "fmi2ExitInitializationMode",
                                         m->type == fmi2CoSimulation ? MODE_STEP_COMPLETE : MODE_EVENT,
                                         msg, sizeof msg), msg);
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
    set_start_values(&m->d, m->type == fmi2CoSimulation);
    return fmi2OK;
}

/* ---- get and set -------------------------------------------------------------------- */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2GetReal", READ_MODES) || !args_ok(m, "fmi2GetReal", vr, nvr, value)) return fmi2Error;
    return result(m, get_reals(&m->d, "fmi2GetReal", vr, nvr, value, msg, sizeof msg), msg);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2SetReal", ALL_MODES) || !args_ok(m, "fmi2SetReal", vr, nvr, value)) return fmi2Error;
    return result(m, set_reals(&m->d, "fmi2SetReal", vr, nvr, value, msg, sizeof msg), msg);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2GetBoolean", READ_MODES) || !args_ok(m, "fmi2GetBoolean", vr, nvr, value)) return fmi2Error;
    if (!bool_vrs_ok(&m->d, "fmi2GetBoolean", vr, nvr, false, msg, sizeof msg)) return FAIL(m, "%s", msg);
    for (size_t i = 0; i < nvr; i++) value[i] = m->d.b[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!allowed(m, "fmi2SetBoolean", ALL_MODES) || !args_ok(m, "fmi2SetBoolean", vr, nvr, value)) return fmi2Error;
    if (!bool_vrs_ok(&m->d, "fmi2SetBoolean", vr, nvr, true, msg, sizeof msg)) return FAIL(m, "%s", msg);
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
    char msg[MSG_LEN];
    if (!restorable(&m->d, d, fn, msg, sizeof msg)) return FAIL(m, "%s", msg);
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
    char msg[MSG_LEN];
    ModelData d;
    ModelData *copy;
    if (!m) return fmi2Error;
    if (!bytes || !state) return FAIL(m, "fmi2DeSerializeFMUstate: NULL argument");
    if (!deserialize((const unsigned char *)bytes, size, "fmi2DeSerializeFMUstate", &d, msg, sizeof msg))
        return FAIL(m, "%s", msg);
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
    char msg[MSG_LEN];
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi2Error;
    return result(m, do_step(&m->d, "fmi2DoStep", currentCommunicationPoint, communicationStepSize,
                             msg, sizeof msg), msg);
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

/* A Model Exchange call in one of `modes`: false (logged) otherwise. */
static bool me_allowed(ModelInstance *m, const char *fn, int modes)
{
    char msg[MSG_LEN];
    if (!m) return false;
    if (!is_me(&m->d, fn, msg, sizeof msg)) {
        logf_(m, fmi2Error, "logStatusError", "%s", msg);
        return false;
    }
    return allowed(m, fn, modes);
}

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    ModelInstance *m = c;
    if (!me_allowed(m, "fmi2EnterEventMode", MODE_EVENT | MODE_CONTINUOUS)) return fmi2Error;
    m->d.mode = MODE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    ModelInstance *m = c;
    if (!me_allowed(m, "fmi2NewDiscreteStates", MODE_EVENT)) return fmi2Error;
    if (!info) return FAIL(m, "fmi2NewDiscreteStates: eventInfo is NULL");
    model_event(&m->d);
    m->d.outputsValid = false;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = is_finite(m->d.nextEventTime) ? fmi2True : fmi2False;
    info->nextEventTime = is_finite(m->d.nextEventTime) ? m->d.nextEventTime : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    ModelInstance *m = c;
    if (!me_allowed(m, "fmi2EnterContinuousTimeMode", MODE_EVENT)) return fmi2Error;
    m->d.mode = MODE_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    ModelInstance *m = c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!me_allowed(m, "fmi2CompletedIntegratorStep", MODE_CONTINUOUS)) return fmi2Error;
    if (!enterEventMode || !terminateSimulation) return FAIL(m, "fmi2CompletedIntegratorStep: NULL argument");
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!me_allowed(m, "fmi2SetTime", MODE_EVENT | MODE_CONTINUOUS)) return fmi2Error;
    return result(m, set_time(&m->d, "fmi2SetTime", time, msg, sizeof msg), msg);
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!me_allowed(m, "fmi2SetContinuousStates", MODE_CONTINUOUS)) return fmi2Error;
    return result(m, set_states(&m->d, "fmi2SetContinuousStates", x, nx, msg, sizeof msg), msg);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!me_allowed(m, "fmi2GetDerivatives", READ_MODES)) return fmi2Error;
    return result(m, get_derivatives(&m->d, "fmi2GetDerivatives", derivatives, nx, msg, sizeof msg), msg);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    (void)eventIndicators;
    if (!me_allowed(m, "fmi2GetEventIndicators", READ_MODES)) return fmi2Error;
    return result(m, count_ok("fmi2GetEventIndicators", "ni", ni, N_EVENT_INDICATORS, msg, sizeof msg), msg);
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!me_allowed(m, "fmi2GetContinuousStates", READ_MODES)) return fmi2Error;
    return result(m, get_states(&m->d, "fmi2GetContinuousStates", x, nx, msg, sizeof msg), msg);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    ModelInstance *m = c;
    char msg[MSG_LEN];
    if (!me_allowed(m, "fmi2GetNominalsOfContinuousStates", ALL_MODES)) return fmi2Error;
    return result(m, get_nominals("fmi2GetNominalsOfContinuousStates", x_nominal, nx, msg, sizeof msg), msg);
}
