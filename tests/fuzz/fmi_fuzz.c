/* Randomized FMI 2.0 call sequences against one model, for the address and undefined-behaviour
 * sanitizers.
 *
 * Built by `make asan` with one model's FMU, fmus/common/fmu2.c, into
 * fmus/build/asan/fuzz_<Model>. Usage:
 *
 *     fuzz_<Model> SEED ITERATIONS [-v]
 *
 * Each iteration performs one randomly chosen action on one of two instance slots: instantiate
 * (Co-Simulation or Model Exchange, sometimes with a wrong GUID or NULL arguments), set and get
 * of random value references (out-of-range ones included) with random values (NaN, +-inf, huge,
 * denormal, plausible), initialization calls in random order, doStep with random times and
 * sizes, get/set/free/serialize/deserialize of FMU states (also truncated and foreign bytes),
 * the Model Exchange functions, status queries, reset, terminate, free, and calls with NULL
 * pointers where an error return is the FMU's only correct answer. Return codes are not judged
 * except for two contract checks: every status is one of fmi2OK..fmi2Pending, and fmi2Instantiate
 * refuses a wrong GUID. The program exits 0 unless a sanitizer trips (non-zero exit, report on
 * stderr) or a contract check fails (exit 3, "contract:" on stderr). -v prints the FMU's log.
 */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "config.h"

#define N_SLOTS 2
#define N_STATE_SLOTS 4
#define MAX_NVR 12

/* -- random numbers: splitmix64 ------------------------------------------------------------ */

static uint64_t rng_state;

static uint64_t rnd(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static unsigned below(unsigned n) { return n ? (unsigned)(rnd() % n) : 0u; }

static double uniform(double lo, double hi) { return lo + (hi - lo) * ((double)(rnd() >> 11) / 9007199254740992.0); }

static int chance(unsigned percent) { return below(100) < percent; }

/* A Real value: mostly plausible (so the models actually integrate), sometimes hostile. */
static double pick_real(void)
{
    uint64_t bits;
    double v;
    switch (below(20)) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return 1e308;
    case 4: return -1e308;
    case 5: return 5e-324;
    case 6: return 0.0;
    case 7: return -0.0;
    case 8: return uniform(-100.0, 0.0);
    case 9: return uniform(0.0, 1.0);
    case 10:
        bits = rnd();
        memcpy(&v, &bits, sizeof v);
        return v;
    case 11: return 1.0;
    default: return uniform(0.1, 10.0);
    }
}

/* A value reference: mostly declared range, sometimes just beyond it or huge. */
static fmi2ValueReference pick_vr(unsigned n_valid)
{
    switch (below(10)) {
    case 0: return (fmi2ValueReference)(n_valid + below(4));
    case 1: return (fmi2ValueReference)0xFFFFFFFFu - below(3);
    default: return (fmi2ValueReference)below(n_valid ? n_valid : 1);
    }
}

static double pick_step(void)
{
    switch (below(12)) {
    case 0: return 0.0;
    case 1: return -1e-3;
    case 2: return NAN;
    case 3: return INFINITY;
    case 4: return 5e-324;
    case 5: return 1e-9;
    case 6: return 0.1;
    case 7: return 1.0;
    default: return 1e-3;
    }
}

/* -- callbacks ----------------------------------------------------------------------------- */

static int verbose;

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    char text[4096];
    va_list ap;
    (void)env;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message ? message : "(null)", ap);
    va_end(ap);
    if (verbose)
        fprintf(stderr, "[%d] %s %s: %s\n", (int)status, instanceName ? instanceName : "(null)",
                category ? category : "(null)", text);
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

static void release(void *p) { free(p); }

static const fmi2CallbackFunctions CALLBACKS = {logger, allocate, release, NULL, NULL};

/* -- bookkeeping --------------------------------------------------------------------------- */

typedef struct {
    fmi2Component c;
    fmi2Type type;
    double time;                          /* the fuzzer's guess of the FMU's time */
    fmi2FMUstate states[N_STATE_SLOTS];
    double stateTime[N_STATE_SLOTS];
    fmi2Byte *blob;                       /* last serialized state */
    size_t blobSize;
} Slot;

