/* The contact patch's area, resolved below the element size: per contact face,
 * the part of the face where the gap to the rigid surfaces (ground and step),
 * interpolated between the face's nodes over the curved tread, closes. */
#ifndef WS_PATCH_H
#define WS_PATCH_H
#include "model.h"

/* The faces' reference areas and sags and the per-node gap scratch, once the
 * contact faces and their neighbours are found. */
void wsPatch_Setup(wsModel *m);
/* Area (m^2, reference configuration) of the patch at the current positions. */
double wsPatch_Area(wsModel *m);

#endif
