#include "integrate.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "beam2.h"
#include "contact.h"
#include "soil.h"
#include "hex8.h"
#include "hub.h"
#include "la.h"
#include "massfactor.h"
#include "material.h"
#include "shell4.h"
#include "tie.h"

struct wsWork {
    double *hexX, *hexF;                                /* gathered coordinates, element forces (24 per) */
    double *shX, *shF, *shM;                            /* shells: 12, 12, 12 per */
    double *bmX, *bmR, *bmF, *bmM;                      /* beams: 6, 18, 6, 6 per */
    double *vox, *voy, *voz, *wox, *woy, *woz;          /* velocities at n-1/2 */
    double *fex, *fey, *fez, *mex, *mey, *mez;          /* external loads and gravity */
    double hubVo[3], hubWo;                             /* hub velocity and spin at n-1/2 */
    double *nodeR;                                      /* 9 per node with rotations: its rotation matrix */
    double *cgX, *cgR, *cgZ, *cgP, *cgQ, *mdv, *cgPrev; /* 3 per selectively scaled node */
    /* per node, constant over a run (masses, supports and ties are set up
     * before it): read every step instead of the conditions they stand for */
    unsigned char *free;  /* freeNode() */
    unsigned char *moves; /* free or a tied slave: its velocity is updated */
    unsigned char *fixed; /* bits 0..5: DOF prescribed (a hub node's are all) */
    /* selective mass matrix: a point's value depends on its node only (a
     * tied node's face weights are the same in all its elements), so
     * massApply interpolates each node once: the points that come first for
     * their node, and for every point the index of its node among them */
    int nsmsUnique, *smsUnique, *smsPointFirst;
    double *smsP; /* 3 per such node: the interpolated values */
};

static int freeNode(const wsModel *m, int i) { return m->active[i] && !m->hubNode[i] && m->mass[i] > 0.0; }

wsWork *wsCreateWork(const wsModel *m)
{
    wsWork *w = wsAlloc(1, sizeof(wsWork));
    w->hexX = wsAlloc((size_t)m->nhex * 24, sizeof(double));
    w->hexF = wsAlloc((size_t)m->nhex * 24, sizeof(double));
    w->shX = wsAlloc((size_t)m->nshell * 12, sizeof(double));
    w->shF = wsAlloc((size_t)m->nshell * 12, sizeof(double));
    w->shM = wsAlloc((size_t)m->nshell * 12, sizeof(double));
    w->bmX = wsAlloc((size_t)m->nbeam * 6, sizeof(double));
    w->bmR = wsAlloc((size_t)m->nbeam * 18, sizeof(double));
    w->bmF = wsAlloc((size_t)m->nbeam * 6, sizeof(double));
    w->bmM = wsAlloc((size_t)m->nbeam * 6, sizeof(double));
    double **a[] = {&w->vox, &w->voy, &w->voz, &w->wox, &w->woy, &w->woz,
                    &w->fex, &w->fey, &w->fez, &w->mex, &w->mey, &w->mez};
    for (size_t k = 0; k < sizeof a / sizeof a[0]; ++k) *a[k] = wsAlloc((size_t)m->nn, sizeof(double));
    w->nodeR = wsAlloc(9 * (size_t)m->nn, sizeof(double));
    double **b[] = {&w->cgX, &w->cgR, &w->cgZ, &w->cgP, &w->cgQ, &w->mdv, &w->cgPrev};
    for (size_t k = 0; k < sizeof b / sizeof b[0]; ++k) *b[k] = wsAlloc(3 * (size_t)m->nsmsNodes, sizeof(double));
    w->free = wsAlloc((size_t)m->nn, 1);
    w->moves = wsAlloc((size_t)m->nn, 1);
    w->fixed = wsAlloc((size_t)m->nn, 1);
    for (int i = 0; i < m->nn; ++i) {
        w->free[i] = (unsigned char)freeNode(m, i);
        w->moves[i] = (unsigned char)(w->free[i] || wsTie_IsSlave(m, i));
        w->fixed[i] = (unsigned char)(m->hubNode[i] ? 0x3f : m->fixMask[i] & 0x3f);
    }
    int points = m->nsms > 0 ? m->smsStart[m->nsms] : 0, *firstOf = wsAlloc((size_t)m->nn + 1, sizeof(int));
    w->smsUnique = wsAlloc((size_t)points + 1, sizeof(int));
    w->smsPointFirst = wsAlloc((size_t)points + 1, sizeof(int));
    for (int i = 0; i < m->nn; ++i) firstOf[i] = -1;
    for (int a = 0; a < points; ++a) {
        int i = m->smsPointNode[a];
        if (firstOf[i] < 0) {
            firstOf[i] = w->nsmsUnique;
            w->smsUnique[w->nsmsUnique++] = a;
        }
        w->smsPointFirst[a] = firstOf[i];
    }
    w->smsP = wsAlloc(3 * (size_t)w->nsmsUnique + 1, sizeof(double));
    wsFree(firstOf);
    return w;
}