static Slot slots[N_SLOTS];
static unsigned long calls, contract_failures;

/* Successful calls of the functions that show how deep the sequences reach. */
static const char *const WATCHED[] = {"fmi2ExitInitializationMode", "fmi2DoStep",
                                      "fmi2GetDerivatives", "fmi2SetFMUstate",
                                      "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"};
#define N_WATCHED (sizeof WATCHED / sizeof WATCHED[0])
static unsigned long ok_counts[N_WATCHED];

static fmi2Status check(fmi2Status s, const char *fn)
{
    calls++;
    if (s == fmi2OK)
        for (size_t i = 0; i < N_WATCHED; i++)
            if (strcmp(fn, WATCHED[i]) == 0) ok_counts[i]++;
    if ((int)s < (int)fmi2OK || (int)s > (int)fmi2Pending) {
        fprintf(stderr, "contract: %s returned %d, not an fmi2Status\n", fn, (int)s);
        contract_failures++;
    }
    return s;
}

static void free_states(Slot *s)
{
    for (int i = 0; i < N_STATE_SLOTS; i++)
        if (s->states[i]) {
            check(fmi2FreeFMUstate(s->c, &s->states[i]), "fmi2FreeFMUstate");
            s->states[i] = NULL;
        }
}

static void free_slot(Slot *s)
{
    if (!s->c) return;
    free_states(s);
    fmi2FreeInstance(s->c);
    calls++;
    s->c = NULL;
}

/* -- actions ------------------------------------------------------------------------------- */

static void act_instantiate(Slot *s)
{
    const fmi2Type type = chance(50) ? fmi2CoSimulation : fmi2ModelExchange;
    fmi2Component c;
    if (s->c) free_slot(s);
    switch (below(10)) {
    case 0:  /* wrong GUID: must be refused */
        c = fmi2Instantiate("fuzz", type, "{00000000-0000-0000-0000-000000000000}", NULL,
                            &CALLBACKS, fmi2False, fmi2False);
        calls++;
        if (c) {
            fprintf(stderr, "contract: fmi2Instantiate accepted a wrong GUID\n");
            contract_failures++;
            fmi2FreeInstance(c);
        }
        return;
    case 1:  /* NULL GUID, NULL instance name, NULL callbacks, bad type: must not crash */
        c = fmi2Instantiate("fuzz", type, NULL, NULL, &CALLBACKS, fmi2False, fmi2False);
        if (c) fmi2FreeInstance(c);
        c = fmi2Instantiate(NULL, type, MODEL_GUID, NULL, &CALLBACKS, fmi2False, fmi2False);
        if (c) fmi2FreeInstance(c);
        c = fmi2Instantiate("fuzz", type, MODEL_GUID, NULL, NULL, fmi2False, fmi2False);
        if (c) fmi2FreeInstance(c);
        c = fmi2Instantiate("fuzz", (fmi2Type)(2 + below(5)), MODEL_GUID, NULL, &CALLBACKS,
                            fmi2False, fmi2False);
        if (c) fmi2FreeInstance(c);
        calls += 4;
        return;
    default:
        break;
    }
    s->c = fmi2Instantiate(chance(50) ? "fuzz" : "", type, MODEL_GUID,
                           chance(50) ? "file:///tmp/resources" : NULL, &CALLBACKS,
                           (fmi2Boolean)chance(50), (fmi2Boolean)chance(50));
    calls++;
    s->type = type;
    s->time = 0.0;
}

static void act_set_get_real(Slot *s)
{
    const size_t n = below(MAX_NVR + 1);
    fmi2ValueReference *vr = malloc(sizeof *vr * (n ? n : 1));
    fmi2Real *v = malloc(sizeof *v * (n ? n : 1));
    for (size_t i = 0; i < n; i++) {
        vr[i] = pick_vr(N_REALS);
        v[i] = pick_real();
    }
    if (chance(50)) check(fmi2SetReal(s->c, vr, n, v), "fmi2SetReal");
    else check(fmi2GetReal(s->c, vr, n, v), "fmi2GetReal");
    free(vr);
    free(v);
}

