/* The FMI 2.0 logger callback of the project's master.
 *
 * fmi2CallbackLogger is C-variadic (printf-style); stable Rust can call such a
 * function but cannot define one, so the master's logger lives here. It
 * formats the message with vsnprintf and hands the finished string to a sink
 * (a Rust function) found through the component environment, so every
 * message ends up with the instance that produced it. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*vdcs_master_sink)(void *ctx, const char *instance, int status, const char *category,
                                 const char *message);

/* Layout shared with `LogEnvironment` in src/ffi.rs. */
typedef struct {
    vdcs_master_sink sink;
    void *ctx;
} vdcs_master_env;

void vdcs_master_logger(void *env, const char *instance, int status, const char *category,
                        const char *format, ...) {
    char stack_buf[1024];
    char *buf = stack_buf;
    va_list args;
    int n;
    vdcs_master_env *e = (vdcs_master_env *)env;

    if (format == NULL) format = "";
    va_start(args, format);
    n = vsnprintf(stack_buf, sizeof stack_buf, format, args);
    va_end(args);
    if (n < 0) {
        buf = "(message could not be formatted)";
    } else if ((size_t)n >= sizeof stack_buf) {
        char *heap = (char *)malloc((size_t)n + 1);
        if (heap != NULL) {
            va_start(args, format);
            vsnprintf(heap, (size_t)n + 1, format, args);
            va_end(args);
            buf = heap;
        }
    }
    if (e != NULL && e->sink != NULL) {
        e->sink(e->ctx, instance ? instance : "", status, category ? category : "", buf);
    } else {
        fprintf(stderr, "[%s] %s: %s\n", instance ? instance : "?", category ? category : "", buf);
    }
    if (buf != stack_buf && n >= 0 && (size_t)n >= sizeof stack_buf) free(buf);
}
