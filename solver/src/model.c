/* Building the model from the deck: every card checked, every label resolved,
 * element matrices, masses, contact penalties and the stable step set up. */
#include "model.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "beam2.h"
#include "contact.h"
#include "tie.h"
#include "hex8.h"
#include "la.h"
#include "massfactor.h"
#include "shell4.h"

/* Element families this build implements. */
static int wsElementSupported(wsElemType t) { return t == ws_elemHex8 || t == ws_elemShell4 || t == ws_elemBeam2; }

typedef struct wsSection {
    int card, set, mat;
    wsElemType type;
    int cylindrical;
    double axisX, axisZ;
    double thickness;                 /* shell */
    double area, i2, i3, tj, n1[3];   /* beam */
    int hasN1;
} wsSection;

static const wsCard *findSingle(const wsDeck *d, const char *kw, wsStatus *s)
{
    const wsCard *found = NULL;
    *s = ws_ok;
    for (int i = 0; i < d->ncards; ++i)
        if (strcmp(d->cards[i].keyword, kw) == 0) {
            if (found) {
                *s = wsCard_Error(d, &d->cards[i], "*%s given twice (first at line %d)", kw, found->line);
                return NULL;
            }
            found = &d->cards[i];
        }
    return found;
}

static int setIndex(const wsMesh *m, const wsSet *s) { return s ? (int)(s - m->sets) : -1; }

static wsStatus nodeSet(wsModel *m, const wsCard *c, const char *param, int *out)
{
    const char *name;
    wsStatus s = wsCard_String(&m->deck, c, param, 1, &name);
    if (s) return s;
    const wsSet *set = wsMesh_FindSet(&m->mesh, name, 0);
    if (!set) return wsCard_Error(&m->deck, c, "node set %.60s is not defined", name);
    if (set->n == 0) return wsCard_Error(&m->deck, c, "node set %.60s is empty", name);
    *out = setIndex(&m->mesh, set);
    return ws_ok;
}

static wsStatus readControl(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const wsCard *c = findSingle(d, "CONTROL", &s);
    wsControlDef *k = &m->control;
    k->settleTime = k->driveTime = 0.0;
    k->damping = k->driveDamping = 0.0;
    k->dtTarget = 0.0;
    k->gravity = 0.0;
    k->energyTol = 0.1;
    k->safety = 0.9;
    k->contactFactor = WS_CONTACT_FACTOR;
    k->maxSteps = 50000000L;
    k->selective = 1;
    k->massSolverCg = 0;
    if (s) return s;
    if (!c) return ws_ok;
    const char *const allowed[] = {"SETTLE_TIME", "DRIVE_TIME", "DAMPING", "DRIVE_DAMPING", "DT",
                                   "MAX_STEPS", "GRAVITY", "ENERGY_TOL", "SAFETY", "CONTACT_FACTOR", "MASS_SCALING",
                                   "MASS_SOLVER", NULL};
    if ((s = wsCard_Allow(d, c, allowed))) return s;
    if ((s = wsCard_NoData(d, c))) return s;
    if ((s = wsCard_Double(d, c, "SETTLE_TIME", 0, 0.0, 0.0, 1e6, 0, &k->settleTime))) return s;
    if ((s = wsCard_Double(d, c, "DRIVE_TIME", 0, 0.0, 0.0, 1e6, 0, &k->driveTime))) return s;
    if ((s = wsCard_Double(d, c, "DAMPING", 0, 0.0, 0.0, 1e9, 0, &k->damping))) return s;
    if ((s = wsCard_Double(d, c, "DRIVE_DAMPING", 0, 0.0, 0.0, 1e9, 0, &k->driveDamping))) return s;
    if ((s = wsCard_Double(d, c, "DT", 0, 0.0, 0.0, 1e3, 1, &k->dtTarget))) return s;
    if ((s = wsCard_Double(d, c, "GRAVITY", 0, 0.0, -1e4, 1e4, 0, &k->gravity))) return s;
    if ((s = wsCard_Double(d, c, "ENERGY_TOL", 0, 0.1, 0.0, 1e12, 1, &k->energyTol))) return s;
    if ((s = wsCard_Double(d, c, "SAFETY", 0, 0.9, 0.0, 1.0, 1, &k->safety))) return s;
    if ((s = wsCard_Double(d, c, "CONTACT_FACTOR", 0, WS_CONTACT_FACTOR, 2.0, 1e4, 0, &k->contactFactor))) return s;
    if ((s = wsCard_Long(d, c, "MAX_STEPS", 0, 50000000L, 1, 2000000000L, &k->maxSteps))) return s;
    if (!wsCard_Find(c, "DT")) k->dtTarget = 0.0;
    const char *ms;
    if ((s = wsCard_String(d, c, "MASS_SCALING", 0, &ms))) return s;
    if (!ms || strcasecmp(ms, "SELECTIVE") == 0) k->selective = 1;
    else if (strcasecmp(ms, "CONVENTIONAL") == 0) k->selective = 0;
    else return wsCard_Error(d, c, "MASS_SCALING of *CONTROL must be SELECTIVE or CONVENTIONAL");
    const char *mv;
    if ((s = wsCard_String(d, c, "MASS_SOLVER", 0, &mv))) return s;
    if (!mv || strcasecmp(mv, "AUTO") == 0) k->massSolverCg = 0;
    else if (strcasecmp(mv, "CG") == 0) k->massSolverCg = 1;
    else return wsCard_Error(d, c, "MASS_SOLVER of *CONTROL must be AUTO or CG");
    return ws_ok;
}

static wsStatus readOutput(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const wsCard *c = findSingle(d, "OUTPUT", &s);
    wsOutputDef *o = &m->output;
    memset(o, 0, sizeof *o);
    o->watchSet = -1;
    o->objectiveStart = -1.0;
    if (s || !c) return s;
    const char *const allowed[] = {"HISTORY_DT", "STRAINS", "STRAIN_DT", "FRAMES", "NODES", "ELEMENTS", "WATCH", "OBJECTIVE_START", NULL};
    if ((s = wsCard_Allow(d, c, allowed))) return s;
    if ((s = wsCard_NoData(d, c))) return s;
    long frames;
    if (wsCard_Find(c, "OBJECTIVE_START")) {
        if ((s = wsCard_Double(d, c, "OBJECTIVE_START", 0, 0.0, 0.0, 1e6, 0, &o->objectiveStart))) return s;
        if (!(o->objectiveStart < m->control.driveTime))
            return wsCard_Error(d, c, "OBJECTIVE_START of *OUTPUT must be less than DRIVE_TIME of *CONTROL");
    }
    if ((s = wsCard_Double(d, c, "HISTORY_DT", 0, 0.0, 0.0, 1e6, 1, &o->historyDt))) return s;
    if ((s = wsCard_Double(d, c, "STRAIN_DT", 0, 0.0, 0.0, 1e6, 1, &o->strainDt))) return s;
    if (!wsCard_Find(c, "HISTORY_DT")) o->historyDt = 0.0;
    if (!wsCard_Find(c, "STRAIN_DT")) o->strainDt = 0.0;
    if ((s = wsCard_YesNo(d, c, "STRAINS", 0, &o->strains))) return s;
    if ((s = wsCard_YesNo(d, c, "NODES", 0, &o->nodes))) return s;
    if ((s = wsCard_YesNo(d, c, "ELEMENTS", 0, &o->elements))) return s;
    if ((s = wsCard_Long(d, c, "FRAMES", 0, 0, 0, 10000, &frames))) return s;
    o->frames = (int)frames;
    if (wsCard_Find(c, "WATCH") && (s = nodeSet(m, c, "WATCH", &o->watchSet))) return s;
    return ws_ok;
}

