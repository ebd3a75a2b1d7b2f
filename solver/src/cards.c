/* Reading the deck's cards into the model's definitions (cards.h). */
#include "cards.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include "la.h"
#include "soil.h"

/* Element families this build implements. */
static int elementSupported(wsElemType t) { return t == ws_elemHex8 || t == ws_elemShell4 || t == ws_elemBeam2; }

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

wsStatus wsCards_NodeSet(wsModel *m, const wsCard *c, const char *param, int *out)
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

wsStatus wsCards_ReadControl(wsModel *m)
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
    k->maxAddedMass = WS_MAX_ADDED_MASS;
    k->equilibriumTol = WS_EQUILIBRIUM_TOL;
    k->equilibriumCheck = 1;
    k->keTol = WS_KE_TOL;
    k->swingTol = WS_SWING_TOL;
    if (s) return s;
    /* a run without time has nothing to show: refuse it rather than write
     * the initial state as a result */
    if (!c)
        return wsDeck_Error(d, 0, 1,
                            "the deck defines no time stepping: give *CONTROL with SETTLE_TIME or DRIVE_TIME > 0 (s)");
    const char *const allowed[] = {"SETTLE_TIME",
                                   "DRIVE_TIME",
                                   "DAMPING",
                                   "DRIVE_DAMPING",
                                   "DT",
                                   "MAX_STEPS",
                                   "GRAVITY",
                                   "ENERGY_TOL",
                                   "SAFETY",
                                   "CONTACT_FACTOR",
                                   "MASS_SCALING",
                                   "MASS_SOLVER",
                                   "MAX_ADDED_MASS",
                                   "EQUILIBRIUM_TOL",
                                   "KE_TOL",
                                   "SWING_TOL",
                                   "EQUILIBRIUM_CHECK",
                                   NULL};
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
    if ((s = wsCard_Double(d, c, "MAX_ADDED_MASS", 0, WS_MAX_ADDED_MASS, 0.0, 1e30, 0, &k->maxAddedMass))) return s;
    if ((s = wsCard_Double(d, c, "EQUILIBRIUM_TOL", 0, WS_EQUILIBRIUM_TOL, 0.0, 1e30, 0, &k->equilibriumTol))) return s;
    if ((s = wsCard_YesNo(d, c, "EQUILIBRIUM_CHECK", 1, &k->equilibriumCheck))) return s;
    if ((s = wsCard_Double(d, c, "KE_TOL", 0, WS_KE_TOL, 0.0, 1e30, 0, &k->keTol))) return s;
    if ((s = wsCard_Double(d, c, "SWING_TOL", 0, WS_SWING_TOL, 0.0, 1e30, 0, &k->swingTol))) return s;
    if (!wsCard_Find(c, "DT")) k->dtTarget = 0.0;
    if (!(k->settleTime + k->driveTime > 0.0))
        return wsCard_Error(d, c,
                            "the deck defines no time stepping: SETTLE_TIME or DRIVE_TIME of *CONTROL must be > 0 (s)");
    const char *ms;
    if ((s = wsCard_String(d, c, "MASS_SCALING", 0, &ms))) return s;
    if (!ms || strcasecmp(ms, "SELECTIVE") == 0)
        k->selective = 1;
    else if (strcasecmp(ms, "CONVENTIONAL") == 0)
        k->selective = 0;
    else
        return wsCard_Error(d, c, "MASS_SCALING of *CONTROL must be SELECTIVE or CONVENTIONAL");
    const char *mv;
    if ((s = wsCard_String(d, c, "MASS_SOLVER", 0, &mv))) return s;
    if (!mv || strcasecmp(mv, "AUTO") == 0)
        k->massSolverCg = 0;
    else if (strcasecmp(mv, "CG") == 0)
        k->massSolverCg = 1;
    else
        return wsCard_Error(d, c, "MASS_SOLVER of *CONTROL must be AUTO or CG");
    return ws_ok;
}

