/* The deck's cards read into the model's definitions: control, output, hub,
 * ground and obstacle, supports and loads, sections. Each reader checks its
 * card's parameters and names the deck line of anything wrong. */
#ifndef WS_CARDS_H
#define WS_CARDS_H
#include "model.h"

/* A *SOLID / *SHELL / *BEAM SECTION card: which elements, which material. */
typedef struct wsSection {
    int card, set, mat;
    wsElemType type;
    int cylindrical;
    double axisX, axisZ;
    double thickness;               /* shell */
    double area, i2, i3, tj, n1[3]; /* beam */
    int hasN1;
} wsSection;

/* Every keyword of the deck is one this solver knows. */
wsStatus wsCards_CheckKeywords(const wsDeck *d);
/* The named node set of parameter param (required, not empty). */
wsStatus wsCards_NodeSet(wsModel *m, const wsCard *c, const char *param, int *out);
wsStatus wsCards_ReadControl(wsModel *m);
wsStatus wsCards_ReadOutput(wsModel *m);
wsStatus wsCards_ReadHub(wsModel *m);
wsStatus wsCards_ReadContact(wsModel *m);
wsStatus wsCards_ReadLoadsAndSupports(wsModel *m);
/* *SOIL (after *GROUND): m->soil allocated with its definition, or NULL. */
wsStatus wsCards_ReadSoil(wsModel *m);
/* The section cards; *secOut is allocated (wsFree). */
wsStatus wsCards_ReadSections(wsModel *m, wsSection **secOut, int *nsecOut);

#endif
