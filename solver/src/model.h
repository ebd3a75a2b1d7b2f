/* The model: every field of the simulation, structure-of-arrays of double. */
#ifndef WS_MODEL_H
#define WS_MODEL_H
#include "material.h"
#include "mesh.h"

/* default CONTACT_FACTOR of *CONTROL (see wsMassScaling_SetupTimeStep in massscaling.c) */
#define WS_CONTACT_FACTOR 24.0
/* default MAX_ADDED_MASS of *CONTROL: the conventionally added (rigid-body)
 * mass may reach this many times the physical mass (see DECK.md) */
#define WS_MAX_ADDED_MASS 100.0
/* defaults of the settled-equilibrium checks (EQUILIBRIUM_TOL, KE_TOL, SWING_TOL) */
#define WS_EQUILIBRIUM_TOL 0.05
#define WS_KE_TOL 0.01
#define WS_SWING_TOL 0.1

typedef struct wsControlDef {
    double settleTime, driveTime; /* s */
    double damping, driveDamping; /* 1/s, mass proportional */
    double dtTarget;              /* s, 0: none */
    double gravity;               /* m/s^2 along -z */
    double energyTol, safety;
    double contactFactor;  /* CONTACT_FACTOR: times each contact spring counts in the stable step */
    double maxAddedMass;   /* MAX_ADDED_MASS: bound of the conventionally added mass / physical mass */
    int equilibriumCheck;  /* EQUILIBRIUM_CHECK: judge the settled equilibrium (1) or only report it (0) */
    double equilibriumTol; /* EQUILIBRIUM_TOL: |carried / load - 1| at the end of settling */
    double keTol;          /* KE_TOL: kinetic / internal energy at the end of settling */
    double swingTol;       /* SWING_TOL: contact force swing / load over the settling's last quarter */
    long maxSteps;
    int selective;    /* selective mass scaling (1) or conventional (0) */
    int massSolverCg; /* MASS_SOLVER: 1 CG always, 0 AUTO (factor when it fits) */
} wsControlDef;

typedef struct wsOutputDef {
    double historyDt, strainDt; /* s, 0: default */
    int strains, frames, nodes, elements;
    int watchSet;          /* index in mesh sets or -1 */
    double objectiveStart; /* s into the drive phase; < 0: the hub's ramp */
} wsOutputDef;

typedef struct wsBoundary {
    int set;     /* node set index */
    int dofMask; /* bit k: DOF k+1 */
    double value, ramp, start;
    int velocity;
} wsBoundary;

typedef struct wsLoad {
    int set, dof;
    double force, ramp, start;
} wsLoad;

typedef struct wsHub {
    int present, set;
    double mass, load, omega, vx, vy, ramp, inertia;
    int rampLinear; /* RAMP_SHAPE=LINEAR (1) or SMOOTH (0) */
    double C0[3];   /* reference centre */
    /* state */
    double c[3], v[3], theta, w; /* centre, velocity (n+1/2), angle, spin (n+1/2) */
    double massTotal, inertiaTotal;
    double fx, fy, fz, torque; /* reported forces at the last step */
} wsHub;

