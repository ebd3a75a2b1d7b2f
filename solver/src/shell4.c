#include "shell4.h"
#include <math.h>
#include "core.h"
#include <string.h>
#include "la.h"

static const double RS[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

/* Element frame (rows e1 e2 e3) of a quad: e3 normal to the mean plane,
 * e1 along the mean 1-2 direction. Returns 0 when degenerate. */
WS_KERNEL_HELPER int frame(const double x[12], double E[9], double xc[3])
{
    double g1[3], g2[3], e3[3];
    for (int k = 0; k < 3; ++k) {
        g1[k] = 0.5 * (x[3 + k] + x[6 + k] - x[k] - x[9 + k]);
        g2[k] = 0.5 * (x[6 + k] + x[9 + k] - x[k] - x[3 + k]);
        xc[k] = 0.25 * (x[k] + x[3 + k] + x[6 + k] + x[9 + k]);
    }
    wsCross3(g1, g2, e3);
    if (!wsNormalize3(e3)) return 0;
    double d = wsDot3(g1, e3);
    for (int k = 0; k < 3; ++k) g1[k] -= d * e3[k];
    if (!wsNormalize3(g1)) return 0;
    double e2[3];
    wsCross3(e3, g1, e2);
    for (int k = 0; k < 3; ++k) {
        E[k] = g1[k];
        E[3 + k] = e2[k];
        E[6 + k] = e3[k];
    }
    return 1;
}

/* bilinear shape functions and natural derivatives at (r, s) */
static void shape(double r, double s, double N[4], double dr[4], double ds[4])
{
    for (int a = 0; a < 4; ++a) {
        N[a] = 0.25 * (1 + RS[a][0] * r) * (1 + RS[a][1] * s);
        dr[a] = 0.25 * RS[a][0] * (1 + RS[a][1] * s);
        ds[a] = 0.25 * RS[a][1] * (1 + RS[a][0] * r);
    }
}

/* 2x2 Jacobian J = [[x_r, y_r], [x_s, y_s]] of local coordinates xl (3 per node) */
static double jac2(const double xl[12], const double dr[4], const double ds[4], double J[4], double Ji[4])
{
    J[0] = J[1] = J[2] = J[3] = 0.0;
    for (int a = 0; a < 4; ++a) {
        J[0] += dr[a] * xl[3 * a];
        J[1] += dr[a] * xl[3 * a + 1];
        J[2] += ds[a] * xl[3 * a];
        J[3] += ds[a] * xl[3 * a + 1];
    }
    double d = J[0] * J[3] - J[1] * J[2];
    if (d != 0.0) {
        Ji[0] = J[3] / d;
        Ji[1] = -J[1] / d;
        Ji[2] = -J[2] / d;
        Ji[3] = J[0] / d;
    }
    return d;
}

static void addBtDB(double *K, int n, const double *B, int rows, const double *D, double w, const int *map, int ncol)
{
    /* K[map[i], map[j]] += w B^T D B, with B rows x ncol */
    double DB[3 * 16];
    for (int i = 0; i < rows; ++i)
        for (int c = 0; c < ncol; ++c) {
            double s = 0.0;
            for (int k = 0; k < rows; ++k) s += D[i * rows + k] * B[k * ncol + c];
            DB[i * ncol + c] = s;
        }
    for (int r = 0; r < ncol; ++r)
        for (int c = 0; c < ncol; ++c) {
            double s = 0.0;
            for (int k = 0; k < rows; ++k) s += B[k * ncol + r] * DB[k * ncol + c];
            K[map[r] * n + map[c]] += w * s;
        }
}

int wsShell4_Setup(const double X[12], double E, double nu, double t, double rho, double K[576], double Xl[12],
                   double E0[9], wsShell4Props *p)
{
    double xc[3];
    if (!frame(X, E0, xc)) return 1;
    for (int a = 0; a < 4; ++a) {
        double d[3] = {X[3 * a] - xc[0], X[3 * a + 1] - xc[1], X[3 * a + 2] - xc[2]};
        wsMatVec3(E0, d, Xl + 3 * a);
    }
    memset(K, 0, 576 * sizeof(double));
    double cm = E * t / (1 - nu * nu), cb = E * t * t * t / (12 * (1 - nu * nu)),
           cs = 5.0 / 6.0 * E / (2 * (1 + nu)) * t;
    double Dm[9] = {cm, cm * nu, 0, cm * nu, cm, 0, 0, 0, cm * (1 - nu) / 2};
    double Db[9] = {cb, cb * nu, 0, cb * nu, cb, 0, 0, 0, cb * (1 - nu) / 2};
    double Ds[4] = {cs, 0, 0, cs};
    int mapM[8], mapP[12];
    for (int a = 0; a < 4; ++a) {
        mapM[2 * a] = 6 * a;
        mapM[2 * a + 1] = 6 * a + 1;
        mapP[3 * a] = 6 * a + 2;     /* w */
        mapP[3 * a + 1] = 6 * a + 3; /* theta x */
        mapP[3 * a + 2] = 6 * a + 4; /* theta y */
    }
    /* membrane: plane stress with Wilson-Taylor incompatible modes (1 - r^2,
     * 1 - s^2 for u and v), gradients with the centre Jacobian, condensed */
    double N[4], dr[4], ds[4], J[4], Ji[4], J0[4], J0i[4];
    shape(0, 0, N, dr, ds);
    double det0 = jac2(Xl, dr, ds, J0, J0i);
    if (!(det0 > 0.0)) return 1;
    double kuu[64] = {0}, kua[32] = {0}, kaa[16] = {0}, kaai[16];
    double g = 1.0 / sqrt(3.0), area = 0.0;
    for (int gp = 0; gp < 4; ++gp) {
        double r = RS[gp][0] * g, s = RS[gp][1] * g;
        shape(r, s, N, dr, ds);
        double det = jac2(Xl, dr, ds, J, Ji);
        if (!(det > 0.0)) return 1;
        area += det;
        double B[24] = {0}, G[12] = {0};
        for (int a = 0; a < 4; ++a) {
            double nx = Ji[0] * dr[a] + Ji[1] * ds[a], ny = Ji[2] * dr[a] + Ji[3] * ds[a];
            B[0 * 8 + 2 * a] = nx;
            B[1 * 8 + 2 * a + 1] = ny;
            B[2 * 8 + 2 * a] = ny;
            B[2 * 8 + 2 * a + 1] = nx;
        }
        double dp[2][2] = {{-2 * r, 0}, {0, -2 * s}};
        for (int k = 0; k < 2; ++k) {
            double f = det0 / det;
            double px = (J0i[0] * dp[k][0] + J0i[1] * dp[k][1]) * f, py = (J0i[2] * dp[k][0] + J0i[3] * dp[k][1]) * f;
            G[0 * 4 + 2 * k] = px;
            G[1 * 4 + 2 * k + 1] = py;
            G[2 * 4 + 2 * k] = py;
            G[2 * 4 + 2 * k + 1] = px;
        }
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j) {
                double sum = 0.0;
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) sum += B[k * 8 + i] * Dm[3 * k + l] * B[l * 8 + j];
                kuu[8 * i + j] += sum * det;
            }
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 4; ++j) {
                double sum = 0.0;
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) sum += B[k * 8 + i] * Dm[3 * k + l] * G[l * 4 + j];
                kua[4 * i + j] += sum * det;
            }
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                double sum = 0.0;
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) sum += G[k * 4 + i] * Dm[3 * k + l] * G[l * 4 + j];
                kaa[4 * i + j] += sum * det;
            }
    }
    if (!wsCholeskyInverse(kaa, 4, kaai)) return 1;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
            double sum = 0.0;
            for (int k = 0; k < 4; ++k)
                for (int l = 0; l < 4; ++l) sum += kua[4 * i + k] * kaai[4 * k + l] * kua[4 * j + l];
            K[mapM[i] * 24 + mapM[j]] += kuu[8 * i + j] - sum;
        }
    /* plate, MITC4 (Bathe-Dvorkin): bending from the rotation gradients;
     * transverse shear from covariant strains tied at the edge midpoints:
     * gamma_r = w_r + x_r th_y - y_r th_x (tied at (0,-1), (0,1)),
     * gamma_s = w_s + x_s th_y - y_s th_x (tied at (-1,0), (1,0)). */
    double tieR[2][12], tieS[2][12];
    const double tp[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
    for (int k = 0; k < 4; ++k) {
        shape(tp[k][0], tp[k][1], N, dr, ds);
        jac2(Xl, dr, ds, J, Ji);
        double *row = k < 2 ? tieR[k] : tieS[k - 2];
        const double *d = k < 2 ? dr : ds;
        double xr = k < 2 ? J[0] : J[2], yr = k < 2 ? J[1] : J[3];
        for (int a = 0; a < 4; ++a) {
            row[3 * a] = d[a];
            row[3 * a + 1] = -yr * N[a];
            row[3 * a + 2] = xr * N[a];
        }
    }
    for (int gp = 0; gp < 4; ++gp) {
        double r = RS[gp][0] * g, s = RS[gp][1] * g;
        shape(r, s, N, dr, ds);
        double det = jac2(Xl, dr, ds, J, Ji);
        double Bb[36] = {0}, Bs[24];
        for (int a = 0; a < 4; ++a) {
            double nx = Ji[0] * dr[a] + Ji[1] * ds[a], ny = Ji[2] * dr[a] + Ji[3] * ds[a];
            /* kxx = d th_y/dx, kyy = -d th_x/dy, kxy = d th_y/dy - d th_x/dx */
            Bb[0 * 12 + 3 * a + 2] = nx;
            Bb[1 * 12 + 3 * a + 1] = -ny;
            Bb[2 * 12 + 3 * a + 2] = ny;
            Bb[2 * 12 + 3 * a + 1] = -nx;
        }
        double gr[12], gs[12];
        for (int c = 0; c < 12; ++c) {
            gr[c] = 0.5 * (1 - s) * tieR[0][c] + 0.5 * (1 + s) * tieR[1][c];
            gs[c] = 0.5 * (1 - r) * tieS[0][c] + 0.5 * (1 + r) * tieS[1][c];
        }
        /* [gxz, gyz] = J^-1 [gr, gs] */
        for (int c = 0; c < 12; ++c) {
            Bs[c] = Ji[0] * gr[c] + Ji[1] * gs[c];
            Bs[12 + c] = Ji[2] * gr[c] + Ji[3] * gs[c];
        }
        addBtDB(K, 24, Bb, 3, Db, det, mapP, 12);
        addBtDB(K, 24, Bs, 2, Ds, det, mapP, 12);
    }
    /* drilling: a soft spring on each in-plane rotation relative to the frame */
    double kd = 1e-3 * E / (2 * (1 + nu)) * t * area;
    for (int a = 0; a < 4; ++a) K[(6 * a + 5) * 24 + 6 * a + 5] += kd;
    for (int r = 0; r < 24; ++r)
        for (int c = r + 1; c < 24; ++c) {
            double v = 0.5 * (K[r * 24 + c] + K[c * 24 + r]);
            K[r * 24 + c] = K[c * 24 + r] = v;
        }
    p->area = area;
    p->mass = rho * t * area;
    double L = 0.0;
    for (int a = 0; a < 4; ++a) {
        int b = (a + 1) % 4;
        double d[3] = {X[3 * b] - X[3 * a], X[3 * b + 1] - X[3 * a + 1], X[3 * b + 2] - X[3 * a + 2]};
        L += 0.25 * wsNorm3(d);
    }
    p->length = L;
    double dm[24];
    double mn = p->mass / 4.0, jn = mn * wsShell4_RotaryFactor(area, t);
    for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 6; ++k) dm[6 * a + k] = k < 3 ? mn : jn;
    p->lambda = wsMaxEigenvalue(K, dm, 24);
    return 0;
}

