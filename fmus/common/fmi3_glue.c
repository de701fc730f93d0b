/* FMI 3.0 glue over the same model.c and instance.c as the FMI 2.0 glue: Co-Simulation (step
 * mode only) and Model Exchange. The variables are the FMI 2.0 twin's scalars with the same
 * names; Float64 value references are the FMI 2.0 Real ones, Booleans are VR3_BOOLEAN_BASE +
 * their FMI 2.0 value reference, and VR3_TIME is the independent variable time (config.h).
 * Clocks, Co-Simulation event mode, intermediate update, configuration mode, scheduled
 * execution and derivatives are not provided: those calls return fmi3Error with a message. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "model.h"

typedef struct {
    ModelData d;
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback log;
    bool loggingOn;
} Instance3;

/* ---- logging and checks -------------------------------------------------------------- */

static void log3(Instance3 *m, fmi3Status status, const char *fmt, ...)
{
    char msg[MSG_LEN];
    va_list ap;
    if (!m || !m->log) return;
    if (status == fmi3OK && !m->loggingOn) return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    m->log(m->environment, status, "logStatusError", msg);
}

#define FAIL3(m, ...) (log3((m), fmi3Error, __VA_ARGS__), fmi3Error)

static fmi3Status result3(Instance3 *m, bool ok, const char *msg)
{
    if (ok) return fmi3OK;
    log3(m, fmi3Error, "%s", msg);
    return fmi3Error;
}

static bool allowed3(Instance3 *m, const char *fn, int modes)
{
    char msg[MSG_LEN];
    if (!m) return false;
    if (in_mode(&m->d, fn, modes, msg, sizeof msg)) return true;
    log3(m, fmi3Error, "%s", msg);
    return false;
}

/* Scalars only: one value per value reference. */
static bool arrays_ok(Instance3 *m, const char *fn, const void *vr, size_t nvr, const void *values, size_t nValues)
{
    if (nvr > 0 && (!vr || !values)) {
        log3(m, fmi3Error, "%s: NULL array with nValueReferences = %zu", fn, nvr);
        return false;
    }
    if (nValues != nvr) {
        log3(m, fmi3Error, "%s: nValues = %zu for %zu value references: every variable is a scalar", fn, nValues, nvr);
        return false;
    }
    return true;
}

/* ---- creation ----------------------------------------------------------------------- */

static Instance3 *instantiate(const char *fn, fmi3String instanceName, fmi3String token, bool coSimulation,
                              fmi3Boolean loggingOn, fmi3InstanceEnvironment environment,
                              fmi3LogMessageCallback logMessage)
{
    Instance3 *m;
    if (!instanceName || !*instanceName) {
        if (logMessage) logMessage(environment, fmi3Error, "logStatusError", "instanceName must be a non-empty string");
        return NULL;
    }
    if (!token || strcmp(token, MODEL_GUID) != 0) {
        if (logMessage) {
            char msg[MSG_LEN];
            snprintf(msg, sizeof msg, "%s: instantiationToken %s does not match this FMU's %s", fn,
                     token ? token : "(null)", MODEL_GUID);
            logMessage(environment, fmi3Error, "logStatusError", msg);
        }
        return NULL;
    }
    m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->environment = environment;
    m->log = logMessage;
    m->loggingOn = loggingOn;
    set_start_values(&m->d, coSimulation);
    return m;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage)
{
    (void)resourcePath; (void)visible;
    return instantiate("fmi3InstantiateModelExchange", instanceName, instantiationToken, false, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate)
{
    (void)resourcePath; (void)visible; (void)earlyReturnAllowed; (void)requiredIntermediateVariables;
    (void)nRequiredIntermediateVariables; (void)intermediateUpdate;
    if (eventModeUsed) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                                   "fmi3InstantiateCoSimulation: eventModeUsed: this FMU has no event mode (hasEventMode = false)");
        return NULL;
    }
    return instantiate("fmi3InstantiateCoSimulation", instanceName, instantiationToken, true, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn;
    (void)clockUpdate; (void)lockPreemption; (void)unlockPreemption;
    if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                               "fmi3InstantiateScheduledExecution: not provided (no ScheduledExecution interface)");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (nCategories > 0 && !categories) return FAIL3(m, "fmi3SetDebugLogging: NULL categories with nCategories = %zu", nCategories);
    m->loggingOn = loggingOn;
    return fmi3OK;
}

