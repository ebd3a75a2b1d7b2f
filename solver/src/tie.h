/* Tied interfaces (*TIE): slave nodes bound to the boundary faces of hexahedra,
 * as a finer shell band is bound to a coarser solid core. */
#ifndef WS_TIE_H
#define WS_TIE_H
#include "model.h"

/* Read every *TIE card, find each slave node's face and weights, and move the
 * slave's reference position onto that face. Before the elements are set up. */
wsStatus wsTie_Setup(wsModel *m);
/* Move the slaves' translational masses to their faces' nodes (at the end of
 * every lumped mass assembly). */
void wsTie_DistributeMass(wsModel *m);
/* Stable step: add each slave's contact spring kNode to its face's nodes by
 * its weights (per-node spring stiffness, N/m). */
void wsTie_AddSprings(const wsModel *m, double *kNode);
/* Bound of 1/m for a spring on slave i: sum w_a^2 / M_a over its face's nodes. */
double wsTie_InverseMass(const wsModel *m, int i);
/* Add each slave's total nodal force to its face's nodes by its weights. */
void wsTie_GatherForces(wsModel *m);
/* Slave velocities (after the velocity update) and positions (after the
 * position update) from their faces' nodes. */
void wsTie_Velocities(wsModel *m);
void wsTie_Positions(wsModel *m);
/* 1 if node i is a tied slave (inline: asked per node per step). */
static inline int wsTie_IsSlave(const wsModel *m, int i) { return m->tie.n > 0 && m->tie.slotOf[i] >= 0; }
/* Node i's own translational mass: a slave's before it went to its face. */
double wsTie_OwnMass(const wsModel *m, int i);

#endif
