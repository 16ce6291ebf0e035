/*
 * The fmi2CallbackLogger handed to every FMU instance. It is C-variadic (printf-like), which
 * stable Rust cannot define, so this shim formats the message with vsnprintf and forwards the
 * finished string to fmi_import_log_sink, defined in Rust (src/log.rs).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void fmi_import_log_sink(void *env, const char *instance_name, int status,
                          const char *category, const char *message);

void fmi_import_logger(void *env, const char *instance_name, int status,
                        const char *category, const char *message, ...) {
    char stack_buf[512];
    va_list args;
    int n;

    if (message == NULL) {
        fmi_import_log_sink(env, instance_name, status, category, "");
        return;
    }
    va_start(args, message);
    n = vsnprintf(stack_buf, sizeof stack_buf, message, args);
    va_end(args);
    if (n < 0) {
        /* Bad format: pass the raw format string on rather than lose the message. */
        fmi_import_log_sink(env, instance_name, status, category, message);
    } else if ((size_t)n < sizeof stack_buf) {
        fmi_import_log_sink(env, instance_name, status, category, stack_buf);
    } else {
        /* Long message: format again into a buffer of the exact size. */
        char *heap_buf = malloc((size_t)n + 1);
        if (heap_buf == NULL) {
            stack_buf[sizeof stack_buf - 1] = '\0';
            fmi_import_log_sink(env, instance_name, status, category, stack_buf);
            return;
        }
        va_start(args, message);
        vsnprintf(heap_buf, (size_t)n + 1, message, args);
        va_end(args);
        fmi_import_log_sink(env, instance_name, status, category, heap_buf);
        free(heap_buf);
    }
}