wsStatus wsCards_ReadOutput(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const wsCard *c = findSingle(d, "OUTPUT", &s);
    wsOutputDef *o = &m->output;
    memset(o, 0, sizeof *o);
    o->watchSet = -1;
    o->objectiveStart = -1.0;
    if (s || !c) return s;
    const char *const allowed[] = {"HISTORY_DT", "STRAINS", "STRAIN_DT",       "FRAMES", "NODES",
                                   "ELEMENTS",   "WATCH",   "OBJECTIVE_START", NULL};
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
    if (wsCard_Find(c, "WATCH") && (s = wsCards_NodeSet(m, c, "WATCH", &o->watchSet))) return s;
    return ws_ok;
}

wsStatus wsCards_ReadHub(wsModel *m)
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
    if ((s = wsCards_NodeSet(m, c, "NSET", &h->set))) return s;
    if ((s = wsCard_Double(d, c, "MASS", 0, 0.0, 0.0, 1e9, 0, &h->mass))) return s;
    if ((s = wsCard_Double(d, c, "LOAD", 0, 0.0, 0.0, 1e12, 0, &h->load))) return s;
    if ((s = wsCard_Double(d, c, "OMEGA", 0, 0.0, -1e4, 1e4, 0, &h->omega))) return s;
    if ((s = wsCard_Double(d, c, "VX", 0, 0.0, -1e4, 1e4, 0, &h->vx))) return s;
    if ((s = wsCard_Double(d, c, "VY", 0, 0.0, -1e4, 1e4, 0, &h->vy))) return s;
    if ((s = wsCard_Double(d, c, "RAMP", 0, 0.0, 0.0, 1e6, 0, &h->ramp))) return s;
    if ((s = wsCard_Double(d, c, "INERTIA", 0, 0.0, 0.0, 1e9, 0, &h->inertia))) return s;
    const char *shape;
    if ((s = wsCard_String(d, c, "RAMP_SHAPE", 0, &shape))) return s;
    if (!shape || strcasecmp(shape, "SMOOTH") == 0)
        h->rampLinear = 0;
    else if (strcasecmp(shape, "LINEAR") == 0)
        h->rampLinear = 1;
    else
        return wsCard_Error(d, c, "RAMP_SHAPE of *HUB must be SMOOTH or LINEAR");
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

wsStatus wsCards_ReadContact(wsModel *m)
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
        if ((s = wsCards_NodeSet(m, c, "NSET", &k->set))) return s;
        if (!g) return wsCard_Error(d, c, "*CONTACT needs *GROUND");
        k->present = 1;
    } else if (g) {
        return wsCard_Error(d, g, "*GROUND needs *CONTACT, NSET=... (the nodes that can touch it)");
    }
    return ws_ok;
}

wsStatus wsCards_ReadSoil(wsModel *m)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const wsCard *c = findSingle(d, "SOIL", &s);
    m->soil = NULL;
    if (s || !c) return s;
    const char *const allowed[] = {"KC", "KPHI", "N", "B", "COHESION", "PHI", "K", "UNLOAD_MODULUS", "CELL", NULL};
    if ((s = wsCard_Allow(d, c, allowed))) return s;
    if ((s = wsCard_NoData(d, c))) return s;
    if (!m->contact.groundPresent) return wsCard_Error(d, c, "*SOIL needs *GROUND (its Z is the soil's surface)");
    wsSoilDef k;
    memset(&k, 0, sizeof k);
    k.card = (int)(c - d->cards);
    k.penaltyGiven = m->contact.penalty > 0.0;
    /* moduli of real soils span k_c 0-1e7 Pa/m^(n-1), k_phi 1e4-1e9 Pa/m^n
     * (Wong, Table 2.3; n 0.2-1.6); beyond 1e12 is a unit slip */
    if ((s = wsCard_Double(d, c, "KC", 1, 0.0, 0.0, 1e12, 0, &k.kc))) return s;
    if ((s = wsCard_Double(d, c, "KPHI", 1, 0.0, 0.0, 1e12, 0, &k.kphi))) return s;
    if ((s = wsCard_Double(d, c, "N", 1, 0.0, 0.0, 3.0, 1, &k.n))) return s;
    if ((s = wsCard_Double(d, c, "B", 1, 0.0, 0.0, 100.0, 1, &k.b))) return s;
    if ((s = wsCard_Double(d, c, "COHESION", 0, 0.0, 0.0, 1e9, 0, &k.cohesion))) return s;
    /* radians, as every angle of the deck: 90 degrees and beyond is no friction angle */
    if ((s = wsCard_Double(d, c, "PHI", 0, 0.0, 0.0, 1.5707963267948966, 0, &k.phi))) return s;
    if (!(k.phi < 1.5707963267948966))
        return wsCard_Error(d, c, "PHI of *SOIL must be below pi/2 rad (got %g; angles in radians)", k.phi);
    if ((s = wsCard_Double(d, c, "K", 1, 0.0, 0.0, 10.0, 1, &k.shearK))) return s;
    if ((s = wsCard_Double(d, c, "UNLOAD_MODULUS", 1, 0.0, 0.0, 1e15, 1, &k.unload))) return s;
    if ((s = wsCard_Double(d, c, "CELL", 0, 0.0, 0.0, 100.0, 1, &k.cell))) return s;
    if (!wsCard_Find(c, "CELL")) k.cell = 0.0;
    if (!(k.kc / k.b + k.kphi > 0.0))
        return wsCard_Error(d, c, "*SOIL needs KC / B + KPHI > 0 (a soil that carries no pressure)");
    m->soil = wsAlloc(1, sizeof(wsSoil));
    memset(m->soil, 0, sizeof *m->soil);
    m->soil->def = k;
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

