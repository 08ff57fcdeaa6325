/* A minimal FMI 2.0 co-simulation host for Windows, built with mingw-w64 and run under Wine
 * by tests/python/test_win64.py: it loads binaries/win64/<id>.dll, runs one FMU alone
 * (instantiate, setup, initialize, fixed steps) and prints the Real outputs whose value
 * references it is given, one "time vr value" line per output and communication point,
 * values as %.17g (enough digits to read back the same double). Before initialization it
 * sets the start values given as VR=VALUE (Real) or bVR=0|1 (Boolean).
 *
 * usage: host.exe DLL GUID RESOURCE_URI STEP_S STEPS [VR=VALUE | bVR=0|1]... VR...
 */
#include <string.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <windows.h>

#include "dll.h"

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*Setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                            fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t,
                               const fmi2Real *);
typedef fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference *, size_t,
                                  const fmi2Boolean *);
typedef void (*Free)(fmi2Component);

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", name, status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: host.exe DLL GUID RESOURCE_URI STEP_S STEPS VR...\n");
        return 2;
    }
    HMODULE lib = LoadLibraryA(argv[1]);
    if (!lib) {
        fprintf(stderr, "LoadLibrary(%s) failed: error %lu\n", argv[1], GetLastError());
        return 3;
    }
    double h = atof(argv[4]);
    int steps = atoi(argv[5]);
    int n = 0;
    fmi2ValueReference *vr = calloc((size_t)argc, sizeof *vr);
    fmi2Real *value = calloc((size_t)argc, sizeof *value);
    for (int k = 6; k < argc; k++) {
        if (!strchr(argv[k], '=')) vr[n++] = (fmi2ValueReference)strtoul(argv[k], NULL, 10);
    }
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = ((Instantiate)need(lib, "fmi2Instantiate"))("host", 1 /* fmi2CoSimulation */,
                                                                  argv[2], argv[3], &cb, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 4;
    }
    check(((Setup)need(lib, "fmi2SetupExperiment"))(c, 0, 0.0, 0.0, 0, 0.0), "setup");
    for (int k = 6; k < argc; k++) {
        const char *eq = strchr(argv[k], '=');
        if (!eq) continue;
        if (argv[k][0] == 'b') {
            fmi2ValueReference r = (fmi2ValueReference)strtoul(argv[k] + 1, NULL, 10);
            fmi2Boolean b = atoi(eq + 1) != 0;
            check(((SetBoolean)need(lib, "fmi2SetBoolean"))(c, &r, 1, &b), "fmi2SetBoolean");
        } else {
            fmi2ValueReference r = (fmi2ValueReference)strtoul(argv[k], NULL, 10);
            fmi2Real x = atof(eq + 1);
            check(((SetReal)need(lib, "fmi2SetReal"))(c, &r, 1, &x), "fmi2SetReal");
        }
    }
    check(((Simple)need(lib, "fmi2EnterInitializationMode"))(c), "enter initialization");
    check(((Simple)need(lib, "fmi2ExitInitializationMode"))(c), "exit initialization");
    GetReal get = (GetReal)need(lib, "fmi2GetReal");
    DoStep step = (DoStep)need(lib, "fmi2DoStep");
    for (int i = 0; i <= steps; i++) {
        double t = i * h; /* time is a step count times h, never accumulated */
        if (i > 0) check(step(c, (i - 1) * h, h, 1), "fmi2DoStep");
        check(get(c, vr, (size_t)n, value), "fmi2GetReal");
        for (int k = 0; k < n; k++) printf("%.17g %u %.17g\n", t, vr[k], value[k]);
    }
    check(((Simple)need(lib, "fmi2Terminate"))(c), "fmi2Terminate");
    ((Free)need(lib, "fmi2FreeInstance"))(c);
    FreeLibrary(lib);
    return 0;
}
