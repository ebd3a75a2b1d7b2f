#include "shell4.h"
int wsShell4_Setup(const double X[12], double E, double nu, double t, double rho, double K[576],
                   double Xl[12], double E0[9], wsShell4Props *p)
{
    (void)X; (void)E; (void)nu; (void)t; (void)rho; (void)K; (void)Xl; (void)E0; (void)p;
    return 1;
}
double wsShell4_RotaryFactor(double area, double t) { (void)t; return area / 8.0; }
int wsShell4_Force(const double x[12], const double Rn[36], const double Xl[12],
                   const double E0[9], const double K[576], double f[12], double mo[12],
                   double *energy)
{
    (void)x; (void)Rn; (void)Xl; (void)E0; (void)K; (void)f; (void)mo; (void)energy;
    return 1;
}
