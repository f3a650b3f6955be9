/* A minimal FMI 3.0 Co-Simulation master in C, written against the
 * standard's headers (tests/c_master3/include, unchanged from the FMI
 * standard v3.0.2), loading an unpacked FMU with dlopen/dlsym the way C
 * masters do. Used by tests/c_master3.rs on every FMI 3.0 FMU.
 *
 * usage: c_master3 DIR MODEL_IDENTIFIER TOKEN START STOP STEP
 *                  NFLOAT64 NINT32 NBOOL NSTRING INT32_BASE BOOL_BASE STRING_BASE TIME_VR [OPTION...]
 *   f:VR=X  i:VR=N  b:VR=0|1  s:VR=TEXT   set before initialization (3.0 value references)
 *   nan:VR        a Float64 input: setting NaN/INF in Step Mode must be refused
 *   out:VR        a Float64 output: setting it in Step Mode must be refused
 *
 * The Float64 variables have value references 0..NFLOAT64-1, the Int32
 * ones INT32_BASE.., and so on (what the FMU's modelDescription.xml says).
 * Prints "final <type> VR VALUE" lines (Float64 with 17 digits) and "PASS";
 * exits non-zero at the first failed check, printing "FAIL: why".
 *
 * With C_MASTER3_KEEP_LOADED set the library is not dlclose'd at the end
 * (as tests/c_master/c_cycles.c without "dlclose"): the model tables it
 * builds once stay reachable, so under valgrind every "lost" block is a
 * leak of the calls, not the unloaded library's statics. */

#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define FAIL(...) do { printf("FAIL: "); printf(__VA_ARGS__); printf("\n"); exit(1); } while (0)
#define CHECK(cond, ...) do { if (!(cond)) FAIL(__VA_ARGS__); } while (0)
#define OK(call) do { fmi3Status s_ = (call); CHECK(s_ <= fmi3Warning, "%s returned %d", #call, (int)s_); } while (0)
#define REFUSED(call) do { int e0_ = n_errors; fmi3Status s_ = (call); \
    CHECK(s_ == fmi3Error, "%s returned %d, expected fmi3Error", #call, (int)s_); \
    CHECK(n_errors > e0_, "%s returned fmi3Error without logging a reason", #call); } while (0)

static int n_errors = 0;
static int n_messages = 0;

/* FMI 3.0's logger: not variadic, the message is ready-made. */
static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    n_messages++;
    if (status >= fmi3Error) n_errors++;
    fprintf(stderr, "[%s] %d %s: %s\n", env ? (const char *)env : "?", (int)status,
            category ? category : "?", message ? message : "?");
}

static void *lib;
static int n_symbols = 0;

static void *resolve(const char *name) {
    void *p = dlsym(lib, name);
    CHECK(p != NULL, "symbol %s not found: %s", name, dlerror());
    n_symbols++;
    return p;
}

/* Every function of fmi3Functions.h, resolved by name: a master may load
 * any of them (fmpy's FMU3Slave resolves them all). */
static const char *const ALL[] = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange", "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution", "fmi3FreeInstance", "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate", "fmi3Reset", "fmi3GetFloat32",
    "fmi3GetFloat64", "fmi3GetInt8", "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16", "fmi3GetInt32",
    "fmi3GetUInt32", "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString", "fmi3GetBinary",
    "fmi3GetClock", "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8", "fmi3SetInt16",
    "fmi3SetUInt16", "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64", "fmi3SetUInt64", "fmi3SetBoolean",
    "fmi3SetString", "fmi3SetBinary", "fmi3SetClock", "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode", "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction", "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates", "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates", "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition",
};

#define F(name) static fmi3##name##TYPE *name;
F(GetVersion) F(SetDebugLogging) F(InstantiateModelExchange) F(InstantiateCoSimulation) F(FreeInstance)
F(EnterInitializationMode) F(ExitInitializationMode) F(EnterEventMode) F(Terminate) F(Reset)
F(GetFloat64) F(GetInt32) F(GetBoolean) F(GetString) F(SetFloat64) F(SetInt32) F(SetBoolean) F(SetString)
F(GetFloat32) F(GetInt8) F(GetFMUState) F(SetFMUState) F(FreeFMUState) F(SerializedFMUStateSize)
F(SerializeFMUState) F(DeserializeFMUState) F(GetDirectionalDerivative) F(EnterConfigurationMode)
F(EnterStepMode) F(DoStep) F(SetTime) F(GetIntervalDecimal)
#undef F
#define R(name) name = (fmi3##name##TYPE *)dlsym(lib, "fmi3" #name);

