/* The contact patch's area, resolved below the element size: per contact face,
 * the part of the face where the signed gap to the rigid surfaces (ground and
 * step), interpolated bilinearly between the face's nodes, is negative. */
#ifndef WS_PATCH_H
#define WS_PATCH_H
#include "model.h"

/* The faces' reference areas (filled by the contact setup), their step-edge
 * points and the per-node gaps: allocated once the contact faces are found. */
void wsPatch_Setup(wsModel *m);
/* Area (m^2, reference configuration) of the patch at the current positions;
 * uses the step edge's penetration of the last contact pass on its faces. */
double wsPatch_Area(wsModel *m);

#endif