static wsStatus readHub(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const wsCard *c = findSingle(d, "HUB", &s);
    wsHub *h = &m->hub;
    memset(h, 0, sizeof *h);
    if (s || !c) return s;
    const char *const allowed[] = {"NSET", "MASS", "LOAD", "OMEGA", "VX", "VY", "RAMP", "RAMP_SHAPE", "INERTIA", NULL};
    if ((s = wsCard_Allow(d, c, allowed))) return s;
    if ((s = wsCard_NoData(d, c))) return s;
    if ((s = nodeSet(m, c, "NSET", &h->set))) return s;
    if ((s = wsCard_Double(d, c, "MASS", 0, 0.0, 0.0, 1e9, 0, &h->mass))) return s;
    if ((s = wsCard_Double(d, c, "LOAD", 0, 0.0, 0.0, 1e12, 0, &h->load))) return s;
    if ((s = wsCard_Double(d, c, "OMEGA", 0, 0.0, -1e4, 1e4, 0, &h->omega))) return s;
    if ((s = wsCard_Double(d, c, "VX", 0, 0.0, -1e4, 1e4, 0, &h->vx))) return s;
    if ((s = wsCard_Double(d, c, "VY", 0, 0.0, -1e4, 1e4, 0, &h->vy))) return s;
    if ((s = wsCard_Double(d, c, "RAMP", 0, 0.0, 0.0, 1e6, 0, &h->ramp))) return s;
    if ((s = wsCard_Double(d, c, "INERTIA", 0, 0.0, 0.0, 1e9, 0, &h->inertia))) return s;
    const char *shape;
    if ((s = wsCard_String(d, c, "RAMP_SHAPE", 0, &shape))) return s;
    if (!shape || strcasecmp(shape, "SMOOTH") == 0) h->rampLinear = 0;
    else if (strcasecmp(shape, "LINEAR") == 0) h->rampLinear = 1;
    else return wsCard_Error(d, c, "RAMP_SHAPE of *HUB must be SMOOTH or LINEAR");
    h->present = 1;
    const wsSet *set = &m->mesh.sets[h->set];
    for (int i = 0; i < set->n; ++i) {
        int n = set->idx[i];
        h->C0[0] += m->mesh.X[n] / set->n;
        h->C0[1] += m->mesh.Y[n] / set->n;
        h->C0[2] += m->mesh.Z[n] / set->n;
    }
    return ws_ok;
}

static wsStatus readContactCards(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    wsContact *k = &m->contact;
    memset(k, 0, sizeof *k);
    const wsCard *g = findSingle(d, "GROUND", &s);
    if (s) return s;
    const wsCard *o = findSingle(d, "OBSTACLE", &s);
    if (s) return s;
    const wsCard *c = findSingle(d, "CONTACT", &s);
    if (s) return s;
    if (g) {
        const char *const allowed[] = {"Z", "MU", "PENALTY", "DAMPING_RATIO", NULL};
        if ((s = wsCard_Allow(d, g, allowed))) return s;
        if ((s = wsCard_NoData(d, g))) return s;
        if ((s = wsCard_Double(d, g, "Z", 0, 0.0, -1e6, 1e6, 0, &k->groundZ))) return s;
        if ((s = wsCard_Double(d, g, "MU", 0, 0.0, 0.0, 10.0, 0, &k->mu))) return s;
        if ((s = wsCard_Double(d, g, "PENALTY", 0, 0.0, 0.0, 1e30, 1, &k->penalty))) return s;
        if (!wsCard_Find(g, "PENALTY")) k->penalty = 0.0;
        if ((s = wsCard_Double(d, g, "DAMPING_RATIO", 0, 0.0, 0.0, 1.0, 0, &k->dampingRatio))) return s;
        k->groundPresent = 1;
    }
    if (o) {
        if (!g) return wsCard_Error(d, o, "*OBSTACLE needs *GROUND");
        const char *const allowed[] = {"X", "HEIGHT", "MU", "RADIUS", NULL};
        if ((s = wsCard_Allow(d, o, allowed))) return s;
        if ((s = wsCard_NoData(d, o))) return s;
        if ((s = wsCard_Double(d, o, "X", 1, 0.0, -1e6, 1e6, 0, &k->obsX))) return s;
        if ((s = wsCard_Double(d, o, "HEIGHT", 1, 0.0, 0.0, 1e6, 1, &k->obsH))) return s;
        if ((s = wsCard_Double(d, o, "MU", 0, k->mu, 0.0, 10.0, 0, &k->obsMu))) return s;
        if ((s = wsCard_Double(d, o, "RADIUS", 0, 0.0, 0.0, k->obsH, 0, &k->obsR))) return s;
        k->obstacle = 1;
    }
    if (c) {
        const char *const allowed[] = {"NSET", NULL};
        if ((s = wsCard_Allow(d, c, allowed))) return s;
        if ((s = wsCard_NoData(d, c))) return s;
        if ((s = nodeSet(m, c, "NSET", &k->set))) return s;
        if (!g) return wsCard_Error(d, c, "*CONTACT needs *GROUND");
        k->present = 1;
    } else if (g) {
        return wsCard_Error(d, g, "*GROUND needs *CONTACT, NSET=... (the nodes that can touch it)");
    }
    return ws_ok;
}

static wsStatus parseDofs(const wsDeck *d, const wsCard *c, const char *v, int *mask)
{
    *mask = 0;
    if (!v || !*v) return wsCard_Error(d, c, "DOFS of *BOUNDARY must be digits 1-6");
    for (const char *p = v; *p; ++p) {
        if (*p < '1' || *p > '6') return wsCard_Error(d, c, "DOFS of *BOUNDARY must be digits 1-6 (got '%.20s')", v);
        *mask |= 1 << (*p - '1');
    }
    return ws_ok;
}

static wsStatus readLoadsAndSupports(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    for (int ci = 0; ci < d->ncards; ++ci) {
        const wsCard *c = &d->cards[ci];
        if (strcmp(c->keyword, "BOUNDARY") == 0) {
            const char *const allowed[] = {"NSET", "DOFS", "VALUE", "TYPE", "RAMP", "START", NULL};
            if ((s = wsCard_Allow(d, c, allowed))) return s;
            if ((s = wsCard_NoData(d, c))) return s;
            wsBoundary b;
            memset(&b, 0, sizeof b);
            const char *dofs, *type;
            if ((s = nodeSet(m, c, "NSET", &b.set))) return s;
            if ((s = wsCard_String(d, c, "DOFS", 1, &dofs))) return s;
            if ((s = parseDofs(d, c, dofs, &b.dofMask))) return s;
            if ((s = wsCard_Double(d, c, "VALUE", 0, 0.0, -1e6, 1e6, 0, &b.value))) return s;
            if ((s = wsCard_Double(d, c, "RAMP", 0, 0.0, 0.0, 1e6, 0, &b.ramp))) return s;
            if ((s = wsCard_Double(d, c, "START", 0, 0.0, 0.0, 1e6, 0, &b.start))) return s;
            if ((s = wsCard_String(d, c, "TYPE", 0, &type))) return s;
            if (!type || strcasecmp(type, "DISPLACEMENT") == 0) b.velocity = 0;
            else if (strcasecmp(type, "VELOCITY") == 0) b.velocity = 1;
            else return wsCard_Error(d, c, "TYPE of *BOUNDARY must be DISPLACEMENT or VELOCITY");
            if (!b.velocity && (b.dofMask & 0x38) && b.value != 0.0)
                return wsCard_Error(d, c, "a prescribed rotation must be 0 with TYPE=DISPLACEMENT (use TYPE=VELOCITY)");
            m->bc = wsRealloc(m->bc, (size_t)m->nbc + 1, sizeof(wsBoundary));
            m->bc[m->nbc++] = b;
        } else if (strcmp(c->keyword, "CLOAD") == 0) {
            const char *const allowed[] = {"NSET", "DOF", "FORCE", "RAMP", "START", NULL};
            if ((s = wsCard_Allow(d, c, allowed))) return s;
            if ((s = wsCard_NoData(d, c))) return s;
            wsLoad l;
            long dof;
            memset(&l, 0, sizeof l);
            if ((s = nodeSet(m, c, "NSET", &l.set))) return s;
            if ((s = wsCard_Long(d, c, "DOF", 1, 1, 1, 6, &dof))) return s;
            l.dof = (int)dof - 1;
            if ((s = wsCard_Double(d, c, "FORCE", 1, 0.0, -1e12, 1e12, 0, &l.force))) return s;
            if ((s = wsCard_Double(d, c, "RAMP", 0, 0.0, 0.0, 1e6, 0, &l.ramp))) return s;
            if ((s = wsCard_Double(d, c, "START", 0, 0.0, 0.0, 1e6, 0, &l.start))) return s;
            m->load = wsRealloc(m->load, (size_t)m->nload + 1, sizeof(wsLoad));
            m->load[m->nload++] = l;
        }
    }
    return ws_ok;
}

