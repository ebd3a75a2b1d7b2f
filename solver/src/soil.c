/* Terramechanics ground (soil.h).
 *
 * Each contact node of the tread is a small plate of its faces' area: when it
 * is below the original surface z = Z by a sinkage d, the soil presses it
 * along its inward normal with
 *   loading   (d >= z_p): p = (k_c / b + k_phi) d^n                (Bekker-Wong)
 *   unloading (d <  z_p): p = p(z_p) - k_u (z_p - d), never pulling
 * where z_p is the plastic sinkage of the soil under the node (the deepest it
 * was pressed to) and k_u the stated unloading stiffness; and it shears the
 * tread along its tangent plane by
 *   tau = (c + p tan phi) (1 - exp(-j / K))                     (Janosi-Hanamoto)
 * against the node's accumulated shear displacement j (Wong's j: the slip of
 * the tread element relative to the soil since it engaged). The pressure on a
 * tread face inclined by theta has a horizontal part p tan(theta) per
 * projected area, which integrated over the front of a rolling wheel is the
 * compaction resistance b int_0^z0 p dz (eq 4.12); the shear's part along the
 * travel is the thrust.
 *
 * The height field: a regular grid of cells of size h, stored sparsely (open
 * addressing on the cell's indices), so the wheel may travel anywhere. After
 * the forces, every tread face below the surface is painted into the cells
 * whose centres it covers (two triangles seen from below, the sinkage
 * interpolated linearly), each cell keeping the deepest: the rut. A node
 * reads the rut under it bilinearly from the four cell centres around it, and
 * keeps the deepest sinkage it pressed itself while below the surface (the
 * interpolation fades at the rut's edge, where the tread's edge nodes stand).
 * In front of the bottom of a wheel the rut's profile is concave and the
 * interpolation stays below it, so the nodes there are loading; behind it,
 * a node rising, or sliding back over soil the tread pressed, is unloading. */
#include "soil.h"
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "integrate.h"
#include "la.h"
#include "measure.h"

/* cells are indexed by int: a point farther than this many cells from the
 * origin is beyond the height field (no record, not painted) */
#define WS_SOIL_MAX_INDEX 1e9

/* splitmix64's finaliser: every bit of both indices reaches the low bits */
static uint64_t cellHash(int ix, int iy)
{
    uint64_t k = ((uint64_t)(uint32_t)ix << 32) | (uint64_t)(uint32_t)iy;
    k = (k ^ (k >> 30)) * 0xBF58476D1CE4E5B9ULL;
    k = (k ^ (k >> 27)) * 0x94D049BB133111EBULL;
    return k ^ (k >> 31);
}

static void rehash(wsSoil *s, long cap)
{
    wsSoilCell *old = s->cell;
    unsigned char *oldUsed = s->used;
    long oldCap = s->cap2;
    s->cell = wsAlloc((size_t)cap, sizeof(wsSoilCell));
    s->used = wsAlloc((size_t)cap, 1);
    s->cap2 = cap;
    for (long i = 0; i < oldCap; ++i) {
        if (!oldUsed[i]) continue;
        long h = (long)(cellHash(old[i].ix, old[i].iy) & (uint64_t)(cap - 1));
        while (s->used[h]) h = (h + 1) & (cap - 1);
        s->used[h] = 1;
        s->cell[h] = old[i];
    }
    wsFree(old);
    wsFree(oldUsed);
}

/* The cell (ix, iy), created untouched (z_p = 0) when new; call reserve(s, 1)
 * first, which keeps the table at most half full. */
static long findCell(wsSoil *s, int ix, int iy)
{
    long mask = s->cap2 - 1, h = (long)(cellHash(ix, iy) & (uint64_t)mask);
    while (s->used[h]) {
        if (s->cell[h].ix == ix && s->cell[h].iy == iy) return h;
        h = (h + 1) & mask;
    }
    s->used[h] = 1;
    s->cell[h].ix = ix;
    s->cell[h].iy = iy;
    s->cell[h].zp = 0.0;
    s->ncell++;
    return h;
}

