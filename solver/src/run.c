/* Model lifetime and the time loop: settle, drive, outputs, failure checks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "hub.h"
#include "integrate.h"
#include "massfactor.h"
#include "model.h"
#include "output.h"

#ifndef WS_BUILD_HASH
#define WS_BUILD_HASH "unknown"
#endif
#define WS_VERSION "0.1.0"

const char *wsVersionString(void) { return "wheelsim " WS_VERSION " (" WS_BUILD_HASH ")"; }

wsRunDef wsDefaultRunDef(void)
{
    wsRunDef d;
    d.outdir = ".";
    d.verbose = 0;
    d.progress = 0;
    return d;
}

wsStatus wsCreateModel(const char *deckPath, wsModel **out, wsError *err)
{
    wsModel *m = wsAlloc(1, sizeof(wsModel));
    *out = m;
    wsStatus s = wsReadDeck(deckPath, &m->deck, err);
    if (s) return s;
    s = wsModel_Build(m, err);
    if (s) return s;
    wsHub_Setup(m);
    m->cgTol = 1e-3;
    return ws_ok;
}

void wsDestroyModel(wsModel *m)
{
    if (!m) return;
    wsMesh_Free(&m->mesh);
    wsFreeDeck(&m->deck);
    wsMassFactor_Free(m->massFactor);
    void *p[] = {m->mat, m->X, m->Y, m->Z, m->x, m->y, m->z, m->vx, m->vy, m->vz, m->fx, m->fy, m->fz,
                 m->fix, m->fiy, m->fiz, m->rx, m->ry, m->rz, m->mass, m->massPhys, m->active, m->fixMask,
                 m->hubNode, m->hasRot, m->qw, m->qx, m->qy, m->qz, m->wx, m->wy, m->wz, m->mx, m->my, m->mz,
                 m->mix, m->miy, m->miz, m->jrot, m->jrotPhys, m->hexElem, m->hexNode, m->hexMat, m->hexK,
                 m->hexXr, m->hexJinv, m->hexDn, m->hexAxes, m->hexR, m->hexMass, m->hexLam, m->hexScale, m->hexEnergy,
                 m->hexLen, m->shElem, m->shNode, m->shMat, m->shK, m->shXl, m->shE0, m->shThick, m->shArea,
                 m->shMass, m->shLam, m->shScale, m->shEnergy, m->shLen, m->bmElem, m->bmNode, m->bmMat,
                 m->bmK, m->bmE0, m->bmL0, m->bmArea, m->bmMass, m->bmLam, m->bmScale, m->bmEnergy, m->bc,
                 m->load, m->contact.node, m->contact.area, m->contact.k, m->contact.sg, m->contact.so,
                 m->contact.fn, m->contact.cn, m->contact.fd, m->contact.ft, m->contact.faceNode, m->contact.faceSlot, m->contact.faceSign, m->contact.faceK, m->contact.faceCn, m->contact.se, m->contact.faceNext, m->contact.faceOn, m->contact.faceGap, m->tie.node, m->tie.master, m->tie.w, m->tie.slotOf, m->tie.mass, m->hexSms, m->shSms, m->bmSms, m->smsStart, m->smsPointNode, m->smsPairStart, m->smsPairLocal, m->smsPairW, m->smsNodeStart, m->smsNodeList, m->smsGlobal, m->smsOf, m->smsMu, m->smsMass, m->smsDiag};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; ++i) wsFree(p[i]);
    wsFree(m);
}

/* Start of the measured part of the drive phase (s after the settling). */
double wsModel_ObjectiveStart(const wsModel *m)
{
    double td = m->control.driveTime, t0 = m->output.objectiveStart;
    if (t0 >= 0.0) return t0;
    /* default: the steady drive after the hub's ramp (the ramp is a start-up
     * device of the simulation, not part of the quasi-static manoeuvre) */
    return m->hub.present && m->hub.ramp < td ? m->hub.ramp : 0.0;
}

/* Objective figures over the measured part of the drive phase (from
 * OBJECTIVE_START on). The maxima are taken over means of 200 equal windows of
 * it, so that a single-step spike (a node entering the contact patch) cannot
 * set them; the RMS area uses every step; the mean hub forces every step of the
 * second half of the drive phase. */