static wsStatus readSections(wsModel *m, wsSection **secOut, int *nsecOut)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    wsSection *sec = NULL;
    int nsec = 0;
    for (int ci = 0; ci < d->ncards; ++ci) {
        const wsCard *c = &d->cards[ci];
        int solid = strcmp(c->keyword, "SOLID SECTION") == 0;
        int shell = strcmp(c->keyword, "SHELL SECTION") == 0;
        int beam = strcmp(c->keyword, "BEAM SECTION") == 0;
        if (!solid && !shell && !beam) continue;
        wsSection x;
        memset(&x, 0, sizeof x);
        x.card = ci;
        if (solid) {
            const char *const allowed[] = {"ELSET", "MATERIAL", "AXES", "AXIS_X", "AXIS_Z", NULL};
            if ((s = wsCard_Allow(d, c, allowed))) goto fail;
            if ((s = wsCard_NoData(d, c))) goto fail;
            const char *axes;
            if ((s = wsCard_String(d, c, "AXES", 0, &axes))) goto fail;
            x.type = ws_elemHex8;
            if (!axes || strcasecmp(axes, "CARTESIAN") == 0) x.cylindrical = 0;
            else if (strcasecmp(axes, "CYLINDRICAL") == 0) x.cylindrical = 1;
            else {
                s = wsCard_Error(d, c, "AXES must be CARTESIAN or CYLINDRICAL");
                goto fail;
            }
            double dx = m->hub.present ? m->hub.C0[0] : 0.0, dz = m->hub.present ? m->hub.C0[2] : 0.0;
            if ((s = wsCard_Double(d, c, "AXIS_X", 0, dx, -1e6, 1e6, 0, &x.axisX))) goto fail;
            if ((s = wsCard_Double(d, c, "AXIS_Z", 0, dz, -1e6, 1e6, 0, &x.axisZ))) goto fail;
        } else if (shell) {
            const char *const allowed[] = {"ELSET", "MATERIAL", "THICKNESS", NULL};
            if ((s = wsCard_Allow(d, c, allowed))) goto fail;
            if ((s = wsCard_NoData(d, c))) goto fail;
            x.type = ws_elemShell4;
            if ((s = wsCard_Double(d, c, "THICKNESS", 1, 0.0, 0.0, 10.0, 1, &x.thickness))) goto fail;
        } else {
            const char *const allowed[] = {"ELSET", "MATERIAL", "SECTION", "RADIUS", "WIDTH", "HEIGHT", NULL};
            if ((s = wsCard_Allow(d, c, allowed))) goto fail;
            x.type = ws_elemBeam2;
            const char *shape;
            if ((s = wsCard_String(d, c, "SECTION", 1, &shape))) goto fail;
            if (strcasecmp(shape, "CIRC") == 0) {
                double r;
                if (wsCard_Find(c, "WIDTH") || wsCard_Find(c, "HEIGHT")) {
                    s = wsCard_Error(d, c, "SECTION=CIRC takes RADIUS, not WIDTH/HEIGHT");
                    goto fail;
                }
                if ((s = wsCard_Double(d, c, "RADIUS", 1, 0.0, 0.0, 10.0, 1, &r))) goto fail;
                x.area = M_PI * r * r;
                x.i2 = x.i3 = 0.25 * M_PI * r * r * r * r;
                x.tj = 0.5 * M_PI * r * r * r * r;
            } else if (strcasecmp(shape, "RECT") == 0) {
                double b, h;
                if (wsCard_Find(c, "RADIUS")) {
                    s = wsCard_Error(d, c, "SECTION=RECT takes WIDTH and HEIGHT, not RADIUS");
                    goto fail;
                }
                if ((s = wsCard_Double(d, c, "WIDTH", 1, 0.0, 0.0, 10.0, 1, &b))) goto fail;
                if ((s = wsCard_Double(d, c, "HEIGHT", 1, 0.0, 0.0, 10.0, 1, &h))) goto fail;
                x.area = b * h;
                x.i2 = b * h * h * h / 12.0; /* bending about n1 (the width axis) */
                x.i3 = h * b * b * b / 12.0;
                /* Saint-Venant torsion constant of a rectangle (series) */
                double a = fmax(b, h) / 2.0, bb = fmin(b, h) / 2.0, sum = 0.0;
                for (int k = 1; k < 40; k += 2)
                    sum += tanh(k * M_PI * a / (2.0 * bb)) / pow((double)k, 5.0);
                x.tj = (2.0 * a) * pow(2.0 * bb, 3.0) / 3.0 * (1.0 - 192.0 * (2.0 * bb) / (pow(M_PI, 5.0) * (2.0 * a)) * sum);
            } else {
                s = wsCard_Error(d, c, "SECTION of *BEAM SECTION must be CIRC or RECT");
                goto fail;
            }
            if (c->nData > 1) {
                s = wsLine_Error(d, &d->lines[c->firstData + 1], "*BEAM SECTION takes at most one data line (n1x, n1y, n1z)");
                goto fail;
            }
            if (c->nData == 1) {
                const wsDataLine *l = &d->lines[c->firstData];
                int n;
                if ((s = wsLine_Numbers(d, l, x.n1, 3, &n))) goto fail;
                if (n != 3 || !wsNormalize3(x.n1)) {
                    s = wsLine_Error(d, l, "beam section axis needs three numbers, not all zero");
                    goto fail;
                }
                x.hasN1 = 1;
            }
        }
        if (x.type != ws_elemHex8 && !wsElementSupported(x.type)) {
            s = wsCard_Error(d, c, "*%s is not supported by this wheelsim build", c->keyword);
            goto fail;
        }
        const char *elset, *mat;
        if ((s = wsCard_String(d, c, "ELSET", 1, &elset))) goto fail;
        if ((s = wsCard_String(d, c, "MATERIAL", 1, &mat))) goto fail;
        const wsSet *set = wsMesh_FindSet(&m->mesh, elset, 1);
        if (!set) {
            s = wsCard_Error(d, c, "element set %.60s is not defined", elset);
            goto fail;
        }
        x.set = setIndex(&m->mesh, set);
        x.mat = -1;
        for (int i = 0; i < m->nmat; ++i)
            if (strcasecmp(m->mat[i].name, mat) == 0) x.mat = i;
        if (x.mat < 0) {
            s = wsCard_Error(d, c, "material %.60s is not defined", mat);
            goto fail;
        }
        if (x.type != ws_elemHex8 && !m->mat[x.mat].isotropic) {
            s = wsCard_Error(d, c, "*%s needs an ISOTROPIC material (%.60s is orthotropic)", c->keyword, mat);
            goto fail;
        }
        sec = wsRealloc(sec, (size_t)nsec + 1, sizeof(wsSection));
        sec[nsec++] = x;
    }
    *secOut = sec;
    *nsecOut = nsec;
    return ws_ok;