static void reserve(wsSoil *s, long more)
{
    long cap = s->cap2;
    while (2 * (s->ncell + more) > cap) cap *= 2;
    if (cap != s->cap2) rehash(s, cap);
}

/* The plastic record of cell (ix, iy); 0 where the soil was never pressed. */
static double cellRecord(const wsSoil *s, int ix, int iy)
{
    long mask = s->cap2 - 1, h = (long)(cellHash(ix, iy) & (uint64_t)mask);
    while (s->used[h]) {
        if (s->cell[h].ix == ix && s->cell[h].iy == iy) return s->cell[h].zp;
        h = (h + 1) & mask;
    }
    return 0.0;
}

/* The record at a point: bilinear between the four cell centres around it.
 * Where the wheel's front presses the soil ever deeper, the rut's profile is
 * concave and the interpolation stays below it, so a node going down there
 * is loading; behind the bottom it finds the rut the tread pressed. */
static double recordAt(const wsSoil *s, double x, double y)
{
    double h = s->def.cell, u = x / h - 0.5, v = y / h - 0.5, iu = floor(u), iv = floor(v);
    if (!(fabs(iu) < WS_SOIL_MAX_INDEX && fabs(iv) < WS_SOIL_MAX_INDEX)) return 0.0; /* beyond the field */
    double fu = u - iu, fv = v - iv;
    int i = (int)iu, j = (int)iv;
    return (1.0 - fu) * ((1.0 - fv) * cellRecord(s, i, j) + fv * cellRecord(s, i, j + 1)) +
           fu * ((1.0 - fv) * cellRecord(s, i + 1, j) + fv * cellRecord(s, i + 1, j + 1));
}

/* Paint the sinkage of a tread triangle (its projection on x-y, the depth
 * interpolated linearly) into the records of the cells whose centres it covers. */
static void paintTriangle(wsSoil *s, const double P[3][3])
{
    double h = s->def.cell, Zs = s->surfaceZ;
    double x0 = fmin(P[0][0], fmin(P[1][0], P[2][0])), x1 = fmax(P[0][0], fmax(P[1][0], P[2][0]));
    double y0 = fmin(P[0][1], fmin(P[1][1], P[2][1])), y1 = fmax(P[0][1], fmax(P[1][1], P[2][1]));
    double det = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (P[1][1] - P[0][1]);
    if (!(fabs(det) > 1e-12 * ((x1 - x0) * (y1 - y0) + 1e-300))) return; /* seen edge-on from below */
    double u0 = ceil(x0 / h - 0.5), u1 = floor(x1 / h - 0.5), v0 = ceil(y0 / h - 0.5), v1 = floor(y1 / h - 0.5);
    if (!(fabs(u0) < WS_SOIL_MAX_INDEX && fabs(u1) < WS_SOIL_MAX_INDEX && fabs(v0) < WS_SOIL_MAX_INDEX &&
          fabs(v1) < WS_SOIL_MAX_INDEX))
        return; /* beyond the field */
    int i0 = (int)u0, i1 = (int)u1, j0 = (int)v0, j1 = (int)v1;
    for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) {
            double cx = (i + 0.5) * h - P[0][0], cy = (j + 0.5) * h - P[0][1];
            double l1 = (cx * (P[2][1] - P[0][1]) - cy * (P[2][0] - P[0][0])) / det;
            double l2 = (cy * (P[1][0] - P[0][0]) - cx * (P[1][1] - P[0][1])) / det;
            double l0 = 1.0 - l1 - l2, eps = -1e-9;
            if (l0 < eps || l1 < eps || l2 < eps) continue;
            double depth = Zs - (l0 * P[0][2] + l1 * P[1][2] + l2 * P[2][2]);
            if (!(depth > 0.0)) continue;
            reserve(s, 1);
            wsSoilCell *c = &s->cell[findCell(s, i, j)];
            if (depth > c->zp) c->zp = depth;
        }
}