void wsDestroyWork(wsWork *w)
{
    if (!w) return;
    double *a[] = {w->hexX, w->hexF,  w->shX, w->shF, w->shM, w->bmX, w->bmR, w->bmF, w->bmM,   w->vox,
                   w->voy,  w->voz,   w->wox, w->woy, w->woz, w->fex, w->fey, w->fez, w->mex,   w->mey,
                   w->mez,  w->nodeR, w->cgX, w->cgR, w->cgZ, w->cgP, w->cgQ, w->mdv, w->cgPrev};
    for (size_t k = 0; k < sizeof a / sizeof a[0]; ++k) wsFree(a[k]);
    wsFree(w->free);
    wsFree(w->moves);
    wsFree(w->fixed);
    wsFree(w->smsUnique);
    wsFree(w->smsPointFirst);
    wsFree(w->smsP);
    wsFree(w);
}

int wsModel_Phase(const wsModel *m, double t) { return t < m->control.settleTime ? 0 : 1; }

double wsModel_LoadFactor(const wsModel *m, double t)
{
    /* settling: load and gravity ramped over the first half, held after */
    double ts = m->control.settleTime;
    if (ts <= 0.0) return 1.0;
    double r = t / (0.5 * ts);
    return r > 1.0 ? 1.0 : r;
}

static double ramp(double t, double start, double length)
{
    if (t < start) return 0.0;
    if (length <= 0.0) return 1.0;
    double r = (t - start) / length;
    return r > 1.0 ? 1.0 : r;
}

/* Scatter element nodal forces (and moments, for elements with rotational DOFs) into the
 * global internal force arrays, element by element in a fixed order (deterministic sums). */
static void scatterForces(wsModel *m, const int *elemNodes, const double *f, const double *mo, int nElem,
                          int nodesPerElem)
{
    for (int e = 0; e < nElem; ++e) {
        const int *n = elemNodes + nodesPerElem * e;
        const double *fe = f + 3 * nodesPerElem * e;
        for (int a = 0; a < nodesPerElem; ++a) {
            m->fix[n[a]] += fe[3 * a];
            m->fiy[n[a]] += fe[3 * a + 1];
            m->fiz[n[a]] += fe[3 * a + 2];
        }
        if (!mo) continue;
        const double *me = mo + 3 * nodesPerElem * e;
        for (int a = 0; a < nodesPerElem; ++a) {
            m->mix[n[a]] += me[3 * a];
            m->miy[n[a]] += me[3 * a + 1];
            m->miz[n[a]] += me[3 * a + 2];
        }
    }
}

static void nodeRotation(const wsModel *m, int i, double r[9])
{
    double q[4] = {m->qw[i], m->qx[i], m->qy[i], m->qz[i]};
    wsQuatToMatrix(q, r);
}