/* ---- initialization, modes ---------------------------------------------------------- */

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!allowed3(m, "fmi3EnterInitializationMode", MODE_INSTANTIATED)) return fmi3Error;
    if (!setup_experiment(&m->d, "fmi3EnterInitializationMode", toleranceDefined, tolerance, startTime,
                          stopTimeDefined, stopTime, msg, sizeof msg))
        return FAIL3(m, "%s", msg);
    m->d.mode = MODE_INITIALIZATION;
    m->d.outputsValid = false;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!m) return fmi3Error;
    return result3(m, exit_initialization(&m->d, "fmi3ExitInitializationMode",
                                          m->d.coSimulation ? MODE_STEP_COMPLETE : MODE_EVENT, msg, sizeof msg), msg);
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!m) return fmi3Error;
    if (!is_me(&m->d, "fmi3EnterEventMode", msg, sizeof msg)) return FAIL3(m, "%s (hasEventMode = false)", msg);
    if (!allowed3(m, "fmi3EnterEventMode", MODE_EVENT | MODE_CONTINUOUS)) return fmi3Error;
    m->d.mode = MODE_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance)
{
    Instance3 *m = instance;
    if (!allowed3(m, "fmi3Terminate", MODE_STEP_COMPLETE | MODE_EVENT | MODE_CONTINUOUS)) return fmi3Error;
    m->d.mode = MODE_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    set_start_values(&m->d, m->d.coSimulation);
    return fmi3OK;
}

/* ---- get and set -------------------------------------------------------------------- */

static bool contains_vr(const fmi3ValueReference vr[], size_t nvr, fmi3ValueReference wanted)
{
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] == wanted) return true;
    return false;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!allowed3(m, "fmi3GetFloat64", READ_MODES) || !arrays_ok(m, "fmi3GetFloat64", vr, nvr, values, nValues))
        return fmi3Error;
    if (!contains_vr(vr, nvr, VR3_TIME))
        return result3(m, get_reals(&m->d, "fmi3GetFloat64", vr, nvr, values, msg, sizeof msg), msg);
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] != VR3_TIME && !real_vrs_ok("fmi3GetFloat64", &vr[i], 1, msg, sizeof msg)) return FAIL3(m, "%s", msg);
    refresh_outputs(&m->d);
    for (size_t i = 0; i < nvr; i++) values[i] = vr[i] == VR3_TIME ? m->d.time : m->d.r[vr[i]];
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!allowed3(m, "fmi3SetFloat64", ALL_MODES) || !arrays_ok(m, "fmi3SetFloat64", vr, nvr, values, nValues))
        return fmi3Error;
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] == VR3_TIME) return FAIL3(m, "fmi3SetFloat64: time (independent variable) cannot be set");
    return result3(m, set_reals(&m->d, "fmi3SetFloat64", vr, nvr, values, msg, sizeof msg), msg);
}

/* FMI 3.0 Boolean value reference -> index into d->b (out of range: a value no model has). */
static unsigned bool_index(fmi3ValueReference vr)
{
    return vr >= VR3_BOOLEAN_BASE ? vr - VR3_BOOLEAN_BASE : (unsigned)-1;
}