fail:
    wsFree(sec);
    return s;
}

static const char *const g_known[] = {"HEADING", "NODE", "ELEMENT", "ELSET", "NSET", "MATERIAL",
                                      "SOLID SECTION", "SHELL SECTION", "BEAM SECTION", "HUB",
                                      "GROUND", "OBSTACLE", "CONTACT", "CONTROL", "OUTPUT",
                                      "BOUNDARY", "CLOAD", "INITIAL VELOCITY", "TIE", NULL};

static wsStatus checkKeywords(const wsDeck *d)
{
    for (int i = 0; i < d->ncards; ++i) {
        const wsCard *c = &d->cards[i];
        int ok = 0;
        for (const char *const *k = g_known; *k; ++k)
            if (strcmp(*k, c->keyword) == 0) ok = 1;
        if (!ok) return wsCard_Error(d, c, "unknown keyword *%.40s", c->keyword);
        if (strcmp(c->keyword, "HEADING") == 0 && c->nparam > 0)
            return wsCard_Error(d, c, "*HEADING takes no parameters");
    }
    return ws_ok;
}

static void allocNodes(wsModel *m)
{
    size_t n = (size_t)m->nn;
    double **f[] = {&m->X, &m->Y, &m->Z, &m->x, &m->y, &m->z, &m->vx, &m->vy, &m->vz, &m->fx,
                    &m->fy, &m->fz, &m->fix, &m->fiy, &m->fiz, &m->rx, &m->ry, &m->rz, &m->mass,
                    &m->massPhys, &m->qw, &m->qx, &m->qy, &m->qz, &m->wx, &m->wy, &m->wz,
                    &m->mx, &m->my, &m->mz, &m->mix, &m->miy, &m->miz, &m->jrot, &m->jrotPhys};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i) *f[i] = wsAlloc(n, sizeof(double));
    m->active = wsAlloc(n, 1);
    m->fixMask = wsAlloc(n, 1);
    m->hubNode = wsAlloc(n, 1);
    m->hasRot = wsAlloc(n, 1);
    for (size_t i = 0; i < n; ++i) {
        m->X[i] = m->x[i] = m->mesh.X[i];
        m->Y[i] = m->y[i] = m->mesh.Y[i];
        m->Z[i] = m->z[i] = m->mesh.Z[i];
        m->qw[i] = 1.0;
    }
}