wsStatus wsModel_InternalForces(wsModel *m, wsWork *w)
{
    double t0 = wsWallClock();
    for (int i = 0; i < m->nn; ++i) m->fix[i] = m->fiy[i] = m->fiz[i] = m->mix[i] = m->miy[i] = m->miz[i] = 0.0;
    /* gather */
    for (int h = 0; h < m->nhex; ++h) {
        const int *n = m->hexNode + 8 * h;
        double *x = w->hexX + 24 * h;
        for (int a = 0; a < 8; ++a) {
            x[3 * a] = m->x[n[a]];
            x[3 * a + 1] = m->y[n[a]];
            x[3 * a + 2] = m->z[n[a]];
        }
    }
    /* each node's rotation matrix once, then copied to its elements */
    for (int i = 0; i < m->nn; ++i)
        if (m->hasRot[i]) nodeRotation(m, i, w->nodeR + 9 * i);
    for (int s = 0; s < m->nshell; ++s) {
        const int *n = m->shNode + 4 * s;
        for (int a = 0; a < 4; ++a) {
            w->shX[12 * s + 3 * a] = m->x[n[a]];
            w->shX[12 * s + 3 * a + 1] = m->y[n[a]];
            w->shX[12 * s + 3 * a + 2] = m->z[n[a]];
        }
    }
    for (int b = 0; b < m->nbeam; ++b) {
        const int *n = m->bmNode + 2 * b;
        for (int a = 0; a < 2; ++a) {
            w->bmX[6 * b + 3 * a] = m->x[n[a]];
            w->bmX[6 * b + 3 * a + 1] = m->y[n[a]];
            w->bmX[6 * b + 3 * a + 2] = m->z[n[a]];
            memcpy(w->bmR + 18 * b + 9 * a, w->nodeR + 9 * n[a], 9 * sizeof(double));
        }
    }
    double t1 = wsWallClock();
    /* element kernels */
    int bad = -1, badType = 0;
    double ie = 0.0;
    for (int h = 0; h < m->nhex; ++h) {
        if (wsHex8_Force(w->hexX + 24 * h, m->hexXr + 24 * h, m->hexJinv + 9 * h, m->hexDn + 24 * h, m->hexK + 576 * h,
                         w->hexF + 24 * h, m->hexR + 9 * h, &m->hexEnergy[h]) &&
            bad < 0) {
            bad = h;
            badType = 0;
        }
        ie += m->hexEnergy[h];
    }
    for (int s = 0; s < m->nshell; ++s) {
        const int *n = m->shNode + 4 * s;
        const double *const rn[4] = {w->nodeR + 9 * n[0], w->nodeR + 9 * n[1], w->nodeR + 9 * n[2],
                                     w->nodeR + 9 * n[3]};
        if (wsShell4_Force(w->shX + 12 * s, rn, m->shXl + 12 * s, m->shE0 + 9 * s, m->shK + WS_SHELL4_PACKED * s,
                           w->shF + 12 * s, w->shM + 12 * s, &m->shEnergy[s]) &&
            bad < 0) {
            bad = s;
            badType = 1;
        }
        ie += m->shEnergy[s];
    }
    for (int b = 0; b < m->nbeam; ++b) {
        if (wsBeam2_Force(w->bmX + 6 * b, w->bmR + 18 * b, m->bmE0 + 9 * b, m->bmL0[b], m->bmK + 144 * b,
                          w->bmF + 6 * b, w->bmM + 6 * b, &m->bmEnergy[b]) &&
            bad < 0) {
            bad = b;
            badType = 2;
        }
        ie += m->bmEnergy[b];
    }
    m->ie = ie;
    double t2 = wsWallClock();
    /* scatter */
    scatterForces(m, m->hexNode, w->hexF, NULL, m->nhex, 8);
    scatterForces(m, m->shNode, w->shF, w->shM, m->nshell, 4);
    scatterForces(m, m->bmNode, w->bmF, w->bmM, m->nbeam, 2);
    double t3 = wsWallClock();
    m->prof.gather += t1 - t0;
    m->prof.kernel += t2 - t1;
    m->prof.scatter += t3 - t2;
    if (bad >= 0) {
        static const char *const what[] = {"hexahedron", "shell", "beam"};
        int e = badType == 0 ? m->hexElem[bad] : badType == 1 ? m->shElem[bad] : m->bmElem[bad];
        wsModel_Fail(m, "jacobian", "negative Jacobian (inverted %s element %ld) at t = %.6g s", what[badType],
                     m->mesh.elemLabel[e], m->t);
        return ws_errRun;
    }
    return ws_ok;
}

/* Loads and gravity at t (no damping: that depends on the velocity). */
static void externalForces(wsModel *m, wsWork *w, double t)
{
    double g = m->control.gravity * wsModel_LoadFactor(m, t);
    /* gravity on the physical mass: mass scaling must not add weight */
    for (int i = 0; i < m->nn; ++i) w->fez[i] = -g * m->massPhys[i];
    /* the other components are zero from the allocation on unless loads add to them */
    if (m->nload == 0) return;
    for (int i = 0; i < m->nn; ++i) w->fex[i] = w->fey[i] = w->mex[i] = w->mey[i] = w->mez[i] = 0.0;
    for (int k = 0; k < m->nload; ++k) {
        const wsLoad *l = &m->load[k];
        const wsSet *set = &m->mesh.sets[l->set];
        double f = l->force * ramp(t, l->start, l->ramp);
        double *dst[6] = {w->fex, w->fey, w->fez, w->mex, w->mey, w->mez};
        for (int q = 0; q < set->n; ++q) dst[l->dof][set->idx[q]] += f;
    }
}

/* y = M x on the nodes of the selectively scaled elements (local numbering,
 * 3 per node): lumped part plus, for every element, mu_e sum_a w_al (x_a -
 * mean_e x) at each local node l of its points x_a = sum_l w_al x_l (one
 * weight 1 for a node of its own, a tied node's face weights). */
