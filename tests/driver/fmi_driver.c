/* A minimal FMI 2.0 and FMI 3.0 Co-Simulation driver that loads an FMU binary itself:
 * LoadLibrary and GetProcAddress on Windows (run under Wine by tests/test_fmu_windows.py),
 * dlopen and dlsym elsewhere. Built for both from this one file, it runs one case and prints,
 * after every step, the time and the outputs with 17 significant digits.
 *
 *     fmi_driver [--fmi3] LIBRARY GUID STOP_TIME STEP VR=VALUE... -- OUTPUT_VR...
 *
 * VR=VALUE pairs are set in initialization mode (parameters, start values, inputs held
 * constant). Exit code 0, or 1 with a message on stderr when a call fails. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

typedef void (*Function)(void);  /* any function; cast to its FMI type before the call */

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static Function symbol(Library lib, const char *name) { return (Function)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static Function symbol(Library lib, const char *name)
{
    void *address = dlsym(lib, name);
    Function f;
    memcpy(&f, &address, sizeof f);  /* ISO C has no cast from an object to a function pointer */
    return f;
}
#endif

#define MAX_VARS 64

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    (void)env; (void)category;
    fprintf(stderr, "%s [%d]: %s\n", instance, (int)status, message);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    (void)env; (void)category;
    fprintf(stderr, "[%d]: %s\n", (int)status, message);
}

static void fail(const char *what)
{
    fprintf(stderr, "fmi_driver: %s\n", what);
    exit(1);
}

static Function need(Library lib, const char *name)
{
    Function f = symbol(lib, name);
    if (!f) fail(name);
    return f;
}

typedef struct {
    fmi2ValueReference in[MAX_VARS], out[MAX_VARS];
    double value[MAX_VARS];
    size_t nIn, nOut;
    double stop, h;
} Case;

static void print_row(int k, double h, const double *y, size_t n)
{
    printf("%.17g", (k + 1) * h);
    for (size_t i = 0; i < n; i++) printf(",%.17g", y[i]);
    printf("\n");
}

static void run2(Library lib, const char *guid, const Case *c)
{
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    double y[MAX_VARS];
    int steps = (int)(c->stop / c->h + 0.5);
    fmi2Component m = ((fmi2InstantiateTYPE *)need(lib, "fmi2Instantiate"))("driver", fmi2CoSimulation, guid, "", &cb, fmi2False, fmi2False);
    if (!m) fail("fmi2Instantiate returned NULL");
    if (((fmi2SetupExperimentTYPE *)need(lib, "fmi2SetupExperiment"))(m, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        ((fmi2EnterInitializationModeTYPE *)need(lib, "fmi2EnterInitializationMode"))(m) != fmi2OK ||
        ((fmi2SetRealTYPE *)need(lib, "fmi2SetReal"))(m, c->in, c->nIn, c->value) != fmi2OK ||
        ((fmi2ExitInitializationModeTYPE *)need(lib, "fmi2ExitInitializationMode"))(m) != fmi2OK)
        fail("initialization failed");
    for (int k = 0; k < steps; k++) {
        if (((fmi2DoStepTYPE *)need(lib, "fmi2DoStep"))(m, k * c->h, c->h, fmi2True) != fmi2OK) fail("fmi2DoStep failed");
        if (((fmi2GetRealTYPE *)need(lib, "fmi2GetReal"))(m, c->out, c->nOut, y) != fmi2OK) fail("fmi2GetReal failed");
        print_row(k, c->h, y, c->nOut);
    }
    ((fmi2FreeInstanceTYPE *)need(lib, "fmi2FreeInstance"))(m);
}

static void run3(Library lib, const char *token, const Case *c)
{
    double y[MAX_VARS], last;
    bool event, terminate, early;
    int steps = (int)(c->stop / c->h + 0.5);
    fmi3Instance m = ((fmi3InstantiateCoSimulationTYPE *)need(lib, "fmi3InstantiateCoSimulation"))(
        "driver", token, "", false, false, false, false, NULL, 0, NULL, logger3, NULL);
    if (!m) fail("fmi3InstantiateCoSimulation returned NULL");
    if (((fmi3EnterInitializationModeTYPE *)need(lib, "fmi3EnterInitializationMode"))(m, false, 0.0, 0.0, false, 0.0) != fmi3OK ||
        ((fmi3SetFloat64TYPE *)need(lib, "fmi3SetFloat64"))(m, c->in, c->nIn, c->value, c->nIn) != fmi3OK ||
        ((fmi3ExitInitializationModeTYPE *)need(lib, "fmi3ExitInitializationMode"))(m) != fmi3OK)
        fail("initialization failed");
    for (int k = 0; k < steps; k++) {
        if (((fmi3DoStepTYPE *)need(lib, "fmi3DoStep"))(m, k * c->h, c->h, true, &event, &terminate, &early, &last) != fmi3OK)
            fail("fmi3DoStep failed");
        if (((fmi3GetFloat64TYPE *)need(lib, "fmi3GetFloat64"))(m, c->out, c->nOut, y, c->nOut) != fmi3OK) fail("fmi3GetFloat64 failed");
        print_row(k, c->h, y, c->nOut);
    }
    ((fmi3FreeInstanceTYPE *)need(lib, "fmi3FreeInstance"))(m);
}

int main(int argc, char **argv)
{
    static Case c;
    const int fmi3 = argc > 1 && strcmp(argv[1], "--fmi3") == 0;
    int a = 5 + fmi3;
    Library lib;
    if (argc < a + 1) fail("usage: fmi_driver [--fmi3] LIBRARY GUID STOP_TIME STEP VR=VALUE... -- OUTPUT_VR...");
    c.stop = atof(argv[3 + fmi3]);
    c.h = atof(argv[4 + fmi3]);
    for (; a < argc && strcmp(argv[a], "--") != 0 && c.nIn < MAX_VARS; a++) {
        char *eq = strchr(argv[a], '=');
        if (!eq) fail("an input is VR=VALUE");
        c.in[c.nIn] = (fmi2ValueReference)strtoul(argv[a], NULL, 10);
        c.value[c.nIn++] = strtod(eq + 1, NULL);
    }
    for (a++; a < argc && c.nOut < MAX_VARS; a++) c.out[c.nOut++] = (fmi2ValueReference)strtoul(argv[a], NULL, 10);
    lib = open_library(argv[1 + fmi3]);
    if (!lib) fail("cannot load the library");
    if (fmi3) run3(lib, argv[2 + fmi3], &c);
    else run2(lib, argv[2], &c);
    return 0;
}
