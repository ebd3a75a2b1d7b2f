/* The time loop of a run: step, check, measure, write, move; each phase timed
 * into the model's profile. */
#include <math.h>
#include <stdio.h>
#include "equilibrium.h"
#include "integrate.h"
#include "measure.h"
#include "model.h"
#include "output.h"
#include "soil.h"

wsRunDef wsDefaultRunDef(void)
{
    wsRunDef d;
    d.outdir = ".";
    d.verbose = 0;
    d.progress = 0;
    return d;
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
            wsModel_Fail(m, "step_limit", "step limit: the run needs %.0f steps of %.4g s > MAX_STEPS %ld", nd, m->dt,
                         m->control.maxSteps);
            failed = 1;
        } else {
            N = (long)nd;
            m->dt = T / (double)N;
        }
    }
    /* mass added to the rigid-body modes slows every motion the run is
     * meant to show (selective scaling adds none there) */
    double lumpedRatio = m->physMass > 0.0 ? m->addedMassLumped / m->physMass : 0.0;
    if (!failed && lumpedRatio > m->control.maxAddedMass) {
        wsModel_Fail(
            m, "added_mass",
            "added mass: DT %.4g s needs %.4g times the physical mass added conventionally > MAX_ADDED_MASS %.4g "
            "(the stable step is %.4g s)",
            m->control.dtTarget, lumpedRatio, m->control.maxAddedMass, m->dtStable);
        failed = 1;
        N = 0;
    }
    m->nStepsPlanned = N;
    wsMeasure_SetEnergyFloor(m);
    wsEquilibrium_Setup(m);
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
        double tm = wsWallClock();
        if (wsMeasure_CheckEnergy(m, n)) {
            failed = 1;
            break;
        }
        wsMeasure_Accumulate(m, n == N);
        wsSoil_Accumulate(m);
        wsEquilibrium_Record(m, n, N);
        double to = wsWallClock();
        m->prof.measure += to - tm;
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
    } else {
        /* the run reached its end: is its settled state an equilibrium? */
        failed = wsEquilibrium_Check(m);
    }
    m->prof.total = wsWallClock() - wall0;
    wsDestroyWork(w);
    s = wsOutput_Close(&o, m, failed, wsWallClock() - wall0, err);
    if (def->verbose) {
        const wsProfile *p = &m->prof;
        double tot = p->total > 0.0 ? p->total : 1.0;
        long ne = m->nhex + m->nshell + m->nbeam;
        fprintf(stderr,
                "wheelsim: %ld steps of %.4g s (stable %.4g s), added mass %.4g kg, %d selectively scaled elements, "
                "%.3g mass-solve iterations per step\n",
                m->steps, m->dt, m->dtStable, m->addedMass, m->nsms,
                m->steps > 0 ? (double)m->cgIterations / (double)m->steps : 0.0);
        fprintf(stderr, "wheelsim: profile %-14s %9.4f s (before the time loop)\n", "build", p->build);
        const char *names[] = {"gather",   "kernel", "scatter", "contact", "accelerations",
                               "boundary", "update", "measure", "output"};
        double v[] = {p->gather, p->kernel, p->scatter, p->contact, p->accel, p->bc, p->update, p->measure, p->output};
        for (int k = 0; k < 9; ++k)
            fprintf(stderr, "wheelsim: profile %-14s %9.4f s %5.1f %%\n", names[k], v[k], 100.0 * v[k] / tot);
        fprintf(stderr, "wheelsim: profile total          %9.4f s, kernel %.3g us per element per step\n", p->total,
                (m->steps > 0 && ne > 0) ? 1e6 * p->kernel / ((double)(m->steps + 1) * (double)ne) : 0.0);
    }
    if (s) return s;
    if (failed) return wsError_Run(err, "%s", m->failReason);
    return ws_ok;
}
