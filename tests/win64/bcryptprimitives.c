/* A stand-in for Windows' bcryptprimitives.dll, for the Wine test only. Rust's standard
 * library (1.78 and later) imports ProcessPrng from bcryptprimitives.dll, which every
 * Windows 10 and 11 has, but which Wine 8.0 (Debian 12's wine64) does not provide, so
 * LoadLibrary of our DLLs fails there with error 126. The FMUs do not ship this file: it
 * goes beside the test host only. ProcessPrng fills the buffer from the system's random
 * generator (RtlGenRandom, advapi32's SystemFunction036). */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!RtlGenRandom(data, chunk)) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