wsStatus wsSoil_Setup(wsModel *m)
{
    wsSoil *s = m->soil;
    if (!s) return ws_ok;
    wsContact *c = &m->contact;
    const wsCard *card = &m->deck.cards[s->def.card];
    s->kb = s->def.kc / s->def.b + s->def.kphi;
    s->tanPhi = tan(s->def.phi);
    s->surfaceZ = c->groundZ;
    /* the stable step counts the contact penalty springs, not the soil's, so
     * the soil must be no stiffer (its loading law is capped by the penalty
     * too): a default penalty below UNLOAD_MODULUS is raised to it (the
     * obstacle's springs stiffen with it), a PENALTY given below it is refused */
    if (s->def.unload > c->penalty) {
        if (s->def.penaltyGiven)
            return wsCard_Error(&m->deck, card,
                                "UNLOAD_MODULUS of *SOIL (%g Pa/m) exceeds the PENALTY of *GROUND (%g Pa/m) that the "
                                "stable step accounts for",
                                s->def.unload, c->penalty);
        double r = s->def.unload / c->penalty;
        for (int q = 0; q < c->n; ++q) c->k[q] *= r;
        for (int e = 0; e < c->nface; ++e) c->faceK[e] *= r;
        c->penalty = s->def.unload;
    }
    s->cap = c->penalty;
    if (c->nface == 0) return wsCard_Error(&m->deck, card, "*SOIL needs contact faces (tread shells or hex faces)");
    int n = c->n;
    s->an = wsAlloc((size_t)n * 3, sizeof(double));
    s->j = wsAlloc((size_t)n * 3, sizeof(double));
    s->f = wsAlloc((size_t)n * 3, sizeof(double));
    s->depth = wsAlloc((size_t)n, sizeof(double));
    s->zpNode = wsAlloc((size_t)n, sizeof(double));
    s->in = wsAlloc((size_t)n, 1);
    /* default cell: half the tread faces' mean shorter side, so that a face
     * covers a few cell centres along the travel */
    double meanShort = 0.0;
    for (int e = 0; e < c->nface; ++e) {
        const int *nd = c->faceNode + 4 * e;
        double lmin = 1e300;
        for (int a = 0; a < 4; ++a) {
            int p = nd[a], q = nd[(a + 1) % 4];
            double d[3] = {m->X[q] - m->X[p], m->Y[q] - m->Y[p], m->Z[q] - m->Z[p]};
            lmin = fmin(lmin, wsNorm3(d));
        }
        meanShort += lmin / c->nface;
    }
    if (!(meanShort > 0.0)) return wsCard_Error(&m->deck, card, "*SOIL needs contact faces of a non-zero size");
    if (!(s->def.cell > 0.0)) s->def.cell = 0.5 * meanShort;
    /* a face is painted cell by cell: a hundredth of its side is already
     * 1e4 cells a face */
    if (s->def.cell < 0.01 * meanShort)
        return wsCard_Error(&m->deck, card,
                            "CELL of *SOIL (%g m) is below a hundredth of the contact faces' mean shorter side (%g m)",
                            s->def.cell, meanShort);
    /* travel: the hub's prescribed horizontal velocity, else its rolling direction */
    s->travel[0] = 1.0;
    s->travel[1] = 0.0;
    s->slip = NAN;
    if (m->hub.present) {
        double v = hypot(m->hub.vx, m->hub.vy);
        if (v > 0.0) {
            s->travel[0] = m->hub.vx / v;
            s->travel[1] = m->hub.vy / v;
        } else if (m->hub.omega < 0.0) {
            s->travel[0] = -1.0;
        }
        for (int q = 0; q < n; ++q) {
            int i = c->node[q];
            s->radius = fmax(s->radius, hypot(m->X[i] - m->hub.C0[0], m->Z[i] - m->hub.C0[2]));
        }
        /* longitudinal slip s = 1 - v_x / (omega r) of the prescribed drive */
        if (m->hub.omega != 0.0 && s->radius > 0.0) s->slip = 1.0 - m->hub.vx / (m->hub.omega * s->radius);
    }
    s->cap2 = 1024;
    s->cell = wsAlloc((size_t)s->cap2, sizeof(wsSoilCell));
    s->used = wsAlloc((size_t)s->cap2, 1);
    return ws_ok;
}

