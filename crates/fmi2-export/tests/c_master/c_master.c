/* A minimal FMI 2.0 Co-Simulation master in C, written against the
 * standard's function types only, loading an unpacked FMU with dlopen/dlsym
 * the way C masters do. Used by tests/c_master.rs on every FMU.
 *
 * usage: c_master DIR MODEL_IDENTIFIER GUID START STOP STEP NREAL NINT NBOOL NSTR [OPTION...]
 *   r:VR=X  i:VR=N  b:VR=0|1  s:VR=TEXT   set before initialization
 *   nan:VR        a Real input: setting NaN/INF between steps must be refused
 *   out:VR        a Real output: setting it between steps must be refused
 *
 * Prints "final <type> VR VALUE" lines (reals with 17 digits) and "PASS";
 * exits non-zero at the first failed check, printing "FAIL: why". */

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define FAIL(...) do { printf("FAIL: "); printf(__VA_ARGS__); printf("\n"); exit(1); } while (0)
#define CHECK(cond, ...) do { if (!(cond)) FAIL(__VA_ARGS__); } while (0)
#define OK(call) do { fmi2Status s_ = (call); CHECK(s_ <= fmi2Warning, "%s returned %d", #call, (int)s_); } while (0)
#define REFUSED(call) do { int e0_ = n_errors; fmi2Status s_ = (call); \
    CHECK(s_ == fmi2Error, "%s returned %d, expected fmi2Error", #call, (int)s_); \
    CHECK(n_errors > e0_, "%s returned fmi2Error without logging a reason", #call); } while (0)

/* The 34 functions, resolved by name. */
typedef struct {
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *GetRealOutputDerivatives;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetIntegerStatusTYPE *GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetStringStatusTYPE *GetStringStatus;
} Fmu;

static int n_errors = 0;
static int n_messages = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String format, ...) {
    char buf[4096];
    va_list args;
    (void)env;
    va_start(args, format);
    vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    n_messages++;
    if (status >= fmi2Error) n_errors++;
    fprintf(stderr, "[%s] %d %s: %s\n", name ? name : "?", (int)status, category ? category : "?", buf);
}

static void *resolve(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    CHECK(p != NULL, "symbol %s not found: %s", name, dlerror());
    return p;
}

#define RESOLVE(f) fmu.f = (fmi2##f##TYPE *)resolve(lib, "fmi2" #f); n_symbols++;

typedef struct { char type; fmi2ValueReference vr; const char *value; } Setting;

static Setting settings[64];
static int n_settings = 0;

static void apply_settings(Fmu *fmu, fmi2Component c) {
    for (int i = 0; i < n_settings; i++) {
        Setting *s = &settings[i];
        if (s->type == 'r') { fmi2Real x = strtod(s->value, NULL); OK(fmu->SetReal(c, &s->vr, 1, &x)); }
        if (s->type == 'i') { fmi2Integer x = atoi(s->value); OK(fmu->SetInteger(c, &s->vr, 1, &x)); }
        if (s->type == 'b') { fmi2Boolean x = atoi(s->value) != 0; OK(fmu->SetBoolean(c, &s->vr, 1, &x)); }
        if (s->type == 's') { fmi2String x = s->value; OK(fmu->SetString(c, &s->vr, 1, &x)); }
    }
}

/* Percent-encode a path into a file:/// URI. */
static void file_uri(const char *path, char *out, size_t n) {
    size_t k = (size_t)snprintf(out, n, "file://");
    for (const unsigned char *p = (const unsigned char *)path; *p && k + 4 < n; p++) {
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || strchr("/._-~", *p))
            out[k++] = (char)*p;
        else
            k += (size_t)snprintf(out + k, n - k, "%%%02X", *p);
    }
    out[k] = 0;
}