static void act_set_get_other(Slot *s)
{
    const size_t n = below(5);
    fmi2ValueReference *vr = malloc(sizeof *vr * (n ? n : 1));
    fmi2Boolean *b = malloc(sizeof *b * (n ? n : 1));
    fmi2Integer *k = malloc(sizeof *k * (n ? n : 1));
    fmi2String *str = malloc(sizeof *str * (n ? n : 1));
    for (size_t i = 0; i < n; i++) {
        vr[i] = pick_vr(N_BOOLEANS > 0 ? N_BOOLEANS : 2);
        b[i] = chance(80) ? (fmi2Boolean)below(2) : (fmi2Boolean)(int)rnd();
        k[i] = (fmi2Integer)(int)rnd();
        str[i] = chance(50) ? "text" : NULL;
    }
    switch (below(6)) {
    case 0: check(fmi2SetBoolean(s->c, vr, n, b), "fmi2SetBoolean"); break;
    case 1: check(fmi2GetBoolean(s->c, vr, n, b), "fmi2GetBoolean"); break;
    case 2: check(fmi2SetInteger(s->c, vr, n, k), "fmi2SetInteger"); break;
    case 3: check(fmi2GetInteger(s->c, vr, n, k), "fmi2GetInteger"); break;
    case 4: check(fmi2SetString(s->c, vr, n, str), "fmi2SetString"); break;
    default: check(fmi2GetString(s->c, vr, n, str), "fmi2GetString"); break;
    }
    free(vr);
    free(b);
    free(k);
    free(str);
}

static void act_lifecycle(Slot *s)
{
    switch (below(6)) {
    case 0:
        s->time = chance(70) ? 0.0 : pick_real();
        check(fmi2SetupExperiment(s->c, (fmi2Boolean)chance(50), pick_real(), s->time,
                                  (fmi2Boolean)chance(50), pick_real()), "fmi2SetupExperiment");
        break;
    case 1: check(fmi2EnterInitializationMode(s->c), "fmi2EnterInitializationMode"); break;
    case 2: check(fmi2ExitInitializationMode(s->c), "fmi2ExitInitializationMode"); break;
    case 3: check(fmi2Terminate(s->c), "fmi2Terminate"); break;
    case 4:
        if (check(fmi2Reset(s->c), "fmi2Reset") == fmi2OK) s->time = 0.0;
        break;
    default: {
        fmi2String categories[2] = {"logStatusError", chance(50) ? "noSuchCategory" : "logAll"};
        check(fmi2SetDebugLogging(s->c, (fmi2Boolean)chance(50), below(3), categories),
              "fmi2SetDebugLogging");
        break;
    }
    }
}

/* A valid start: setup, plausible inputs, initialization, a few good steps. Reaches deep states
 * that purely random sequences seldom reach. */