typedef struct wsContact {
    int present, set;
    int n;
    int *node;
    double *area;        /* tributary area, m^2 */
    double *k;           /* penalty stiffness, N/m */
    double *sg, *so;     /* stick springs (3 per node) ground, obstacle */
    double *fn;          /* normal force of the last step (N) */
    double *cn;          /* normal damping coefficient (N s/m) */
    double *fd;          /* viscous part of the normal force of the last step (3 per node) */
    double *ft;          /* tangential (friction) force of the last step (3 per node) */
    double springChange; /* change of the stick springs' energy in the last step */
    double dampingRatio, dampingDissipated;
    int groundPresent;
    double groundZ, mu, penalty;
    int obstacle;
    double obsX, obsH, obsMu, obsR; /* front face, height, friction, corner radius */
    /* contact faces (tread quads), for the step edge against the faces:
     * nodes p0 p1 on one side across the tread, p2 p3 on the other */
    int nface;
    int *faceNode;         /* 4 per face, global node indices */
    int *faceSlot;         /* 4 per face, contact slots */
    double *faceSign;      /* +1/-1: orientation of cross(circumferential, across) outward */
    double *faceK;         /* penalty stiffness of the face (N/m) = p * area */
    double *faceCn;        /* normal damping coefficient (N s/m) */
    double *se;            /* stick springs (3 per face) of the step edge */
    int *faceNext;         /* 2 per face: the face across side p0-p1, across side p2-p3 (-1: none) */
    unsigned char *faceOn; /* the edge pressed on the face in the last step */
    double *faceGap;       /* scratch of the edge pass: how deep the edge is behind the face's curve */
    double *faceArea;      /* reference area of the face (m^2) */
    double *faceSag;       /* reference tread's outward bulge beyond the face's chord at its middle (m) */
    double *gap;           /* per contact node: gap to ground and step of the last step, 0 if touching (m) */
    /* results of the last step */
    double areaInContact; /* the patch's area (patch.c), m^2 */
    double elasticEnergy, frictionDissipated;
    double force[3]; /* total force of ground and step on the body (N) */
} wsContact;

/* Nodes tied to the boundary faces of hexahedra (*TIE): each slave node moves
 * as the bilinear interpolation of a face's four nodes (tie.c). */
typedef struct wsTie {
    int n;        /* tied (slave) nodes */
    int *node;    /* slave node indices */
    int *master;  /* 4 per slave: the face's nodes */
    double *w;    /* 4 per slave: bilinear weights at the slave's point (sum 1) */
    int *slotOf;  /* per node: its slave slot, -1 if not tied */
    double *mass; /* per slave: its own translational mass, moved to the face */
} wsTie;

/* Wall time of each phase of a run (s): building the model, then per step the
 * internal forces (gather, kernel, scatter), contact, accelerations, boundary
 * conditions, velocity and position update, the measured quantities and the
 * output; total: the time loop. */
/* Records of the settled-equilibrium checks (equilibrium.c); forces as
 * fractions of the load W the ground must carry. */
typedef struct wsEquilibrium {
    int applies; /* a body pressed on the ground with SETTLE_TIME > 0 */
    double load; /* W: hub load + weight + downward *CLOAD (N) */
    int settleSeen;
    double settleBalance; /* carried / W at the end of settling */
    double settleKeIe;    /* kinetic (relative to the hub) / internal energy there */
    double settleSwing;   /* max - min of carried / W over the last quarter of settling */
    double fzMin, fzMax;
    double measuredBalance; /* mean carried / W over the measured part of the drive */
    double finalKeIe;       /* kinetic relative to the hub / internal energy at the end */
    double sumMeasured;
    long nMeasured;
    char failed[160]; /* names of the failed checks, comma separated */
} wsEquilibrium;

typedef struct wsProfile {
    double build, gather, kernel, scatter, contact, accel, bc, update, measure, output, total;
} wsProfile;

struct wsModel {
    wsDeck deck;
    wsMesh mesh;
    int nmat;
    wsMaterial *mat;

    /* nodes */
    int nn;
    double *X, *Y, *Z;       /* reference */
    double *x, *y, *z;       /* current */
    double *vx, *vy, *vz;    /* velocity at n+1/2 */
    double *fx, *fy, *fz;    /* force at n */
    double *fix, *fiy, *fiz; /* internal + contact part of it (for reactions) */
    double *rx, *ry, *rz;    /* reactions at prescribed DOFs */
    double *mass, *massPhys;
    unsigned char *active;  /* has mass or belongs to the hub */
    unsigned char *fixMask; /* prescribed DOFs (bits 0..5) */
    unsigned char *hubNode;
    unsigned char *hasRot;     /* shell and beam nodes carry rotations */
    double *qw, *qx, *qy, *qz; /* nodal rotation (quaternion) */
    double *wx, *wy, *wz;      /* angular velocity at n+1/2 (spatial) */
    double *mx, *my, *mz;      /* moments at n */
    double *mix, *miy, *miz;   /* internal part */
    double *jrot, *jrotPhys;   /* rotary inertia (isotropic) */

