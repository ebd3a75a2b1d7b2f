/* Shared basics: error reporting, assertions, allocation. */
#ifndef WS_CORE_H
#define WS_CORE_H
#include <stddef.h>
#include "wheelsim.h"

#define WS_MAX_NAME 128

/* Programmer errors only (never user input): cheap ones always on. */
#define WS_ASSERT(c) ((c) ? (void)0 : wsAssertFail(#c, __FILE__, __LINE__))

void wsAssertFail(const char *cond, const char *file, int line);
void *wsAlloc(size_t count, size_t size);
void *wsRealloc(void *p, size_t count, size_t size);
void wsFree(void *p);
/* Fill err with a located message; returns ws_errInput for one-line returns. */
wsStatus wsError_Set(wsError *err, const char *file, int line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
wsStatus wsError_Run(wsError *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
double wsWallClock(void);

#endif
