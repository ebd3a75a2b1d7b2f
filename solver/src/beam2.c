#include "beam2.h"
int wsBeam2_Setup(const double X[6], double E, double G, double rho, const wsBeam2Section *s,
                  double K[144], double E0[9], wsBeam2Props *p)
{
    (void)X; (void)E; (void)G; (void)rho; (void)s; (void)K; (void)E0; (void)p;
    return 1;
}
double wsBeam2_RotaryFactor(double length, double area) { (void)area; return length * length / 12.0; }
int wsBeam2_Force(const double x[6], const double Rn[18], const double E0[9], double L0,
                  const double K[144], double f[6], double mo[6], double *energy)
{
    (void)x; (void)Rn; (void)E0; (void)L0; (void)K; (void)f; (void)mo; (void)energy;
    return 1;
}
