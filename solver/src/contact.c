#include "contact.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "la.h"
#include "patch.h"
#include "soil.h"
#include "tie.h"

typedef struct Face {
    int n[4];    /* sorted node indices: the key */
    int node[4]; /* as in the element */
    int shell;
} Face;

static int cmpFace(const void *a, const void *b)
{
    const Face *x = a, *y = b;
    for (int k = 0; k < 4; ++k)
        if (x->n[k] != y->n[k]) return (x->n[k] > y->n[k]) - (x->n[k] < y->n[k]);
    return y->shell - x->shell; /* shells first */
}

double wsContact_QuadArea(const wsModel *m, const int *n)
{
    double d1[3] = {m->X[n[2]] - m->X[n[0]], m->Y[n[2]] - m->Y[n[0]], m->Z[n[2]] - m->Z[n[0]]};
    double d2[3] = {m->X[n[3]] - m->X[n[1]], m->Y[n[3]] - m->Y[n[1]], m->Z[n[3]] - m->Z[n[1]]};
    double c[3];
    wsCross3(d1, d2, c);
    return 0.5 * wsNorm3(c);
}

/* Record a contact face for the step-edge pass: reorder its nodes so that
 * p0 p1 and p3 p2 are the two sides running across the tread (the sides more
 * nearly parallel to the axle y) and fix the sign that makes the normal
 * cross(circumferential, across) point out of the body. */
static void addFace(const wsModel *m, wsContact *c, const int *node, int shellOnly, const int *slot)
{
    double P[4][3];
    for (int a = 0; a < 4; ++a) {
        P[a][0] = m->X[node[a]];
        P[a][1] = m->Y[node[a]];
        P[a][2] = m->Z[node[a]];
    }
    double e01[3], e03[3], n[3];
    for (int k = 0; k < 3; ++k) {
        e01[k] = P[1][k] - P[0][k];
        e03[k] = P[3][k] - P[0][k];
    }
    wsCross3(e01, e03, n); /* outward for a hex face (its node order) */
    int across01 = fabs(e01[1]) / (wsNorm3(e01) + 1e-300) >= fabs(e03[1]) / (wsNorm3(e03) + 1e-300);
    /* order p0 p1 p2 p3 with p0-p1 and p3-p2 across the tread */
    int order[4];
    if (across01) {
        order[0] = 0;
        order[1] = 1;
        order[2] = 2;
        order[3] = 3;
    } else {
        order[0] = 0;
        order[1] = 3;
        order[2] = 2;
        order[3] = 1;
    }
    int *fn = c->faceNode + 4 * c->nface, *fs = c->faceSlot + 4 * c->nface;
    for (int a = 0; a < 4; ++a) {
        fn[a] = node[order[a]];
        fs[a] = slot[fn[a]];
    }
    double q[4][3];
    for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 3; ++k) q[a][k] = P[order[a]][k];
    double circ[3], acr[3], nr[3];
    for (int k = 0; k < 3; ++k) {
        circ[k] = 0.5 * (q[2][k] + q[3][k]) - 0.5 * (q[0][k] + q[1][k]);
        acr[k] = 0.5 * (q[1][k] - q[0][k] + q[2][k] - q[3][k]);
    }
    wsCross3(circ, acr, nr);
    double outward[3] = {n[0], n[1], n[2]};
    if (shellOnly && m->hub.present) {
        /* away from the hub centre */
        for (int k = 0; k < 3; ++k) outward[k] = 0.25 * (q[0][k] + q[1][k] + q[2][k] + q[3][k]) - m->hub.C0[k];
        outward[1] = 0.0;
    }
    c->faceSign[c->nface] = wsDot3(nr, outward) >= 0.0 ? 1.0 : -1.0;
    c->nface++;
}

typedef struct Side {
    int a, b; /* sorted node indices */
    int face, side;
} Side;

static int cmpSide(const void *x, const void *y)
{
    const Side *p = x, *q = y;
    if (p->a != q->a) return (p->a > q->a) - (p->a < q->a);
    if (p->b != q->b) return (p->b > q->b) - (p->b < q->b);
    return (p->face > q->face) - (p->face < q->face);
}

