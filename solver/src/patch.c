/* The contact patch's area (patch.h).
 *
 * Counting the whole tributary area of every node that touches makes the area
 * jump by a node row at a time, so a design change smaller than what moves a
 * row in or out of the patch does not move the area at all. Here the patch is
 * where the deformed tread meets the rigid surfaces between the nodes. The
 * deformed tread is the reference tread displaced by the elements' own
 * (bilinear) interpolation of the nodal displacements; the reference tread is
 * not the faces' flat chords but the smooth surface they approximate, which
 * bulges beyond each chord round the tread by the sag of the curve the
 * step-edge pass already uses (the Catmull-Rom curve through the midpoints of
 * the faces' sides across the tread), a parabola 4 sag t (1 - t) over the
 * face. So each contact node has a signed gap g to the ground and the step,
 * taken as 0 where it penetrates (the penetration is the penalty's, and the
 * patch must not grow with it), g is interpolated bilinearly over each contact
 * face less the sag, and the face counts with the part of its parameter square
 * where that is not positive, times its reference area. On a convex tread the
 * area is a continuous function of the nodal positions (a node row entering
 * contact adds area from zero); the sag, of order h^2 / 8R for elements h on a
 * tread of radius R, vanishes under refinement. */
#include "patch.h"
#include <math.h>
#include "contact.h"
#include "core.h"
#include "la.h"

/* Reference midpoint of side k of face e (k = 0: p0 p1, k = 1: p3 p2). */
static void sideMid(const wsModel *m, int e, int k, double M[3])
{
    const int *n = m->contact.faceNode + 4 * e;
    int a = n[k ? 3 : 0], b = n[k ? 2 : 1];
    M[0] = 0.5 * (m->X[a] + m->X[b]);
    M[1] = 0.5 * (m->Y[a] + m->Y[b]);
    M[2] = 0.5 * (m->Z[a] + m->Z[b]);
}

/* Outward bulge of the reference curve beyond face e's chord at its middle:
 * the Hermite segment with Catmull-Rom tangents T1 = (M2 - M0) / 2 and
 * T2 = (M3 - M1) / 2 lies (T1 - T2) / 8 off the chord at t = 1/2. A free end
 * continues the chord (no bulge from that side). */
static double faceSag(const wsModel *m, int e)
{
    const wsContact *c = &m->contact;
    double M[4][3];
    sideMid(m, e, 0, M[1]);
    sideMid(m, e, 1, M[2]);
    for (int k = 0; k < 2; ++k) {
        int j = k ? 3 : 0, nb = c->faceNext[2 * e + k];
        if (nb >= 0) {
            int far = c->faceNext[2 * nb] == e ? 1 : 0;
            sideMid(m, nb, far, M[j]);
        } else {
            for (int d = 0; d < 3; ++d) M[j][d] = k ? 2.0 * M[2][d] - M[1][d] : 2.0 * M[1][d] - M[2][d];
        }
    }
    const int *n = c->faceNode + 4 * e;
    const double *R[3] = {m->X, m->Y, m->Z};
    double circ[3], acr[3], nr[3], D[3];
    for (int d = 0; d < 3; ++d) {
        circ[d] = M[2][d] - M[1][d];
        acr[d] = 0.5 * (R[d][n[1]] - R[d][n[0]] + R[d][n[2]] - R[d][n[3]]);
        D[d] = ((M[2][d] - M[0][d]) - (M[3][d] - M[1][d])) / 16.0;
    }
    wsCross3(circ, acr, nr);
    double nn = wsNorm3(nr);
    return nn > 0.0 ? c->faceSign[e] * wsDot3(D, nr) / nn : 0.0;
}

void wsPatch_Setup(wsModel *m)
{
    wsContact *c = &m->contact;
    int nf = c->nface > 0 ? c->nface : 1;
    c->faceArea = wsAlloc((size_t)nf, sizeof(double));
    c->faceSag = wsAlloc((size_t)nf, sizeof(double));
    c->gap = wsAlloc((size_t)(c->n > 0 ? c->n : 1), sizeof(double));
    for (int e = 0; e < c->nface; ++e) {
        c->faceArea[e] = wsContact_QuadArea(m, c->faceNode + 4 * e);
        c->faceSag[e] = faceSag(m, e);
    }
}

/* Signed distance (m) in the x-z plane from (x, z) to the step x >= x0,
 * z <= top, its edge rounded to radius r: the quadrant shrunk by r about the
 * edge's axis C = (x0 + r, top - r), minus r (negative inside). */
static double stepDistance(double x, double z, double x0, double top, double r)
{
    double px = x - x0 - r, pz = z - top + r, d;
    if (px >= 0.0 && pz <= 0.0)
        d = fmax(-px, pz);
    else if (px < 0.0 && pz > 0.0)
        d = sqrt(px * px + pz * pz);
    else
        d = px < 0.0 ? -px : pz;
    return d - r;
}

