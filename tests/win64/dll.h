/* What the two Windows test hosts (host.c for FMI 2.0, host3.c for FMI 3.0) share: looking up
   an FMU function in the DLL, and stopping on a status worse than Warning. */
#ifndef ARCC_WIN64_DLL_H
#define ARCC_WIN64_DLL_H

#include <stdio.h>
#include <stdlib.h>
#include <windows.h>

typedef void (*Function)(void);

/* The function `name` of the DLL, cast through the generic function type. */
static Function need(HMODULE lib, const char *name) {
    FARPROC f = GetProcAddress(lib, name);
    if (!f) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(3);
    }
    return (Function)(void *)f;
}

/* Exits with 4 when the status `s` (fmi2Status or fmi3Status: OK 0, Warning 1, then worse)
   is worse than Warning; returns it otherwise. */
static int check(int s, const char *what) {
    if (s > 1) {
        fprintf(stderr, "%s returned status %d\n", what, s);
        exit(4);
    }
    return s;
}

#endif
