/* Rigid hub: the HUB nodes move as one body, spin and horizontal velocity
 * prescribed in the drive phase, vertical motion free under the wheel load. */
#ifndef WS_HUB_H
#define WS_HUB_H
#include "model.h"

void wsHub_Setup(wsModel *m);
/* Advance the hub to n+1/2 (velocities, over dtv) and n+1 (pose, over dt)
 * from the forces at n. loadFactor: settle ramp at t^n. */
void wsHub_Advance(wsModel *m, double t, double dt, double dtv, double loadFactor, double damping);
/* Exact rigid positions (and rotations) of the hub nodes at the new pose. */
void wsHub_Place(wsModel *m);
/* Lateral and torsional deflection of the contact patch (see DECK.md). */
void wsHub_Deflections(const wsModel *m, double *lateral, double *torsional);

#endif