    /* hexahedra */
    int nhex;
    int *hexElem; /* index in mesh elements */
    int *hexNode; /* 8 per */
    int *hexMat;
    float *hexK; /* 24x24 per element, single precision halves the memory traffic */
    double *hexXr, *hexDn, *hexAxes, *hexR;
    double *hexJinv; /* 9 per hex: inverse geometric inertia of the reference shape (hex8.c) */
    double *hexMass, *hexLam, *hexScale, *hexEnergy, *hexLen;

    /* shells */
    int nshell;
    int *shElem, *shNode, *shMat;
    float *shK;
    double *shXl, *shE0, *shThick, *shArea;
    double *shMass, *shLam, *shScale, *shEnergy, *shLen;

    /* beams */
    int nbeam;
    int *bmElem, *bmNode, *bmMat;
    double *bmK, *bmE0, *bmL0, *bmArea;
    double *bmMass, *bmLam, *bmScale, *bmEnergy;

    wsHub hub;
    wsContact contact;
    struct wsSoil *soil; /* *SOIL: the terramechanics ground (soil.h); NULL: the rigid plane */
    wsTie tie;
    wsEquilibrium equilibrium;
    int nbc, nload;
    wsBoundary *bc;
    wsLoad *load;
    wsControlDef control;
    wsOutputDef output;

    /* selective mass scaling: element e adds mu_e (I - 1 1^T / n) to the
     * translational mass of its n nodes (no inertia added to rigid motion).
     * Its nodes are points a = smsStart[e] .. smsStart[e+1]-1, each a weighted
     * sum of local DOF nodes, pairs smsPairStart[a] .. smsPairStart[a+1]-1 (one
     * pair of weight 1 for a node of its own; a tied slave's face nodes) */
    unsigned char *hexSms, *shSms, *bmSms;
    int nsms, nsmsNodes;
    int *smsStart, *smsPointNode; /* element -> points; point -> its global node */
    int *smsPairStart, *smsPairLocal;
    double *smsPairW;
    int *smsNodeStart, *smsNodeList; /* element -> its distinct local nodes (the matrix graph) */
    int *smsGlobal, *smsOf;          /* local -> global node, global -> local (-1) */
    double *smsMu;
    double *smsMass, *smsDiag; /* lumped mass, Jacobi preconditioner (local) */
    long cgIterations;
    double cgTol;                    /* relative residual of the mass solve */
    struct wsMassFactor *massFactor; /* exact solve (massfactor.h), NULL: the CG */

    /* time stepping */
    double dtStable, dt, addedMass, physMass;
    double addedMassLumped; /* the conventional (lumped, rigid-body) part of addedMass */
    long steps, nStepsPlanned;
    double t;
    /* energies */
    double ke, ie, ce, fricE, dampE, contactDampE, work, workAbs, e0, energyRef, energyError, energyFloor;
    double energyErrorPeak;                      /* largest |balance - initial| over the run (J) */
    double pendingWork, pendingDamp, pendingAbs; /* first half step, booked after row 0 */
    /* objectives over the drive phase */
    double maxLat, maxTors, sumArea2, sumTorque, sumFx, sumFy;
    long nDrive, nDriveHalf, window, windowCount;
    double windowLat, windowTors;
    double lateral, torsional;
    double hubPosN[3]; /* hub centre at t^n (before the position update) */
    wsProfile prof;
    char failReason[512];
    char failure[32]; /* what failed, one word (DECK.md, summary.json "failure"); empty: nothing */
    int untrusted;    /* the run reached its end but a check of its result failed */
};

/* Record a failure of the run: its one-word code and the reason (model.c). */
void wsModel_Fail(wsModel *m, const char *code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
