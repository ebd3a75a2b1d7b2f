/* Measured quantities of a run (measure.h): the objectives over the drive
 * phase and the energy balance. */
#include "measure.h"
#include <math.h>
#include <stdio.h>
#include "integrate.h"
#include "soil.h"

/* steps whose energy errors are judged together at the last of them */
#define WS_ENERGY_STARTUP 100

/* Start of the measured part of the drive phase (s after the settling). */
double wsMeasure_ObjectiveStart(const wsModel *m)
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
void wsMeasure_Accumulate(wsModel *m, int last)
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
    double ts = settle + wsMeasure_ObjectiveStart(m), td = settle + drive - ts;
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

/* energy floor of the runaway check: 1e-3 of the work of the applied loads
 * over the model size (a start-up transient stays far below it, an
 * instability does not) */
void wsMeasure_SetEnergyFloor(wsModel *m)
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
    double L =
        sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    m->energyFloor = 1e-3 * F * L;
}

int wsMeasure_CheckEnergy(wsModel *m, long n)
{
    double soilE = m->soil ? m->soil->work : 0.0; /* given to the soil (soil.h) */
    double total = m->ke + m->ie + m->ce + m->fricE + m->dampE + m->contactDampE + soilE - m->work;
    if (!isfinite(total) || !isfinite(m->hubPosN[2])) {
        wsModel_Fail(m, "nan", "NaN or infinite value in the solution at step %ld (t = %.6g s)", n, m->t);
        return 1;
    }
    if (n == 0) m->e0 = total;
    m->energyRef = fmax(m->energyRef,
                        fmax(fmax(m->ke, m->ie), fmax(fabs(m->work), m->dampE + m->fricE + m->contactDampE + soilE)));
    m->energyError = m->energyRef > 0.0 ? fabs(total - m->e0) / m->energyRef : 0.0;
    m->energyErrorPeak = fmax(m->energyErrorPeak, fabs(total - m->e0));
    /* runaway: the error is large even against all the energy that flowed in
     * and out through loads and supports (start-up transients of a stiff
     * model exchange much more energy than they keep). Every step counts from
     * the first: over the first WS_ENERGY_STARTUP steps the energies are too
     * small to judge a step by its own scale (a prescribed ramp's first step
     * misses a fifth of its energy), so their largest error is judged against
     * the scale reached at the end of them, or at the end of a shorter run
     * (one of a single step is judged at once); every later step on its own. */
    double ref = fmax(fmax(m->energyRef, m->workAbs), m->energyFloor);
    long judgeAt = m->nStepsPlanned < WS_ENERGY_STARTUP ? m->nStepsPlanned : WS_ENERGY_STARTUP;
    if (n < judgeAt) return 0;
    double judged = n == judgeAt ? m->energyErrorPeak : fabs(total - m->e0);
    if (ref > 1e-200 && judged > m->control.energyTol * ref) {
        wsModel_Fail(m, "energy", "runaway energy: relative energy error %.3g > ENERGY_TOL %.3g at t = %.6g s",
                     judged / ref, m->control.energyTol, m->t);
        return 1;
    }
    return 0;
}