static void massApply(const wsModel *m, wsWork *w, const double *x, double *y)
{
    int ns = m->nsmsNodes;
    for (int j = 0; j < ns; ++j) {
        double mj = m->smsMass[j];
        y[3 * j] = mj * x[3 * j];
        y[3 * j + 1] = mj * x[3 * j + 1];
        y[3 * j + 2] = mj * x[3 * j + 2];
    }
    /* x_a, once per node */
    double *xp = w->smsP;
    for (int u = 0; u < w->nsmsUnique; ++u) {
        int a = w->smsUnique[u];
        double *p = xp + 3 * u;
        int r0 = m->smsPairStart[a], r1 = m->smsPairStart[a + 1];
        if (r1 - r0 == 1) {
            const double *x0 = x + 3 * m->smsPairLocal[r0];
            p[0] = x0[0];
            p[1] = x0[1];
            p[2] = x0[2];
            continue;
        }
        p[0] = p[1] = p[2] = 0.0;
        for (int r = r0; r < r1; ++r) {
            const double *xl = x + 3 * m->smsPairLocal[r];
            double wr = m->smsPairW[r];
            p[0] += wr * xl[0];
            p[1] += wr * xl[1];
            p[2] += wr * xl[2];
        }
    }
    for (int e = 0; e < m->nsms; ++e) {
        int a0 = m->smsStart[e], a1 = m->smsStart[e + 1];
        double mu = m->smsMu[e], inv = 1.0 / (double)(a1 - a0);
        double mean[3] = {0, 0, 0};
        for (int a = a0; a < a1; ++a) {
            const double *p = xp + 3 * w->smsPointFirst[a];
            mean[0] += p[0];
            mean[1] += p[1];
            mean[2] += p[2];
        }
        for (int k = 0; k < 3; ++k) mean[k] *= inv;
        for (int a = a0; a < a1; ++a) {
            const double *p = xp + 3 * w->smsPointFirst[a];
            double d[3] = {mu * (p[0] - mean[0]), mu * (p[1] - mean[1]), mu * (p[2] - mean[2])};
            int r0 = m->smsPairStart[a], r1 = m->smsPairStart[a + 1];
            if (r1 - r0 == 1) {
                int l = 3 * m->smsPairLocal[r0];
                y[l] += d[0];
                y[l + 1] += d[1];
                y[l + 2] += d[2];
                continue;
            }
            for (int r = r0; r < r1; ++r) {
                int l = 3 * m->smsPairLocal[r];
                double wr = m->smsPairW[r];
                y[l] += wr * d[0];
                y[l + 1] += wr * d[1];
                y[l + 2] += wr * d[2];
            }
        }
    }
}

/* Accelerations a = M^-1 f of the nodes of selectively scaled elements (3
 * per local node, in w->cgX): the exact solve with the Cholesky factor of
 * the constant mass matrix, or without one a Jacobi-preconditioned conjugate
 * gradient warm started from the previous step, to a relative residual
 * cgTol. The other free nodes' lumped f / m is taken in the velocity update. */
static void smsAccelerations(wsModel *m, wsWork *w)
{
    int ns = m->nsmsNodes;
    const double *f[3] = {m->fx, m->fy, m->fz};
    if (m->nsms == 0) return;
    if (m->massFactor) {
        double *b = w->cgX;
        for (int j = 0; j < ns; ++j) {
            int i = m->smsGlobal[j];
            for (int k = 0; k < 3; ++k) b[3 * j + k] = f[k][i];
        }
        wsMassFactor_Solve(m->massFactor, b);
        return;
    }
    double *x = w->cgX, *r = w->cgR, *z = w->cgZ, *p = w->cgP, *q = w->cgQ;
    /* start from the linear extrapolation of the last two solutions */
    for (int l = 0; l < 3 * ns; ++l) {
        double prev = w->cgPrev[l];
        w->cgPrev[l] = x[l];
        x[l] = 2.0 * x[l] - prev;
    }
    massApply(m, w, x, q);
    double fn = 0.0, rz = 0.0, rn = 0.0;
    for (int j = 0; j < ns; ++j) {
        int i = m->smsGlobal[j];
        double id = 1.0 / m->smsDiag[j];
        for (int k = 0; k < 3; ++k) {
            int l = 3 * j + k;
            double fi = f[k][i];
            r[l] = fi - q[l];
            z[l] = r[l] * id;
            p[l] = z[l];
            rz += r[l] * z[l];
            fn += fi * fi;
            rn += r[l] * r[l];
        }
    }
    double tol2 = m->cgTol * m->cgTol * fn;
    for (int it = 0; it < 500 && rn > tol2; ++it) {
        massApply(m, w, p, q);
        double pq = 0.0;
        for (int l = 0; l < 3 * ns; ++l) pq += p[l] * q[l];
        if (!(pq > 0.0)) break;
        double alpha = rz / pq, rzNew = 0.0;
        rn = 0.0;
        for (int j = 0; j < ns; ++j) {
            double id = 1.0 / m->smsDiag[j];
            for (int k = 0; k < 3; ++k) {
                int l = 3 * j + k;
                x[l] += alpha * p[l];
                r[l] -= alpha * q[l];
                z[l] = r[l] * id;
                rzNew += r[l] * z[l];
                rn += r[l] * r[l];
            }
        }
        double beta = rzNew / rz;
        rz = rzNew;
        for (int l = 0; l < 3 * ns; ++l) p[l] = z[l] + beta * p[l];
        m->cgIterations++;
    }
}

