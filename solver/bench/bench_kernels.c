/* Element-kernel benchmark: the internal forces of a deck's model, timed by
 * the solver's own profile (gather, kernel, scatter), on a deformed state.
 *
 *   bench_kernels DECK [EVALUATIONS [REPEATS]]
 *
 * The state: every node at x = Q (X + u(X)), Q a rotation of 0.3 rad about
 * the axle (y) and u a smooth field of strains about 2e-3 (stretch, shear and
 * bending of the wheel), nodal rotations Q times a small node-dependent turn.
 * So the hexahedra's polar decomposition iterates as in a rolling wheel and the
 * shells' relative rotations are small but non-zero. Each repeat times
 * EVALUATIONS passes: the solver's internal forces (its kernel phase, from the
 * profile), and each element type's kernel alone over gathered local arrays.
 * Printed in microseconds per element-step: the minimum (the figure least
 * disturbed by other work on a shared machine) and the median over the
 * repeats; and a checksum of the forces so that two builds can be compared. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core.h"
#include "hex8.h"
#include "integrate.h"
#include "la.h"
#include "model.h"
#include "shell4.h"

static int cmpDouble(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void deform(wsModel *m)
{
    const double angle = 0.3, c = cos(angle), s = sin(angle);
    for (int i = 0; i < m->nn; ++i) {
        double X = m->X[i], Y = m->Y[i], Z = m->Z[i];
        double u[3] = {2e-3 * X + 1e-3 * Z + 4e-3 * Z * Z, -1e-3 * Y + 5e-4 * X, 1.5e-3 * Z - 1e-3 * X + 3e-3 * X * Y};
        double p[3] = {X + u[0], Y + u[1], Z + u[2]};
        m->x[i] = c * p[0] + s * p[2];
        m->y[i] = p[1];
        m->z[i] = -s * p[0] + c * p[2];
        /* nodal rotation: about y by angle + 1e-3 X, then about x by 1e-3 Z */
        double a = 0.5 * (angle + 1e-3 * X), b = 0.5 * 1e-3 * Z;
        double qy[4] = {cos(a), 0.0, sin(a), 0.0}, qx[4] = {cos(b), sin(b), 0.0, 0.0};
        m->qw[i] = qy[0] * qx[0] - qy[2] * qx[2];
        m->qx[i] = qy[0] * qx[1] + qy[1] * qx[0] + qy[2] * qx[3] - qy[3] * qx[2];
        m->qy[i] = qy[0] * qx[2] - qy[1] * qx[3] + qy[2] * qx[0] + qy[3] * qx[1];
        m->qz[i] = qy[0] * qx[3] + qy[1] * qx[2] - qy[2] * qx[1] + qy[3] * qx[0];
    }
}

/* The core's clock now (GHz) from a chain of dependent integer multiplies,
 * 3 cycles each; 0 where it cannot be measured. The clock of a shared machine
 * changes with the load on the other cores: cycles per element-step (time
 * times this clock, measured beside each repeat) take that change out, though
 * not the time the core spends on other processes. */
static double clockGHz(void)
{
#if defined(__GNUC__) && defined(__x86_64__)
    const long n = 1000000;
    unsigned long a = 3;
    double t0 = wsWallClock();
    for (long i = 0; i < n; ++i) __asm__ volatile("imul %0, %0\n\timul %0, %0\n\timul %0, %0\n\timul %0, %0" : "+r"(a));
    return 12.0 * n / (wsWallClock() - t0) * 1e-9;
#else
    return 0.0;
#endif
}

