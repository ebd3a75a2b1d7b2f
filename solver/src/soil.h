/* Terramechanics ground (*SOIL): the soil under the wheel as a height field
 * of cells that sink plastically under the tread's pressure (Bekker-Wong
 * pressure-sinkage with elastic unloading) and resist shear by
 * Janosi-Hanamoto, in the manner of the Soil Contact Model (Project Chrono). */
#ifndef WS_SOIL_H
#define WS_SOIL_H
#include "model.h"

/* The card's parameters (SI; the angle in radians). */
typedef struct wsSoilDef {
    double kc, kphi, n, b; /* Bekker: p = (kc / b + kphi) z^n; kc Pa/m^(n-1), kphi Pa/m^n, b m */
    double cohesion;       /* c (Pa) */
    double phi;            /* internal friction angle (rad) */
    double shearK;         /* Janosi-Hanamoto shear deformation modulus K (m) */
    double unload;         /* unloading / reloading stiffness (Pa/m) */
    double cell;           /* cell size h of the height field (m), 0: half the tread faces' shorter side */
    int card;              /* index of the card in the deck (for setup errors) */
    int penaltyGiven;      /* *GROUND gave PENALTY */
} wsSoilDef;

/* One cell of the height field (centre ((ix + 1/2) h, (iy + 1/2) h)): the
 * deepest sinkage the soil there has been pressed to, its plastic record. */
typedef struct wsSoilCell {
    int ix, iy;
    double zp; /* plastic sinkage below the original surface (m) */
} wsSoilCell;

typedef struct wsSoil {
    wsSoilDef def;
    double kb;        /* kc / b + kphi */
    double tanPhi;    /* tan(phi) */
    double cap;       /* the contact penalty (Pa/m): the soil's stiffness never exceeds it */
    double surfaceZ;  /* the original surface: *GROUND's Z */
    double travel[2]; /* unit direction of travel in x-y (the hub's velocity, else +x) */
    double radius;    /* rolling radius: the largest reference distance of a tread node from the spin axis */
    double slip;      /* 1 - v / (omega radius), NAN without a spin */
    /* per contact node (contact slot) */
    double *an;        /* current outward area vector of the node's faces (3 per node, m^2) */
    double *j;         /* accumulated shear displacement in the tread's tangent plane (3 per node, m) */
    double *f;         /* soil force of the last step (3 per node, N) */
    double *depth;     /* sinkage of the node below the original surface in the last step (m) */
    double *zpNode;    /* deepest sinkage the node pressed since it went below the surface (m) */
    unsigned char *in; /* the node pressed the soil in the last step */
    /* cells: open addressing on (ix, iy), capacity a power of two */
    wsSoilCell *cell;
    unsigned char *used;
    long ncell, cap2;
    /* results of the last step */
    double sinkage;    /* deepest sinkage of a pressing tread node (m) */
    double resistance; /* motion resistance: minus the pressure forces along the travel (N) */
    double thrust;     /* shear forces along the travel (N) */
    double support;    /* vertical force of the soil on the body (N) */
    double work;       /* energy the body gave the soil so far (J): plastic work and stored rebound */
    /* means over the measured part of the drive phase */
    double sumSinkage, sumResistance, sumThrust;
    long nMeasured;
} wsSoil;

/* After wsContact_Setup: normals, footprints, penalty cap, rolling radius. */
wsStatus wsSoil_Setup(wsModel *m);
/* The soil's forces on the contact nodes at the current positions (velocities
 * at n-1/2), added to the nodal forces, to the contact nodes' normal forces
 * (contact area) and to ftot; then the cells' plastic records are updated. */
void wsSoil_Apply(wsModel *m, double dt, double ftot[3]);
/* Energy the body gives the soil over a step: the soil forces' work with the
 * mid-step velocities (vo: v^{n-1/2}, the model: v^{n+1/2}), dw the interval. */
double wsSoil_Work(const wsModel *m, const double *vox, const double *voy, const double *voz, double dw);
/* Add the step to the means over the measured part of the drive phase. */
void wsSoil_Accumulate(wsModel *m);
void wsSoil_Free(wsSoil *s);

#endif