/* p on the virgin loading curve, capped by the penalty's p = P d (for n < 1
 * the curve's slope is unbounded at d = 0; the stable step bounds P). */
static double loadingPressure(const wsSoil *s, double d) { return fmin(s->kb * pow(d, s->def.n), s->cap * d); }

void wsSoil_Apply(wsModel *m, double dt, double ftot[3])
{
    wsSoil *s = m->soil;
    wsContact *c = &m->contact;
    double Zs = s->surfaceZ;
    int n = c->n;
    /* current outward area vectors of the nodes: a quarter of each face's */
    memset(s->an, 0, (size_t)n * 3 * sizeof(double));
    for (int e = 0; e < c->nface; ++e) {
        const int *nd = c->faceNode + 4 * e;
        if (fmin(fmin(m->z[nd[0]], m->z[nd[1]]), fmin(m->z[nd[2]], m->z[nd[3]])) >= Zs) continue;
        double q[4][3];
        for (int a = 0; a < 4; ++a) {
            q[a][0] = m->x[nd[a]];
            q[a][1] = m->y[nd[a]];
            q[a][2] = m->z[nd[a]];
        }
        double circ[3], acr[3], av[3];
        for (int k = 0; k < 3; ++k) {
            circ[k] = 0.5 * (q[2][k] + q[3][k]) - 0.5 * (q[0][k] + q[1][k]);
            acr[k] = 0.5 * (q[1][k] - q[0][k] + q[2][k] - q[3][k]);
        }
        wsCross3(circ, acr, av);
        for (int a = 0; a < 4; ++a) {
            double *an = s->an + 3 * c->faceSlot[4 * e + a];
            for (int k = 0; k < 3; ++k) an[k] += 0.25 * c->faceSign[e] * av[k];
        }
    }
    s->sinkage = s->resistance = s->thrust = s->support = 0.0;
    /* the forces, from the records as the last step left them */
    for (int q = 0; q < n; ++q) {
        int i = c->node[q];
        double *j = s->j + 3 * q, *f = s->f + 3 * q, *an = s->an + 3 * q;
        double d = Zs - m->z[i], A = wsNorm3(an);
        f[0] = f[1] = f[2] = 0.0;
        s->in[q] = 0;
        s->depth[q] = d;
        /* a node below the surface whose faces look down into the soil */
        if (!(d > 0.0) || !(A > 0.0) || !(an[2] < -0.2 * A)) {
            j[0] = j[1] = j[2] = 0.0;
            s->zpNode[q] = 0.0;
            continue;
        }
        double nrm[3] = {an[0] / A, an[1] / A, an[2] / A};
        /* the soil under the node: the rut the tread pressed there, and at
         * least what the node itself pressed since it went below the surface
         * (the cells' interpolation fades at the rut's edges, where the
         * tread's edge nodes stand) */
        double zp = fmax(recordAt(s, m->x[i], m->y[i]), s->zpNode[q]), p;
        s->zpNode[q] = fmax(zp, d);
        if (d >= zp)
            p = loadingPressure(s, d);
        else
            p = fmax(0.0, loadingPressure(s, zp) - s->def.unload * (zp - d));
        s->in[q] = 1;
        if (!(p > 0.0)) {
            /* risen off the rebounded soil: no contact, no shear */
            j[0] = j[1] = j[2] = 0.0;
            continue;
        }
        /* shear: the tangential slip accumulates in the tangent plane */
        double v[3] = {m->vx[i], m->vy[i], m->vz[i]};
        double vn = wsDot3(v, nrm), jn = wsDot3(j, nrm);
        for (int k = 0; k < 3; ++k) j[k] += -jn * nrm[k] + dt * (v[k] - vn * nrm[k]);
        double jm = wsNorm3(j), fs[3] = {0, 0, 0};
        if (jm > 0.0) {
            double tau = (s->def.cohesion + p * s->tanPhi) * (1.0 - exp(-jm / s->def.shearK));
            for (int k = 0; k < 3; ++k) fs[k] = -tau * A * j[k] / jm;
        }
        double fp[3] = {-p * A * nrm[0], -p * A * nrm[1], -p * A * nrm[2]};
        for (int k = 0; k < 3; ++k) {
            f[k] = fp[k] + fs[k];
            ftot[k] += f[k];
        }
        m->fix[i] += f[0];
        m->fiy[i] += f[1];
        m->fiz[i] += f[2];
        c->fn[q] += p * A;
        s->sinkage = fmax(s->sinkage, d);
        s->resistance -= fp[0] * s->travel[0] + fp[1] * s->travel[1];
        s->thrust += fs[0] * s->travel[0] + fs[1] * s->travel[1];
        s->support += f[2];
    }
    /* the records: the tread faces below the surface, two triangles each,
     * painted into the cells under them (the next step reads them) */
    for (int e = 0; e < c->nface; ++e) {
        const int *nd = c->faceNode + 4 * e;
        if (fmin(fmin(m->z[nd[0]], m->z[nd[1]]), fmin(m->z[nd[2]], m->z[nd[3]])) >= Zs) continue;
        double P[4][3];
        for (int a = 0; a < 4; ++a) {
            P[a][0] = m->x[nd[a]];
            P[a][1] = m->y[nd[a]];
            P[a][2] = m->z[nd[a]];
        }
        double T0[3][3], T1[3][3];
        for (int k = 0; k < 3; ++k) {
            T0[0][k] = P[0][k];
            T0[1][k] = P[1][k];
            T0[2][k] = P[2][k];
            T1[0][k] = P[0][k];
            T1[1][k] = P[2][k];
            T1[2][k] = P[3][k];
        }
        paintTriangle(s, (const double(*)[3])T0);
        paintTriangle(s, (const double(*)[3])T1);
    }
}