wsStatus wsCards_ReadLoadsAndSupports(wsModel *m)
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
            if ((s = wsCards_NodeSet(m, c, "NSET", &b.set))) return s;
            if ((s = wsCard_String(d, c, "DOFS", 1, &dofs))) return s;
            if ((s = parseDofs(d, c, dofs, &b.dofMask))) return s;
            if ((s = wsCard_Double(d, c, "VALUE", 0, 0.0, -1e6, 1e6, 0, &b.value))) return s;
            if ((s = wsCard_Double(d, c, "RAMP", 0, 0.0, 0.0, 1e6, 0, &b.ramp))) return s;
            if ((s = wsCard_Double(d, c, "START", 0, 0.0, 0.0, 1e6, 0, &b.start))) return s;
            if ((s = wsCard_String(d, c, "TYPE", 0, &type))) return s;
            if (!type || strcasecmp(type, "DISPLACEMENT") == 0)
                b.velocity = 0;
            else if (strcasecmp(type, "VELOCITY") == 0)
                b.velocity = 1;
            else
                return wsCard_Error(d, c, "TYPE of *BOUNDARY must be DISPLACEMENT or VELOCITY");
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
            if ((s = wsCards_NodeSet(m, c, "NSET", &l.set))) return s;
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

wsStatus wsCards_ReadSections(wsModel *m, wsSection **secOut, int *nsecOut)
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
            if (!axes || strcasecmp(axes, "CARTESIAN") == 0)
                x.cylindrical = 0;
            else if (strcasecmp(axes, "CYLINDRICAL") == 0)
                x.cylindrical = 1;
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
                for (int k = 1; k < 40; k += 2) sum += tanh(k * M_PI * a / (2.0 * bb)) / pow((double)k, 5.0);
                x.tj = (2.0 * a) * pow(2.0 * bb, 3.0) / 3.0 *
                       (1.0 - 192.0 * (2.0 * bb) / (pow(M_PI, 5.0) * (2.0 * a)) * sum);
            } else {
                s = wsCard_Error(d, c, "SECTION of *BEAM SECTION must be CIRC or RECT");
                goto fail;
            }
            if (c->nData > 1) {
                s = wsLine_Error(d, &d->lines[c->firstData + 1],
                                 "*BEAM SECTION takes at most one data line (n1x, n1y, n1z)");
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
        if (x.type != ws_elemHex8 && !elementSupported(x.type)) {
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

static const char *const g_known[] = {"HEADING",  "NODE",          "ELEMENT",          "ELSET",        "NSET",
                                      "MATERIAL", "SOLID SECTION", "SHELL SECTION",    "BEAM SECTION", "HUB",
                                      "GROUND",   "OBSTACLE",      "CONTACT",          "CONTROL",      "OUTPUT",
                                      "BOUNDARY", "CLOAD",         "INITIAL VELOCITY", "TIE",          "SOIL",
                                      NULL};

wsStatus wsCards_CheckKeywords(const wsDeck *d)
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