int main(int argc, char **argv) {
    if (argc < 11) {
        fprintf(stderr, "usage: c_master DIR ID GUID START STOP STEP NREAL NINT NBOOL NSTR [OPTION...]\n");
        return 2;
    }
    const char *dir = argv[1], *id = argv[2], *guid = argv[3];
    double start = atof(argv[4]), stop = atof(argv[5]), h = atof(argv[6]);
    size_t nreal = (size_t)atoi(argv[7]), nint = (size_t)atoi(argv[8]);
    size_t nbool = (size_t)atoi(argv[9]), nstr = (size_t)atoi(argv[10]);
    int nan_vr = -1, out_vr = -1;
    for (int a = 11; a < argc; a++) {
        if (strncmp(argv[a], "nan:", 4) == 0) { nan_vr = atoi(argv[a] + 4); continue; }
        if (strncmp(argv[a], "out:", 4) == 0) { out_vr = atoi(argv[a] + 4); continue; }
        char *eq = strchr(argv[a], '=');
        CHECK(argv[a][1] == ':' && eq && n_settings < 64, "bad option %s", argv[a]);
        settings[n_settings].type = argv[a][0];
        settings[n_settings].vr = (fmi2ValueReference)atoi(argv[a] + 2);
        settings[n_settings].value = eq + 1;
        n_settings++;
    }

    char so[4096];
    snprintf(so, sizeof so, "%s/binaries/linux64/%s.so", dir, id);
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    CHECK(lib != NULL, "dlopen %s: %s", so, dlerror());

    Fmu fmu;
    int n_symbols = 0;
    RESOLVE(GetTypesPlatform) RESOLVE(GetVersion) RESOLVE(SetDebugLogging) RESOLVE(Instantiate)
    RESOLVE(FreeInstance) RESOLVE(SetupExperiment) RESOLVE(EnterInitializationMode)
    RESOLVE(ExitInitializationMode) RESOLVE(Terminate) RESOLVE(Reset) RESOLVE(GetReal)
    RESOLVE(GetInteger) RESOLVE(GetBoolean) RESOLVE(GetString) RESOLVE(SetReal) RESOLVE(SetInteger)
    RESOLVE(SetBoolean) RESOLVE(SetString) RESOLVE(GetFMUstate) RESOLVE(SetFMUstate)
    RESOLVE(FreeFMUstate) RESOLVE(SerializedFMUstateSize) RESOLVE(SerializeFMUstate)
    RESOLVE(DeSerializeFMUstate) RESOLVE(GetDirectionalDerivative) RESOLVE(SetRealInputDerivatives)
    RESOLVE(GetRealOutputDerivatives) RESOLVE(DoStep) RESOLVE(CancelStep) RESOLVE(GetStatus)
    RESOLVE(GetRealStatus) RESOLVE(GetIntegerStatus) RESOLVE(GetBooleanStatus) RESOLVE(GetStringStatus)
    printf("symbols %d\n", n_symbols);
    CHECK(strcmp(fmu.GetVersion(), fmi2Version) == 0, "version %s", fmu.GetVersion());
    CHECK(strcmp(fmu.GetTypesPlatform(), fmi2TypesPlatform) == 0, "platform %s", fmu.GetTypesPlatform());

    char res[8192], resdir[4200];
    snprintf(resdir, sizeof resdir, "%s/resources", dir);
    file_uri(resdir, res, sizeof res);
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};

    /* Refusals at instantiation: wrong GUID, Model Exchange, bad URI. */
    int e0 = n_errors;
    CHECK(fmu.Instantiate("bad", fmi2CoSimulation, "{not-the-guid}", res, &cb, fmi2False, fmi2False) == NULL,
          "wrong GUID accepted");
    CHECK(fmu.Instantiate("me", fmi2ModelExchange, guid, res, &cb, fmi2False, fmi2False) == NULL,
          "Model Exchange accepted");
    CHECK(fmu.Instantiate("uri", fmi2CoSimulation, guid, "http://example.org/x", &cb, fmi2False, fmi2False) == NULL,
          "http resource location accepted");
    CHECK(n_errors == e0 + 3, "refused instantiations logged %d errors, expected 3", n_errors - e0);

    fmi2Component c = fmu.Instantiate("c_master", fmi2CoSimulation, guid, res, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "instantiation failed");
    const fmi2String bad_category[] = {"noSuchCategory"};
    REFUSED(fmu.SetDebugLogging(c, fmi2True, 1, bad_category));
    const fmi2String categories[] = {"logStatusWarning", "logStatusDiscard"};
    OK(fmu.SetDebugLogging(c, fmi2True, 2, categories));
    REFUSED(fmu.DoStep(c, start, h, fmi2True));            /* not initialized */
    REFUSED(fmu.GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, NULL));
    CHECK(fmu.SetupExperiment(NULL, fmi2False, 0, start, fmi2True, stop) == fmi2Error, "NULL instance accepted");

    OK(fmu.SetupExperiment(c, fmi2True, 1e-6, start, fmi2True, stop));
    apply_settings(&fmu, c);
    OK(fmu.EnterInitializationMode(c));
    OK(fmu.ExitInitializationMode(c));
    REFUSED(fmu.CancelStep(c));
    fmi2Integer pending;
    REFUSED(fmu.GetIntegerStatus(c, fmi2PendingStatus, &pending));

    fmi2ValueReference *rv = calloc(nreal + 1, sizeof *rv), *iv = calloc(nint + 1, sizeof *iv);
    fmi2ValueReference *bv = calloc(nbool + 1, sizeof *bv), *sv = calloc(nstr + 1, sizeof *sv);
    for (size_t k = 0; k < nreal; k++) rv[k] = (fmi2ValueReference)k;
    for (size_t k = 0; k < nint; k++) iv[k] = (fmi2ValueReference)k;
    for (size_t k = 0; k < nbool; k++) bv[k] = (fmi2ValueReference)k;
    for (size_t k = 0; k < nstr; k++) sv[k] = (fmi2ValueReference)k;

    long n = lround((stop - start) / h), half = n / 2;
    CHECK(n >= 2, "fewer than 2 steps");
    fmi2Real *first = calloc(nreal + 1, sizeof(fmi2Real));
    fmi2Real *trace = calloc((size_t)(n - half) * nreal + 1, sizeof(fmi2Real));
    fmi2Real *again = calloc((size_t)(n - half) * nreal + 1, sizeof(fmi2Real));
    fmi2Byte *bytes = NULL;
    size_t size = 0;

    for (long k = 0; k < n; k++) {
        double t = start + (double)k * h;
        if (k == half) {
            fmi2FMUstate st = NULL;
            OK(fmu.GetFMUstate(c, &st));
            OK(fmu.SerializedFMUstateSize(c, st, &size));
            bytes = malloc(size);
            REFUSED(fmu.SerializeFMUstate(c, st, bytes, size - 1));
            OK(fmu.SerializeFMUstate(c, st, bytes, size));
            OK(fmu.FreeFMUstate(c, &st));
            CHECK(st == NULL, "FreeFMUstate left the pointer set");
            if (out_vr >= 0) {
                fmi2ValueReference o = (fmi2ValueReference)out_vr;
                fmi2Real one = 1.0;
                REFUSED(fmu.SetReal(c, &o, 1, &one));
            }
            if (nan_vr >= 0) {
                fmi2ValueReference u = (fmi2ValueReference)nan_vr;
                fmi2Real bad[2] = {NAN, INFINITY};
                REFUSED(fmu.SetReal(c, &u, 1, &bad[0]));
                REFUSED(fmu.SetReal(c, &u, 1, &bad[1]));
            }
        }
        REFUSED(fmu.DoStep(c, t + 0.5 * h, h, fmi2True));    /* wrong communication point */
        OK(fmu.DoStep(c, t, h, fmi2True));
        if (nreal && k >= half) OK(fmu.GetReal(c, rv, nreal, trace + (size_t)(k - half) * nreal));
    }

    fmi2Real last_time = 0;
    fmi2Boolean terminated = fmi2True;
    OK(fmu.GetRealStatus(c, fmi2LastSuccessfulTime, &last_time));
    OK(fmu.GetBooleanStatus(c, fmi2Terminated, &terminated));
    CHECK(fabs(last_time - stop) <= 1e-9 * fabs(stop) + 1e-12, "last successful time %g, stop %g", last_time, stop);
    CHECK(!terminated, "terminated after a complete run");
    REFUSED(fmu.DoStep(c, stop, h, fmi2True));               /* past the stop time */

    fmi2Real *r = calloc(nreal + 1, sizeof *r);
    fmi2Integer *iw = calloc(nint + 1, sizeof *iw);
    fmi2Boolean *bw = calloc(nbool + 1, sizeof *bw);
    fmi2String *sw = calloc(nstr + 1, sizeof *sw);
    if (nreal) OK(fmu.GetReal(c, rv, nreal, r));
    if (nint) OK(fmu.GetInteger(c, iv, nint, iw));
    if (nbool) OK(fmu.GetBoolean(c, bv, nbool, bw));
    if (nstr) OK(fmu.GetString(c, sv, nstr, sw));
    for (size_t k = 0; k < nreal; k++) printf("final real %zu %.17g\n", k, r[k]);
    for (size_t k = 0; k < nint; k++) printf("final integer %zu %d\n", k, iw[k]);
    for (size_t k = 0; k < nbool; k++) printf("final boolean %zu %d\n", k, bw[k]);
    for (size_t k = 0; k < nstr; k++) printf("final string %zu %s\n", k, sw[k]);
    fmi2ValueReference bad_vr = (fmi2ValueReference)(nreal + 1000);
    REFUSED(fmu.GetReal(c, &bad_vr, 1, r));

    /* Restore the state of the half-way point and run the second half again. */
    fmi2FMUstate restored = NULL;
    OK(fmu.DeSerializeFMUstate(c, bytes, size, &restored));
    bytes[0] ^= 0x55;
    fmi2FMUstate bad_state = NULL;
    REFUSED(fmu.DeSerializeFMUstate(c, bytes, size, &bad_state));
    OK(fmu.SetFMUstate(c, restored));
    OK(fmu.FreeFMUstate(c, &restored));
    for (long k = half; k < n; k++) {
        OK(fmu.DoStep(c, start + (double)k * h, h, fmi2True));
        if (nreal) OK(fmu.GetReal(c, rv, nreal, again + (size_t)(k - half) * nreal));
    }
    CHECK(memcmp(trace, again, (size_t)(n - half) * nreal * sizeof(fmi2Real)) == 0,
          "restored run differs from the original");
    printf("restored %ld steps bit for bit\n", n - half);

    OK(fmu.Terminate(c));
    REFUSED(fmu.DoStep(c, stop, h, fmi2True));
    if (nreal) REFUSED(fmu.SetReal(c, rv, 1, r));      /* nothing may be set after Terminate */

    /* Reset: back to start values; the first step must be the same as in a fresh run. */
    OK(fmu.Reset(c));
    if (nreal) REFUSED(fmu.GetReal(c, rv, 1, r));      /* nothing to read before initialization */
    OK(fmu.SetupExperiment(c, fmi2True, 1e-6, start, fmi2True, stop));
    apply_settings(&fmu, c);
    OK(fmu.EnterInitializationMode(c));
    OK(fmu.ExitInitializationMode(c));
    OK(fmu.DoStep(c, start, h, fmi2True));
    if (nreal) OK(fmu.GetReal(c, rv, nreal, first));

    fmi2Component fresh = fmu.Instantiate("fresh", fmi2CoSimulation, guid, res, &cb, fmi2False, fmi2False);
    CHECK(fresh != NULL, "second instance failed");
    OK(fmu.SetupExperiment(fresh, fmi2True, 1e-6, start, fmi2True, stop));
    apply_settings(&fmu, fresh);
    OK(fmu.EnterInitializationMode(fresh));
    OK(fmu.ExitInitializationMode(fresh));
    OK(fmu.DoStep(fresh, start, h, fmi2True));
    if (nreal) OK(fmu.GetReal(fresh, rv, nreal, r));
    CHECK(memcmp(first, r, nreal * sizeof(fmi2Real)) == 0, "first step after Reset differs from a fresh instance");
    printf("reset reproduces a fresh instance\n");
    OK(fmu.Terminate(fresh));
    fmu.FreeInstance(fresh);

    OK(fmu.Terminate(c));
    fmu.FreeInstance(c);
    fmu.FreeInstance(NULL);
    free(bytes); free(rv); free(iv); free(bv); free(sv); free(r); free(iw); free(bw); free(sw);
    free(first); free(trace); free(again);
    dlclose(lib);
    printf("messages %d errors %d\n", n_messages, n_errors);
    printf("PASS\n");
    return 0;
}
