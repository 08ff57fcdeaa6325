/* A minimal FMI 3.0 co-simulation host for Windows, the FMI 3.0 counterpart of host.c, built
 * with mingw-w64 and run under Wine by tests/python/test_win64.py: it loads
 * binaries/x86_64-windows/<id>.dll, runs one FMU alone (instantiate, initialize, fixed steps)
 * and prints the Float64 values whose value references it is given, one "time vr value" line
 * per value and communication point, values as %.17g (enough digits to read back the same
 * double).
 *
 * Before initialization it sets the start values given as VR=VALUE (Float64) or bVR=0|1
 * (Boolean); iVR=VALUE is a Float64 input, set then and again before every step, as fmpy
 * applies its inputs. The communication points are k * STEP_S and each step goes from one to
 * the next (its size the difference of the two), the grid that fmpy's simulate_fmu steps on,
 * so that the two runs make the same calls with the same arguments.
 *
 * Only the functions of the FMI 3.0 standard's fmi3FunctionTypes.h that the run needs are
 * declared, with the argument lists the standard gives them.
 *
 * usage: host3.exe DLL TOKEN STEP_S STEPS [VR=VALUE | iVR=VALUE | bVR=0|1]... VR...
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <windows.h>

#include "dll.h"

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef const char *fmi3String;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef int fmi3Status; /* the enum fmi3Status: fmi3OK = 0 ... fmi3Fatal = 4 */

typedef void (*LogMessage)(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
typedef void (*IntermediateUpdate)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean,
                                   fmi3Boolean, fmi3Boolean, fmi3Boolean *, fmi3Float64 *);

typedef fmi3Instance (*InstantiateCoSimulation)(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    LogMessage logMessage, IntermediateUpdate intermediateUpdate);
typedef fmi3Status (*EnterInitializationMode)(fmi3Instance, fmi3Boolean toleranceDefined,
                                              fmi3Float64 tolerance, fmi3Float64 startTime,
                                              fmi3Boolean stopTimeDefined, fmi3Float64 stopTime);
typedef fmi3Status (*Simple)(fmi3Instance);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference[], size_t nValueReferences,
                                 fmi3Float64[], size_t nValues);
typedef fmi3Status (*SetFloat64)(fmi3Instance, const fmi3ValueReference[], size_t nValueReferences,
                                 const fmi3Float64[], size_t nValues);
typedef fmi3Status (*SetBoolean)(fmi3Instance, const fmi3ValueReference[], size_t nValueReferences,
                                 const fmi3Boolean[], size_t nValues);
typedef fmi3Status (*DoStep)(fmi3Instance, fmi3Float64 currentCommunicationPoint,
                             fmi3Float64 communicationStepSize,
                             fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                             fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                             fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime);
typedef void (*FreeInstance)(fmi3Instance);

/* The FMU's messages go to stderr, with the environment (here the instance name) in front. */
static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                        fmi3String message) {
    fprintf(stderr, "[%s %d %s] %s\n", (const char *)env, status, category ? category : "",
            message ? message : "");
}

/* The start values and inputs of the command line, `inputs_only` for the iVR=VALUE ones. */
static void set_values(HMODULE lib, fmi3Instance c, int argc, char **argv, bool inputs_only) {
    for (int k = 5; k < argc; k++) {
        const char *eq = strchr(argv[k], '=');
        if (!eq) continue;
        char kind = argv[k][0];
        if (inputs_only && kind != 'i') continue;
        const char *digits = (kind == 'b' || kind == 'i') ? argv[k] + 1 : argv[k];
        fmi3ValueReference r = (fmi3ValueReference)strtoul(digits, NULL, 10);
        if (kind == 'b') {
            fmi3Boolean b = atoi(eq + 1) != 0;
            check(((SetBoolean)need(lib, "fmi3SetBoolean"))(c, &r, 1, &b, 1), "fmi3SetBoolean");
        } else {
            fmi3Float64 x = atof(eq + 1);
            check(((SetFloat64)need(lib, "fmi3SetFloat64"))(c, &r, 1, &x, 1), "fmi3SetFloat64");
        }
    }
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: host3.exe DLL TOKEN STEP_S STEPS [VR=VALUE | iVR=VALUE | "
                        "bVR=0|1]... VR...\n");
        return 2;
    }
    HMODULE lib = LoadLibraryA(argv[1]);
    if (!lib) {
        fprintf(stderr, "LoadLibrary(%s) failed: error %lu\n", argv[1], GetLastError());
        return 3;
    }
    double h = atof(argv[3]);
    int steps = atoi(argv[4]);
    size_t n = 0;
    fmi3ValueReference *vr = calloc((size_t)argc, sizeof *vr);
    fmi3Float64 *value = calloc((size_t)argc, sizeof *value);
    for (int k = 5; k < argc; k++) {
        if (!strchr(argv[k], '=')) vr[n++] = (fmi3ValueReference)strtoul(argv[k], NULL, 10);
    }
    static char name[] = "host3";
    fmi3Instance c = ((InstantiateCoSimulation)need(lib, "fmi3InstantiateCoSimulation"))(
        name, argv[2], NULL, false, false, false /* no Event Mode */,
        false /* no early return */, NULL, 0, name, log_message, NULL);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation failed\n");
        return 4;
    }
    set_values(lib, c, argc, argv, false);
    double stop = steps * h;
    check(((EnterInitializationMode)need(lib, "fmi3EnterInitializationMode"))(c, false, 0.0, 0.0,
                                                                             true, stop),
          "fmi3EnterInitializationMode");
    check(((Simple)need(lib, "fmi3ExitInitializationMode"))(c), "fmi3ExitInitializationMode");
    GetFloat64 get = (GetFloat64)need(lib, "fmi3GetFloat64");
    DoStep step = (DoStep)need(lib, "fmi3DoStep");
    for (int i = 0; i <= steps; i++) {
        double t = i * h; /* a step count times h, never accumulated */
        if (i > 0) {
            double from = (i - 1) * h;
            fmi3Boolean event = true, terminate = true, early = true;
            fmi3Float64 last = -1.0;
            set_values(lib, c, argc, argv, true);
            check(step(c, from, t - from, true, &event, &terminate, &early, &last), "fmi3DoStep");
            if (event || early || terminate || last != t) {
                fprintf(stderr,
                        "fmi3DoStep to %.17g: eventHandlingNeeded %d, terminateSimulation %d, "
                        "earlyReturn %d, lastSuccessfulTime %.17g\n",
                        t, event, terminate, early, last);
                return 5;
            }
        }
        check(get(c, vr, n, value, n), "fmi3GetFloat64");
        for (size_t k = 0; k < n; k++) printf("%.17g %u %.17g\n", t, vr[k], value[k]);
    }
    check(((Simple)need(lib, "fmi3Terminate"))(c), "fmi3Terminate");
    ((FreeInstance)need(lib, "fmi3FreeInstance"))(c);
    FreeLibrary(lib);
    free(vr);
    free(value);
    return 0;
}