static bool bools3_ok(Instance3 *m, const char *fn, const fmi3ValueReference vr[], size_t nvr, bool forSet)
{
    char msg[MSG_LEN];
    for (size_t i = 0; i < nvr; i++) {
        const unsigned b = bool_index(vr[i]);
        if (b >= nBooleans || BOOL_VARS[b].kind == VAR_UNUSED) {
            log3(m, fmi3Error, "%s: no Boolean variable has value reference %u", fn, (unsigned)vr[i]);
            return false;
        }
        if (!bool_vrs_ok(&m->d, fn, &b, 1, forSet, msg, sizeof msg)) {
            log3(m, fmi3Error, "%s", msg);
            return false;
        }
    }
    return true;
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Boolean values[], size_t nValues)
{
    Instance3 *m = instance;
    if (!allowed3(m, "fmi3GetBoolean", READ_MODES) || !arrays_ok(m, "fmi3GetBoolean", vr, nvr, values, nValues) ||
        !bools3_ok(m, "fmi3GetBoolean", vr, nvr, false))
        return fmi3Error;
    for (size_t i = 0; i < nvr; i++) values[i] = m->d.b[bool_index(vr[i])] != 0;
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues)
{
    Instance3 *m = instance;
    if (!allowed3(m, "fmi3SetBoolean", ALL_MODES) || !arrays_ok(m, "fmi3SetBoolean", vr, nvr, values, nValues) ||
        !bools3_ok(m, "fmi3SetBoolean", vr, nvr, true))
        return fmi3Error;
    for (size_t i = 0; i < nvr; i++) m->d.b[bool_index(vr[i])] = values[i] ? 1 : 0;
    if (nvr > 0) m->d.outputsValid = false;
    return fmi3OK;
}

/* The models have no variables of the other types: any value reference is an error. */
static fmi3Status no_variables3(fmi3Instance instance, const char *fn, const char *type,
                                const fmi3ValueReference vr[], size_t nvr)
{
    Instance3 *m = instance;
    if (!allowed3(m, fn, ALL_MODES)) return fmi3Error;
    if (nvr > 0) return FAIL3(m, "%s: no %s variable has value reference %u", fn, type, vr ? (unsigned)vr[0] : 0u);
    return fmi3OK;
}