/* Neighbours across the two sides that run across the tread (p0-p1 and
 * p3-p2): the faces the step edge passes on to. */
static void linkFaces(wsContact *c)
{
    int n = c->nface;
    c->faceNext = wsAlloc((size_t)(n > 0 ? 2 * n : 1), sizeof(int));
    c->faceOn = wsAlloc((size_t)(n > 0 ? n : 1), sizeof(unsigned char));
    c->faceGap = wsAlloc((size_t)(n > 0 ? n : 1), sizeof(double));
    Side *sides = wsAlloc((size_t)(n > 0 ? 2 * n : 1), sizeof(Side));
    for (int e = 0; e < n; ++e) {
        const int *p = c->faceNode + 4 * e;
        int pair[2][2] = {{p[0], p[1]}, {p[3], p[2]}};
        for (int k = 0; k < 2; ++k) {
            Side *s = &sides[2 * e + k];
            s->a = pair[k][0] < pair[k][1] ? pair[k][0] : pair[k][1];
            s->b = pair[k][0] < pair[k][1] ? pair[k][1] : pair[k][0];
            s->face = e;
            s->side = k;
            c->faceNext[2 * e + k] = -1;
        }
    }
    qsort(sides, (size_t)(2 * n), sizeof(Side), cmpSide);
    for (int i = 0; i + 1 < 2 * n; ++i) {
        const Side *s = &sides[i], *t = &sides[i + 1];
        if (s->a == t->a && s->b == t->b && s->face != t->face) {
            c->faceNext[2 * s->face + s->side] = t->face;
            c->faceNext[2 * t->face + t->side] = s->face;
        }
    }
    wsFree(sides);
}