static void report(const char *what, double *us, const double *ghz, int repeats)
{
    double *cycles = malloc((size_t)repeats * sizeof(double));
    for (int r = 0; r < repeats; ++r) cycles[r] = us[r] * 1e3 * ghz[r];
    qsort(us, (size_t)repeats, sizeof(double), cmpDouble);
    qsort(cycles, (size_t)repeats, sizeof(double), cmpDouble);
    printf("%-26s us per element-step: min %.4f median %.4f max %.4f; cycles: min %.0f median %.0f\n", what, us[0],
           us[repeats / 2], us[repeats - 1], cycles[0], cycles[repeats / 2]);
    free(cycles);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_kernels DECK [EVALUATIONS [REPEATS]]\n");
        return 1;
    }
    int evals = argc > 2 ? atoi(argv[2]) : 200, repeats = argc > 3 ? atoi(argv[3]) : 15;
    if (evals < 1 || repeats < 1) {
        fprintf(stderr, "bench_kernels: EVALUATIONS and REPEATS must be positive\n");
        return 1;
    }
    wsError err;
    memset(&err, 0, sizeof err);
    wsModel *m = NULL;
    if (wsCreateModel(argv[1], &m, &err) != ws_ok) {
        fprintf(stderr, "bench_kernels: %s:%d: %s\n", err.file, err.line, err.msg);
        wsDestroyModel(m);
        return 2;
    }
    wsWork *w = wsCreateWork(m);
    deform(m);
    long ne = (long)m->nhex + m->nshell + m->nbeam;
    double *us = malloc(4 * (size_t)repeats * sizeof(double)), *usHex = us + repeats, *usShell = us + 2 * repeats;
    double *ghz = us + 3 * repeats;
    if (wsModel_InternalForces(m, w) != ws_ok) { /* warm-up; also checks the state */
        fprintf(stderr, "bench_kernels: %s\n", m->failReason);
        return 3;
    }
    /* the kernels' inputs gathered as the solver gathers them */
    double *hexX = malloc((size_t)m->nhex * 24 * sizeof(double)), *hexF = malloc((size_t)m->nhex * 24 * sizeof(double));
    double *shX = malloc((size_t)m->nshell * 12 * sizeof(double)), *nodeR = malloc((size_t)m->nn * 9 * sizeof(double));
    double *shF = malloc((size_t)m->nshell * 12 * sizeof(double)),
           *shM = malloc((size_t)m->nshell * 12 * sizeof(double));
    for (int h = 0; h < m->nhex; ++h)
        for (int a = 0; a < 8; ++a) {
            int i = m->hexNode[8 * h + a];
            hexX[24 * h + 3 * a] = m->x[i];
            hexX[24 * h + 3 * a + 1] = m->y[i];
            hexX[24 * h + 3 * a + 2] = m->z[i];
        }
    for (int k = 0; k < m->nshell; ++k)
        for (int a = 0; a < 4; ++a) {
            int i = m->shNode[4 * k + a];
            double q[4] = {m->qw[i], m->qx[i], m->qy[i], m->qz[i]};
            shX[12 * k + 3 * a] = m->x[i];
            shX[12 * k + 3 * a + 1] = m->y[i];
            shX[12 * k + 3 * a + 2] = m->z[i];
            wsQuatToMatrix(q, nodeR + 9 * i);
        }
    double eHex = 0.0, eShell = 0.0;
    for (int r = 0; r < repeats; ++r) {
        double g0 = clockGHz();
        double k0 = m->prof.kernel;
        for (int e = 0; e < evals; ++e) wsModel_InternalForces(m, w);
        us[r] = 1e6 * (m->prof.kernel - k0) / ((double)evals * ne);
        double t0 = wsWallClock();
        for (int e = 0; e < evals; ++e) {
            eHex = 0.0;
            for (int h = 0; h < m->nhex; ++h) {
                double en;
                wsHex8_Force(hexX + 24 * h, m->hexXr + 24 * h, m->hexJinv + 9 * h, m->hexDn + 24 * h, m->hexK + 576 * h,
                             hexF + 24 * h, m->hexR + 9 * h, &en);
                eHex += en;
            }
        }
        double t1 = wsWallClock();
        for (int e = 0; e < evals; ++e) {
            eShell = 0.0;
            for (int k = 0; k < m->nshell; ++k) {
                double en;
                const int *n = m->shNode + 4 * k;
                const double *const rn[4] = {nodeR + 9 * n[0], nodeR + 9 * n[1], nodeR + 9 * n[2], nodeR + 9 * n[3]};
                wsShell4_Force(shX + 12 * k, rn, m->shXl + 12 * k, m->shE0 + 9 * k, m->shK + WS_SHELL4_PACKED * k,
                               shF + 12 * k, shM + 12 * k, &en);
                eShell += en;
            }
        }
        double t2 = wsWallClock();
        usHex[r] = m->nhex ? 1e6 * (t1 - t0) / ((double)evals * m->nhex) : 0.0;
        usShell[r] = m->nshell ? 1e6 * (t2 - t1) / ((double)evals * m->nshell) : 0.0;
        ghz[r] = 0.5 * (g0 + clockGHz());
    }
    double sum = 0.0;
    for (int i = 0; i < m->nn; ++i)
        sum +=
            fabs(m->fix[i]) + fabs(m->fiy[i]) + fabs(m->fiz[i]) + fabs(m->mix[i]) + fabs(m->miy[i]) + fabs(m->miz[i]);
    printf("%s: %d hexahedra, %d shells, %d beams; %d repeats of %d evaluations\n", wsVersionString(), m->nhex,
           m->nshell, m->nbeam, repeats, evals);
    report("solver kernel phase, all", us, ghz, repeats);
    report("hexahedron kernel alone", usHex, ghz, repeats);
    report("shell kernel alone", usShell, ghz, repeats);
    printf("internal energy %.17g J (hexahedra %.17g, shells %.17g), force checksum %.17g\n", m->ie, eHex, eShell, sum);
    free(hexX);
    free(hexF);
    free(shX);
    free(nodeR);
    free(shF);
    free(shM);
    free(us);
    wsDestroyWork(w);
    wsDestroyModel(m);
    return 0;
}