#define NO_VARIABLES(Type, CType)                                                                   \
    fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,      \
                             CType values[], size_t nValues)                                        \
    {                                                                                               \
        (void)values; (void)nValues;                                                                \
        return no_variables3(instance, "fmi3Get" #Type, #Type, vr, nvr);                            \
    }                                                                                               \
    fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,      \
                             const CType values[], size_t nValues)                                  \
    {                                                                                               \
        (void)values; (void)nValues;                                                                \
        return no_variables3(instance, "fmi3Set" #Type, #Type, vr, nvr);                            \
    }

NO_VARIABLES(Float32, fmi3Float32)
NO_VARIABLES(Int8, fmi3Int8)
NO_VARIABLES(UInt8, fmi3UInt8)
NO_VARIABLES(Int16, fmi3Int16)
NO_VARIABLES(UInt16, fmi3UInt16)
NO_VARIABLES(Int32, fmi3Int32)
NO_VARIABLES(UInt32, fmi3UInt32)
NO_VARIABLES(Int64, fmi3Int64)
NO_VARIABLES(UInt64, fmi3UInt64)
NO_VARIABLES(String, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues)
{
    (void)valueSizes; (void)values; (void)nValues;
    return no_variables3(instance, "fmi3GetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues)
{
    (void)valueSizes; (void)values; (void)nValues;
    return no_variables3(instance, "fmi3SetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
{
    (void)values;
    return no_variables3(instance, "fmi3GetClock", "Clock", vr, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
{
    (void)values;
    return no_variables3(instance, "fmi3SetClock", "Clock", vr, nvr);
}

/* ---- not provided ------------------------------------------------------------------- */

static fmi3Status not_provided(fmi3Instance instance, const char *fn, const char *why)
{
    if (!instance) return fmi3Error;
    return FAIL3((Instance3 *)instance, "%s: not provided (%s)", fn, why);
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{
    (void)valueReference; (void)nDependencies;
    return not_provided(instance, "fmi3GetNumberOfVariableDependencies", "the dependencies are in ModelStructure");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies)
{
    (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents;
    (void)dependencyKinds; (void)nDependencies;
    return not_provided(instance, "fmi3GetVariableDependencies", "the dependencies are in ModelStructure");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed;
    (void)sensitivity; (void)nSensitivity;
    return not_provided(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives = false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed;
    (void)sensitivity; (void)nSensitivity;
    return not_provided(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives = false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance)
{ return not_provided(instance, "fmi3EnterConfigurationMode", "no structural parameters"); }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance)
{ return not_provided(instance, "fmi3ExitConfigurationMode", "no structural parameters"); }

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)nvr; (void)intervals; (void)qualifiers; return not_provided(instance, "fmi3GetIntervalDecimal", "no clocks"); }
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)nvr; (void)counters; (void)resolutions; (void)qualifiers; return not_provided(instance, "fmi3GetIntervalFraction", "no clocks"); }
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[])
{ (void)vr; (void)nvr; (void)shifts; return not_provided(instance, "fmi3GetShiftDecimal", "no clocks"); }
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{ (void)vr; (void)nvr; (void)counters; (void)resolutions; return not_provided(instance, "fmi3GetShiftFraction", "no clocks"); }
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 intervals[])
{ (void)vr; (void)nvr; (void)intervals; return not_provided(instance, "fmi3SetIntervalDecimal", "no clocks"); }
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)nvr; (void)counters; (void)resolutions; return not_provided(instance, "fmi3SetIntervalFraction", "no clocks"); }
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 shifts[])
{ (void)vr; (void)nvr; (void)shifts; return not_provided(instance, "fmi3SetShiftDecimal", "no clocks"); }
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)nvr; (void)counters; (void)resolutions; return not_provided(instance, "fmi3SetShiftFraction", "no clocks"); }
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance)
{ return not_provided(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates = false"); }
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference, fmi3Float64 activationTime)
{ (void)clockReference; (void)activationTime; return not_provided(instance, "fmi3ActivateModelPartition", "no ScheduledExecution interface"); }
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr; (void)orders; (void)values; (void)nValues;
    if (instance && nvr == 0) return fmi3OK;
    return not_provided(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder = 0");
}

/* ---- FMU state ---------------------------------------------------------------------- */

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    Instance3 *m = instance;
    ModelData *copy;
    if (!allowed3(m, "fmi3GetFMUState", ALL_MODES)) return fmi3Error;
    if (!state) return FAIL3(m, "fmi3GetFMUState: FMUState pointer is NULL");
    copy = *state ? *state : malloc(sizeof *copy);
    if (!copy) return FAIL3(m, "fmi3GetFMUState: out of memory");
    *copy = m->d;
    *state = copy;
    return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!allowed3(m, "fmi3SetFMUState", ALL_MODES)) return fmi3Error;
    if (!state) return FAIL3(m, "fmi3SetFMUState: FMUState is NULL");
    if (!restorable(&m->d, state, "fmi3SetFMUState", msg, sizeof msg)) return FAIL3(m, "%s", msg);
    m->d = *(const ModelData *)state;
    return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (!state) return FAIL3(m, "fmi3FreeFMUState: FMUState pointer is NULL");
    free(*state);
    *state = NULL;
    return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t *size)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (!state || !size) return FAIL3(m, "fmi3SerializedFMUStateSize: NULL argument");
    *size = sizeof(ModelData);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte bytes[], size_t size)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (!state || !bytes) return FAIL3(m, "fmi3SerializeFMUState: NULL argument");
    if (size < sizeof(ModelData)) return FAIL3(m, "fmi3SerializeFMUState: size = %zu: needs %zu bytes", size, sizeof(ModelData));
    memcpy(bytes, state, sizeof(ModelData));
    return fmi3OK;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte bytes[], size_t size, fmi3FMUState *state)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    ModelData d;
    ModelData *copy;
    if (!m) return fmi3Error;
    if (!bytes || !state) return FAIL3(m, "fmi3DeserializeFMUState: NULL argument");
    if (!deserialize(bytes, size, "fmi3DeserializeFMUState", &d, msg, sizeof msg)) return FAIL3(m, "%s", msg);
    copy = *state ? *state : malloc(sizeof *copy);
    if (!copy) return FAIL3(m, "fmi3DeserializeFMUState: out of memory");
    *copy = d;
    *state = copy;
    return fmi3OK;
}

/* ---- Co-Simulation ------------------------------------------------------------------ */

fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{
    return not_provided(instance, "fmi3EnterStepMode", "no event mode: the instance is in step mode from initialization on");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean *eventHandlingNeeded,
                      fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    bool ok;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi3Error;
    if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime)
        return FAIL3(m, "fmi3DoStep: NULL argument");
    ok = do_step(&m->d, "fmi3DoStep", currentCommunicationPoint, communicationStepSize, msg, sizeof msg);
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = m->d.time;
    return result3(m, ok, msg);
}

/* ---- Model Exchange ----------------------------------------------------------------- */

static bool me_allowed3(Instance3 *m, const char *fn, int modes)
{
    char msg[MSG_LEN];
    if (!m) return false;
    if (!is_me(&m->d, fn, msg, sizeof msg)) {
        log3(m, fmi3Error, "%s", msg);
        return false;
    }
    return allowed3(m, fn, modes);
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime)
{
    Instance3 *m = instance;
    if (!me_allowed3(m, "fmi3UpdateDiscreteStates", MODE_EVENT)) return fmi3Error;
    if (!discreteStatesNeedUpdate || !terminateSimulation || !nominalsOfContinuousStatesChanged ||
        !valuesOfContinuousStatesChanged || !nextEventTimeDefined || !nextEventTime)
        return FAIL3(m, "fmi3UpdateDiscreteStates: NULL argument");
    model_event(&m->d);
    m->d.outputsValid = false;
    *discreteStatesNeedUpdate = fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = is_finite(m->d.nextEventTime);
    *nextEventTime = is_finite(m->d.nextEventTime) ? m->d.nextEventTime : 0.0;
    return fmi3OK;
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance)
{
    Instance3 *m = instance;
    if (!me_allowed3(m, "fmi3EnterContinuousTimeMode", MODE_EVENT)) return fmi3Error;
    m->d.mode = MODE_CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
{
    Instance3 *m = instance;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!me_allowed3(m, "fmi3CompletedIntegratorStep", MODE_CONTINUOUS)) return fmi3Error;
    if (!enterEventMode || !terminateSimulation) return FAIL3(m, "fmi3CompletedIntegratorStep: NULL argument");
    *enterEventMode = fmi3False;
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!me_allowed3(m, "fmi3SetTime", MODE_EVENT | MODE_CONTINUOUS)) return fmi3Error;
    return result3(m, set_time(&m->d, "fmi3SetTime", time, msg, sizeof msg), msg);
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t nx)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!me_allowed3(m, "fmi3SetContinuousStates", MODE_CONTINUOUS)) return fmi3Error;
    return result3(m, set_states(&m->d, "fmi3SetContinuousStates", x, nx, msg, sizeof msg), msg);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[], size_t nx)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!me_allowed3(m, "fmi3GetContinuousStateDerivatives", READ_MODES)) return fmi3Error;
    return result3(m, get_derivatives(&m->d, "fmi3GetContinuousStateDerivatives", derivatives, nx, msg, sizeof msg), msg);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t ni)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    (void)eventIndicators;
    if (!me_allowed3(m, "fmi3GetEventIndicators", READ_MODES)) return fmi3Error;
    return result3(m, count_ok("fmi3GetEventIndicators", "nEventIndicators", ni, N_EVENT_INDICATORS, msg, sizeof msg), msg);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t nx)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!me_allowed3(m, "fmi3GetContinuousStates", READ_MODES)) return fmi3Error;
    return result3(m, get_states(&m->d, "fmi3GetContinuousStates", x, nx, msg, sizeof msg), msg);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nx)
{
    Instance3 *m = instance;
    char msg[MSG_LEN];
    if (!me_allowed3(m, "fmi3GetNominalsOfContinuousStates", ALL_MODES)) return fmi3Error;
    return result3(m, get_nominals("fmi3GetNominalsOfContinuousStates", nominals, nx, msg, sizeof msg), msg);
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *n)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (!n) return FAIL3(m, "fmi3GetNumberOfEventIndicators: NULL argument");
    *n = N_EVENT_INDICATORS;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *n)
{
    Instance3 *m = instance;
    if (!m) return fmi3Error;
    if (!n) return FAIL3(m, "fmi3GetNumberOfContinuousStates: NULL argument");
    *n = N_STATES;
    return fmi3OK;
}