typedef struct { char type; fmi3ValueReference vr; const char *value; } Setting;

static Setting settings[64];
static int n_settings = 0;

static void apply_settings(fmi3Instance c) {
    for (int i = 0; i < n_settings; i++) {
        Setting *s = &settings[i];
        if (s->type == 'f') { fmi3Float64 x = strtod(s->value, NULL); OK(SetFloat64(c, &s->vr, 1, &x, 1)); }
        if (s->type == 'i') { fmi3Int32 x = atoi(s->value); OK(SetInt32(c, &s->vr, 1, &x, 1)); }
        if (s->type == 'b') { fmi3Boolean x = atoi(s->value) != 0; OK(SetBoolean(c, &s->vr, 1, &x, 1)); }
        if (s->type == 's') { fmi3String x = s->value; OK(SetString(c, &s->vr, 1, &x, 1)); }
    }
}

static fmi3Instance instantiate(const char *name, const char *token, const char *res, fmi3Boolean event_mode) {
    return InstantiateCoSimulation(name, token, res, fmi3False, fmi3True, event_mode, fmi3False, NULL, 0,
                                   (fmi3InstanceEnvironment)name, log_message, NULL);
}

/* One step with every out-argument, which must all be written. */
static fmi3Status step(fmi3Instance c, double t, double h, fmi3Boolean *terminate, double *last) {
    fmi3Boolean event = fmi3True, early = fmi3True;
    *terminate = fmi3True;
    *last = -1;
    fmi3Status s = DoStep(c, t, h, fmi3True, &event, terminate, &early, last);
    if (s <= fmi3Warning)
        CHECK(!event && !early, "DoStep: eventHandlingNeeded %d, earlyReturn %d", event, early);
    return s;
}

