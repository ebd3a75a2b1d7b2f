/* Result files: history.csv, summary.json, strains.bin, nodes.csv,
 * elements.csv, watch.csv, VTK frames. Every file is written under a
 * temporary name and renamed when complete. */
#ifndef WS_OUTPUT_H
#define WS_OUTPUT_H
#include <stdio.h>
#include "model.h"

typedef struct wsOutputFiles {
    char dir[2048];
    FILE *history, *extra, *strains, *watch, *soil;
    int nframes;
    double *frameTimes;
    double *eps; /* strain scratch (6 per hex) */
    float *eps32;
    int writeFailed;
} wsOutputFiles;

wsStatus wsOutput_Open(wsOutputFiles *o, const wsModel *m, const char *dir, wsError *err);
void wsOutput_History(wsOutputFiles *o, const wsModel *m);
void wsOutput_Strains(wsOutputFiles *o, const wsModel *m);
void wsOutput_Frame(wsOutputFiles *o, const wsModel *m, int k);
/* Close the streams, write the end-of-run files and summary.json. */
wsStatus wsOutput_Close(wsOutputFiles *o, const wsModel *m, int failed, double wall, wsError *err);

#endif
