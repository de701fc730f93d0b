/* A minimal FMI 2.0 Co-Simulation driver that loads an FMU binary itself: LoadLibrary and
 * GetProcAddress on Windows (run under Wine by tests/test_fmu_windows.py), dlopen and dlsym
 * elsewhere. Built for both from this one file, it runs one case and prints, after every step,
 * the time and the outputs with 17 significant digits.
 *
 *     fmi2_driver LIBRARY GUID STOP_TIME STEP VR=VALUE... -- OUTPUT_VR...
 *
 * VR=VALUE pairs are set in initialization mode (parameters, start values, inputs held
 * constant). Exit code 0, or 1 with a message on stderr when a call fails. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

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

static void fail(const char *what)
{
    fprintf(stderr, "fmi2_driver: %s\n", what);
    exit(1);
}

static Function need(Library lib, const char *name)
{
    Function f = symbol(lib, name);
    if (!f) fail(name);
    return f;
}

int main(int argc, char **argv)
{
    fmi2ValueReference in[MAX_VARS], out[MAX_VARS];
    fmi2Real value[MAX_VARS], y[MAX_VARS];
    size_t nIn = 0, nOut = 0;
    int k, a = 5, steps;
    double stop, h;
    Library lib;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c;
    if (argc < 6) fail("usage: fmi2_driver LIBRARY GUID STOP_TIME STEP VR=VALUE... -- OUTPUT_VR...");
    stop = atof(argv[3]);
    h = atof(argv[4]);
    for (; a < argc && strcmp(argv[a], "--") != 0 && nIn < MAX_VARS; a++) {
        char *eq = strchr(argv[a], '=');
        if (!eq) fail("an input is VR=VALUE");
        in[nIn] = (fmi2ValueReference)strtoul(argv[a], NULL, 10);
        value[nIn++] = strtod(eq + 1, NULL);
    }
    for (a++; a < argc && nOut < MAX_VARS; a++) out[nOut++] = (fmi2ValueReference)strtoul(argv[a], NULL, 10);
    lib = open_library(argv[1]);
    if (!lib) fail("cannot load the library");
    c = ((fmi2InstantiateTYPE *)need(lib, "fmi2Instantiate"))("driver", fmi2CoSimulation, argv[2], "", &cb, fmi2False, fmi2False);
    if (!c) fail("fmi2Instantiate returned NULL");
    if (((fmi2SetupExperimentTYPE *)need(lib, "fmi2SetupExperiment"))(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        ((fmi2EnterInitializationModeTYPE *)need(lib, "fmi2EnterInitializationMode"))(c) != fmi2OK ||
        ((fmi2SetRealTYPE *)need(lib, "fmi2SetReal"))(c, in, nIn, value) != fmi2OK ||
        ((fmi2ExitInitializationModeTYPE *)need(lib, "fmi2ExitInitializationMode"))(c) != fmi2OK)
        fail("initialization failed");
    steps = (int)(stop / h + 0.5);
    for (k = 0; k < steps; k++) {
        size_t i;
        if (((fmi2DoStepTYPE *)need(lib, "fmi2DoStep"))(c, k * h, h, fmi2True) != fmi2OK) fail("fmi2DoStep failed");
        if (((fmi2GetRealTYPE *)need(lib, "fmi2GetReal"))(c, out, nOut, y) != fmi2OK) fail("fmi2GetReal failed");
        printf("%.17g", (k + 1) * h);
        for (i = 0; i < nOut; i++) printf(",%.17g", y[i]);
        printf("\n");
    }
    ((fmi2FreeInstanceTYPE *)need(lib, "fmi2FreeInstance"))(c);
    return 0;
}