int main(int argc, char **argv) {
    if (argc < 15) {
        fprintf(stderr, "usage: c_master3 DIR ID TOKEN START STOP STEP NF64 NI32 NBOOL NSTR I32BASE BOOLBASE STRBASE TIMEVR [OPTION...]\n");
        return 2;
    }
    const char *dir = argv[1], *id = argv[2], *token = argv[3];
    double start = atof(argv[4]), stop = atof(argv[5]), h = atof(argv[6]);
    size_t nreal = (size_t)atoi(argv[7]), nint = (size_t)atoi(argv[8]);
    size_t nbool = (size_t)atoi(argv[9]), nstr = (size_t)atoi(argv[10]);
    fmi3ValueReference int_base = (fmi3ValueReference)atol(argv[11]), bool_base = (fmi3ValueReference)atol(argv[12]);
    fmi3ValueReference str_base = (fmi3ValueReference)atol(argv[13]), time_vr = (fmi3ValueReference)atol(argv[14]);
    int nan_vr = -1, out_vr = -1;
    for (int a = 15; a < argc; a++) {
        if (strncmp(argv[a], "nan:", 4) == 0) { nan_vr = atoi(argv[a] + 4); continue; }
        if (strncmp(argv[a], "out:", 4) == 0) { out_vr = atoi(argv[a] + 4); continue; }
        char *eq = strchr(argv[a], '=');
        CHECK(argv[a][1] == ':' && eq && n_settings < 64, "bad option %s", argv[a]);
        settings[n_settings].type = argv[a][0];
        settings[n_settings].vr = (fmi3ValueReference)atol(argv[a] + 2);
        settings[n_settings].value = eq + 1;
        n_settings++;
    }

    char so[4096];
    snprintf(so, sizeof so, "%s/binaries/x86_64-linux/%s.so", dir, id);
    lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    CHECK(lib != NULL, "dlopen %s: %s", so, dlerror());
    for (size_t k = 0; k < sizeof ALL / sizeof ALL[0]; k++) resolve(ALL[k]);
    printf("symbols %d\n", n_symbols);
    R(GetVersion) R(SetDebugLogging) R(InstantiateModelExchange) R(InstantiateCoSimulation) R(FreeInstance)
    R(EnterInitializationMode) R(ExitInitializationMode) R(EnterEventMode) R(Terminate) R(Reset)
    R(GetFloat64) R(GetInt32) R(GetBoolean) R(GetString) R(SetFloat64) R(SetInt32) R(SetBoolean) R(SetString)
    R(GetFloat32) R(GetInt8) R(GetFMUState) R(SetFMUState) R(FreeFMUState) R(SerializedFMUStateSize)
    R(SerializeFMUState) R(DeserializeFMUState) R(GetDirectionalDerivative) R(EnterConfigurationMode)
    R(EnterStepMode) R(DoStep) R(SetTime) R(GetIntervalDecimal)
    CHECK(strcmp(GetVersion(), fmi3Version) == 0, "version %s", GetVersion());

    /* resourcePath: a native path with a trailing separator, not a URI. */
    char res[4200], uri[4300];
    snprintf(res, sizeof res, "%s/resources/", dir);
    snprintf(uri, sizeof uri, "file://%s/resources/", dir);

    /* Refusals at instantiation: wrong token, event mode, a URI, Model Exchange. */
    int e0 = n_errors;
    CHECK(instantiate("bad", "{not-the-token}", res, fmi3False) == NULL, "wrong token accepted");
    CHECK(instantiate("event", token, res, fmi3True) == NULL, "eventModeUsed accepted without hasEventMode");
    CHECK(instantiate("uri", token, uri, fmi3False) == NULL, "a file: URI accepted as resourcePath");
    CHECK(instantiate("", token, res, fmi3False) == NULL, "an empty instanceName accepted");
    CHECK(InstantiateModelExchange("me", token, res, fmi3False, fmi3True, NULL, log_message) == NULL,
          "Model Exchange accepted");
    CHECK(n_errors == e0 + 5, "refused instantiations logged %d errors, expected 5", n_errors - e0);

    /* loggingOn = false: the FMU must not call the logger at all. */
    fmi3Instance c = InstantiateCoSimulation("c_master3", token, res, fmi3False, fmi3False, fmi3False, fmi3False,
                                             NULL, 0, (fmi3InstanceEnvironment) "c_master3", log_message, NULL);
    CHECK(c != NULL, "instantiation failed");
    int m0 = n_messages;
    CHECK(DoStep(c, start, h, fmi3True, NULL, NULL, NULL, NULL) == fmi3Error, "DoStep before initialization");
    CHECK(n_messages == m0, "the FMU logged with loggingOn = false");
    const fmi3String bad_category[] = {"noSuchCategory"};
    CHECK(SetDebugLogging(c, fmi3True, 1, bad_category) == fmi3Error, "unknown category accepted");
    /* Only errors from now on (categories narrow what is logged). */
    const fmi3String errors_only[] = {"logStatusError"};
    OK(SetDebugLogging(c, fmi3True, 1, errors_only));
    fmi3Boolean terminate = fmi3False;
    double last = 0;
    REFUSED(step(c, start, h, &terminate, &last));                /* not initialized */
    REFUSED(GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, 0, NULL, 0));
    REFUSED(EnterEventMode(c));
    REFUSED(EnterConfigurationMode(c));
    REFUSED(SetTime(c, start));
    REFUSED(GetIntervalDecimal(c, NULL, 0, NULL, NULL));
    CHECK(EnterInitializationMode(NULL, fmi3False, 0, start, fmi3True, stop) == fmi3Error, "NULL instance accepted");
    REFUSED(EnterInitializationMode(c, fmi3False, 0, start, fmi3True, start - 1)); /* stop before start */

    apply_settings(c);
    OK(EnterInitializationMode(c, fmi3True, 1e-6, start, fmi3True, stop));
    OK(ExitInitializationMode(c));
    REFUSED(EnterStepMode(c)); /* no event mode: already in Step Mode */
    fmi3Float64 now = -1;
    OK(GetFloat64(c, &time_vr, 1, &now, 1));
    CHECK(now == start, "time %g after initialization, start %g", now, start);
    fmi3Float32 f32;
    fmi3ValueReference zero = 0;
    REFUSED(GetFloat32(c, &zero, 1, &f32, 1));
    OK(GetInt8(c, NULL, 0, NULL, 0)); /* no value reference: nothing to do */

    fmi3ValueReference *rv = calloc(nreal + 1, sizeof *rv), *iv = calloc(nint + 1, sizeof *iv);
    fmi3ValueReference *bv = calloc(nbool + 1, sizeof *bv), *sv = calloc(nstr + 1, sizeof *sv);
    for (size_t k = 0; k < nreal; k++) rv[k] = (fmi3ValueReference)k;
    for (size_t k = 0; k < nint; k++) iv[k] = int_base + (fmi3ValueReference)k;
    for (size_t k = 0; k < nbool; k++) bv[k] = bool_base + (fmi3ValueReference)k;
    for (size_t k = 0; k < nstr; k++) sv[k] = str_base + (fmi3ValueReference)k;
    if (nreal) {
        fmi3Float64 two[2];
        REFUSED(GetFloat64(c, rv, 1, two, 2)); /* nValues must equal nValueReferences */
        if (nint) REFUSED(GetFloat64(c, iv, 1, two, 1)); /* an Int32 reference is no Float64 */
    }

    long n = lround((stop - start) / h), half = n / 2;
    CHECK(n >= 2, "fewer than 2 steps");
    fmi3Float64 *first = calloc(nreal + 1, sizeof(fmi3Float64));
    fmi3Float64 *trace = calloc((size_t)(n - half) * nreal + 1, sizeof(fmi3Float64));
    fmi3Float64 *again = calloc((size_t)(n - half) * nreal + 1, sizeof(fmi3Float64));
    fmi3Byte *bytes = NULL;
    size_t size = 0;

    for (long k = 0; k < n; k++) {
        double t = start + (double)k * h;
        if (k == half) {
            fmi3FMUState st = NULL;
            OK(GetFMUState(c, &st));
            OK(SerializedFMUStateSize(c, st, &size));
            bytes = malloc(size);
            REFUSED(SerializeFMUState(c, st, bytes, size - 1));
            OK(SerializeFMUState(c, st, bytes, size));
            OK(FreeFMUState(c, &st));
            CHECK(st == NULL, "FreeFMUState left the pointer set");
            fmi3Float64 one = 1.0;
            REFUSED(SetFloat64(c, &time_vr, 1, &one, 1));
            if (out_vr >= 0) {
                fmi3ValueReference o = (fmi3ValueReference)out_vr;
                REFUSED(SetFloat64(c, &o, 1, &one, 1));
            }
            if (nan_vr >= 0) {
                fmi3ValueReference u = (fmi3ValueReference)nan_vr;
                fmi3Float64 bad[2] = {NAN, INFINITY};
                REFUSED(SetFloat64(c, &u, 1, &bad[0], 1));
                REFUSED(SetFloat64(c, &u, 1, &bad[1], 1));
            }
            fmi3Boolean ev, tm, er;
            REFUSED(DoStep(c, t, h, fmi3True, &ev, &tm, &er, NULL)); /* an out-argument NULL */
        }
        REFUSED(step(c, t + 0.5 * h, h, &terminate, &last));    /* wrong communication point */
        OK(step(c, t, h, &terminate, &last));
        CHECK(!terminate, "terminateSimulation after a complete step");
        CHECK(fabs(last - (t + h)) <= 1e-9 * fabs(t + h) + 1e-12, "lastSuccessfulTime %g, expected %g", last, t + h);
        if (nreal && k >= half) OK(GetFloat64(c, rv, nreal, trace + (size_t)(k - half) * nreal, nreal));
    }
    OK(GetFloat64(c, &time_vr, 1, &now, 1));
    CHECK(fabs(now - stop) <= 1e-9 * fabs(stop) + 1e-12, "time %g at the end, stop %g", now, stop);
    REFUSED(step(c, stop, h, &terminate, &last));               /* past the stop time */

    fmi3Float64 *r = calloc(nreal + 1, sizeof *r);
    fmi3Int32 *iw = calloc(nint + 1, sizeof *iw);
    fmi3Boolean *bw = calloc(nbool + 1, sizeof *bw);
    fmi3String *sw = calloc(nstr + 1, sizeof *sw);
    if (nreal) OK(GetFloat64(c, rv, nreal, r, nreal));
    if (nint) OK(GetInt32(c, iv, nint, iw, nint));
    if (nbool) OK(GetBoolean(c, bv, nbool, bw, nbool));
    if (nstr) OK(GetString(c, sv, nstr, sw, nstr));
    for (size_t k = 0; k < nreal; k++) printf("final float64 %u %.17g\n", rv[k], r[k]);
    for (size_t k = 0; k < nint; k++) printf("final int32 %u %d\n", iv[k], iw[k]);
    for (size_t k = 0; k < nbool; k++) printf("final boolean %u %d\n", bv[k], (int)bw[k]);
    for (size_t k = 0; k < nstr; k++) printf("final string %u %s\n", sv[k], sw[k]);
    fmi3ValueReference bad_vr = (fmi3ValueReference)(nreal + 1000);
    REFUSED(GetFloat64(c, &bad_vr, 1, r, 1));

    /* Restore the state of the half-way point and run the second half again. */
    fmi3FMUState restored = NULL;
    OK(DeserializeFMUState(c, bytes, size, &restored));
    bytes[0] ^= 0x55;
    fmi3FMUState bad_state = NULL;
    REFUSED(DeserializeFMUState(c, bytes, size, &bad_state));
    OK(SetFMUState(c, restored));
    OK(FreeFMUState(c, &restored));
    for (long k = half; k < n; k++) {
        OK(step(c, start + (double)k * h, h, &terminate, &last));
        if (nreal) OK(GetFloat64(c, rv, nreal, again + (size_t)(k - half) * nreal, nreal));
    }
    CHECK(memcmp(trace, again, (size_t)(n - half) * nreal * sizeof(fmi3Float64)) == 0,
          "restored run differs from the original");
    printf("restored %ld steps bit for bit\n", n - half);

    OK(Terminate(c));
    REFUSED(step(c, stop, h, &terminate, &last));
    if (nreal) REFUSED(SetFloat64(c, rv, 1, r, 1));      /* nothing may be set after Terminate */

    /* Reset: back to start values; the first step must be the same as in a fresh run. */
    OK(Reset(c));
    if (nreal) REFUSED(GetFloat64(c, rv, 1, r, 1));      /* nothing to read before initialization */
    apply_settings(c);
    OK(EnterInitializationMode(c, fmi3True, 1e-6, start, fmi3True, stop));
    OK(ExitInitializationMode(c));
    OK(step(c, start, h, &terminate, &last));
    if (nreal) OK(GetFloat64(c, rv, nreal, first, nreal));

    fmi3Instance fresh = instantiate("fresh", token, NULL, fmi3False); /* NULL: no resource path */
    CHECK(fresh != NULL, "second instance failed");
    apply_settings(fresh);
    OK(EnterInitializationMode(fresh, fmi3True, 1e-6, start, fmi3True, stop));
    OK(ExitInitializationMode(fresh));
    OK(step(fresh, start, h, &terminate, &last));
    if (nreal) OK(GetFloat64(fresh, rv, nreal, r, nreal));
    CHECK(memcmp(first, r, nreal * sizeof(fmi3Float64)) == 0, "first step after Reset differs from a fresh instance");
    printf("reset reproduces a fresh instance\n");
    OK(Terminate(fresh));
    FreeInstance(fresh);

    OK(Terminate(c));
    FreeInstance(c);
    FreeInstance(NULL);
    free(bytes); free(rv); free(iv); free(bv); free(sv); free(r); free(iw); free(bw); free(sw);
    free(first); free(trace); free(again);
    if (!getenv("C_MASTER3_KEEP_LOADED")) dlclose(lib);
    printf("messages %d errors %d\n", n_messages, n_errors);
    printf("PASS\n");
    return 0;
}
