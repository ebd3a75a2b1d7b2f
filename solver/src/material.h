/* Linear elastic materials: orthotropic (9 constants) and isotropic. */
#ifndef WS_MATERIAL_H
#define WS_MATERIAL_H
#include "deck.h"

typedef struct wsMaterial {
    char name[WS_MAX_NAME];
    int isotropic;
    double E[3], G[3], nu[3]; /* E1 E2 E3; G12 G23 G31; nu12 nu23 nu31 */
    double rho;
    double C[36]; /* stiffness in material axes, Voigt 11 22 33 12 23 31, engineering shear */
    int card;
} wsMaterial;

/* Parse one *MATERIAL card and its data line; checks positive definiteness. */
wsStatus wsMaterial_Read(wsMaterial *mat, const wsDeck *d, int card);
/* Strain transformation Q (6x6) with eps_material = Q eps_global, where the
 * rows of a (3x3) are the material axes in global coordinates. */
void wsStrainTransform(const double a[9], double q[36]);
/* C_global = Q^T C_material Q */
void wsRotateStiffness(const double cm[36], const double a[9], double cg[36]);
double wsMaterial_MaxModulus(const wsMaterial *mat);

#endif
