/* Explicit central-difference time stepping. */
#ifndef WS_INTEGRATE_H
#define WS_INTEGRATE_H
#include "model.h"

typedef struct wsWork wsWork; /* scratch arrays of the step */

wsWork *wsCreateWork(const wsModel *m);
void wsDestroyWork(wsWork *w);
/* First part of a step from t^n: forces at x^n, velocities to n+1/2,
 * energies and measures at t^n. Returns ws_ok or ws_errRun with
 * m->failReason set. */
wsStatus wsModel_Step(wsModel *m, wsWork *w);
/* Second part: positions and rotations to n+1 (after the outputs at t^n). */
void wsModel_Move(wsModel *m);
/* Internal forces only (for the end-of-run state). */
wsStatus wsModel_InternalForces(wsModel *m, wsWork *w);
/* Current phase (0 settle, 1 drive) and settle load factor at time t. */
int wsModel_Phase(const wsModel *m, double t);
double wsModel_LoadFactor(const wsModel *m, double t);
/* Strain of every hexahedron in material axes from the last rotations. */
void wsModel_HexStrains(const wsModel *m, double *eps6);

#endif