wsStatus wsContact_Setup(wsModel *m)
{
    wsContact *c = &m->contact;
    if (!c->present) return ws_ok;
    const wsSet *set = &m->mesh.sets[c->set];
    c->n = set->n;
    c->node = wsAlloc((size_t)c->n, sizeof(int));
    c->area = wsAlloc((size_t)c->n, sizeof(double));
    c->k = wsAlloc((size_t)c->n, sizeof(double));
    c->sg = wsAlloc((size_t)c->n * 3, sizeof(double));
    c->so = wsAlloc((size_t)c->n * 3, sizeof(double));
    c->fn = wsAlloc((size_t)c->n, sizeof(double));
    int *slot = wsAlloc((size_t)m->nn, sizeof(int));
    for (int i = 0; i < m->nn; ++i) slot[i] = -1;
    for (int q = 0; q < c->n; ++q) {
        c->node[q] = set->idx[q];
        slot[set->idx[q]] = q;
    }
    /* faces whose four nodes are contact nodes: shell faces and hex faces */
    static const int hf[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    int nf = 0, cap = 64;
    Face *f = wsAlloc((size_t)cap, sizeof(Face));
    for (int h = 0; h < m->nhex; ++h)
        for (int k = 0; k < 6; ++k) {
            Face x;
            int all = 1;
            for (int a = 0; a < 4; ++a) {
                x.node[a] = x.n[a] = m->hexNode[8 * h + hf[k][a]];
                if (slot[x.n[a]] < 0) all = 0;
            }
            /* all hex faces are kept so that interior ones can be recognised */
            (void)all;
            x.shell = 0;
            wsSort4(x.n);
            if (nf == cap) f = wsRealloc(f, (size_t)(cap *= 2), sizeof(Face));
            f[nf++] = x;
        }
    for (int s = 0; s < m->nshell; ++s) {
        Face x;
        for (int a = 0; a < 4; ++a) x.node[a] = x.n[a] = m->shNode[4 * s + a];
        x.shell = 1;
        wsSort4(x.n);
        if (nf == cap) f = wsRealloc(f, (size_t)(cap *= 2), sizeof(Face));
        f[nf++] = x;
    }
    qsort(f, (size_t)nf, sizeof(Face), cmpFace);
    c->faceNode = wsAlloc((size_t)nf * 4, sizeof(int));
    c->faceSlot = wsAlloc((size_t)nf * 4, sizeof(int));
    c->faceSign = wsAlloc((size_t)nf, sizeof(double));
    c->nface = 0;
    for (int i = 0; i < nf;) {
        int j = i, nhexf = 0, nshf = 0, hexAt = -1;
        while (j < nf && memcmp(f[j].n, f[i].n, sizeof f[i].n) == 0) {
            if (f[j].shell)
                ++nshf;
            else {
                ++nhexf;
                hexAt = j;
            }
            ++j;
        }
        int all = 1;
        for (int a = 0; a < 4; ++a)
            if (slot[f[i].n[a]] < 0) all = 0;
        /* a shell face counts once; a hex face only if it is on the boundary */
        if (all && (nshf > 0 || nhexf == 1)) {
            double A = wsContact_QuadArea(m, f[i].node);
            for (int a = 0; a < 4; ++a) c->area[slot[f[i].n[a]]] += 0.25 * A;
            /* hex face order is outward; a shell without a hex faces away
             * from the hub centre (or keeps its own normal without a hub) */
            addFace(m, c, hexAt >= 0 ? f[hexAt].node : f[i].node, hexAt < 0, slot);
        }
        i = j;
    }
    wsFree(f);
    /* penalty: pressure per penetration, from the elements touching contact nodes */
    double p = c->penalty;
    if (!(p > 0.0)) {
        /* the solid under the contact nodes: theirs, or the faces tied ones ride on */
        unsigned char *under = wsAlloc((size_t)m->nn, 1);
        for (int q = 0; q < c->n; ++q) {
            int i = c->node[q];
            under[i] = 1;
            if (wsTie_IsSlave(m, i))
                for (int a = 0; a < 4; ++a)
                    if (m->tie.w[4 * m->tie.slotOf[i] + a] > 0.0) under[m->tie.master[4 * m->tie.slotOf[i] + a]] = 1;
        }
        double E = 0.0, L = 0.0;
        int nl = 0;
        for (int h = 0; h < m->nhex; ++h) {
            int touch = 0;
            for (int a = 0; a < 8; ++a) touch |= under[m->hexNode[8 * h + a]];
            if (!touch) continue;
            E = fmax(E, wsMaterial_MaxModulus(&m->mat[m->hexMat[h]]));
            L += m->hexLen[h];
            ++nl;
        }
        wsFree(under);
        if (nl > 0) {
            p = 10.0 * E / (L / nl);
        } else {
            double q = 0.0;
            for (int s = 0; s < m->nshell; ++s) {
                int touch = 0;
                for (int a = 0; a < 4; ++a) touch |= slot[m->shNode[4 * s + a]] >= 0;
                if (!touch) continue;
                double Ls = m->shLen[s];
                q = fmax(q, m->mat[m->shMat[s]].E[0] * m->shThick[s] / (Ls * Ls));
            }
            if (q > 0.0)
                p = 10.0 * q;
            else {
                /* beams only: the strut's axial stiffness per unit area */
                for (int b = 0; b < m->nbeam; ++b) {
                    int touch = slot[m->bmNode[2 * b]] >= 0 || slot[m->bmNode[2 * b + 1]] >= 0;
                    if (touch) q = fmax(q, m->mat[m->bmMat[b]].E[0] / m->bmL0[b]);
                }
                p = q > 0.0 ? 10.0 * q : 1e9;
            }
        }
        /* cap: at 1e11 Pa/m a contact pressure of 100 kPa penetrates 1 um, far
         * below any deformation of interest; stiffer springs only excite
         * friction flutter of stiff (steel) bodies sliding on the ground */
        if (p > 1e11) p = 1e11;
        c->penalty = p;
    }
    /* nodes without a face (beam ends) get the mean area for their spring only */
    double meanA = 0.0;
    int na = 0;
    for (int q = 0; q < c->n; ++q)
        if (c->area[q] > 0.0) {
            meanA += c->area[q];
            ++na;
        }
    meanA = na ? meanA / na : 0.0;
    if (na == 0) {
        double L = 0.0;
        int nb = 0;
        for (int b = 0; b < m->nbeam; ++b) {
            L += m->bmL0[b];
            ++nb;
        }
        meanA = nb ? pow(L / nb, 2.0) : 1e-4;
    }
    for (int q = 0; q < c->n; ++q) c->k[q] = p * (c->area[q] > 0.0 ? c->area[q] : meanA);
    c->faceK = wsAlloc((size_t)(c->nface > 0 ? c->nface : 1), sizeof(double));
    c->faceCn = wsAlloc((size_t)(c->nface > 0 ? c->nface : 1), sizeof(double));
    c->se = wsAlloc((size_t)(c->nface > 0 ? c->nface : 1) * 3, sizeof(double));
    for (int e = 0; e < c->nface; ++e) c->faceK[e] = p * wsContact_QuadArea(m, c->faceNode + 4 * e);
    linkFaces(c);
    wsPatch_Setup(m);
    c->cn = wsAlloc((size_t)c->n, sizeof(double));
    c->fd = wsAlloc((size_t)c->n * 3, sizeof(double));
    c->ft = wsAlloc((size_t)c->n * 3, sizeof(double));
    wsFree(slot);
    return ws_ok;
}

/* One rigid face: normal n (unit), penetration pen > 0, stick spring s (3). */
static double faceForce(double k, double cn, double mu, const double n[3], double pen, const double v[3], double s[3],
                        double dt, double f[3], double *elastic, double *dSpring, double damped[3], double tang[3])
{
    /* normal: penalty k pen plus a viscous part cn * (approach speed), never
     * pulling; the viscous part stops contact chatter of light stiff nodes */
    double approach = -wsDot3(v, n);
    double fn = k * pen + cn * approach;
    if (fn < 0.0) fn = 0.0;
    /* the viscous part, booked as dissipation with the mid-step velocity */
    for (int j = 0; j < 3; ++j) damped[j] += (fn - k * pen) * n[j];
    /* tangential velocity and stick spring kept in the tangent plane */
    double vn = wsDot3(v, n), sn = wsDot3(s, n);
    double st[3];
    for (int j = 0; j < 3; ++j) st[j] = s[j] - sn * n[j] + dt * (v[j] - vn * n[j]);
    double ft[3] = {-k * st[0], -k * st[1], -k * st[2]};
    double ftn = wsNorm3(ft), lim = mu * fn;
    /* the whole old spring: the part normal to a new face (a node passing
     * round the step corner) is lost to dissipation, not to nowhere */
    double eOld = 0.5 * k * wsDot3(s, s);
    if (ftn > lim) {
        /* slip: return to the Coulomb cone */
        double r = ftn > 0.0 ? lim / ftn : 0.0;
        for (int j = 0; j < 3; ++j) {
            ft[j] *= r;
            st[j] *= r;
        }
    } else {
        /* stick: the same viscous ratio as the normal direction damps the
         * tangential vibration of a stuck node (friction flutter of stiff
         * contacts); still bounded by the cone */
        for (int j = 0; j < 3; ++j) ft[j] -= cn * (v[j] - vn * n[j]);
        double fv = wsNorm3(ft);
        if (fv > lim && fv > 0.0)
            for (int j = 0; j < 3; ++j) ft[j] *= lim / fv;
    }
    /* friction dissipation = work of the tangential force (booked with the
     * mid-step velocity after the update) minus the change of the stick
     * spring's stored energy */
    double eNew = 0.5 * k * wsDot3(st, st);
    *dSpring += eNew - eOld;
    for (int j = 0; j < 3; ++j) tang[j] += ft[j];
    for (int j = 0; j < 3; ++j) {
        s[j] = st[j];
        f[j] = fn * n[j] + ft[j];
    }
    *elastic += 0.5 * k * pen * pen + 0.5 * k * wsDot3(st, st);
    return fn;
}

static void releaseSpring(double k, double s[3], double *dSpring)
{
    /* a node leaving the surface loses its stick energy (dissipated) */
    *dSpring -= 0.5 * k * wsDot3(s, s);
    s[0] = s[1] = s[2] = 0.0;
}

void wsContact_SetDamping(wsModel *m)
{
    /* c_n = 2 zeta sqrt(k m) with the node's translational mass */
    wsContact *c = &m->contact;
    for (int q = 0; q < c->n; ++q) c->cn[q] = 2.0 * c->dampingRatio * sqrt(c->k[q] * wsTie_OwnMass(m, c->node[q]));
    for (int e = 0; e < c->nface; ++e) {
        double mf = 0.0;
        for (int a = 0; a < 4; ++a) mf += wsTie_OwnMass(m, c->faceNode[4 * e + a]);
        c->faceCn[e] = 2.0 * c->dampingRatio * sqrt(c->faceK[e] * mf);
    }
}

/* Side k of contact face e: k = 0 the nodes p0 p1, k = 1 the nodes p3 p2. */
static void sideNodes(const wsContact *c, int e, int k, int node[2], int slot[2])
{
    int a = k ? 3 : 0, b = k ? 2 : 1;
    node[0] = c->faceNode[4 * e + a];
    node[1] = c->faceNode[4 * e + b];
    slot[0] = c->faceSlot[4 * e + a];
    slot[1] = c->faceSlot[4 * e + b];
}

/* The face across side k of face e and, through *far, which of its sides is
 * away from e; -1 when e has no neighbour there. */
static int neighbourAcross(const wsContact *c, int e, int k, int *far)
{
    int nb = c->faceNext[2 * e + k];
    *far = nb >= 0 && c->faceNext[2 * nb] == e ? 1 : 0;
    return nb;
}

/* The Hermite segment P(t) = h00 M1 + h10 T1 + h01 M2 + h11 T2 and, when
 * dP / ddP are given, its first and second derivatives; h[4] receives the
 * basis values (h00, h10, h01, h11). */
static void hermitePoint(double t, const double M1[3], const double T1[3], const double M2[3], const double T2[3],
                         double h[4], double P[3], double dP[3], double ddP[3])
{
    double t2 = t * t, t3 = t2 * t;
    h[0] = 2 * t3 - 3 * t2 + 1;
    h[1] = t3 - 2 * t2 + t;
    h[2] = -2 * t3 + 3 * t2;
    h[3] = t3 - t2;
    double d[4] = {6 * t2 - 6 * t, 3 * t2 - 4 * t + 1, -6 * t2 + 6 * t, 3 * t2 - 2 * t};
    double dd[4] = {12 * t - 6, 6 * t - 4, -12 * t + 6, 6 * t - 2};
    for (int k = 0; k < 3; ++k) {
        P[k] = h[0] * M1[k] + h[1] * T1[k] + h[2] * M2[k] + h[3] * T2[k];
        if (dP) dP[k] = d[0] * M1[k] + d[1] * T1[k] + d[2] * M2[k] + d[3] * T2[k];
        if (ddP) ddP[k] = dd[0] * M1[k] + dd[1] * T1[k] + dd[2] * M2[k] + dd[3] * T2[k];
    }
}

/* The step's edge against the contact faces. The edge is a cylinder of radius
 * r along y (r = 0: the sharp edge) with its axis at C = (x0 + r, Z + h - r).
 * Node-to-surface contact alone lets it slip between two tread nodes; so each
 * strip of faces along the circumference is seen by the edge as one smooth
 * (C1) curve: the Catmull-Rom spline through the midpoints of the sides that
 * run across the tread, one cubic segment per face. A flat facet per face
 * would leave a kink at every node line, and the edge, pressed into a kink,
 * is held there by the two facets' normals (a force ratio far above mu) or
 * falls through the gap between their ranges on the convex side; the curve
 * has one closest point to the axis, moving continuously from face to face.
 * The face whose segment holds the closest point presses with the stiffness
 * of its nodes together (penalty times face area) along the curve's normal,
 * its force spread over the nodes of the four sides that shape the segment;
 * friction, stick spring and damping as for a node, and the stick state
 * passes with the closest point from face to face. */
static void edgeContact(wsModel *m, double dt, double *elastic, double *dSpring, double ftot[3])
{
    wsContact *c = &m->contact;
    double r = c->obsR, cx = c->obsX + r, cz = c->groundZ + c->obsH - r;
    unsigned char *was = c->faceOn;
    for (int e = 0; e < c->nface; ++e) {
        c->faceGap[e] = 0.0;
        /* the four side midpoints M[0..3] (j = 0, 3: the neighbours' far
         * sides) and, per midpoint, its two nodes */
        int node[4][2], slot[4][2], have[4] = {0, 1, 1, 0};
        double M[4][3];
        sideNodes(c, e, 0, node[1], slot[1]);
        sideNodes(c, e, 1, node[2], slot[2]);
        for (int k = 0; k < 2; ++k) {
            int far, nb = neighbourAcross(c, e, k, &far), j = k ? 3 : 0;
            if (nb >= 0) {
                sideNodes(c, nb, far, node[j], slot[j]);
                have[j] = 1;
            }
        }
        for (int j = 0; j < 4; ++j) {
            if (!have[j]) continue;
            int i0 = node[j][0], i1 = node[j][1];
            M[j][0] = 0.5 * (m->x[i0] + m->x[i1]);
            M[j][1] = 0.5 * (m->y[i0] + m->y[i1]);
            M[j][2] = 0.5 * (m->z[i0] + m->z[i1]);
        }
        /* a free end continues the chord */
        for (int d = 0; d < 3; ++d) {
            if (!have[0]) M[0][d] = 2.0 * M[1][d] - M[2][d];
            if (!have[3]) M[3][d] = 2.0 * M[2][d] - M[1][d];
        }
        /* a quick reject: the axis farther from the segment than its chord */
        double chord[3] = {M[2][0] - M[1][0], M[2][1] - M[1][1], M[2][2] - M[1][2]};
        double cl2 = chord[0] * chord[0] + chord[2] * chord[2], cl = sqrt(cl2);
        double mx = 0.5 * (M[1][0] + M[2][0]) - cx, mz = 0.5 * (M[1][2] + M[2][2]) - cz;
        double reach = 1.5 * cl + r;
        if (!(cl > 0.0) || mx * mx + mz * mz > reach * reach) continue;
        /* closest point of the segment to the axis in the x-z plane: Newton
         * on (P - C).P' = 0 from the chord's projection */
        double t = ((cx - M[1][0]) * chord[0] + (cz - M[1][2]) * chord[2]) / cl2;
        t = fmin(1.0, fmax(0.0, t));
        double T1[3], T2[3], P[3], dP[3], g1 = 0.0;
        for (int d = 0; d < 3; ++d) {
            T1[d] = 0.5 * (M[2][d] - M[0][d]);
            T2[d] = 0.5 * (M[3][d] - M[1][d]);
        }
        double h[4];
        for (int it = 0; it < 8; ++it) {
            double ddP[3];
            hermitePoint(t, M[1], T1, M[2], T2, h, P, dP, ddP);
            double Dx = P[0] - cx, Dz = P[2] - cz;
            g1 = Dx * dP[0] + Dz * dP[2];
            double g2 = dP[0] * dP[0] + dP[2] * dP[2] + Dx * ddP[0] + Dz * ddP[2];
            if (!(g2 > 0.0)) break;
            double tn = fmin(1.0, fmax(0.0, t - g1 / g2));
            if (fabs(tn - t) < 1e-12) break;
            t = tn;
        }
        {
            /* P, P' at the final t */
            hermitePoint(t, M[1], T1, M[2], T2, h, P, dP, NULL);
            g1 = (P[0] - cx) * dP[0] + (P[2] - cz) * dP[2];
            /* the closest point belongs to the neighbour when it lies beyond
             * a shared side (at t = 1 always: the neighbour's t = 0) */
            if ((t >= 1.0 && have[3]) || (t <= 0.0 && g1 > 0.0 && have[0])) continue;
            /* at a free end of an open strip the closest point can be its
             * last point with the axis beyond it: the edge is past the end,
             * not behind the surface (the end's nodes meet it as nodes) */
            if ((t >= 1.0 && g1 < 0.0 && !have[3]) || (t <= 0.0 && g1 > 0.0 && !have[0])) continue;
            /* Catmull-Rom weights of the four midpoints */
            double w[4] = {-0.5 * h[1], h[0] - 0.5 * h[3], h[2] + 0.5 * h[1], 0.5 * h[3]};
            if (!have[0]) {
                w[1] += 2.0 * w[0];
                w[2] -= w[0];
                w[0] = 0.0;
            }
            if (!have[3]) {
                w[2] += 2.0 * w[3];
                w[1] -= w[3];
                w[3] = 0.0;
            }
            /* normal: cross(P', across), outward */
            const int *nd = c->faceNode + 4 * e;
            double acr[3] = {0.5 * (m->x[nd[1]] - m->x[nd[0]] + m->x[nd[2]] - m->x[nd[3]]),
                             0.5 * (m->y[nd[1]] - m->y[nd[0]] + m->y[nd[2]] - m->y[nd[3]]),
                             0.5 * (m->z[nd[1]] - m->z[nd[0]] + m->z[nd[2]] - m->z[nd[3]])};
            double n[3];
            wsCross3(dP, acr, n);
            double nn = wsNorm3(n);
            if (!(nn > 0.0)) continue;
            for (int d = 0; d < 3; ++d) n[d] *= c->faceSign[e] / nn;
            /* penetration of the cylinder behind the curve; a curve farther
             * than its own length behind the axis is another part of the body */
            double g = (P[0] - cx) * n[0] + (P[2] - cz) * n[2] + r;
            if (!(g > 0.0 && g < cl + r && fabs(n[1]) <= 0.7)) continue;
            c->faceGap[e] = g;
            double *s = c->se + 3 * e;
            if (!was[e]) {
                /* the closest point arrives from a neighbour: the tread point
                 * it holds keeps its stick state */
                int far, from = neighbourAcross(c, e, t < 0.5 ? 0 : 1, &far);
                if (from >= 0 && was[from])
                    for (int j = 0; j < 3; ++j) s[j] = c->se[3 * from + j];
                *dSpring += 0.5 * c->faceK[e] * wsDot3(s, s);
            }
            double v[3] = {0, 0, 0};
            for (int j = 0; j < 4; ++j)
                for (int a = 0; a < 2 && have[j]; ++a) {
                    int i = node[j][a];
                    v[0] += 0.5 * w[j] * m->vx[i];
                    v[1] += 0.5 * w[j] * m->vy[i];
                    v[2] += 0.5 * w[j] * m->vz[i];
                }
            double in[3] = {-n[0], -n[1], -n[2]};
            double f[3], damped[3] = {0, 0, 0}, tang[3] = {0, 0, 0};
            double fn =
                faceForce(c->faceK[e], c->faceCn[e], c->obsMu, in, g, v, s, dt, f, elastic, dSpring, damped, tang);
            for (int j = 0; j < 4; ++j)
                for (int a = 0; a < 2 && have[j]; ++a) {
                    int i = node[j][a], qs = slot[j][a];
                    double wa = 0.5 * w[j];
                    m->fix[i] += wa * f[0];
                    m->fiy[i] += wa * f[1];
                    m->fiz[i] += wa * f[2];
                    for (int d = 0; d < 3; ++d) {
                        c->fd[3 * qs + d] += wa * damped[d];
                        c->ft[3 * qs + d] += wa * tang[d];
                    }
                }
            /* the normal force counts for the face's own nodes (contact area,
             * lateral deflection weights) by where the point lies on it */
            c->fn[slot[1][0]] += 0.5 * (1.0 - t) * fn;
            c->fn[slot[1][1]] += 0.5 * (1.0 - t) * fn;
            c->fn[slot[2][0]] += 0.5 * t * fn;
            c->fn[slot[2][1]] += 0.5 * t * fn;
            for (int j = 0; j < 3; ++j) ftot[j] += f[j];
        }
    }
    for (int e = 0; e < c->nface; ++e) {
        if (c->faceGap[e] > 0.0) {
            was[e] = 1;
            continue;
        }
        /* released: a stick spring the neighbour took over was booked there */
        if (was[e]) releaseSpring(c->faceK[e], c->se + 3 * e, dSpring);
        was[e] = 0;
    }
}

void wsContact_Apply(wsModel *m, double dt)
{
    wsContact *c = &m->contact;
    if (!c->present) return;
    double elastic = 0.0, dSpring = 0.0, ftot[3] = {0, 0, 0};
    double Z = c->groundZ;
    for (int q = 0; q < c->n; ++q) {
        int i = c->node[q];
        double v[3] = {m->vx[i], m->vy[i], m->vz[i]};
        double f[3], fnTot = 0.0, k = c->k[q];
        double *damped = c->fd + 3 * q, *tang = c->ft + 3 * q;
        damped[0] = damped[1] = damped[2] = 0.0;
        tang[0] = tang[1] = tang[2] = 0.0;
        /* ground plane z = Z (a *SOIL takes its place, below) */
        double pen = m->soil ? 0.0 : Z - m->z[i];
        if (pen > 0.0) {
            const double n[3] = {0, 0, 1};
            fnTot += faceForce(k, c->cn[q], c->mu, n, pen, v, c->sg + 3 * q, dt, f, &elastic, &dSpring, damped, tang);
            for (int j = 0; j < 3; ++j) ftot[j] += f[j];
            m->fix[i] += f[0];
            m->fiy[i] += f[1];
            m->fiz[i] += f[2];
        } else {
            releaseSpring(k, c->sg + 3 * q, &dSpring);
        }
        /* step x >= x0, Z <= z <= Z + h with its edge rounded to radius r
         * (centre C = (x0 + r, Z + h - r)): near the edge pushed out along the
         * radius from C, elsewhere through the nearer face (top or front) */
        int inStep = 0;
        if (c->obstacle) {
            double r = c->obsR, top = Z + c->obsH - m->z[i], front = m->x[i] - c->obsX;
            double px = front - r, pz = r - top; /* position relative to C */
            double n[3] = {0, 0, 0}, p2 = 0.0;
            if (px < 0.0 && pz > 0.0) {
                /* the rounded edge's quarter (empty for a sharp edge); a node
                 * of the contact faces meets it through the faces' curve */
                double d = sqrt(px * px + pz * pz);
                if (d < r && !(c->area[q] > 0.0 && c->nface > 0)) {
                    inStep = 1;
                    p2 = r - d;
                    n[0] = d > 0.0 ? px / d : -M_SQRT1_2;
                    n[2] = d > 0.0 ? pz / d : M_SQRT1_2;
                }
            } else if (top > 0.0 && front > 0.0) {
                inStep = 1;
                if (top <= front) {
                    n[2] = 1.0;
                    p2 = top;
                } else {
                    n[0] = -1.0;
                    p2 = front;
                }
            }
            if (inStep) {
                fnTot +=
                    faceForce(k, c->cn[q], c->obsMu, n, p2, v, c->so + 3 * q, dt, f, &elastic, &dSpring, damped, tang);
                for (int j = 0; j < 3; ++j) ftot[j] += f[j];
                m->fix[i] += f[0];
                m->fiy[i] += f[1];
                m->fiz[i] += f[2];
            }
        }
        if (!inStep) releaseSpring(k, c->so + 3 * q, &dSpring);
        c->fn[q] = fnTot;
    }
    if (m->soil) wsSoil_Apply(m, dt, ftot);
    if (c->obstacle) edgeContact(m, dt, &elastic, &dSpring, ftot);
    c->elasticEnergy = elastic;
    c->springChange = dSpring;
    c->areaInContact = wsPatch_Area(m);
    for (int j = 0; j < 3; ++j) c->force[j] = ftot[j];
}
