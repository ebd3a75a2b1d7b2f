/* Tied interfaces: *TIE, NSET=slaves, ELSET=hexahedra or shells [, TOLERANCE=d].
 *
 * Each slave node is bound to the boundary face of the ELSET's hexahedra (or to
 * the ELSET's shell, a shell being its own face) that it lies on: its position and velocity are the bilinear interpolation of the
 * face's four nodes at the slave's point (xi, eta), weights N_a. The constraint
 * is kinematic: the slave's translational mass and every force on it (elements,
 * contact, loads, gravity) go to the face's nodes by the same weights, so the
 * tie transmits force without doing work, and momentum is kept. The slave's
 * rotations (a shell node's) stay free. Moving the mass to the face's nodes is
 * the lumped form of the constrained mass T^T M T; it keeps the total mass and
 * the stable step bound (by Jensen's inequality, the Rayleigh quotient of a tied
 * element with the lumped masses never exceeds its own). */
#include "tie.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "la.h"

typedef struct TieFace {
    int key[4];  /* sorted node indices */
    int node[4]; /* in the hexahedron's order (a bilinear patch) */
} TieFace;

static int cmpTieFace(const void *a, const void *b)
{
    const TieFace *x = a, *y = b;
    for (int k = 0; k < 4; ++k)
        if (x->key[k] != y->key[k]) return (x->key[k] > y->key[k]) - (x->key[k] < y->key[k]);
    return 0;
}

/* Boundary faces of the hexahedra of an element set (faces not shared by two of
 * them), and each shell of the set as one face (a lattice's struts end on the
 * tread band's shells). */
