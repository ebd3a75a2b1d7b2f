/* Penalty contact of the CONTACT nodes with the rigid ground and step,
 * regularised Coulomb friction; the patch area is measured by patch.c. */
#ifndef WS_CONTACT_H
#define WS_CONTACT_H
#include "model.h"

/* Tributary areas and penalty stiffness (after the elements are set up). */
wsStatus wsContact_Setup(wsModel *m);
/* Add contact forces at the current positions (velocities at n-1/2) to the
 * nodal forces; updates the stick springs, energies and contact area. */
void wsContact_Apply(wsModel *m, double dt);
/* Normal contact damping coefficients, once the masses are final. */
void wsContact_SetDamping(wsModel *m);

/* area of a quadrilateral face with nodes n[0..3], half the cross product of its
 * diagonals (exact for a planar quad); the tread faces' measure of area */
double wsContact_QuadArea(const wsModel *m, const int *n);

#endif
