/* The FMI 2.0 logger is C-variadic (printf-style). Rust cannot define such a function on
 * stable, so this shim formats the message and forwards the finished string to a Rust sink.
 * componentEnvironment points to a bridge_cosim_log_target.
 *
 * The format comes from the FMU and is not trusted: an FMU that passes a message holding a
 * stray "%s" as the format (and no argument) would make vsnprintf read a garbage pointer and
 * kill the master. So the shim walks the format itself, one conversion at a time, and
 * formats each with snprintf and its one argument: "%n" is never honoured (its argument is
 * consumed, nothing is written), an unknown conversion ends the interpretation (the rest is
 * copied as text), and the string of a "%s" is first copied through a pipe, which the kernel
 * checks (EFAULT) instead of the process faulting: an argument that is no readable string
 * prints as "(invalid string argument)". Numbers read from a missing argument are garbage
 * but harmless. Each string argument is read up to STRING_MAX bytes, the message up to
 * MESSAGE_MAX bytes. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void (*bridge_cosim_log_sink)(void *user, const char *instance, int status,
                                      const char *category, const char *message);

struct bridge_cosim_log_target {
    bridge_cosim_log_sink sink;
    void *user;
};

enum { STRING_MAX = 65536, MESSAGE_MAX = 1 << 20, SPEC_MAX = 64 };

struct text {
    char *data;
    size_t len, cap;
    int failed;
};

static void append(struct text *t, const char *s, size_t n) {
    if (t->failed || t->len >= MESSAGE_MAX || n == 0) return;
    if (n > MESSAGE_MAX - t->len) n = MESSAGE_MAX - t->len;
    if (t->len + n + 1 > t->cap) {
        size_t cap = t->cap ? t->cap : 256;
        while (cap < t->len + n + 1) cap *= 2;
        char *grown = realloc(t->data, cap);
        if (grown == NULL) {
            t->failed = 1;
            return;
        }
        t->data = grown;
        t->cap = cap;
    }
    memcpy(t->data + t->len, s, n);
    t->len += n;
    t->data[t->len] = '\0';
}

/* snprintf one conversion into the text (spec is a complete "%...c"). */
#define APPEND_FORMATTED(t, spec, value)                                    \
    do {                                                                    \
        char small[256];                                                    \
        int needed = snprintf(small, sizeof small, spec, value);            \
        if (needed < 0) break;                                              \
        if ((size_t)needed < sizeof small) {                                \
            append(t, small, (size_t)needed);                               \
        } else if ((size_t)needed <= MESSAGE_MAX) {                         \
            char *big = malloc((size_t)needed + 1);                         \
            if (big == NULL) break;                                         \
            snprintf(big, (size_t)needed + 1, spec, value);                 \
            append(t, big, (size_t)needed);                                 \
            free(big);                                                      \
        }                                                                   \
    } while (0)

/* Copy the NUL-terminated string at p (at most STRING_MAX bytes) into a new buffer, reading
 * it through a pipe so that unreadable memory is an error, not a fault. NULL if it cannot. */
static char *safe_string(const char *p) {
    int fds[2];
    if (p == NULL || pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) return NULL;
    char *copy = malloc(STRING_MAX + 1);
    size_t len = 0;
    int ok = copy != NULL;
    while (ok && len < STRING_MAX) {
        /* One chunk, never across a page boundary: a page is readable or it is not. */
        uintptr_t at = (uintptr_t)(p + len);
        size_t chunk = 4096 - (at % 4096);
        if (chunk > STRING_MAX - len) chunk = STRING_MAX - len;
        ssize_t written = write(fds[1], p + len, chunk);
        if (written <= 0) {
            ok = 0; /* EFAULT: not readable */
            break;
        }
        ssize_t got = read(fds[0], copy + len, (size_t)written);
        if (got != written) {
            ok = 0;
            break;
        }
        void *nul = memchr(copy + len, '\0', (size_t)got);
        len += (size_t)got;
        if (nul != NULL) break;
    }
    close(fds[0]);
    close(fds[1]);
    if (!ok) {
        free(copy);
        return NULL;
    }
    copy[len < STRING_MAX ? len : STRING_MAX] = '\0';
    return copy;
}

