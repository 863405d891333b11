/* SPDX-License-Identifier: MIT
 * app/solid.h - what the solid kinds (TLSPH, classic UL; finite elements next) share at run
 * time: external force from gravity, the coupling and the loads; constrained velocities and the
 * constraints' reactions; the leapfrog's kick and drift with the work of the external forces.
 *
 * Leapfrog (kick-drift-kick, symplectic):
 *   v(n+1/2) = v(n) + dt/2 a(n);  x(n+1) = x(n) + dt v(n+1/2);  a(n+1) = f(x(n+1))/m;
 *   v(n+1) = v(n+1/2) + dt/2 a(n+1).
 * Constrained components take their prescribed velocity (0 when fixed); the force the constraint
 * exerts, R = m (a_prescribed - a_free), is kept for reaction probes and the energy balance. */
#ifndef FSI_SOLID_H
#define FSI_SOLID_H
#include "app/case.h"

/** fext = m g + the fluid's held coupling force (or MRIStep's forcing) + the loads at s->t. */
void fsi_solid_apply_loads(struct fsi_body *b, const struct fsi_stage *s);
/** Constrained velocity components to their value at time t. */
void fsi_solid_constrain(struct fsi_body *b, fsi_real t);
/** Free accelerations of constrained components replaced by the prescribed ones; R kept. */
void fsi_solid_constrain_accel(struct fsi_body *b, fsi_real t, fsi_real dt);
void fsi_solid_kick(struct fsi_body *b, fsi_real h, fsi_real t_after, bool work);
void fsi_solid_drift(struct fsi_body *b, fsi_real h);
void fsi_solid_add_work(struct fsi_body *b, fsi_real h);
/** A solid's energy probe: the column names (when @p cols) and the values (when @p val) kinetic,
 *  strain, hourglass, the external work and their balance; returns the count (5). */
int fsi_solid_energy(const struct fsi_body *b, char (*cols)[16], fsi_real *val, fsi_real kinetic,
                     fsi_real strain, fsi_real hourglass);
/** x and v, their rates v and a (SUNDIALS). */
void fsi_solid_state(const struct fsi_body *b, struct fsi_body_state *st);

#endif /* FSI_SOLID_H */
