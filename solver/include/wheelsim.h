/* wheelsim: explicit finite-element solver for compliant wheels.
 * The one public header: build a model from a deck, run it, destroy it. */
#ifndef WHEELSIM_H
#define WHEELSIM_H

/* Exit-code-like status of every fallible call. */
typedef enum wsStatus {
    ws_ok = 0,
    ws_errIO = 1,    /* cannot read or write a file */
    ws_errInput = 2, /* bad deck: file and line are set */
    ws_errRun = 3    /* the run itself failed (NaN, negative Jacobian, ...) */
} wsStatus;

/* Where and what went wrong; only main prints it. */
typedef struct wsError {
    char file[1024];
    int line;
    char msg[512];
} wsError;

typedef struct wsModel wsModel;

/* Run settings that are not physics (they never change results). */
typedef struct wsRunDef {
    const char *outdir;
    int verbose;
    int progress; /* print a progress line at most once per second */
} wsRunDef;

wsRunDef wsDefaultRunDef(void);
const char *wsVersionString(void);
wsStatus wsCreateModel(const char *deckPath, wsModel **model, wsError *err);
wsStatus wsModel_Run(wsModel *model, const wsRunDef *def, wsError *err);
void wsDestroyModel(wsModel *model);

#endif