static void act_proper_run(Slot *s)
{
    const unsigned steps = 1 + below(50);
    if (!s->c) return;
    if (check(fmi2Reset(s->c), "fmi2Reset") != fmi2OK) return;
    s->time = 0.0;
    check(fmi2SetupExperiment(s->c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    if (chance(50)) {  /* extreme but possibly valid parameters and start values */
        for (unsigned k = below(4); k > 0; k--) {
            fmi2ValueReference vr = pick_vr(N_REALS);
            fmi2Real v = pick_real();
            check(fmi2SetReal(s->c, &vr, 1, &v), "fmi2SetReal");
        }
    }
    check(fmi2EnterInitializationMode(s->c), "fmi2EnterInitializationMode");
    check(fmi2ExitInitializationMode(s->c), "fmi2ExitInitializationMode");
    for (unsigned k = 0; k < steps; k++) {
        fmi2ValueReference vr = (fmi2ValueReference)(20 + below(4));
        fmi2Real v = uniform(-20.0, 20.0);
        check(fmi2SetReal(s->c, &vr, 1, &v), "fmi2SetReal");
        if (s->type == fmi2CoSimulation) {
            if (check(fmi2DoStep(s->c, s->time, 1e-3, fmi2True), "fmi2DoStep") == fmi2OK)
                s->time += 1e-3;
        } else {
            fmi2Real x[N_STATES > 0 ? N_STATES : 1], dx[N_STATES > 0 ? N_STATES : 1];
            fmi2EventInfo info;
            fmi2Boolean enter, stop;
            check(fmi2NewDiscreteStates(s->c, &info), "fmi2NewDiscreteStates");
            check(fmi2EnterContinuousTimeMode(s->c), "fmi2EnterContinuousTimeMode");
            check(fmi2SetTime(s->c, s->time += 1e-3), "fmi2SetTime");
            check(fmi2GetContinuousStates(s->c, x, N_STATES), "fmi2GetContinuousStates");
            check(fmi2GetDerivatives(s->c, dx, N_STATES), "fmi2GetDerivatives");
            for (int i = 0; i < N_STATES; i++) x[i] += 1e-3 * dx[i];
            check(fmi2SetContinuousStates(s->c, x, N_STATES), "fmi2SetContinuousStates");
            check(fmi2CompletedIntegratorStep(s->c, fmi2True, &enter, &stop),
                  "fmi2CompletedIntegratorStep");
        }
    }
}

static void act_do_step(Slot *s)
{
    double t = s->time, h = pick_step();
    fmi2Real last;
    switch (below(8)) {
    case 0: t = pick_real(); break;
    case 1: t = s->time + 1e-3; break;
    default: break;
    }
    if (check(fmi2DoStep(s->c, t, h, (fmi2Boolean)chance(50)), "fmi2DoStep") == fmi2OK)
        s->time = t + h;
    if (fmi2GetRealStatus(s->c, fmi2LastSuccessfulTime, &last) == fmi2OK) s->time = last;
    calls++;
}

static void act_states(Slot *s)
{
    const unsigned i = below(N_STATE_SLOTS);
    size_t size = 0;
    switch (below(6)) {
    case 0:
        if (check(fmi2GetFMUstate(s->c, &s->states[i]), "fmi2GetFMUstate") == fmi2OK)
            s->stateTime[i] = s->time;
        break;
    case 1:
        if (s->states[i] &&
            check(fmi2SetFMUstate(s->c, s->states[i]), "fmi2SetFMUstate") == fmi2OK)
            s->time = s->stateTime[i];
        break;
    case 2:
        check(fmi2FreeFMUstate(s->c, &s->states[i]), "fmi2FreeFMUstate");
        break;
    case 3:  /* serialize, sometimes into a buffer one byte short */
        if (!s->states[i]) break;
        if (check(fmi2SerializedFMUstateSize(s->c, s->states[i], &size),
                  "fmi2SerializedFMUstateSize") != fmi2OK || size == 0 || size > (1u << 20))
            break;
        free(s->blob);
        s->blobSize = chance(80) ? size : size - 1;
        s->blob = malloc(s->blobSize ? s->blobSize : 1);
        if (check(fmi2SerializeFMUstate(s->c, s->states[i], s->blob, s->blobSize),
                  "fmi2SerializeFMUstate") != fmi2OK)
            memset(s->blob, 0, s->blobSize);
        break;
    case 4: {  /* deserialize: as written, truncated, or foreign bytes */
        size_t n = s->blobSize;
        fmi2Byte *bytes;
        if (!s->blob) break;
        switch (below(4)) {
        case 0: n = below((unsigned)n + 1); break;
        case 1: n = n + 1 + below(16); break;
        default: break;
        }
        bytes = malloc(n ? n : 1);
        memcpy(bytes, s->blob, n < s->blobSize ? n : s->blobSize);
        if (n > s->blobSize) memset(bytes + s->blobSize, 0xA5, n - s->blobSize);
        if (chance(20))
            for (size_t k = 0; k < n; k++) bytes[k] = (fmi2Byte)rnd();
        if (check(fmi2DeSerializeFMUstate(s->c, bytes, n, &s->states[i]),
                  "fmi2DeSerializeFMUstate") == fmi2OK)
            s->stateTime[i] = s->time;
        free(bytes);
        break;
    }
    default:
        check(fmi2GetFMUstate(s->c, &s->states[i]), "fmi2GetFMUstate");
        check(fmi2SetFMUstate(s->c, s->states[i]), "fmi2SetFMUstate");
        break;
    }
}

static void act_model_exchange(Slot *s)
{
    /* Array lengths: the right one or a wrong one; the buffers are exactly that long, so a
     * write past the declared length is caught by the address sanitizer. */
    const size_t nx = chance(70) ? (size_t)N_STATES : below(N_STATES + 3);
    const size_t nz = chance(70) ? (size_t)N_EVENT_INDICATORS : below(3);
    fmi2Real *x = malloc(sizeof *x * (nx ? nx : 1));
    fmi2Real *z = malloc(sizeof *z * (nz ? nz : 1));
    fmi2EventInfo info;
    fmi2Boolean enter, stop;
    for (size_t i = 0; i < nx; i++) x[i] = pick_real();
    switch (below(10)) {
    case 0: check(fmi2SetTime(s->c, chance(80) ? uniform(0.0, 20.0) : pick_real()), "fmi2SetTime"); break;
    case 1: check(fmi2SetContinuousStates(s->c, x, nx), "fmi2SetContinuousStates"); break;
    case 2: check(fmi2GetDerivatives(s->c, x, nx), "fmi2GetDerivatives"); break;
    case 3: check(fmi2GetEventIndicators(s->c, z, nz), "fmi2GetEventIndicators"); break;
    case 4: check(fmi2GetContinuousStates(s->c, x, nx), "fmi2GetContinuousStates"); break;
    case 5: check(fmi2GetNominalsOfContinuousStates(s->c, x, nx), "fmi2GetNominalsOfContinuousStates"); break;
    case 6: check(fmi2EnterEventMode(s->c), "fmi2EnterEventMode"); break;
    case 7: check(fmi2NewDiscreteStates(s->c, &info), "fmi2NewDiscreteStates"); break;
    case 8: check(fmi2EnterContinuousTimeMode(s->c), "fmi2EnterContinuousTimeMode"); break;
    default:
        check(fmi2CompletedIntegratorStep(s->c, (fmi2Boolean)chance(50), &enter, &stop),
              "fmi2CompletedIntegratorStep");
        break;
    }
    free(x);
    free(z);
}

static void act_queries(Slot *s)
{
    const fmi2StatusKind kind = (fmi2StatusKind)below(6);
    fmi2Status st;
    fmi2Real r;
    fmi2Integer k;
    fmi2Boolean b;
    fmi2String str;
    fmi2ValueReference vr[3] = {pick_vr(N_REALS), pick_vr(N_REALS), pick_vr(N_REALS)};
    fmi2Integer order[3] = {1, (fmi2Integer)below(3), 1};
    fmi2Real v[3] = {pick_real(), pick_real(), pick_real()}, dv[3];
    switch (below(9)) {
    case 0: check(fmi2GetStatus(s->c, kind, &st), "fmi2GetStatus"); break;
    case 1: check(fmi2GetRealStatus(s->c, kind, &r), "fmi2GetRealStatus"); break;
    case 2: check(fmi2GetIntegerStatus(s->c, kind, &k), "fmi2GetIntegerStatus"); break;
    case 3: check(fmi2GetBooleanStatus(s->c, kind, &b), "fmi2GetBooleanStatus"); break;
    case 4: check(fmi2GetStringStatus(s->c, kind, &str), "fmi2GetStringStatus"); break;
    case 5: check(fmi2CancelStep(s->c), "fmi2CancelStep"); break;
    case 6: check(fmi2SetRealInputDerivatives(s->c, vr, below(4), order, v), "fmi2SetRealInputDerivatives"); break;
    case 7: check(fmi2GetRealOutputDerivatives(s->c, vr, below(4), order, v), "fmi2GetRealOutputDerivatives"); break;
    default:
        check(fmi2GetDirectionalDerivative(s->c, vr, below(4), vr, below(4), v, dv),
              "fmi2GetDirectionalDerivative");
        break;
    }
    if (chance(5)) {
        calls += 2;
        if (!fmi2GetTypesPlatform() || !fmi2GetVersion())
            fprintf(stderr, "contract: fmi2GetTypesPlatform or fmi2GetVersion returned NULL\n");
    }
}

/* NULL pointers where the standard leaves the FMU no answer but an error return. */
static void act_null(Slot *s)
{
    fmi2ValueReference vr[2] = {0, 1};
    fmi2Real v[2] = {1.0, 2.0};
    fmi2FMUstate state = NULL;
    switch (below(16)) {
    case 0: check(fmi2DoStep(NULL, 0.0, 1e-3, fmi2True), "fmi2DoStep(NULL)"); break;
    case 1: check(fmi2SetReal(NULL, vr, 2, v), "fmi2SetReal(NULL)"); break;
    case 2: check(fmi2GetReal(NULL, vr, 2, v), "fmi2GetReal(NULL)"); break;
    case 3: check(fmi2EnterInitializationMode(NULL), "fmi2EnterInitializationMode(NULL)"); break;
    case 4: check(fmi2Reset(NULL), "fmi2Reset(NULL)"); break;
    case 5: fmi2FreeInstance(NULL); calls++; break;
    case 6: check(fmi2SetReal(s->c, NULL, 2, v), "fmi2SetReal(vr NULL)"); break;
    case 7: check(fmi2GetReal(s->c, vr, 2, NULL), "fmi2GetReal(value NULL)"); break;
    case 8: check(fmi2GetFMUstate(s->c, NULL), "fmi2GetFMUstate(NULL)"); break;
    case 9: check(fmi2FreeFMUstate(s->c, NULL), "fmi2FreeFMUstate(NULL)"); break;
    case 10: check(fmi2FreeFMUstate(s->c, &state), "fmi2FreeFMUstate(&NULL)"); break;
    case 11: check(fmi2SetFMUstate(s->c, NULL), "fmi2SetFMUstate(NULL)"); break;
    case 12: check(fmi2SerializedFMUstateSize(s->c, s->states[0], NULL), "fmi2SerializedFMUstateSize(NULL)"); break;
    case 13: check(fmi2DeSerializeFMUstate(s->c, NULL, 16, &state), "fmi2DeSerializeFMUstate(NULL)");
        if (state) check(fmi2FreeFMUstate(s->c, &state), "fmi2FreeFMUstate");
        break;
    case 14: check(fmi2NewDiscreteStates(s->c, NULL), "fmi2NewDiscreteStates(NULL)"); break;
    default: check(fmi2SetDebugLogging(s->c, fmi2True, 2, NULL), "fmi2SetDebugLogging(NULL)"); break;
    }
}

int main(int argc, char **argv)
{
    unsigned long iterations;
    if (argc < 3) {
        fprintf(stderr, "usage: %s SEED ITERATIONS [-v]\n", argv[0]);
        return 2;
    }
    rng_state = strtoull(argv[1], NULL, 10);
    iterations = strtoul(argv[2], NULL, 10);
    verbose = argc > 3 && strcmp(argv[3], "-v") == 0;

    for (unsigned long it = 0; it < iterations; it++) {
        Slot *s = &slots[below(N_SLOTS)];
        const unsigned action = below(100);
        if (!s->c || action < 3) {
            act_instantiate(s);
            continue;
        }
        if (action < 6) free_slot(s);
        else if (action < 26) act_set_get_real(s);
        else if (action < 31) act_set_get_other(s);
        else if (action < 43) act_lifecycle(s);
        else if (action < 50) act_proper_run(s);
        else if (action < 65) act_do_step(s);
        else if (action < 78) act_states(s);
        else if (action < 88) act_model_exchange(s);
        else if (action < 95) act_queries(s);
        else act_null(s);
    }
    for (int i = 0; i < N_SLOTS; i++) {
        free_slot(&slots[i]);
        free(slots[i].blob);
    }
    fprintf(stderr, "fuzz seed %s: %lu iterations, %lu FMI calls, %lu contract failures; OK:",
            argv[1], iterations, calls, contract_failures);
    for (size_t i = 0; i < N_WATCHED; i++) fprintf(stderr, " %s %lu", WATCHED[i] + 4, ok_counts[i]);
    fprintf(stderr, "\n");
    return contract_failures ? 3 : 0;
}
