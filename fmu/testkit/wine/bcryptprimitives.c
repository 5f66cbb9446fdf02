/* A stand-in for Windows' bcryptprimitives.dll, for tests under Wine only (issue 10).
 *
 * Every Rust >= 1.78 Windows binary imports ProcessPrng from bcryptprimitives.dll, which
 * Windows 10 and later ship and Debian's Wine 8.0 lacks, so LoadLibrary of our DLLs fails with
 * error 126 there. The test puts this DLL beside its importer, where the loader looks first;
 * the shipped .fmu files never carry it. ProcessPrng fills the buffer from RtlGenRandom. */
#include <windows.h>
#define SystemFunction036 NTAPI SystemFunction036
#include <ntsecapi.h>
#undef SystemFunction036

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len)
{
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!RtlGenRandom(data, n))
            return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