/* v^{n+1/2} from v^{n-1/2} under f and the damping force -c m v, integrated
 * exactly over the step: v+ = v- e^{-c dt} + dt (f/m) (1 - e^{-c dt})/(c dt),
 * stable for any c dt (heavy damping relaxes a stiff model monotonically).
 * dtv is dt, or dt/2 on the first step (v^0 is given at t = 0). */
static void velocities(wsModel *m, wsWork *w, double dtv, double c)
{
    double decay = exp(-c * dtv), phi = c * dtv > 1e-12 ? (1.0 - decay) / (c * dtv) : 1.0 - 0.5 * c * dtv;
    for (int i = 0; i < m->nn; ++i) {
        w->vox[i] = m->vx[i];
        w->voy[i] = m->vy[i];
        w->voz[i] = m->vz[i];
        w->wox[i] = m->wx[i];
        w->woy[i] = m->wy[i];
        w->woz[i] = m->wz[i];
        m->fx[i] = m->fix[i] + w->fex[i];
        m->fy[i] = m->fiy[i] + w->fey[i];
        m->fz[i] = m->fiz[i] + w->fez[i];
        m->mx[i] = m->mix[i] + w->mex[i];
        m->my[i] = m->miy[i] + w->mey[i];
        m->mz[i] = m->miz[i] + w->mez[i];
    }
    wsTie_GatherForces(m);
    smsAccelerations(m, w);
    int nn = m->nn;
    const int *smsOf = m->nsms > 0 ? m->smsOf : NULL;
    /* in the drive phase the damping acts on the motion relative to the hub's
     * rigid-body velocity field v_r = v_hub + w_hub x (x - c), so it calms
     * vibrations without dragging the rolling, sliding wheel */
    int relative = m->hub.present && wsModel_Phase(m, m->t) == 1 && c > 0.0;
    for (int i = 0; i < nn; ++i) {
        /* a tied slave's translation follows its face (wsTie_Velocities); its
         * rotations are its own */
        if (!w->moves[i]) continue;
        int slave = !w->free[i] && wsTie_IsSlave(m, i);
        double h = dtv * phi, vr[3] = {0, 0, 0};
        if (relative) {
            double px = m->x[i] - m->hub.c[0], pz = m->z[i] - m->hub.c[2];
            vr[0] = m->hub.v[0] + m->hub.w * pz;
            vr[1] = m->hub.v[1];
            vr[2] = m->hub.v[2] - m->hub.w * px;
        }
        if (!slave) {
            /* a free node: lumped f / m, or its selectively scaled solve */
            int l = smsOf ? smsOf[i] : -1;
            double a[3];
            if (l >= 0) {
                a[0] = w->cgX[3 * l];
                a[1] = w->cgX[3 * l + 1];
                a[2] = w->cgX[3 * l + 2];
            } else {
                a[0] = m->fx[i] / m->mass[i];
                a[1] = m->fy[i] / m->mass[i];
                a[2] = m->fz[i] / m->mass[i];
            }
            m->vx[i] = vr[0] + decay * (m->vx[i] - vr[0]) + h * a[0];
            m->vy[i] = vr[1] + decay * (m->vy[i] - vr[1]) + h * a[1];
            m->vz[i] = vr[2] + decay * (m->vz[i] - vr[2]) + h * a[2];
        }
        if (m->hasRot[i] && m->jrot[i] > 0.0) {
            /* isotropic rotary inertia: J w' = M (no gyroscopic term) */
            double hj = dtv * phi / m->jrot[i], wr = relative ? m->hub.w : 0.0;
            m->wx[i] = decay * m->wx[i] + hj * m->mx[i];
            m->wy[i] = wr + decay * (m->wy[i] - wr) + hj * m->my[i];
            m->wz[i] = decay * m->wz[i] + hj * m->mz[i];
        }
    }
}

