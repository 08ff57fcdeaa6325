/* The host side of the FMI 2.0 logger callback, for the arcc master.
 *
 * fmi2CallbackLogger is printf-style and variadic, which stable Rust cannot define. This
 * function formats the message with vsnprintf and hands the finished string to the Rust sink
 * whose pointer is the first field of the component environment (see src/master/logger.rs),
 * so no C code calls a Rust symbol by name. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*arcc_log_sink)(void *env, const char *instance, int status,
                              const char *category, const char *message);

/* The layout of the Rust `LogEnv`: the sink comes first. */
typedef struct {
    arcc_log_sink sink;
} arcc_log_env;

void arcc_master_logger(void *env, const char *instance, int status, const char *category,
                        const char *fmt, ...) {
    char small[1024];
    char *buf = small;
    va_list ap;
    int n;
    if (env == NULL || fmt == NULL) {
        return;
    }
    va_start(ap, fmt);
    n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0) {
        buf = "(unformattable log message)";
    } else if ((size_t)n >= sizeof small) {
        char *big = malloc((size_t)n + 1);
        if (big != NULL) {
            va_start(ap, fmt);
            vsnprintf(big, (size_t)n + 1, fmt, ap);
            va_end(ap);
            buf = big;
        }
    }
    ((arcc_log_env *)env)->sink(env, instance, status, category, buf);
    if (buf != small && n >= 0 && (size_t)n >= sizeof small) {
        free(buf);
    }
}