static wsStatus boundaryFaces(wsModel *m, const wsCard *c, const wsSet *set, TieFace **out, int *nout)
{
    static const int hf[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    TieFace *f = wsAlloc((size_t)(6 * set->n > 0 ? 6 * set->n : 1), sizeof(TieFace));
    int nf = 0;
    for (int q = 0; q < set->n; ++q) {
        int e = set->idx[q];
        const int *en = m->mesh.elemNode + 8 * e;
        if (m->mesh.elemType[e] == ws_elemShell4) {
            for (int a = 0; a < 4; ++a) f[nf].node[a] = f[nf].key[a] = en[a];
            wsSort4(f[nf].key);
            ++nf;
            continue;
        }
        if (m->mesh.elemType[e] != ws_elemHex8) {
            wsFree(f);
            return wsCard_Error(&m->deck, c,
                                "ELSET holds element %ld, which is neither a hexahedron nor a shell (only those can be "
                                "tied to)",
                                m->mesh.elemLabel[e]);
        }
        for (int k = 0; k < 6; ++k) {
            for (int a = 0; a < 4; ++a) f[nf].node[a] = f[nf].key[a] = en[hf[k][a]];
            wsSort4(f[nf].key);
            ++nf;
        }
    }
    qsort(f, (size_t)nf, sizeof(TieFace), cmpTieFace);
    int nb = 0;
    for (int i = 0; i < nf;) {
        int j = i + 1;
        while (j < nf && cmpTieFace(&f[i], &f[j]) == 0) ++j;
        if (j - i == 1) f[nb++] = f[i];
        i = j;
    }
    *out = f;
    *nout = nb;
    return ws_ok;
}

/* A boundary face's corners, centre, the gap a slave may have from it, and its
 * reach from the centre (the quick reject), computed once per *TIE card. */
typedef struct FaceGeo {
    double P[4][3], centre[3], allowedGap, reach;
} FaceGeo;

static FaceGeo *faceGeometry(const wsModel *m, const TieFace *f, int nf, double tol)
{
    FaceGeo *g = wsAlloc((size_t)(nf > 0 ? nf : 1), sizeof(FaceGeo));
    for (int e = 0; e < nf; ++e) {
        FaceGeo *q = &g[e];
        double edge = 0.0;
        for (int a = 0; a < 4; ++a) {
            int n = f[e].node[a];
            q->P[a][0] = m->X[n];
            q->P[a][1] = m->Y[n];
            q->P[a][2] = m->Z[n];
        }
        for (int k = 0; k < 3; ++k) q->centre[k] = 0.25 * (q->P[0][k] + q->P[1][k] + q->P[2][k] + q->P[3][k]);
        for (int a = 0; a < 4; ++a) {
            double dv[3] = {q->P[(a + 1) % 4][0] - q->P[a][0], q->P[(a + 1) % 4][1] - q->P[a][1],
                            q->P[(a + 1) % 4][2] - q->P[a][2]};
            edge += 0.25 * wsNorm3(dv);
        }
        q->allowedGap = tol > 0.0 ? tol : 0.05 * edge;
        q->reach = 2.0 * edge + q->allowedGap;
    }
    return g;
}

static void bilinearWeights(double xi, double eta, double w[4])
{
    w[0] = 0.25 * (1.0 - xi) * (1.0 - eta);
    w[1] = 0.25 * (1.0 + xi) * (1.0 - eta);
    w[2] = 0.25 * (1.0 + xi) * (1.0 + eta);
    w[3] = 0.25 * (1.0 - xi) * (1.0 + eta);
}

/* Closest point of the bilinear patch P to p (Gauss-Newton, kept on the patch):
 * returns the distance and the weights there. */
static double closestPoint(double P[4][3], const double p[3], double w[4])
{
    double xi = 0.0, eta = 0.0;
    for (int it = 0; it < 30; ++it) {
        double r[3], dx[3], de[3];
        bilinearWeights(xi, eta, w);
        for (int k = 0; k < 3; ++k) {
            r[k] = w[0] * P[0][k] + w[1] * P[1][k] + w[2] * P[2][k] + w[3] * P[3][k] - p[k];
            dx[k] = 0.25 * ((1.0 - eta) * (P[1][k] - P[0][k]) + (1.0 + eta) * (P[2][k] - P[3][k]));
            de[k] = 0.25 * ((1.0 - xi) * (P[3][k] - P[0][k]) + (1.0 + xi) * (P[2][k] - P[1][k]));
        }
        double a = wsDot3(dx, dx), b = wsDot3(dx, de), d = wsDot3(de, de);
        double gx = wsDot3(dx, r), ge = wsDot3(de, r), det = a * d - b * b;
        if (!(det > 0.0)) break;
        double sx = -(d * gx - b * ge) / det, se = -(a * ge - b * gx) / det;
        double nx = fmin(1.0, fmax(-1.0, xi + sx)), ne = fmin(1.0, fmax(-1.0, eta + se));
        double moved = fabs(nx - xi) + fabs(ne - eta);
        xi = nx;
        eta = ne;
        if (moved < 1e-14) break;
    }
    /* a point on an edge or corner gets exact weights there */
    if (fabs(fabs(xi) - 1.0) < 1e-12) xi = xi > 0.0 ? 1.0 : -1.0;
    if (fabs(fabs(eta) - 1.0) < 1e-12) eta = eta > 0.0 ? 1.0 : -1.0;
    bilinearWeights(xi, eta, w);
    double r[3];
    for (int k = 0; k < 3; ++k) r[k] = w[0] * P[0][k] + w[1] * P[1][k] + w[2] * P[2][k] + w[3] * P[3][k] - p[k];
    return wsNorm3(r);
}

static int inSet(const wsSet *s, int i)
{
    for (int q = 0; q < s->n; ++q)
        if (s->idx[q] == i) return 1;
    return 0;
}

/* Bind the slaves of one *TIE card. */
static wsStatus tieCard(wsModel *m, const wsCard *c, unsigned char *isMaster)
{
    const wsDeck *d = &m->deck;
    wsStatus s;
    const char *const allowed[] = {"NSET", "ELSET", "TOLERANCE", NULL};
    if ((s = wsCard_Allow(d, c, allowed))) return s;
    if ((s = wsCard_NoData(d, c))) return s;
    const char *nname, *ename;
    if ((s = wsCard_String(d, c, "NSET", 1, &nname))) return s;
    if ((s = wsCard_String(d, c, "ELSET", 1, &ename))) return s;
    const wsSet *slaves = wsMesh_FindSet(&m->mesh, nname, 0), *elems = wsMesh_FindSet(&m->mesh, ename, 1);
    if (!slaves) return wsCard_Error(d, c, "node set %.60s is not defined", nname);
    if (!elems) return wsCard_Error(d, c, "element set %.60s is not defined", ename);
    if (slaves->n == 0 || elems->n == 0) return wsCard_Error(d, c, "*TIE sets must not be empty");
    double tol = 0.0;
    if ((s = wsCard_Double(d, c, "TOLERANCE", 0, 0.0, 0.0, 1e6, 1, &tol))) return s;
    if (!wsCard_Find(c, "TOLERANCE")) tol = 0.0; /* per face: 5 % of its mean edge */
    TieFace *f = NULL;
    int nf = 0;
    if ((s = boundaryFaces(m, c, elems, &f, &nf))) return s;
    FaceGeo *geo = faceGeometry(m, f, nf, tol);
    unsigned char *onElems = wsAlloc((size_t)m->nn, 1);
    for (int q = 0; q < elems->n; ++q)
        for (int a = 0; a < 8; ++a) {
            int n = m->mesh.elemNode[8 * elems->idx[q] + a];
            if (n >= 0) onElems[n] = 1; /* a shell's last four entries are unused (-1) */
        }
    wsTie *t = &m->tie;
    t->node = wsRealloc(t->node, (size_t)(t->n + slaves->n), sizeof(int));
    t->master = wsRealloc(t->master, (size_t)(t->n + slaves->n) * 4, sizeof(int));
    t->w = wsRealloc(t->w, (size_t)(t->n + slaves->n) * 4, sizeof(double));
    for (int q = 0; q < slaves->n && !s; ++q) {
        int i = slaves->idx[q];
        long label = m->mesh.nodeLabel[i];
        if (onElems[i])
            s = wsCard_Error(d, c, "node %ld is a node of ELSET %.60s itself", label, ename);
        else if (t->slotOf[i] >= 0)
            s = wsCard_Error(d, c, "node %ld is tied twice", label);
        else if (isMaster[i])
            s = wsCard_Error(d, c, "node %ld carries another tie's slaves and cannot be tied itself", label);
        else if (m->hub.present && inSet(&m->mesh.sets[m->hub.set], i))
            s = wsCard_Error(d, c, "node %ld is in the hub and cannot also be tied", label);
        for (int b = 0; b < m->nbc && !s; ++b)
            if (inSet(&m->mesh.sets[m->bc[b].set], i))
                s = wsCard_Error(d, c, "node %ld has a *BOUNDARY and cannot also be tied", label);
        if (s) break;
        double p[3] = {m->X[i], m->Y[i], m->Z[i]}, best = 1e300, bestW[4] = {0, 0, 0, 0};
        int bestFace = -1;
        for (int e = 0; e < nf; ++e) {
            FaceGeo *q = &geo[e];
            double dc[3] = {q->centre[0] - p[0], q->centre[1] - p[1], q->centre[2] - p[2]};
            if (wsNorm3(dc) > q->reach) continue; /* quick reject */
            double w[4], gap = closestPoint(q->P, p, w);
            /* relative to the allowance, so that the face a point lies on wins */
            if (gap <= q->allowedGap && gap / q->allowedGap < best) {
                best = gap / q->allowedGap;
                bestFace = e;
                memcpy(bestW, w, sizeof bestW);
            }
        }
        if (bestFace < 0) {
            s = wsCard_Error(d, c, "node %ld is on no boundary face of ELSET %.60s (farther than %s)", label, ename,
                             tol > 0.0 ? "TOLERANCE" : "5 % of the face's size");
            break;
        }
        for (int a = 0; a < 4 && !s; ++a)
            if (bestW[a] > 0.0 && t->slotOf[f[bestFace].node[a]] >= 0)
                s = wsCard_Error(d, c, "node %ld would carry node %ld, which is tied itself", label,
                                 m->mesh.nodeLabel[f[bestFace].node[a]]);
        if (s) break;
        int k = t->n++;
        t->node[k] = i;
        t->slotOf[i] = k;
        double X[3] = {0, 0, 0};
        for (int a = 0; a < 4; ++a) {
            int n = f[bestFace].node[a];
            t->master[4 * k + a] = n;
            t->w[4 * k + a] = bestW[a];
            if (bestW[a] > 0.0) isMaster[n] = 1;
            X[0] += bestW[a] * m->X[n];
            X[1] += bestW[a] * m->Y[n];
            X[2] += bestW[a] * m->Z[n];
        }
        /* the slave starts on the face: no initial strain from the tie */
        m->X[i] = m->x[i] = m->mesh.X[i] = X[0];
        m->Y[i] = m->y[i] = m->mesh.Y[i] = X[1];
        m->Z[i] = m->z[i] = m->mesh.Z[i] = X[2];
    }
    wsFree(onElems);
    wsFree(geo);
    wsFree(f);
    return s;
}

wsStatus wsTie_Setup(wsModel *m)
{
    wsTie *t = &m->tie;
    memset(t, 0, sizeof *t);
    t->slotOf = wsAlloc((size_t)m->nn, sizeof(int));
    for (int i = 0; i < m->nn; ++i) t->slotOf[i] = -1;
    unsigned char *isMaster = wsAlloc((size_t)m->nn, 1);
    wsStatus s = ws_ok;
    for (int ci = 0; ci < m->deck.ncards && !s; ++ci)
        if (strcmp(m->deck.cards[ci].keyword, "TIE") == 0) s = tieCard(m, &m->deck.cards[ci], isMaster);
    wsFree(isMaster);
    t->mass = wsAlloc((size_t)(t->n > 0 ? t->n : 1), sizeof(double));
    return s;
}

double wsTie_OwnMass(const wsModel *m, int i)
{
    int k = m->tie.n > 0 ? m->tie.slotOf[i] : -1;
    return k >= 0 && m->tie.mass ? m->tie.mass[k] : m->mass[i];
}

void wsTie_DistributeMass(wsModel *m)
{
    wsTie *t = &m->tie;
    for (int k = 0; k < t->n; ++k) {
        int i = t->node[k];
        t->mass[k] = m->mass[i];
        for (int a = 0; a < 4; ++a) m->mass[t->master[4 * k + a]] += t->w[4 * k + a] * m->mass[i];
        m->mass[i] = 0.0;
    }
}

void wsTie_AddSprings(const wsModel *m, double *kNode)
{
    /* a spring k on the slave stores k (sum w_a x_a)^2 <= sum_a w_a k x_a^2
     * (Jensen): at most w_a k on each face node */
    const wsTie *t = &m->tie;
    for (int k = 0; k < t->n; ++k)
        for (int a = 0; a < 4; ++a) kNode[t->master[4 * k + a]] += t->w[4 * k + a] * kNode[t->node[k]];
}

double wsTie_InverseMass(const wsModel *m, int i)
{
    /* (sum w_a x_a)^2 <= (sum w_a^2 / M_a) (sum M_a x_a^2) (Cauchy-Schwarz) */
    const wsTie *t = &m->tie;
    int k = t->slotOf[i];
    double s = 0.0;
    for (int a = 0; a < 4; ++a) {
        double Ma = m->mass[t->master[4 * k + a]], w = t->w[4 * k + a];
        if (w > 0.0) s += Ma > 0.0 ? w * w / Ma : 1e300;
    }
    return s;
}

void wsTie_GatherForces(wsModel *m)
{
    const wsTie *t = &m->tie;
    for (int k = 0; k < t->n; ++k) {
        int i = t->node[k];
        for (int a = 0; a < 4; ++a) {
            int n = t->master[4 * k + a];
            double w = t->w[4 * k + a];
            m->fx[n] += w * m->fx[i];
            m->fy[n] += w * m->fy[i];
            m->fz[n] += w * m->fz[i];
        }
    }
}

/* sum_a N_a u[a] over slave k's face nodes, for the node arrays ux, uy, uz */
static void interpolate(const wsTie *t, int k, const double *ux, const double *uy, const double *uz, double out[3])
{
    out[0] = out[1] = out[2] = 0.0;
    for (int a = 0; a < 4; ++a) {
        int n = t->master[4 * k + a];
        double w = t->w[4 * k + a];
        out[0] += w * ux[n];
        out[1] += w * uy[n];
        out[2] += w * uz[n];
    }
}

void wsTie_Velocities(wsModel *m)
{
    const wsTie *t = &m->tie;
    for (int k = 0; k < t->n; ++k) {
        double v[3];
        interpolate(t, k, m->vx, m->vy, m->vz, v);
        int i = t->node[k];
        m->vx[i] = v[0];
        m->vy[i] = v[1];
        m->vz[i] = v[2];
    }
}

void wsTie_Positions(wsModel *m)
{
    const wsTie *t = &m->tie;
    for (int k = 0; k < t->n; ++k) {
        double x[3];
        interpolate(t, k, m->x, m->y, m->z, x);
        int i = t->node[k];
        m->x[i] = x[0];
        m->y[i] = x[1];
        m->z[i] = x[2];
    }
}
