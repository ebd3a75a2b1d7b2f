/* Explicit central-difference time stepping. */
#ifndef WS_INTEGRATE_H
#define WS_INTEGRATE_H
#include "model.h"

typedef struct wsWork wsWork; /* scratch arrays of the step */

wsWork *wsCreateWork(const wsModel *m);
void wsDestroyWork(wsWork *w);
/* One step from t^n: forces at x^n, velocities to n+1/2, positions to n+1
 * (positions kept when !advance: the last step only measures).
 * Returns ws_ok or ws_errRun with m->failReason set. */
wsStatus wsModel_Step(wsModel *m, wsWork *w, int advance);
/* Internal forces only (for the end-of-run state). */
wsStatus wsModel_InternalForces(wsModel *m, wsWork *w);
/* Current phase (0 settle, 1 drive) and settle load factor at time t. */
int wsModel_Phase(const wsModel *m, double t);
double wsModel_LoadFactor(const wsModel *m, double t);
/* Strain of every hexahedron in material axes from the last rotations. */
void wsModel_HexStrains(const wsModel *m, double *eps6);

#endif