static void accumulate(wsModel *m, int last)
{
    double settle = m->control.settleTime, drive = m->control.driveTime;
    if (wsModel_Phase(m, m->t) != 1 || drive <= 0.0) return;
    if (m->t >= settle + 0.5 * drive) {
        m->nDriveHalf++;
        m->sumTorque += m->hub.torque;
        m->sumFx += m->hub.fx;
        m->sumFy += m->hub.fy;
    }
    /* the measured window [ts, ts + td] */
    double ts = settle + wsModel_ObjectiveStart(m), td = settle + drive - ts;
    if (m->t < ts || td <= 0.0) return;
    m->nDrive++;
    m->sumArea2 += m->contact.areaInContact * m->contact.areaInContact;
    long win = (long)floor((m->t - ts) / td * 200.0);
    if (win > 199) win = 199;
    if (win != m->window && m->windowCount > 0) {
        m->maxLat = fmax(m->maxLat, fabs(m->windowLat / m->windowCount));
        m->maxTors = fmax(m->maxTors, fabs(m->windowTors / m->windowCount));
        m->windowLat = m->windowTors = 0.0;
        m->windowCount = 0;
    }
    m->window = win;
    m->windowLat += m->lateral;
    m->windowTors += m->torsional;
    m->windowCount++;
    if (last) {
        m->maxLat = fmax(m->maxLat, fabs(m->windowLat / m->windowCount));
        m->maxTors = fmax(m->maxTors, fabs(m->windowTors / m->windowCount));
    }
}

static int checkEnergy(wsModel *m, long n)
{
    double total = m->ke + m->ie + m->ce + m->fricE + m->dampE + m->contactDampE - m->work;
    if (!isfinite(total) || !isfinite(m->hubPosN[2])) {
        snprintf(m->failReason, sizeof m->failReason, "NaN or infinite value in the solution at step %ld (t = %.6g s)", n, m->t);
        return 1;
    }
    if (n == 0) m->e0 = total;
    m->energyRef = fmax(m->energyRef, fmax(fmax(m->ke, m->ie), fmax(fabs(m->work), m->dampE + m->fricE + m->contactDampE)));
    m->energyError = m->energyRef > 0.0 ? fabs(total - m->e0) / m->energyRef : 0.0;
    m->energyErrorPeak = fmax(m->energyErrorPeak, fabs(total - m->e0));
    /* runaway: the error is large even against all the energy that flowed in
     * and out through loads and supports (start-up transients of a stiff
     * model exchange much more energy than they keep) */
    double ref = fmax(fmax(m->energyRef, m->workAbs), m->energyFloor);
    if (n > 100 && ref > 1e-200 && fabs(total - m->e0) > m->control.energyTol * ref) {
        snprintf(m->failReason, sizeof m->failReason, "runaway energy: relative energy error %.3g > ENERGY_TOL %.3g at t = %.6g s",
                 m->energyError, m->control.energyTol, m->t);
        return 1;
    }
    return 0;
}