/* Prescribed DOFs (later *BOUNDARY cards win) and the hub. */
static void boundaryConditions(wsModel *m, double t, double dt, double dtv, double loadFactor, double c)
{
    for (int b = 0; b < m->nbc; ++b) {
        const wsBoundary *bc = &m->bc[b];
        const wsSet *set = &m->mesh.sets[bc->set];
        double vPresc = bc->value * ramp(t + 0.5 * dt, bc->start, bc->ramp);
        double uNext = bc->value * ramp(t + dt, bc->start, bc->ramp);
        for (int q = 0; q < set->n; ++q) {
            int i = set->idx[q];
            double *x[3] = {&m->x[i], &m->y[i], &m->z[i]}, X[3] = {m->X[i], m->Y[i], m->Z[i]};
            double *v[6] = {&m->vx[i], &m->vy[i], &m->vz[i], &m->wx[i], &m->wy[i], &m->wz[i]};
            for (int k = 0; k < 6; ++k) {
                if (!(bc->dofMask & (1 << k))) continue;
                if (bc->velocity || k >= 3)
                    *v[k] = bc->velocity ? vPresc : 0.0;
                else
                    *v[k] = (X[k] + uNext - *x[k]) / dt;
            }
        }
    }
    if (m->hub.present) {
        wsHub_Advance(m, t, dt, dtv, loadFactor, c);
        const wsSet *set = &m->mesh.sets[m->hub.set];
        double ct = cos(m->hub.theta), st = sin(m->hub.theta);
        for (int q = 0; q < set->n; ++q) {
            int i = set->idx[q];
            double rx = m->X[i] - m->hub.C0[0], ry = m->Y[i] - m->hub.C0[1], rz = m->Z[i] - m->hub.C0[2];
            double nx = m->hub.c[0] + ct * rx + st * rz, ny = m->hub.c[1] + ry, nz = m->hub.c[2] - st * rx + ct * rz;
            m->vx[i] = (nx - m->x[i]) / dt;
            m->vy[i] = (ny - m->y[i]) / dt;
            m->vz[i] = (nz - m->z[i]) / dt;
            if (m->hasRot[i]) {
                m->wx[i] = 0.0;
                m->wy[i] = m->hub.w;
                m->wz[i] = 0.0;
            }
        }
    }
}

/* Energies at t^n with v^n = (v^{n-1/2} + v^{n+1/2})/2 (v^0 on the first
 * step); reactions at prescribed DOFs r = m a - f; work of loads, gravity,
 * reactions and hub; damping dissipation from the damping force that the
 * velocity update applied, f_d = m (v+ - v-)/dtv - f. */
