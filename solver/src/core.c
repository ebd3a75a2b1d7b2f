#include "core.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void wsAssertFail(const char *cond, const char *file, int line)
{
    fprintf(stderr, "wheelsim: internal error: assertion %s failed at %s:%d\n", cond, file, line);
    abort();
}

void *wsAlloc(size_t count, size_t size)
{
    void *p = calloc(count ? count : 1, size ? size : 1);
    if (!p) {
        fprintf(stderr, "wheelsim: out of memory\n");
        exit(1);
    }
    return p;
}

void *wsRealloc(void *p, size_t count, size_t size)
{
    void *q = realloc(p, (count ? count : 1) * (size ? size : 1));
    if (!q) {
        fprintf(stderr, "wheelsim: out of memory\n");
        exit(1);
    }
    return q;
}

void wsFree(void *p) { free(p); }

wsStatus wsError_Set(wsError *err, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    /* one printable line only: raw bytes of a bad deck must never break the
     * one-line contract (vertical tabs, form feeds, non-ASCII separators) */
    for (char *c = err->msg; *c; ++c)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c >= 0x7f) *c = '?';
    for (char *c = err->file; *c; ++c)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c >= 0x7f) *c = '?';
    return ws_errInput;
}

wsStatus wsError_Run(wsError *err, const char *fmt, ...)
{
    va_list ap;
    err->file[0] = 0;
    err->line = 0;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    for (char *c = err->msg; *c; ++c)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c >= 0x7f) *c = '?';
    return ws_errRun;
}

double wsWallClock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