wsStatus wsModel_Run(wsModel *m, const wsRunDef *def, wsError *err)
{
    double wall0 = wsWallClock();
    double T = m->control.settleTime + m->control.driveTime;
    long N = 0;
    int failed = 0;
    if (T > 0.0) {
        double nd = ceil(T / m->dt * (1.0 - 1e-12));
        if (nd < 1.0) nd = 1.0;
        if (nd > (double)m->control.maxSteps) {
            snprintf(m->failReason, sizeof m->failReason, "step limit: the run needs %.0f steps of %.4g s > MAX_STEPS %ld",
                     nd, m->dt, m->control.maxSteps);
            failed = 1;
        } else {
            N = (long)nd;
            m->dt = T / (double)N;
        }
    }
    m->nStepsPlanned = N;
    /* energy floor of the runaway check: 1e-3 of the work of the applied loads
     * over the model size (a start-up transient stays far below it, an
     * instability does not) */
    {
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, F = m->hub.load;
        for (int i = 0; i < m->nn; ++i) {
            double p[3] = {m->X[i], m->Y[i], m->Z[i]};
            for (int k = 0; k < 3; ++k) {
                lo[k] = fmin(lo[k], p[k]);
                hi[k] = fmax(hi[k], p[k]);
            }
        }
        F += fabs(m->control.gravity) * (m->physMass + m->hub.mass);
        for (int k = 0; k < m->nload; ++k) F += fabs(m->load[k].force) * m->mesh.sets[m->load[k].set].n;
        double L = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
        m->energyFloor = 1e-3 * F * L;
    }
    wsOutputFiles o;
    wsStatus s = wsOutput_Open(&o, m, def->outdir, err);
    if (s) return s;
    wsWork *w = wsCreateWork(m);
    double hdt = m->output.historyDt > 0.0 ? m->output.historyDt : (T > 0.0 ? T / 1000.0 : 1.0);
    double sdt = m->output.strainDt > 0.0 ? m->output.strainDt : hdt;
    long nextH = 0, nextS = 0;
    int nextFrame = 0, nframes = m->output.frames;
    double lastProgress = wall0;
    for (long n = 0; n <= N && !failed; ++n) {
        m->t = (double)n * m->dt;
        m->steps = n;
        wsStatus st = wsModel_Step(m, w);
        if (st) {
            failed = 1;
            break;
        }
        if (checkEnergy(m, n)) {
            failed = 1;
            break;
        }
        accumulate(m, n == N);
        double to = wsWallClock();
        /* output times on a fixed grid, compared in step units to stay exact */
        if (n == N || m->t + 0.5 * m->dt >= (double)nextH * hdt) {
            wsOutput_History(&o, m);
            nextH = (long)floor((m->t + 0.5 * m->dt) / hdt) + 1;
        }
        if (o.strains && (n == N || m->t + 0.5 * m->dt >= (double)nextS * sdt)) {
            wsOutput_Strains(&o, m);
            nextS = (long)floor((m->t + 0.5 * m->dt) / sdt) + 1;
        }
        if (nframes > 0) {
            double tf = T > 0.0 ? T * (double)(nextFrame + 1) / nframes : 0.0;
            if (nextFrame < nframes && (n == N || m->t + 0.5 * m->dt >= tf)) {
                wsOutput_Frame(&o, m, nextFrame);
                ++nextFrame;
            }
        }
        if (n == 0) {
            m->work += m->pendingWork;
            m->dampE += m->pendingDamp;
            m->workAbs += m->pendingAbs;
        }
        m->prof.output += wsWallClock() - to;
        if (def->progress && wsWallClock() - lastProgress >= 1.0) {
            lastProgress = wsWallClock();
            fprintf(stderr, "wheelsim: t = %.4g / %.4g s, step %ld / %ld, contact area %.4g m^2\n", m->t, T, n, N,
                    m->contact.areaInContact);
        }
        m->steps = n;
        if (n < N) wsModel_Move(m);
    }
    if (failed) {
        /* history of what was reached */
        wsOutput_History(&o, m);
    }
    m->prof.total = wsWallClock() - wall0;
    wsDestroyWork(w);
    s = wsOutput_Close(&o, m, failed, wsWallClock() - wall0, err);
    if (def->verbose) {
        const wsProfile *p = &m->prof;
        double tot = p->total > 0.0 ? p->total : 1.0;
        long ne = m->nhex + m->nshell + m->nbeam;
        fprintf(stderr, "wheelsim: %ld steps of %.4g s (stable %.4g s), added mass %.4g kg, %d selectively scaled elements, %.3g mass-solve iterations per step\n",
                m->steps, m->dt, m->dtStable, m->addedMass, m->nsms, m->steps > 0 ? (double)m->cgIterations / (double)m->steps : 0.0);
        const char *names[] = {"gather", "kernel", "scatter", "contact", "accelerations", "boundary", "update", "output"};
        double v[] = {p->gather, p->kernel, p->scatter, p->contact, p->accel, p->bc, p->update, p->output};
        for (int k = 0; k < 8; ++k) fprintf(stderr, "wheelsim: profile %-14s %9.4f s %5.1f %%\n", names[k], v[k], 100.0 * v[k] / tot);
        fprintf(stderr, "wheelsim: profile total          %9.4f s, kernel %.3g us per element per step\n", p->total,
                (m->steps > 0 && ne > 0) ? 1e6 * p->kernel / ((double)(m->steps + 1) * (double)ne) : 0.0);
    }
    if (s) return s;
    if (failed) return wsError_Run(err, "%s", m->failReason);
    return ws_ok;
}