double wsShell4_RotaryFactor(double area, double t)
{
    /* rotary inertia scaled up to about (element size)^2 / 4 per unit mass so
     * that bending and transverse shear do not set the step (quasi-static) */
    return fmax(0.25 * area, t * t / 12.0);
}

/* Local DOF numbers of the membrane (2 per node) and plate (3 per node) blocks. */
static const int MEMBRANE[8] = {0, 1, 6, 7, 12, 13, 18, 19};
static const int PLATE[12] = {2, 3, 4, 8, 9, 10, 14, 15, 16, 20, 21, 22};

void wsShell4_Pack(const double K[576], float packed[WS_SHELL4_PACKED])
{
    int q = 0;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) packed[q++] = (float)K[MEMBRANE[i] * 24 + MEMBRANE[j]];
    for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i) packed[q++] = (float)K[PLATE[i] * 24 + PLATE[j]];
    for (int a = 0; a < 4; ++a) packed[q++] = (float)K[(6 * a + 5) * 24 + 6 * a + 5];
}

WS_KERNEL int wsShell4_Force(const double x[12], const double *const Rn[4], const double Xl[12], const double E0[9],
                             const float K[WS_SHELL4_PACKED], double f[12], double mo[12], double *energy)
{
    /* corotational: frame E from the current nodes, local displacement
     * u = E (x - x_c) - Xl, local rotation th = log(E R_a E0^T).
     * The four nodes are independent until the stiffness product: each array
     * below holds one quantity of the four nodes ([..][a]), so that every
     * statement is one vector operation over the nodes. Each node's numbers
     * are the same operations in the same order as node by node. */
    double Ec[9], xc[3];
    if (!frame(x, Ec, xc)) return 1;
    double r[3][4], u[3][4], rn[9][4], t1[9][4], t2[9][4], th[3][4];
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a) r[k][a] = x[3 * a + k] - xc[k];
    for (int k = 0; k < 9; ++k)
        for (int a = 0; a < 4; ++a) rn[k][a] = Rn[a][k];
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a)
            u[k][a] = (Ec[3 * k] * r[0][a] + Ec[3 * k + 1] * r[1][a] + Ec[3 * k + 2] * r[2][a]) - Xl[3 * a + k];
    /* t1 = Ec R_a, t2 = t1 E0^T */
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int a = 0; a < 4; ++a)
                t1[3 * i + j][a] = Ec[3 * i] * rn[j][a] + Ec[3 * i + 1] * rn[3 + j][a] + Ec[3 * i + 2] * rn[6 + j][a];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int a = 0; a < 4; ++a)
                t2[3 * i + j][a] =
                    t1[3 * i][a] * E0[3 * j] + t1[3 * i + 1][a] * E0[3 * j + 1] + t1[3 * i + 2][a] * E0[3 * j + 2];
    /* rotation vectors: the small-angle branch of wsVectorFromRotation for all
     * four, then that function itself for a node outside it */
    int small[4];
    for (int a = 0; a < 4; ++a) {
        double v0 = 0.5 * (t2[7][a] - t2[5][a]), v1 = 0.5 * (t2[2][a] - t2[6][a]), v2 = 0.5 * (t2[3][a] - t2[1][a]);
        double tr = t2[0][a] + t2[4][a] + t2[8][a], s2 = v0 * v0 + v1 * v1 + v2 * v2;
        double fs = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * 5.0 / 112.0));
        small[a] = (tr > 2.9) & (s2 < 0.01); /* no branch: the loop vectorises */
        th[0][a] = fs * v0;
        th[1][a] = fs * v1;
        th[2][a] = fs * v2;
    }
    for (int a = 0; a < 4; ++a)
        if (!small[a]) {
            double m[9], t[3];
            for (int k = 0; k < 9; ++k) m[k] = t2[k][a];
            wsVectorFromRotation(m, t);
            for (int k = 0; k < 3; ++k) th[k][a] = t[k];
        }
    /* f_local = K d block by block, column by column (K symmetric), in
     * block-local order so that each column update vectorises */
    double dm[8], dp[12], fm[8] = {0}, fp[12] = {0}, fd[4];
    for (int a = 0; a < 4; ++a) {
        dm[2 * a] = u[0][a];
        dm[2 * a + 1] = u[1][a];
        dp[3 * a] = u[2][a];
        dp[3 * a + 1] = th[0][a];
        dp[3 * a + 2] = th[1][a];
    }
    const float *km = K, *kp = K + 64, *kd = K + 64 + 144;
    for (int c = 0; c < 8; ++c) {
        const float *kc = km + 8 * c;
        double dc = dm[c];
        for (int i = 0; i < 8; ++i) fm[i] += (double)kc[i] * dc;
    }
    for (int c = 0; c < 12; ++c) {
        const float *kc = kp + 12 * c;
        double dc = dp[c];
        /* in blocks of 4 rows: as one loop of 12 the compiler leaves it scalar */
        for (int b = 0; b < 12; b += 4)
            for (int i = b; i < b + 4; ++i) fp[i] += (double)kc[i] * dc;
    }
    for (int a = 0; a < 4; ++a) fd[a] = (double)kd[a] * th[2][a];
    /* strain energy d.K.d/2, summed in local DOF order (u1 u2 u3 th1 th2 th3 per node) */
    double e = 0.0;
    for (int a = 0; a < 4; ++a) {
        e += fm[2 * a] * dm[2 * a];
        e += fm[2 * a + 1] * dm[2 * a + 1];
        e += fp[3 * a] * dp[3 * a];
        e += fp[3 * a + 1] * dp[3 * a + 1];
        e += fp[3 * a + 2] * dp[3 * a + 2];
        e += fd[a] * th[2][a];
    }
    *energy = 0.5 * e;
    /* back to the current frame, f = -Ec^T f_local per node */
    double fl[6][4], g[6][4];
    for (int a = 0; a < 4; ++a) {
        fl[0][a] = fm[2 * a];
        fl[1][a] = fm[2 * a + 1];
        fl[2][a] = fp[3 * a];
        fl[3][a] = fp[3 * a + 1];
        fl[4][a] = fp[3 * a + 2];
        fl[5][a] = fd[a];
    }
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a) {
            g[k][a] = -(Ec[k] * fl[0][a] + Ec[3 + k] * fl[1][a] + Ec[6 + k] * fl[2][a]);
            g[3 + k][a] = -(Ec[k] * fl[3][a] + Ec[3 + k] * fl[4][a] + Ec[6 + k] * fl[5][a]);
        }
    for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 3; ++k) {
            f[3 * a + k] = g[k][a];
            mo[3 * a + k] = g[3 + k][a];
        }
    return 0;
}
