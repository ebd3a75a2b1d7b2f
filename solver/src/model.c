/* Model building and lifetime: the deck read, every card checked and every
 * label resolved (cards.c), the elements (elements.c), supports and loads, the
 * contact, the stable step and mass scaling (massscaling.c), the initial
 * velocities. */
#include "model.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "cards.h"
#include "contact.h"
#include "elements.h"
#include "hub.h"
#include "la.h"
#include "massfactor.h"
#include "massscaling.h"
#include "soil.h"
#include "tie.h"

static void allocNodes(wsModel *m)
{
    size_t n = (size_t)m->nn;
    double **f[] = {&m->X,    &m->Y,        &m->Z,  &m->x,   &m->y,   &m->z,   &m->vx,   &m->vy,      &m->vz,
                    &m->fx,   &m->fy,       &m->fz, &m->fix, &m->fiy, &m->fiz, &m->rx,   &m->ry,      &m->rz,
                    &m->mass, &m->massPhys, &m->qw, &m->qx,  &m->qy,  &m->qz,  &m->wx,   &m->wy,      &m->wz,
                    &m->mx,   &m->my,       &m->mz, &m->mix, &m->miy, &m->miz, &m->jrot, &m->jrotPhys};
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
        if ((s = wsCards_NodeSet(m, c, "NSET", &set))) return s;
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

static wsStatus buildModel(wsModel *m, wsError *err)
{
    wsDeck *d = &m->deck;
    wsStatus s;
    wsSection *sec = NULL;
    int nsec = 0, *secOf = NULL;
    d->err = err;
    if ((s = wsCards_CheckKeywords(d))) return s;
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
    if ((s = wsCards_ReadControl(m))) return s;
    if ((s = wsCards_ReadOutput(m))) return s;
    if ((s = wsCards_ReadHub(m))) return s;
    if ((s = wsCards_ReadContact(m))) return s;
    if ((s = wsCards_ReadSoil(m))) return s;
    if ((s = wsCards_ReadLoadsAndSupports(m))) return s;
    if ((s = wsCards_ReadSections(m, &sec, &nsec))) return s;
    /* one section per element */
    secOf = wsAlloc((size_t)m->mesh.ne, sizeof(int));
    for (int e = 0; e < m->mesh.ne; ++e) secOf[e] = -1;
    for (int k = 0; k < nsec; ++k) {
        const wsSet *set = &m->mesh.sets[sec[k].set];
        const wsCard *c = &d->cards[sec[k].card];
        for (int q = 0; q < set->n; ++q) {
            int e = set->idx[q];
            if (secOf[e] >= 0) {
                s = wsCard_Error(d, c, "element %ld already has a section (line %d)", m->mesh.elemLabel[e],
                                 d->cards[sec[secOf[e]].card].line);
                goto done;
            }
            if (m->mesh.elemType[e] != sec[k].type) {
                static const char *const names[] = {"8-node hexahedron", "4-node shell", "2-node beam"};
                s = wsCard_Error(d, c, "*%s cannot be given to element %ld (a %s)", c->keyword, m->mesh.elemLabel[e],
                                 names[m->mesh.elemType[e]]);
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
    if ((s = wsElements_SetupHexes(m, sec, secOf))) goto done;
    if ((s = wsElements_SetupShells(m, sec, secOf))) goto done;
    if ((s = wsElements_SetupBeams(m, sec, secOf))) goto done;
    wsMassScaling_Assemble(m, 1);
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
                s = wsCard_Error(d, c, "node %ld has no rotational DOFs (only shell and beam nodes do)",
                                 m->mesh.nodeLabel[i]);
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
                    s = wsCard_Error(d, &d->cards[ci], "node %ld has no rotational DOFs for a moment",
                                     m->mesh.nodeLabel[set->idx[q]]);
                    goto done;
                }
        }
    }
    if ((s = wsContact_Setup(m))) goto done;
    if ((s = wsSoil_Setup(m))) goto done;
    wsMassScaling_SetupTimeStep(m);
    if (m->contact.present) wsContact_SetDamping(m);
    if ((s = applyInitialVelocity(m))) goto done;
done:
    wsFree(sec);
    wsFree(secOf);
    return s;
}

wsStatus wsCreateModel(const char *deckPath, wsModel **out, wsError *err)
{
    double wall0 = wsWallClock();
    wsModel *m = wsAlloc(1, sizeof(wsModel));
    *out = m;
    wsStatus s = wsReadDeck(deckPath, &m->deck, err);
    if (s) return s;
    s = buildModel(m, err);
    if (s) return s;
    wsHub_Setup(m);
    m->cgTol = 1e-3;
    m->prof.build = wsWallClock() - wall0;
    return ws_ok;
}

void wsDestroyModel(wsModel *m)
{
    if (!m) return;
    wsMesh_Free(&m->mesh);
    wsFreeDeck(&m->deck);
    wsMassFactor_Free(m->massFactor);
    wsSoil_Free(m->soil);
    void *p[] = {m->mat,
                 m->X,
                 m->Y,
                 m->Z,
                 m->x,
                 m->y,
                 m->z,
                 m->vx,
                 m->vy,
                 m->vz,
                 m->fx,
                 m->fy,
                 m->fz,
                 m->fix,
                 m->fiy,
                 m->fiz,
                 m->rx,
                 m->ry,
                 m->rz,
                 m->mass,
                 m->massPhys,
                 m->active,
                 m->fixMask,
                 m->hubNode,
                 m->hasRot,
                 m->qw,
                 m->qx,
                 m->qy,
                 m->qz,
                 m->wx,
                 m->wy,
                 m->wz,
                 m->mx,
                 m->my,
                 m->mz,
                 m->mix,
                 m->miy,
                 m->miz,
                 m->jrot,
                 m->jrotPhys,
                 m->hexElem,
                 m->hexNode,
                 m->hexMat,
                 m->hexK,
                 m->hexXr,
                 m->hexJinv,
                 m->hexDn,
                 m->hexAxes,
                 m->hexR,
                 m->hexMass,
                 m->hexLam,
                 m->hexScale,
                 m->hexEnergy,
                 m->hexLen,
                 m->shElem,
                 m->shNode,
                 m->shMat,
                 m->shK,
                 m->shXl,
                 m->shE0,
                 m->shThick,
                 m->shArea,
                 m->shMass,
                 m->shLam,
                 m->shScale,
                 m->shEnergy,
                 m->shLen,
                 m->bmElem,
                 m->bmNode,
                 m->bmMat,
                 m->bmK,
                 m->bmE0,
                 m->bmL0,
                 m->bmArea,
                 m->bmMass,
                 m->bmLam,
                 m->bmScale,
                 m->bmEnergy,
                 m->bc,
                 m->load,
                 m->contact.node,
                 m->contact.area,
                 m->contact.k,
                 m->contact.sg,
                 m->contact.so,
                 m->contact.fn,
                 m->contact.cn,
                 m->contact.fd,
                 m->contact.ft,
                 m->contact.faceNode,
                 m->contact.faceSlot,
                 m->contact.faceSign,
                 m->contact.faceK,
                 m->contact.faceCn,
                 m->contact.se,
                 m->contact.faceNext,
                 m->contact.faceOn,
                 m->contact.faceGap,
                 m->contact.faceArea,
                 m->contact.faceSag,
                 m->contact.gap,
                 m->tie.node,
                 m->tie.master,
                 m->tie.w,
                 m->tie.slotOf,
                 m->tie.mass,
                 m->hexSms,
                 m->shSms,
                 m->bmSms,
                 m->smsStart,
                 m->smsPointNode,
                 m->smsPairStart,
                 m->smsPairLocal,
                 m->smsPairW,
                 m->smsNodeStart,
                 m->smsNodeList,
                 m->smsGlobal,
                 m->smsOf,
                 m->smsMu,
                 m->smsMass,
                 m->smsDiag};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; ++i) wsFree(p[i]);
    wsFree(m);
}

void wsModel_Fail(wsModel *m, const char *code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->failReason, sizeof m->failReason, fmt, ap);
    va_end(ap);
    snprintf(m->failure, sizeof m->failure, "%s", code);
}
