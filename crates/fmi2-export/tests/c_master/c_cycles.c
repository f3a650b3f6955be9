/* Instantiate/step/free cycles of one FMU through its C ABI, for valgrind
 * memcheck (tests/valgrind.rs, scripts/valgrind.sh): every allocation the
 * FMU makes in a cycle must be freed by the end of it.
 *
 * usage: c_cycles DIR MODEL_IDENTIFIER GUID NREAL CYCLES STEPS STEP [dlclose]
 *
 * Without "dlclose" the library stays loaded at exit: the model tables it
 * builds once per load (Rust statics) are then "still reachable", and any
 * "lost" block is a leak of the cycles. With "dlclose" those tables
 * (about 240 kB, whatever the number of cycles) are reported lost: they are
 * not freed when the library is unloaded.
 *
 * One cycle: instantiate (logging on), setup, enter/exit initialization,
 * STEPS steps, get all Reals, FMU state get/serialize/deserialize/set/free,
 * a refused call (error logged), reset, initialize again, one step,
 * terminate, free. Prints "cycles N" and "PASS". */

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define FAIL(...) do { printf("FAIL: "); printf(__VA_ARGS__); printf("\n"); exit(1); } while (0)
#define OK(call) do { fmi2Status s_ = (call); if (s_ > fmi2Warning) FAIL("%s returned %d", #call, (int)s_); } while (0)

static long n_messages = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String format, ...) {
    char buf[1024];
    va_list args;
    (void)env; (void)name; (void)status; (void)category;
    va_start(args, format);
    vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    n_messages++;
}

#define SYM(T, name) T *name = (T *)dlsym(lib, "fmi2" #name); if (!name) FAIL("no fmi2" #name)

int main(int argc, char **argv) {
    if (argc != 8 && argc != 9) {
        fprintf(stderr, "usage: c_cycles DIR ID GUID NREAL CYCLES STEPS STEP [dlclose]\n");
        return 2;
    }
    const char *dir = argv[1], *id = argv[2], *guid = argv[3];
    size_t nreal = (size_t)atol(argv[4]);
    long cycles = atol(argv[5]), steps = atol(argv[6]);
    double h = atof(argv[7]);
    char so[4096], res[4200];
    snprintf(so, sizeof so, "%s/binaries/linux64/%s.so", dir, id);
    snprintf(res, sizeof res, "file://%s/resources", dir);
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) FAIL("dlopen %s: %s", so, dlerror());
    SYM(fmi2InstantiateTYPE, Instantiate);
    SYM(fmi2FreeInstanceTYPE, FreeInstance);
    SYM(fmi2SetupExperimentTYPE, SetupExperiment);
    SYM(fmi2EnterInitializationModeTYPE, EnterInitializationMode);
    SYM(fmi2ExitInitializationModeTYPE, ExitInitializationMode);
    SYM(fmi2DoStepTYPE, DoStep);
    SYM(fmi2GetRealTYPE, GetReal);
    SYM(fmi2SetRealTYPE, SetReal);
    SYM(fmi2GetFMUstateTYPE, GetFMUstate);
    SYM(fmi2SetFMUstateTYPE, SetFMUstate);
    SYM(fmi2FreeFMUstateTYPE, FreeFMUstate);
    SYM(fmi2SerializedFMUstateSizeTYPE, SerializedFMUstateSize);
    SYM(fmi2SerializeFMUstateTYPE, SerializeFMUstate);
    SYM(fmi2DeSerializeFMUstateTYPE, DeSerializeFMUstate);
    SYM(fmi2ResetTYPE, Reset);
    SYM(fmi2TerminateTYPE, Terminate);

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2ValueReference *vr = calloc(nreal + 1, sizeof *vr);
    fmi2Real *x = calloc(nreal + 1, sizeof *x);
    for (size_t k = 0; k < nreal; k++) vr[k] = (fmi2ValueReference)k;
    for (long n = 0; n < cycles; n++) {
        fmi2Component c = Instantiate("cycle", fmi2CoSimulation, guid, res, &cb, fmi2False, fmi2True);
        if (!c) FAIL("instantiation %ld refused", n);
        OK(SetupExperiment(c, fmi2False, 0, 0, fmi2True, (double)(steps + 1) * h));
        OK(EnterInitializationMode(c));
        OK(ExitInitializationMode(c));
        for (long k = 0; k < steps; k++) OK(DoStep(c, (double)k * h, h, fmi2True));
        OK(GetReal(c, vr, nreal, x));
        fmi2FMUstate st = NULL, back = NULL;
        size_t size = 0;
        OK(GetFMUstate(c, &st));
        OK(SerializedFMUstateSize(c, st, &size));
        fmi2Byte *bytes = malloc(size);
        OK(SerializeFMUstate(c, st, bytes, size));
        OK(DeSerializeFMUstate(c, bytes, size, &back));
        OK(SetFMUstate(c, back));
        OK(FreeFMUstate(c, &back));
        OK(FreeFMUstate(c, &st));
        free(bytes);
        fmi2Real nan = 0.0 / 0.0;
        if (nreal && SetReal(c, vr, 1, &nan) != fmi2Error) FAIL("NaN accepted");
        OK(Reset(c));
        OK(SetupExperiment(c, fmi2False, 0, 0, fmi2True, 1.0));
        OK(EnterInitializationMode(c));
        OK(ExitInitializationMode(c));
        OK(DoStep(c, 0, h, fmi2True));
        OK(Terminate(c));
        FreeInstance(c);
    }
    free(vr);
    free(x);
    if (argc == 9 && strcmp(argv[8], "dlclose") == 0) dlclose(lib);
    printf("cycles %ld messages %ld\nPASS\n", cycles, n_messages);
    return 0;
}