static void energies(wsModel *m, wsWork *w, double dtv, int first)
{
    double ke = 0.0, work = 0.0, damp = 0.0, wabs = 0.0;
    double hubF[3] = {0, 0, 0}, hubT = 0.0;
    double dw = dtv; /* length of the interval the increments cover */
    if (m->nsms > 0) {
        /* M (v+ - v-) with the selective part, for the damping work; and the
         * kinetic energy of the deformation modes it carries */
        double *dv = w->cgQ;
        for (int j = 0; j < m->nsmsNodes; ++j) {
            int i = m->smsGlobal[j];
            dv[3 * j] = m->vx[i] - w->vox[i];
            dv[3 * j + 1] = m->vy[i] - w->voy[i];
            dv[3 * j + 2] = m->vz[i] - w->voz[i];
        }
        massApply(m, w, dv, w->mdv);
        double vp[3 * 8];
        for (int e = 0; e < m->nsms; ++e) {
            int a0 = m->smsStart[e], a1 = m->smsStart[e + 1], np = a1 - a0;
            /* x / n is x * (1 / n) exactly when n is a power of two (a shell's
             * 4, a hexahedron's 8): the multiply, else the division */
            double n = (double)np, mean[3] = {0, 0, 0}, sum = 0.0;
            for (int a = 0; a < np; ++a) {
                int i = m->smsPointNode[a0 + a];
                double *p = vp + 3 * a;
                if (first) {
                    p[0] = w->vox[i];
                    p[1] = w->voy[i];
                    p[2] = w->voz[i];
                } else {
                    p[0] = 0.5 * (w->vox[i] + m->vx[i]);
                    p[1] = 0.5 * (w->voy[i] + m->vy[i]);
                    p[2] = 0.5 * (w->voz[i] + m->vz[i]);
                }
            }
            if ((np & (np - 1)) == 0) {
                double inv = 1.0 / n;
                for (int a = 0; a < np; ++a)
                    for (int k = 0; k < 3; ++k) mean[k] += vp[3 * a + k] * inv;
            } else {
                for (int a = 0; a < np; ++a)
                    for (int k = 0; k < 3; ++k) mean[k] += vp[3 * a + k] / n;
            }
            for (int a = 0; a < np; ++a)
                for (int k = 0; k < 3; ++k) {
                    double d = vp[3 * a + k] - mean[k];
                    sum += d * d;
                }
            ke += 0.5 * m->smsMu[e] * sum;
        }
    }
    for (int i = 0; i < m->nn; ++i) {
        m->rx[i] = m->ry[i] = m->rz[i] = 0.0;
        if (!m->active[i]) continue;
        double mi = m->mass[i];
        int slave = wsTie_IsSlave(m, i);
        double vo[3] = {w->vox[i], w->voy[i], w->voz[i]}, vn[3] = {m->vx[i], m->vy[i], m->vz[i]};
        double f[3] = {m->fx[i], m->fy[i], m->fz[i]};
        double vm[3], vk[3];
        for (int k = 0; k < 3; ++k) {
            vm[k] = 0.5 * (vo[k] + vn[k]);
            vk[k] = first ? vo[k] : vm[k];
        }
        ke += 0.5 * mi * wsDot3(vk, vk);
        double pe = dw * (w->fex[i] * vm[0] + w->fey[i] * vm[1] + w->fez[i] * vm[2]);
        work += pe;
        wabs += fabs(pe);
        double r[3] = {0, 0, 0}, mdv[3];
        int l = m->nsms > 0 ? m->smsOf[i] : -1, fixed = w->fixed[i];
        for (int k = 0; k < 3; ++k) mdv[k] = l >= 0 ? w->mdv[3 * l + k] : mi * (vn[k] - vo[k]);
        for (int k = 0; k < 3; ++k) {
            double g = mdv[k] / dtv - f[k];
            if (fixed & (1 << k))
                r[k] = g;
            else if (!slave)
                damp -= dw * g * vm[k]; /* a slave's force moved to its face */
        }
        m->rx[i] = r[0];
        m->ry[i] = r[1];
        m->rz[i] = r[2];
        double pr = dw * wsDot3(r, vm);
        work += pr;
        wabs += fabs(pr);
        if (m->hasRot[i]) {
            double j = m->jrot[i];
            double wo[3] = {w->wox[i], w->woy[i], w->woz[i]}, wn[3] = {m->wx[i], m->wy[i], m->wz[i]};
            double mo[3] = {m->mx[i], m->my[i], m->mz[i]}, wm[3], wk[3];
            for (int k = 0; k < 3; ++k) {
                wm[k] = 0.5 * (wo[k] + wn[k]);
                wk[k] = first ? wo[k] : wm[k];
            }
            ke += 0.5 * j * wsDot3(wk, wk);
            work += dw * (w->mex[i] * wm[0] + w->mey[i] * wm[1] + w->mez[i] * wm[2]);
            double rr[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                double g = j * (wn[k] - wo[k]) / dtv - mo[k];
                if (fixed & (1 << (k + 3)))
                    rr[k] = g;
                else
                    damp -= dw * g * wm[k];
            }
            work += dw * wsDot3(rr, wm);
            if (m->hubNode[i]) hubT += rr[1];
        }
        if (m->hubNode[i]) {
            /* torque about +y of the reaction, lever arm from the hub centre */
            double px = m->x[i] - m->hub.c[0], pz = m->z[i] - m->hub.c[2];
            hubT += pz * r[0] - px * r[2];
            for (int k = 0; k < 3; ++k) hubF[k] += r[k];
        }
    }
    if (m->hub.present) {
        /* the hub's own mass and inertia */
        wsHub *h = &m->hub;
        double vm[3], vk[3], a[3], wm = 0.5 * (w->hubWo + h->w), alpha = (h->w - w->hubWo) / dtv;
        for (int k = 0; k < 3; ++k) {
            vm[k] = 0.5 * (w->hubVo[k] + h->v[k]);
            vk[k] = first ? w->hubVo[k] : vm[k];
            a[k] = (h->v[k] - w->hubVo[k]) / dtv;
        }
        double wk = first ? w->hubWo : wm;
        ke += 0.5 * h->mass * wsDot3(vk, vk) + 0.5 * h->inertia * wk * wk;
        work += dw * (h->mass * wsDot3(a, vm) + h->inertia * alpha * wm);
        h->fx = hubF[0] + h->mass * a[0];
        h->fy = hubF[1] + h->mass * a[1];
        h->torque = hubT + h->inertia * alpha;
    }
    /* viscous contact force and friction: work with the mid-step velocity
     * (friction: minus the change of the stick springs' energy) */
    double fric = -m->contact.springChange;
    for (int q = 0; q < m->contact.n; ++q) {
        int i = m->contact.node[q];
        const double *fd = m->contact.fd + 3 * q, *ft = m->contact.ft + 3 * q;
        double vm[3] = {0.5 * (w->vox[i] + m->vx[i]), 0.5 * (w->voy[i] + m->vy[i]), 0.5 * (w->voz[i] + m->vz[i])};
        damp -= dw * wsDot3(fd, vm);
        fric -= dw * wsDot3(ft, vm);
    }
    m->contact.frictionDissipated += fric;
    /* the soil's plastic work and stored rebound */
    if (m->soil) m->soil->work += wsSoil_Work(m, w->vox, w->voy, w->voz, dw);
    m->ke = ke;
    /* the first step's increments (t = 0 to dt/2) are booked after row t = 0 */
    if (first) {
        m->pendingWork = work;
        m->pendingDamp = damp;
        m->pendingAbs = wabs;
    } else {
        m->work += work;
        m->dampE += damp;
        m->workAbs += wabs;
    }
}

