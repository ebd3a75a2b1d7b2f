#include "hub.h"
#include <math.h>
#include "la.h"

void wsHub_Setup(wsModel *m)
{
    wsHub *h = &m->hub;
    if (!h->present) return;
    const wsSet *set = &m->mesh.sets[h->set];
    h->massTotal = h->mass;
    h->inertiaTotal = h->inertia;
    for (int q = 0; q < set->n; ++q) {
        int i = set->idx[q];
        double rx = m->X[i] - h->C0[0], rz = m->Z[i] - h->C0[2];
        h->massTotal += m->mass[i];
        h->inertiaTotal += m->mass[i] * (rx * rx + rz * rz) + m->jrot[i];
    }
    for (int k = 0; k < 3; ++k) {
        h->c[k] = h->C0[k];
        h->v[k] = 0.0;
    }
    h->theta = h->w = 0.0;
}

static double driveRamp(const wsModel *m, double t)
{
    double ts = m->control.settleTime, tr = m->hub.ramp;
    if (t < ts) return 0.0;
    if (tr <= 0.0) return 1.0;
    double r = (t - ts) / tr;
    if (r >= 1.0) return 1.0;
    /* smooth: 3 r^2 - 2 r^3, so the hub's acceleration starts and ends at zero
     * and the ramp does not strike the wheel's slow modes (the hub travels the
     * same distance as with the linear ramp) */
    return m->hub.rampLinear ? r : r * r * (3.0 - 2.0 * r);
}

void wsHub_Advance(wsModel *m, double t, double dt, double dtv, double loadFactor, double damping)
{
    wsHub *h = &m->hub;
    if (!h->present) return;
    const wsSet *set = &m->mesh.sets[h->set];
    /* vertical: M z'' = (force of the wheel and gravity on the hub nodes)
     *                   - W s(t) - M_hub g s(t) - c M z' */
    double fz = 0.0, fzWheel = 0.0;
    for (int q = 0; q < set->n; ++q) {
        int i = set->idx[q];
        fz += m->fz[i];
        fzWheel += m->fiz[i];
    }
    double g = m->control.gravity * loadFactor;
    double az = (fz - h->load * loadFactor - h->mass * g) / h->massTotal;
    double decay = exp(-damping * dtv), phi = damping * dtv > 1e-12 ? (1.0 - decay) / (damping * dtv) : 1.0;
    h->v[2] = decay * h->v[2] + dtv * phi * az;
    h->fz = fzWheel;
    /* horizontal velocity and spin prescribed at t^{n+1/2} */
    double r = driveRamp(m, t + 0.5 * dt);
    h->v[0] = h->vx * r;
    h->v[1] = h->vy * r;
    h->w = h->omega * r;
    for (int k = 0; k < 3; ++k) h->c[k] += dt * h->v[k];
    h->theta += dt * h->w;
}

void wsHub_Place(wsModel *m)
{
    wsHub *h = &m->hub;
    if (!h->present) return;
    const wsSet *set = &m->mesh.sets[h->set];
    double c = cos(h->theta), s = sin(h->theta);
    /* rotation about +y by theta: x' = c x + s z, z' = -s x + c z */
    double qh[4] = {cos(0.5 * h->theta), 0.0, sin(0.5 * h->theta), 0.0};
    for (int q = 0; q < set->n; ++q) {
        int i = set->idx[q];
        double rx = m->X[i] - h->C0[0], ry = m->Y[i] - h->C0[1], rz = m->Z[i] - h->C0[2];
        m->x[i] = h->c[0] + c * rx + s * rz;
        m->y[i] = h->c[1] + ry;
        m->z[i] = h->c[2] - s * rx + c * rz;
        if (m->hasRot[i]) {
            m->qw[i] = qh[0];
            m->qx[i] = qh[1];
            m->qy[i] = qh[2];
            m->qz[i] = qh[3];
        }
    }
}

void wsHub_Deflections(const wsModel *m, double *lateral, double *torsional)
{
    const wsContact *c = &m->contact;
    *lateral = *torsional = 0.0;
    if (!c->present || c->n == 0) return;
    double C0[3] = {0, 0, 0}, C[3], theta = 0.0, dy = 0.0;
    if (m->hub.present) {
        for (int k = 0; k < 3; ++k) {
            C0[k] = m->hub.C0[k];
            C[k] = m->hub.c[k];
        }
        theta = m->hub.theta;
        dy = m->hub.c[1] - m->hub.C0[1];
    } else {
        for (int q = 0; q < c->n; ++q) {
            C0[0] += m->X[c->node[q]] / c->n;
            C0[1] += m->Y[c->node[q]] / c->n;
            C0[2] += m->Z[c->node[q]] / c->n;
        }
        for (int k = 0; k < 3; ++k) C[k] = C0[k];
    }
    /* patch: contact-force weighted lateral displacement relative to the hub */
    double sw = 0.0, sy = 0.0;
    for (int q = 0; q < c->n; ++q) {
        int i = c->node[q];
        if (c->fn[q] > 0.0) {
            sw += c->fn[q];
            sy += c->fn[q] * (m->y[i] - m->Y[i] - dy);
        }
    }
    if (sw > 0.0) *lateral = sy / sw;
    /* tread: mean rotation about the spin axis relative to the hub's */
    if (!m->hub.present) return;
    /* the angle (measured from +z towards +x) from the node's reference arm
     * turned with the hub, u, to its current arm v: atan2(u x v, u . v) in
     * (-pi, pi], one atan2 per node */
    double ct = cos(theta), sn = sin(theta), st = 0.0;
    for (int q = 0; q < c->n; ++q) {
        int i = c->node[q];
        double rx = m->X[i] - C0[0], rz = m->Z[i] - C0[2];
        double ux = ct * rx + sn * rz, uz = -sn * rx + ct * rz;
        double vx = m->x[i] - C[0], vz = m->z[i] - C[2];
        st += atan2(vx * uz - vz * ux, vx * ux + vz * uz);
    }
    *torsional = st / c->n;
}
