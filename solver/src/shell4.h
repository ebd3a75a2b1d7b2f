/* 4-node shell: corotational flat quad, membrane (incompatible modes) +
 * MITC4 plate + drilling stiffness; 6 DOFs per node. */
#ifndef WS_SHELL4_H
#define WS_SHELL4_H

typedef struct wsShell4Props {
    double area, mass, lambda, length;
} wsShell4Props;

/* Reference set-up. X: 4 nodes (x y z). Out: K (24x24, local DOFs u1 u2 u3
 * th1 th2 th3 per node), Xl (reference local coordinates relative to the
 * centroid, 3 per node), E0 (reference frame, rows e1 e2 e3). Returns 0 or 1
 * (degenerate). */
int wsShell4_Setup(const double X[12], double E, double nu, double t, double rho, double K[576], double Xl[12],
                   double E0[9], wsShell4Props *p);
/* The local stiffness has three exact blocks (the rest is zero): membrane
 * (u1 u2 of the 4 nodes, 8 x 8), plate (u3 th1 th2, 12 x 12) and drilling (th3,
 * diagonal). Packed as WS_SHELL4_PACKED floats, column-major per block, so the
 * force kernel reads 212 numbers instead of 576 and adds the same terms in the
 * same order as the full product (the zeros add nothing). */
#define WS_SHELL4_PACKED (64 + 144 + 4)
void wsShell4_Pack(const double K[576], float packed[WS_SHELL4_PACKED]);
/* Rotary inertia per unit nodal mass (m^2). */
double wsShell4_RotaryFactor(double area, double t);
/* Internal force and moment (what the element exerts on its nodes).
 * x: current coordinates; Rn: each node's rotation matrix (9, row-major),
 * read where the step keeps them once per node. Out f (12), mo (12). */
int wsShell4_Force(const double x[12], const double *const Rn[4], const double Xl[12], const double E0[9],
                   const float K[WS_SHELL4_PACKED], double f[12], double mo[12], double *energy);

#endif