static void positions(wsModel *m, double dt)
{
    for (int i = 0; i < m->nn; ++i) {
        if (!m->active[i] || m->hubNode[i]) continue;
        m->x[i] += dt * m->vx[i];
        m->y[i] += dt * m->vy[i];
        m->z[i] += dt * m->vz[i];
        if (m->hasRot[i]) {
            double q[4] = {m->qw[i], m->qx[i], m->qy[i], m->qz[i]};
            double th[3] = {dt * m->wx[i], dt * m->wy[i], dt * m->wz[i]};
            wsQuatRotate(q, th);
            m->qw[i] = q[0];
            m->qx[i] = q[1];
            m->qy[i] = q[2];
            m->qz[i] = q[3];
        }
    }
    wsHub_Place(m);
}

void wsModel_Move(wsModel *m)
{
    double t0 = wsWallClock();
    positions(m, m->dt);
    wsTie_Positions(m);
    m->prof.update += wsWallClock() - t0;
}

wsStatus wsModel_Step(wsModel *m, wsWork *w)
{
    double dt = m->dt, t = m->t;
    int first = m->steps == 0;
    double dtv = first ? 0.5 * dt : dt;
    int phase = wsModel_Phase(m, t);
    double c = phase == 0 ? m->control.damping : m->control.driveDamping;
    double lf = wsModel_LoadFactor(m, t);
    wsStatus s = wsModel_InternalForces(m, w);
    if (s) return s;
    double t0 = wsWallClock();
    wsContact_Apply(m, dt);
    /* measures at t^n: contact forces at x^n, hub still at its pose at n */
    for (int k = 0; k < 3; ++k) m->hubPosN[k] = m->hub.present ? m->hub.c[k] : 0.0;
    wsHub_Deflections(m, &m->lateral, &m->torsional);
    double t1 = wsWallClock();
    externalForces(m, w, t);
    velocities(m, w, dtv, c);
    double t2 = wsWallClock();
    for (int k = 0; k < 3; ++k) w->hubVo[k] = m->hub.v[k];
    w->hubWo = m->hub.w;
    boundaryConditions(m, t, dt, dtv, lf, c);
    wsTie_Velocities(m);
    double t3 = wsWallClock();
    m->hub.fz = 0.0;
    if (m->hub.present) {
        const wsSet *set = &m->mesh.sets[m->hub.set];
        for (int q = 0; q < set->n; ++q) m->hub.fz += m->fiz[set->idx[q]];
    }
    energies(m, w, dtv, first);
    m->ce = m->contact.elasticEnergy;
    m->fricE = m->contact.frictionDissipated;

    double t4 = wsWallClock();
    m->prof.contact += t1 - t0;
    m->prof.accel += t2 - t1;
    m->prof.bc += t3 - t2;
    m->prof.update += t4 - t3;
    return ws_ok;
}

void wsModel_HexStrains(const wsModel *m, double *eps6)
{
    for (int h = 0; h < m->nhex; ++h) {
        double x[24], eg[6], q[36];
        const int *n = m->hexNode + 8 * h;
        for (int a = 0; a < 8; ++a) {
            x[3 * a] = m->x[n[a]];
            x[3 * a + 1] = m->y[n[a]];
            x[3 * a + 2] = m->z[n[a]];
        }
        wsHex8_Strain(x, m->hexXr + 24 * h, m->hexDn + 24 * h, m->hexR + 9 * h, eg);
        /* corotated global axes to material axes: eps_m = Q eps */
        wsStrainTransform(m->hexAxes + 9 * h, q);
        for (int i = 0; i < 6; ++i) {
            double s = 0.0;
            for (int k = 0; k < 6; ++k) s += q[6 * i + k] * eg[k];
            eps6[6 * h + i] = s;
        }
    }
}