/* The part [*lo, *hi] of [t0, t1] where the linear function from g0 to g1 is
 * not positive; returns its length (0: none). */
static double negativePart(double t0, double g0, double t1, double g1, double *lo, double *hi)
{
    *lo = t0;
    *hi = t1;
    if (g0 > 0.0 && g1 > 0.0) return 0.0;
    if (g0 <= 0.0 && g1 <= 0.0) return t1 - t0;
    double tc = t0 + (t1 - t0) * g0 / (g0 - g1); /* the zero crossing */
    if (g0 <= 0.0)
        *hi = tc;
    else
        *lo = tc;
    return *hi - *lo;
}

/* The parts of [0, 1] where a + b t + q t^2 is not positive, as up to two
 * intervals [lo, hi]; returns how many. Roots by the cancellation-free form. */
static int quadraticNegative(double a, double b, double q, double lo[2], double hi[2])
{
    if (q == 0.0) return negativePart(0.0, a, 1.0, a + b, lo, hi) > 0.0;
    double D = b * b - 4.0 * a * q;
    if (!(D > 0.0)) {
        /* no crossing: negative everywhere or nowhere, as the vertex */
        lo[0] = 0.0;
        hi[0] = 1.0;
        return q < 0.0;
    }
    double h = -0.5 * (b + copysign(sqrt(D), b)), r1 = h / q, r2 = a / h;
    if (r1 > r2) {
        double tmp = r1;
        r1 = r2;
        r2 = tmp;
    }
    int n = 0;
    if (q > 0.0) {
        /* convex: negative between the roots */
        if (r1 < 1.0 && r2 > 0.0) {
            lo[n] = fmax(r1, 0.0);
            hi[n++] = fmin(r2, 1.0);
        }
    } else {
        /* concave: negative outside them */
        if (r1 > 0.0) {
            lo[n] = 0.0;
            hi[n++] = fmin(r1, 1.0);
        }
        if (r2 < 1.0) {
            lo[n] = fmax(r2, 0.0);
            hi[n++] = 1.0;
        }
    }
    return n;
}

/* 6-point Gauss-Legendre rule on [0, 1] across the face (s). */
static const double GS[6] = {0.033765242898423986, 0.16939530676686774, 0.38069040695840156,
                             0.61930959304159844,  0.83060469323313226, 0.96623475710157601};
static const double GW[6] = {0.085662246189585173, 0.18038078652406930, 0.23395696728634552,
                             0.23395696728634552,  0.18038078652406930, 0.085662246189585173};

double wsPatch_Area(wsModel *m)
{
    wsContact *c = &m->contact;
    double Z = c->groundZ, top = Z + c->obsH;
    if (m->soil) {
        /* a deformable ground has no fixed surface to meet: the nodes the soil
         * presses count with their whole tributary areas */
        double area = 0.0;
        for (int q = 0; q < c->n; ++q)
            if (c->fn[q] > 0.0) area += c->area[q];
        return area;
    }
    for (int q = 0; q < c->n; ++q) {
        int i = c->node[q];
        double g = m->z[i] - Z;
        if (c->obstacle) g = fmin(g, stepDistance(m->x[i], m->z[i], c->obsX, top, c->obsR));
        /* a node that penetrates lies on the surface: its depth is the
         * penalty's regularisation, which must not widen the patch */
        c->gap[q] = fmax(g, 0.0);
    }
    double area = 0.0;
    for (int e = 0; e < c->nface; ++e) {
        /* corners: p0 (s 0, t 0), p1 (1, 0), p2 (1, 1), p3 (0, 1); t runs round
         * the tread from side p0-p1 to side p3-p2 */
        const int *sl = c->faceSlot + 4 * e;
        double g0 = c->gap[sl[0]], g1 = c->gap[sl[1]], g2 = c->gap[sl[2]], g3 = c->gap[sl[3]];
        double sag = c->faceSag[e];
        /* the bilinear field less the sag lies between min(corners) - max(sag, 0)
         * and max(corners) - min(sag, 0) */
        if (fmin(fmin(g0, g1), fmin(g2, g3)) - fmax(sag, 0.0) > 0.0) continue;
        if (fmax(fmax(g0, g1), fmax(g2, g3)) - fmin(sag, 0.0) <= 0.0) {
            area += c->faceArea[e];
            continue;
        }
        /* per line round the tread at s: where the gap
         * (1 - t) ga + t gb - 4 sag t (1 - t) is not positive */
        double frac = 0.0;
        for (int k = 0; k < 6; ++k) {
            double s = GS[k], ga = (1.0 - s) * g0 + s * g1, gb = (1.0 - s) * g3 + s * g2, lo[2], hi[2];
            int n = quadraticNegative(ga, gb - ga - 4.0 * sag, 4.0 * sag, lo, hi);
            for (int j = 0; j < n; ++j) frac += GW[k] * (hi[j] - lo[j]);
        }
        area += frac * c->faceArea[e];
    }
    return area;
}