static void format_message(struct text *out, const char *format, va_list args) {
    const char *p = format;
    while (*p) {
        const char *percent = strchr(p, '%');
        if (percent == NULL) {
            append(out, p, strlen(p));
            return;
        }
        append(out, p, (size_t)(percent - p));
        const char *q = percent + 1;
        if (*q == '%') {
            append(out, "%", 1);
            p = q + 1;
            continue;
        }
        /* %[flags][width][.precision][length]conversion, '*' resolved to numbers. */
        char spec[SPEC_MAX];
        size_t n = 0;
        spec[n++] = '%';
        while (*q && strchr("-+ #0'", *q) && n < 8) spec[n++] = *q++;
        if (*q == '*') {
            n += (size_t)snprintf(spec + n, SPEC_MAX - n, "%d", va_arg(args, int));
            q++;
        } else {
            while (*q >= '0' && *q <= '9' && n < 24) spec[n++] = *q++;
        }
        if (*q == '.') {
            spec[n++] = *q++;
            if (*q == '*') {
                n += (size_t)snprintf(spec + n, SPEC_MAX - n, "%d", va_arg(args, int));
                q++;
            } else {
                while (*q >= '0' && *q <= '9' && n < 40) spec[n++] = *q++;
            }
        }
        char length[3] = {0};
        size_t ln = 0;
        while (*q && strchr("hljztLq", *q) && ln < 2) length[ln++] = *q++;
        char conversion = *q;
        if (conversion == '\0' || n + ln + 2 > SPEC_MAX ||
            !strchr("diouxXeEfFgGaAcspn", conversion)) {
            /* Not a conversion this shim knows: the rest is text. */
            append(out, percent, strlen(percent));
            return;
        }
        memcpy(spec + n, length, ln);
        n += ln;
        spec[n++] = conversion;
        spec[n] = '\0';
        int is_long = ln == 1 && (length[0] == 'l' || length[0] == 'q');
        int is_long_long = (ln == 2 && length[0] == 'l') ||
                           (ln == 1 && (length[0] == 'q' || length[0] == 'j'));
        int is_size = ln == 1 && (length[0] == 'z' || length[0] == 't');
        switch (conversion) {
        case 'd':
        case 'i':
            if (is_long_long) APPEND_FORMATTED(out, spec, va_arg(args, long long));
            else if (is_long) APPEND_FORMATTED(out, spec, va_arg(args, long));
            else if (is_size) APPEND_FORMATTED(out, spec, va_arg(args, ptrdiff_t));
            else APPEND_FORMATTED(out, spec, va_arg(args, int));
            break;
        case 'o':
        case 'u':
        case 'x':
        case 'X':
            if (is_long_long) APPEND_FORMATTED(out, spec, va_arg(args, unsigned long long));
            else if (is_long) APPEND_FORMATTED(out, spec, va_arg(args, unsigned long));
            else if (is_size) APPEND_FORMATTED(out, spec, va_arg(args, size_t));
            else APPEND_FORMATTED(out, spec, va_arg(args, unsigned int));
            break;
        case 'c':
            APPEND_FORMATTED(out, spec, va_arg(args, int));
            break;
        case 'p':
            APPEND_FORMATTED(out, spec, va_arg(args, void *));
            break;
        case 'n':
            (void)va_arg(args, void *); /* never written through */
            break;
        case 's': {
            const char *arg = va_arg(args, const char *);
            if (arg == NULL) {
                append(out, "(null)", 6);
                break;
            }
            char *copy = safe_string(arg);
            if (copy == NULL) {
                append(out, "(invalid string argument)", 25);
                break;
            }
            if (ln != 0) { /* %ls: wide strings are not read; print the narrow copy */
                spec[n - 1 - ln] = 's';
                spec[n - ln] = '\0';
            }
            APPEND_FORMATTED(out, spec, copy);
            free(copy);
            break;
        }
        default: /* floating point */
            if (ln == 1 && length[0] == 'L') APPEND_FORMATTED(out, spec, va_arg(args, long double));
            else APPEND_FORMATTED(out, spec, va_arg(args, double));
            break;
        }
        p = q + 1;
    }
}

void bridge_cosim_fmi2_logger(void *environment, const char *instance, int status,
                              const char *category, const char *format, ...) {
    struct bridge_cosim_log_target *target = environment;
    if (target == NULL || target->sink == NULL) return;
    if (format == NULL) format = "(null message)";
    struct text out = {NULL, 0, 0, 0};
    va_list args;
    va_start(args, format);
    format_message(&out, format, args);
    va_end(args);
    if (out.failed) {
        target->sink(target->user, instance, status, category, "(unformattable log message)");
    } else if (out.data == NULL) {
        target->sink(target->user, instance, status, category, "");
    } else {
        target->sink(target->user, instance, status, category, out.data);
    }
    free(out.data);
}