static wsStatus setupHexes(wsModel *m, const wsSection *sec, const int *secOf)
{
    const wsMesh *me = &m->mesh;
    int n = 0;
    for (int e = 0; e < me->ne; ++e) n += me->elemType[e] == ws_elemHex8;
    m->nhex = n;
    m->hexElem = wsAlloc((size_t)n, sizeof(int));
    m->hexNode = wsAlloc((size_t)n * 8, sizeof(int));
    m->hexMat = wsAlloc((size_t)n, sizeof(int));
    m->hexK = wsAlloc((size_t)n * 576, sizeof(float));
    m->hexXr = wsAlloc((size_t)n * 24, sizeof(double));
    m->hexJinv = wsAlloc((size_t)n * 9, sizeof(double));
    m->hexDn = wsAlloc((size_t)n * 24, sizeof(double));
    m->hexAxes = wsAlloc((size_t)n * 9, sizeof(double));
    m->hexR = wsAlloc((size_t)n * 9, sizeof(double));
    m->hexMass = wsAlloc((size_t)n, sizeof(double));
    m->hexLam = wsAlloc((size_t)n, sizeof(double));
    m->hexScale = wsAlloc((size_t)n, sizeof(double));
    m->hexEnergy = wsAlloc((size_t)n, sizeof(double));
    m->hexLen = wsAlloc((size_t)n, sizeof(double));
    m->hexSms = wsAlloc((size_t)n, 1);
    int h = 0;
    for (int e = 0; e < me->ne; ++e) {
        if (me->elemType[e] != ws_elemHex8) continue;
        const wsSection *s = &sec[secOf[e]];
        const wsMaterial *mat = &m->mat[s->mat];
        double X[24], xc[3] = {0, 0, 0};
        for (int a = 0; a < 8; ++a) {
            int i = me->elemNode[8 * e + a];
            m->hexNode[8 * h + a] = i;
            X[3 * a] = m->X[i];
            X[3 * a + 1] = m->Y[i];
            X[3 * a + 2] = m->Z[i];
            for (int k = 0; k < 3; ++k) xc[k] += X[3 * a + k] / 8.0;
        }
        for (int a = 0; a < 8; ++a)
            for (int k = 0; k < 3; ++k) m->hexXr[24 * h + 3 * a + k] = X[3 * a + k] - xc[k];
        wsHex8_MomentInertiaInverse(m->hexXr + 24 * h, m->hexJinv + 9 * h);
        double *A = m->hexAxes + 9 * h;
        memset(A, 0, 9 * sizeof(double));
        if (!s->cylindrical) {
            A[0] = A[4] = A[8] = 1.0;
        } else {
            double er[3] = {xc[0] - s->axisX, 0.0, xc[2] - s->axisZ}, ea[3] = {0, 1, 0}, ec[3];
            if (!(wsNorm3(er) > 1e-12))
                return wsLine_Error(&m->deck, &m->deck.lines[me->elemLine[e]], "element %ld lies on the cylindrical axis", me->elemLabel[e]);
            wsNormalize3(er);
            wsCross3(ea, er, ec);
            for (int k = 0; k < 3; ++k) {
                A[k] = er[k];
                A[3 + k] = ec[k];
                A[6 + k] = ea[k];
            }
        }
        double Cg[36], vol, K[576];
        wsRotateStiffness(mat->C, A, Cg);
        if (wsHex8_Stiffness(X, Cg, K, m->hexDn + 24 * h, &vol))
            return wsLine_Error(&m->deck, &m->deck.lines[me->elemLine[e]], "element %ld has a non-positive Jacobian (node order or shape)", me->elemLabel[e]);
        m->hexMat[h] = s->mat;
        m->hexElem[h] = e;
        m->hexMass[h] = mat->rho * vol;
        double dm[24];
        for (int k = 0; k < 24; ++k) dm[k] = m->hexMass[h] / 8.0;
        m->hexLam[h] = 1.02 * wsMaxEigenvalue(K, dm, 24);
        for (int k = 0; k < 576; ++k) m->hexK[576 * h + k] = (float)K[k];
        m->hexScale[h] = 1.0;
        /* mean edge length: 12 edges of the brick */
        static const int ed[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
        double L = 0.0;
        for (int k = 0; k < 12; ++k) {
            double dd[3] = {X[3 * ed[k][1]] - X[3 * ed[k][0]], X[3 * ed[k][1] + 1] - X[3 * ed[k][0] + 1], X[3 * ed[k][1] + 2] - X[3 * ed[k][0] + 2]};
            L += wsNorm3(dd) / 12.0;
        }
        m->hexLen[h] = L;
        for (int k = 0; k < 9; ++k) m->hexR[9 * h + k] = (k % 4 == 0) ? 1.0 : 0.0;
        ++h;
    }
    return ws_ok;
}

static wsStatus setupShells(wsModel *m, const wsSection *sec, const int *secOf)
{
    const wsMesh *me = &m->mesh;
    int n = 0;
    for (int e = 0; e < me->ne; ++e) n += me->elemType[e] == ws_elemShell4;
    m->nshell = n;
    m->shElem = wsAlloc((size_t)n, sizeof(int));
    m->shNode = wsAlloc((size_t)n * 4, sizeof(int));
    m->shMat = wsAlloc((size_t)n, sizeof(int));
    m->shK = wsAlloc((size_t)n * WS_SHELL4_PACKED, sizeof(float));
    m->shXl = wsAlloc((size_t)n * 12, sizeof(double));
    m->shE0 = wsAlloc((size_t)n * 9, sizeof(double));
    m->shThick = wsAlloc((size_t)n, sizeof(double));
    m->shArea = wsAlloc((size_t)n, sizeof(double));
    m->shMass = wsAlloc((size_t)n, sizeof(double));
    m->shLam = wsAlloc((size_t)n, sizeof(double));
    m->shScale = wsAlloc((size_t)n, sizeof(double));
    m->shEnergy = wsAlloc((size_t)n, sizeof(double));
    m->shLen = wsAlloc((size_t)n, sizeof(double));
    m->shSms = wsAlloc((size_t)n, 1);
    int k = 0;
    for (int e = 0; e < me->ne; ++e) {
        if (me->elemType[e] != ws_elemShell4) continue;
        const wsSection *s = &sec[secOf[e]];
        const wsMaterial *mat = &m->mat[s->mat];
        double X[12];
        for (int a = 0; a < 4; ++a) {
            int i = me->elemNode[8 * e + a];
            m->shNode[4 * k + a] = i;
            X[3 * a] = m->X[i];
            X[3 * a + 1] = m->Y[i];
            X[3 * a + 2] = m->Z[i];
            m->hasRot[i] = 1;
        }
        wsShell4Props p;
        double K[576];
        if (wsShell4_Setup(X, mat->E[0], mat->nu[0], s->thickness, mat->rho, K, m->shXl + 12 * k, m->shE0 + 9 * k, &p))
            return wsLine_Error(&m->deck, &m->deck.lines[me->elemLine[e]], "shell element %ld is degenerate or too warped", me->elemLabel[e]);
        wsShell4_Pack(K, m->shK + WS_SHELL4_PACKED * k);
        m->shElem[k] = e;
        m->shMat[k] = s->mat;
        m->shThick[k] = s->thickness;
        m->shArea[k] = p.area;
        m->shMass[k] = p.mass;
        m->shLam[k] = 1.02 * p.lambda;
        m->shScale[k] = 1.0;
        m->shLen[k] = p.length;
        ++k;
    }
    return ws_ok;
}

static wsStatus setupBeams(wsModel *m, const wsSection *sec, const int *secOf)
{
    const wsMesh *me = &m->mesh;
    int n = 0;
    for (int e = 0; e < me->ne; ++e) n += me->elemType[e] == ws_elemBeam2;
    m->nbeam = n;
    m->bmElem = wsAlloc((size_t)n, sizeof(int));
    m->bmNode = wsAlloc((size_t)n * 2, sizeof(int));
    m->bmMat = wsAlloc((size_t)n, sizeof(int));
    m->bmK = wsAlloc((size_t)n * 144, sizeof(double));
    m->bmE0 = wsAlloc((size_t)n * 9, sizeof(double));
    m->bmL0 = wsAlloc((size_t)n, sizeof(double));
    m->bmArea = wsAlloc((size_t)n, sizeof(double));
    m->bmMass = wsAlloc((size_t)n, sizeof(double));
    m->bmLam = wsAlloc((size_t)n, sizeof(double));
    m->bmScale = wsAlloc((size_t)n, sizeof(double));
    m->bmEnergy = wsAlloc((size_t)n, sizeof(double));
    m->bmSms = wsAlloc((size_t)n, 1);
    int k = 0;
    for (int e = 0; e < me->ne; ++e) {
        if (me->elemType[e] != ws_elemBeam2) continue;
        const wsSection *s = &sec[secOf[e]];
        const wsMaterial *mat = &m->mat[s->mat];
        double X[6];
        for (int a = 0; a < 2; ++a) {
            int i = me->elemNode[8 * e + a];
            m->bmNode[2 * k + a] = i;
            X[3 * a] = m->X[i];
            X[3 * a + 1] = m->Y[i];
            X[3 * a + 2] = m->Z[i];
            m->hasRot[i] = 1;
        }
        wsBeam2Section bs = {s->area, s->i2, s->i3, s->tj, {s->n1[0], s->n1[1], s->n1[2]}, s->hasN1};
        wsBeam2Props p;
        int r = wsBeam2_Setup(X, mat->E[0], mat->G[0], mat->rho, &bs, m->bmK + 144 * k, m->bmE0 + 9 * k, &p);
        if (r == 1)
            return wsLine_Error(&m->deck, &m->deck.lines[me->elemLine[e]], "beam element %ld has zero length", me->elemLabel[e]);
        if (r == 2)
            return wsLine_Error(&m->deck, &m->deck.lines[m->deck.cards[s->card].firstData], "beam section axis n1 is parallel to beam element %ld", me->elemLabel[e]);
        m->bmElem[k] = e;
        m->bmMat[k] = s->mat;
        m->bmL0[k] = p.length;
        m->bmArea[k] = s->area;
        m->bmMass[k] = p.mass;
        m->bmLam[k] = 1.02 * p.lambda;
        m->bmScale[k] = 1.0;
        ++k;
    }
    return ws_ok;
}

/* Lumped masses (translational and rotary) from the element masses and scales. */
static void assembleMasses(wsModel *m, int physical)
{
    for (int i = 0; i < m->nn; ++i) m->mass[i] = m->jrot[i] = 0.0;
    /* selectively scaled elements keep their physical translational masses
     * (their added mass is in the non-diagonal part) */
    for (int h = 0; h < m->nhex; ++h) {
        double me = m->hexMass[h] * ((physical || m->hexSms[h]) ? 1.0 : m->hexScale[h]) / 8.0;
        for (int a = 0; a < 8; ++a) m->mass[m->hexNode[8 * h + a]] += me;
    }
    for (int k = 0; k < m->nshell; ++k) {
        double sc = physical ? 1.0 : m->shScale[k];
        double me = m->shMass[k] * sc / 4.0;
        double j = me * wsShell4_RotaryFactor(m->shArea[k], m->shThick[k]);
        if (m->shSms[k]) me = m->shMass[k] / 4.0;
        for (int a = 0; a < 4; ++a) {
            m->mass[m->shNode[4 * k + a]] += me;
            m->jrot[m->shNode[4 * k + a]] += j;
        }
    }
    for (int k = 0; k < m->nbeam; ++k) {
        double sc = physical ? 1.0 : m->bmScale[k];
        double me = m->bmMass[k] * sc / 2.0;
        double j = me * wsBeam2_RotaryFactor(m->bmL0[k], m->bmArea[k]);
        if (m->bmSms[k]) me = m->bmMass[k] / 2.0;
        for (int a = 0; a < 2; ++a) {
            m->mass[m->bmNode[2 * k + a]] += me;
            m->jrot[m->bmNode[2 * k + a]] += j;
        }
    }
    /* a tied slave's translational mass belongs to its face's nodes */
    wsTie_DistributeMass(m);
}

/* Largest k_i/m_i among an element's contact nodes (0 if none). */
static double contactRate(const wsModel *m, const int *nodes, int nen, const double *kNode)
{
    double r = 0.0;
    for (int a = 0; a < nen; ++a) {
        int i = nodes[a];
        if (kNode[i] > 0.0 && wsTie_IsSlave(m, i)) r = fmax(r, kNode[i] * wsTie_InverseMass(m, i));
        else if (kNode[i] > 0.0 && m->mass[i] > 0.0) r = fmax(r, kNode[i] / m->mass[i]);
    }
    return r;
}

static int allFree(const wsModel *m, const int *nodes, int nen)
{
    for (int a = 0; a < nen; ++a)
        if (m->hubNode[nodes[a]] || m->fixMask[nodes[a]]) return 0;
    return 1;
}

/* Selective mass scaling (Olovsson et al. 2005): a scaled element whose nodes
 * are all free adds its mass only to the deformation modes. The contact
 * springs see the unscaled translational masses, so an element whose contact
 * nodes would then break the step stays conventionally scaled. */
static void selectElements(wsModel *m, const double *kNode, double lamT)
{
    /* elements scaled by less than 2 at most double their own (small) mass:
     * conventional scaling costs nothing there and keeps the mass solve small */
    const double th = 2.0;
    for (int h = 0; h < m->nhex; ++h) m->hexSms[h] = m->hexScale[h] > th && allFree(m, m->hexNode + 8 * h, 8);
    for (int k = 0; k < m->nshell; ++k) m->shSms[k] = m->shScale[k] > th && allFree(m, m->shNode + 4 * k, 4);
    for (int k = 0; k < m->nbeam; ++k) m->bmSms[k] = m->bmScale[k] > th && allFree(m, m->bmNode + 2 * k, 2);
    /* the deformation modes still need lambda_e / s_e + kappa <= lambda_T with
     * kappa now from the lighter nodes: raise s_e, or fall back to
     * conventional scaling when the contact spring alone takes half the step */
    struct {
        int n, nen;
        const int *node;
        const double *lam;
        double *scale;
        unsigned char *flag;
    } fam[3] = {{m->nhex, 8, m->hexNode, m->hexLam, m->hexScale, m->hexSms},
                {m->nshell, 4, m->shNode, m->shLam, m->shScale, m->shSms},
                {m->nbeam, 2, m->bmNode, m->bmLam, m->bmScale, m->bmSms}};
    for (int it = 0; it < 20; ++it) {
        assembleMasses(m, 0);
        int changed = 0;
        for (int f = 0; f < 3; ++f)
            for (int e = 0; e < fam[f].n; ++e) {
                if (!fam[f].flag[e]) continue;
                double kap = contactRate(m, fam[f].node + fam[f].nen * e, fam[f].nen, kNode);
                if (fam[f].lam[e] / fam[f].scale[e] + kap <= lamT * 1.0000001) continue;
                if (kap > 0.5 * lamT) fam[f].flag[e] = 0;
                else fam[f].scale[e] = fam[f].lam[e] / (lamT - kap) * 1.000001;
                changed = 1;
            }
        if (!changed) break;
    }
}

/* Local DOF number of global node i in the selective system (new if unseen). */
static int smsLocalOf(wsModel *m, int i, int *ns)
{
    if (m->smsOf[i] < 0) {
        m->smsOf[i] = *ns;
        m->smsGlobal[(*ns)++] = i;
    }
    return m->smsOf[i];
}

static void buildSelective(wsModel *m)
{
    int n = 0, points = 0;
    for (int h = 0; h < m->nhex; ++h) if (m->hexSms[h]) ++n, points += 8;
    for (int k = 0; k < m->nshell; ++k) if (m->shSms[k]) ++n, points += 4;
    for (int k = 0; k < m->nbeam; ++k) if (m->bmSms[k]) ++n, points += 2;
    m->nsms = n;
    m->smsStart = wsAlloc((size_t)n + 1, sizeof(int));
    m->smsPointNode = wsAlloc((size_t)points + 1, sizeof(int));
    m->smsPairStart = wsAlloc((size_t)points + 1, sizeof(int));
    m->smsPairLocal = wsAlloc((size_t)4 * points + 1, sizeof(int));
    m->smsPairW = wsAlloc((size_t)4 * points + 1, sizeof(double));
    m->smsNodeStart = wsAlloc((size_t)n + 1, sizeof(int));
    m->smsNodeList = wsAlloc((size_t)4 * points + 1, sizeof(int));
    m->smsMu = wsAlloc((size_t)n, sizeof(double));
    m->smsOf = wsAlloc((size_t)m->nn, sizeof(int));
    m->smsGlobal = wsAlloc((size_t)m->nn, sizeof(int));
    for (int i = 0; i < m->nn; ++i) m->smsOf[i] = -1;
    int e = 0, a = 0, q = 0, nl = 0;
    struct {
        int n, nen;
        const int *node;
        const double *scale, *mass;
        const unsigned char *flag;
    } fam[3] = {{m->nhex, 8, m->hexNode, m->hexScale, m->hexMass, m->hexSms},
                {m->nshell, 4, m->shNode, m->shScale, m->shMass, m->shSms},
                {m->nbeam, 2, m->bmNode, m->bmScale, m->bmMass, m->bmSms}};
    int ns = 0;
    for (int f = 0; f < 3; ++f)
        for (int k = 0; k < fam[f].n; ++k) {
            if (!fam[f].flag[k]) continue;
            m->smsStart[e] = a;
            m->smsNodeStart[e] = nl;
            for (int b = 0; b < fam[f].nen; ++b) {
                int i = fam[f].node[fam[f].nen * k + b];
                m->smsPointNode[a] = i;
                m->smsPairStart[a++] = q;
                if (wsTie_IsSlave(m, i)) {
                    /* a tied node is the bilinear sum of its face's nodes */
                    int t = m->tie.slotOf[i];
                    for (int c = 0; c < 4; ++c) {
                        if (!(m->tie.w[4 * t + c] > 0.0)) continue;
                        m->smsPairLocal[q] = smsLocalOf(m, m->tie.master[4 * t + c], &ns);
                        m->smsPairW[q++] = m->tie.w[4 * t + c];
                    }
                } else {
                    m->smsPairLocal[q] = smsLocalOf(m, i, &ns);
                    m->smsPairW[q++] = 1.0;
                }
            }
            /* the element's distinct local nodes */
            for (int r = m->smsPairStart[m->smsStart[e]]; r < q; ++r) {
                int l = m->smsPairLocal[r], seen = 0;
                for (int u = m->smsNodeStart[e]; u < nl; ++u) seen |= m->smsNodeList[u] == l;
                if (!seen) m->smsNodeList[nl++] = l;
            }
            m->smsMu[e++] = (fam[f].scale[k] - 1.0) * fam[f].mass[k] / fam[f].nen;
        }
    m->smsStart[e] = a;
    m->smsPairStart[a] = q;
    m->smsNodeStart[e] = nl;
    m->nsmsNodes = ns;
    m->smsMass = wsAlloc((size_t)ns, sizeof(double));
    m->smsDiag = wsAlloc((size_t)ns, sizeof(double));
    for (int j = 0; j < ns; ++j) m->smsMass[j] = m->smsDiag[j] = m->mass[m->smsGlobal[j]];
    /* diagonal of mu_e [sum_a x_a^2 - (sum_a x_a)^2 / n], x_a = sum w x_l:
     * mu_e [sum_a w_al^2 - (sum_a w_al)^2 / n] */
    double *wsum = wsAlloc((size_t)(ns > 0 ? ns : 1), sizeof(double));
    double *wsq = wsAlloc((size_t)(ns > 0 ? ns : 1), sizeof(double));
    for (int k = 0; k < n; ++k) {
        int nen = m->smsStart[k + 1] - m->smsStart[k];
        for (int b = m->smsStart[k]; b < m->smsStart[k + 1]; ++b)
            for (int r = m->smsPairStart[b]; r < m->smsPairStart[b + 1]; ++r) {
                double w = m->smsPairW[r];
                wsq[m->smsPairLocal[r]] += w * w;
                wsum[m->smsPairLocal[r]] += w;
            }
        for (int u = m->smsNodeStart[k]; u < m->smsNodeStart[k + 1]; ++u) {
            int l = m->smsNodeList[u];
            m->smsDiag[l] += m->smsMu[k] * (wsq[l] - wsum[l] * wsum[l] / nen);
            wsq[l] = wsum[l] = 0.0;
        }
    }
    wsFree(wsum);
    wsFree(wsq);
}

/* The selective mass matrix is constant: factor it once (envelope Cholesky in
 * reverse Cuthill-McKee order) unless MASS_SOLVER=CG, the envelope would pass
 * 3e7 doubles (240 MB) or a pivot is not positive; the step then keeps the
 * conjugate gradient. */
static void setupMassSolver(wsModel *m)
{
    m->massFactor = NULL;
    if (m->nsms == 0 || m->control.massSolverCg) return;
    wsMassFactorStatus st;
    m->massFactor = wsMassFactor_Build(m->nsmsNodes, m->smsMass, m->nsms, m->smsStart, m->smsPairStart, m->smsPairLocal,
                                       m->smsPairW, m->smsNodeStart, m->smsNodeList, m->smsMu, 3e7, &st);
}

/* Stable step and mass scaling (see DECK.md: element eigenvalue bound plus the
 * contact springs, conventional per-element scaling to the target step). */
static void setupTimeStep(wsModel *m)
{
    double *kNode = wsAlloc((size_t)m->nn, sizeof(double));
    double *kNodeScaled = wsAlloc((size_t)m->nn, sizeof(double));
    double *kNodeSelective = wsAlloc((size_t)m->nn, sizeof(double));
    /* The stable step counts each contact spring CONTACT_FACTOR times (default
     * 24: omega_c dt <= 0.37 at SAFETY 0.9), so that it resolves a node's
     * touch: central differences gain about (omega_c dt)^2 / 3 of the energy a
     * spring takes up as it switches on, and a touch on the stiff default
     * penalty excites the elements' fastest modes, whose energy the balance
     * books at whole steps. An elastic impact then balances within 0.5 % (4
     * times: 4.3 %; tests/solver/test_energy.py). Scaling the mass to a
     * target step (a quasi-static run) counts them 4 times, twice that with an
     * obstacle (a node can press on ground and step at once): a node starting
     * to touch gains little energy (no chatter) without mass added for the
     * margin. A selectively scaled node keeps the rigorous bound, k_i once,
     * twice with an obstacle. */
    double factor = m->contact.obstacle ? 2.0 : 1.0;
    for (int c = 0; c < m->contact.n; ++c) {
        kNode[m->contact.node[c]] = m->control.contactFactor * m->contact.k[c];
        kNodeScaled[m->contact.node[c]] = 4.0 * factor * m->contact.k[c];
        kNodeSelective[m->contact.node[c]] = factor * m->contact.k[c];
    }
    wsTie_AddSprings(m, kNode);
    wsTie_AddSprings(m, kNodeScaled);
    wsTie_AddSprings(m, kNodeSelective);
    double safety = m->control.safety;
    assembleMasses(m, 1);
    for (int i = 0; i < m->nn; ++i) {
        m->massPhys[i] = m->mass[i];
        m->jrotPhys[i] = m->jrot[i];
    }
    double lamMax = 0.0;
    for (int h = 0; h < m->nhex; ++h) lamMax = fmax(lamMax, m->hexLam[h] + contactRate(m, m->hexNode + 8 * h, 8, kNode));
    for (int k = 0; k < m->nshell; ++k) lamMax = fmax(lamMax, m->shLam[k] + contactRate(m, m->shNode + 4 * k, 4, kNode));
    for (int k = 0; k < m->nbeam; ++k) lamMax = fmax(lamMax, m->bmLam[k] + contactRate(m, m->bmNode + 2 * k, 2, kNode));
    m->dtStable = lamMax > 0.0 ? safety * 2.0 / sqrt(lamMax) : 1e30;
    m->dt = m->dtStable;
    m->addedMass = 0.0;
    if (m->control.dtTarget > 0.0) {
        double target = m->control.dtTarget;
        if (target > m->dtStable) {
            /* lambda allowed at the target step */
            double lamT = pow(2.0 * safety / target, 2.0);
            for (int it = 0; it < 50; ++it) {
                int changed = 0;
                for (int h = 0; h < m->nhex; ++h) {
                    double l = m->hexLam[h] / m->hexScale[h] + contactRate(m, m->hexNode + 8 * h, 8, kNodeScaled);
                    if (l > lamT * 1.0000001) {
                        m->hexScale[h] *= l / lamT;
                        changed = 1;
                    }
                }
                for (int k = 0; k < m->nshell; ++k) {
                    double l = m->shLam[k] / m->shScale[k] + contactRate(m, m->shNode + 4 * k, 4, kNodeScaled);
                    if (l > lamT * 1.0000001) {
                        m->shScale[k] *= l / lamT;
                        changed = 1;
                    }
                }
                for (int k = 0; k < m->nbeam; ++k) {
                    double l = m->bmLam[k] / m->bmScale[k] + contactRate(m, m->bmNode + 2 * k, 2, kNodeScaled);
                    if (l > lamT * 1.0000001) {
                        m->bmScale[k] *= l / lamT;
                        changed = 1;
                    }
                }
                assembleMasses(m, 0);
                if (!changed) break;
            }
            /* a selectively scaled node carries the mass of its elements'
             * deformation modes too: its spring alone is far slower than
             * k_i / m_i (a single node: about 1/50 of it in omega^2 at 200-fold
             * scaling), so the rigorous bound without the chatter margin is
             * kept there; otherwise doubling the penalty would turn a scaled
             * tread band to conventional scaling and give it 200 times its
             * rolling inertia */
            if (m->control.selective) selectElements(m, kNodeSelective, lamT);
            /* a last rise of 0.1 % covers what the loop left */
            m->dt = target / 1.001;
        } else {
            m->dt = target;
        }
    }
    assembleMasses(m, 0);
    m->addedMass = 0.0;
    m->physMass = 0.0;
    for (int i = 0; i < m->nn; ++i) {
        m->addedMass += m->mass[i] - m->massPhys[i];
        m->physMass += m->massPhys[i];
    }
    buildSelective(m);
    setupMassSolver(m);

    for (int e = 0; e < m->nsms; ++e) m->addedMass += m->smsMu[e] * (m->smsStart[e + 1] - m->smsStart[e]);
    if (m->addedMass < 0.0) m->addedMass = 0.0;
    wsFree(kNode);
    wsFree(kNodeScaled);
    wsFree(kNodeSelective);
}

static wsStatus applyInitialVelocity(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    for (int ci = 0; ci < d->ncards; ++ci) {
        const wsCard *c = &d->cards[ci];
        if (strcmp(c->keyword, "INITIAL VELOCITY") != 0) continue;
        const char *const allowed[] = {"NSET", "VX", "VY", "VZ", "WX", "WY", "WZ", "CX", "CY", "CZ", NULL};
        if ((s = wsCard_Allow(d, c, allowed))) return s;
        if ((s = wsCard_NoData(d, c))) return s;
        int set;
        double v[3], w[3], cc[3];
        const char *nv[3] = {"VX", "VY", "VZ"}, *nw[3] = {"WX", "WY", "WZ"}, *nc[3] = {"CX", "CY", "CZ"};
        if ((s = nodeSet(m, c, "NSET", &set))) return s;
        for (int k = 0; k < 3; ++k) {
            if ((s = wsCard_Double(d, c, nv[k], 0, 0.0, -1e5, 1e5, 0, &v[k]))) return s;
            if ((s = wsCard_Double(d, c, nw[k], 0, 0.0, -1e5, 1e5, 0, &w[k]))) return s;
            if ((s = wsCard_Double(d, c, nc[k], 0, 0.0, -1e6, 1e6, 0, &cc[k]))) return s;
        }
        const wsSet *st = &m->mesh.sets[set];
        for (int q = 0; q < st->n; ++q) {
            int i = st->idx[q];
            double r[3] = {m->X[i] - cc[0], m->Y[i] - cc[1], m->Z[i] - cc[2]}, wr[3];
            wsCross3(w, r, wr);
            m->vx[i] = v[0] + wr[0];
            m->vy[i] = v[1] + wr[1];
            m->vz[i] = v[2] + wr[2];
            if (m->hasRot[i]) {
                m->wx[i] = w[0];
                m->wy[i] = w[1];
                m->wz[i] = w[2];
            }
        }
    }
    return ws_ok;
}

wsStatus wsModel_Build(wsModel *m, wsError *err)
{
    wsDeck *d = &m->deck;
    wsStatus s;
    wsSection *sec = NULL;
    int nsec = 0, *secOf = NULL;
    wsDeck_SetError(err);
    if ((s = checkKeywords(d))) return s;
    if ((s = wsMesh_Read(&m->mesh, d))) return s;
    m->nn = m->mesh.nn;
    allocNodes(m);
    for (int ci = 0; ci < d->ncards; ++ci) {
        if (strcmp(d->cards[ci].keyword, "MATERIAL") != 0) continue;
        wsMaterial mat;
        if ((s = wsMaterial_Read(&mat, d, ci))) return s;
        for (int i = 0; i < m->nmat; ++i)
            if (strcasecmp(m->mat[i].name, mat.name) == 0)
                return wsCard_Error(d, &d->cards[ci], "material %.60s defined twice", mat.name);
        m->mat = wsRealloc(m->mat, (size_t)m->nmat + 1, sizeof(wsMaterial));
        m->mat[m->nmat++] = mat;
    }
    if ((s = readControl(m))) return s;
    if ((s = readOutput(m))) return s;
    if ((s = readHub(m))) return s;
    if ((s = readContactCards(m))) return s;
    if ((s = readLoadsAndSupports(m))) return s;
    if ((s = readSections(m, &sec, &nsec))) return s;
    /* one section per element */
    secOf = wsAlloc((size_t)m->mesh.ne, sizeof(int));
    for (int e = 0; e < m->mesh.ne; ++e) secOf[e] = -1;
    for (int k = 0; k < nsec; ++k) {
        const wsSet *set = &m->mesh.sets[sec[k].set];
        const wsCard *c = &d->cards[sec[k].card];
        for (int q = 0; q < set->n; ++q) {
            int e = set->idx[q];
            if (secOf[e] >= 0) {
                s = wsCard_Error(d, c, "element %ld already has a section (line %d)", m->mesh.elemLabel[e], d->cards[sec[secOf[e]].card].line);
                goto done;
            }
            if (m->mesh.elemType[e] != sec[k].type) {
                static const char *const names[] = {"8-node hexahedron", "4-node shell", "2-node beam"};
                s = wsCard_Error(d, c, "*%s cannot be given to element %ld (a %s)", c->keyword, m->mesh.elemLabel[e], names[m->mesh.elemType[e]]);
                goto done;
            }
            secOf[e] = k;
        }
    }
    for (int e = 0; e < m->mesh.ne; ++e)
        if (secOf[e] < 0) {
            s = wsLine_Error(d, &d->lines[m->mesh.elemLine[e]], "element %ld has no section", m->mesh.elemLabel[e]);
            goto done;
        }
    if (m->mesh.ne == 0) {
        s = wsDeck_Error(d, 0, 1, "the deck has no elements");
        goto done;
    }
    if ((s = wsTie_Setup(m))) goto done;
    if ((s = setupHexes(m, sec, secOf))) goto done;
    if ((s = setupShells(m, sec, secOf))) goto done;
    if ((s = setupBeams(m, sec, secOf))) goto done;
    assembleMasses(m, 1);
    for (int i = 0; i < m->nn; ++i) m->active[i] = m->mass[i] > 0.0 || wsTie_IsSlave(m, i);
    if (m->hub.present) {
        const wsSet *set = &m->mesh.sets[m->hub.set];
        for (int q = 0; q < set->n; ++q) {
            m->hubNode[set->idx[q]] = 1;
            m->active[set->idx[q]] = 1;
        }
    }
    /* supports: mark DOFs, refuse conflicts with the hub and missing rotations */
    for (int b = 0; b < m->nbc; ++b) {
        const wsSet *set = &m->mesh.sets[m->bc[b].set];
        const wsCard *c = NULL;
        int seen = 0;
        for (int ci = 0; ci < d->ncards; ++ci)
            if (strcmp(d->cards[ci].keyword, "BOUNDARY") == 0 && seen++ == b) c = &d->cards[ci];
        for (int q = 0; q < set->n; ++q) {
            int i = set->idx[q];
            if (m->hubNode[i]) {
                s = wsCard_Error(d, c, "node %ld is in the hub and cannot also have a *BOUNDARY", m->mesh.nodeLabel[i]);
                goto done;
            }
            if ((m->bc[b].dofMask & 0x38) && !m->hasRot[i]) {
                s = wsCard_Error(d, c, "node %ld has no rotational DOFs (only shell and beam nodes do)", m->mesh.nodeLabel[i]);
                goto done;
            }
            m->fixMask[i] |= (unsigned char)m->bc[b].dofMask;
        }
    }
    {
        int seen = 0;
        for (int ci = 0; ci < d->ncards; ++ci) {
            if (strcmp(d->cards[ci].keyword, "CLOAD") != 0) continue;
            const wsLoad *l = &m->load[seen++];
            const wsSet *set = &m->mesh.sets[l->set];
            for (int q = 0; q < set->n; ++q)
                if (l->dof >= 3 && !m->hasRot[set->idx[q]]) {
                    s = wsCard_Error(d, &d->cards[ci], "node %ld has no rotational DOFs for a moment", m->mesh.nodeLabel[set->idx[q]]);
                    goto done;
                }
        }
    }
    if ((s = wsContact_Setup(m))) goto done;
    setupTimeStep(m);
    if (m->contact.present) wsContact_SetDamping(m);
    if ((s = applyInitialVelocity(m))) goto done;
done:
    wsFree(sec);
    wsFree(secOf);
    return s;
}