double wsSoil_Work(const wsModel *m, const double *vox, const double *voy, const double *voz, double dw)
{
    const wsSoil *s = m->soil;
    const wsContact *c = &m->contact;
    double w = 0.0;
    for (int q = 0; q < c->n; ++q) {
        if (!s->in[q]) continue;
        int i = c->node[q];
        const double *f = s->f + 3 * q;
        double vm[3] = {0.5 * (vox[i] + m->vx[i]), 0.5 * (voy[i] + m->vy[i]), 0.5 * (voz[i] + m->vz[i])};
        w -= dw * wsDot3(f, vm);
    }
    return w;
}

void wsSoil_Accumulate(wsModel *m)
{
    wsSoil *s = m->soil;
    if (!s || m->control.driveTime <= 0.0 || wsModel_Phase(m, m->t) != 1) return;
    if (m->t < m->control.settleTime + wsMeasure_ObjectiveStart(m)) return;
    s->sumSinkage += s->sinkage;
    s->sumResistance += s->resistance;
    s->sumThrust += s->thrust;
    s->nMeasured++;
}

void wsSoil_Free(wsSoil *s)
{
    if (!s) return;
    void *p[] = {s->an, s->j, s->f, s->depth, s->zpNode, s->in, s->cell, s->used};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; ++i) wsFree(p[i]);
    wsFree(s);
}
