/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/fluid_test.h - what the test_fluid_*.c files share: parameters, tanks
 * (fluid_test.c) and the list of tests (main in test_fluid_sph.c).
 *
 * Sets are built as the app would build them: lattices from fsi_lattice_fill (testutil.h;
 * spacing DP, points at (k + 1/2) DP), h = 1.3 DP, fluid mass rho dp^dim, wall mass
 * rho0 dp^dim. Expected values come from the formulas in docs/fluid_sph.md evaluated by hand in
 * these files, from O(N^2) loops, or from exact invariants (pair antisymmetry). */
#ifndef FLUID_TEST_H
#define FLUID_TEST_H
#include <stdbool.h>

#include "core/particles.h"
#include "fluid_sph/wcsph.h"

#define DP 0.01
#define HFAC 1.3
#define RHO0 1000.0
#define GRAV 9.81

/* ---- parameters and fields ------------------------------------------------------------------- */

/* Model parameters: the defaults with dp = DP, h = HFAC dp, rho0 = RHO0, c0 = @p c0. */
struct fsi_wcsph_params params(fsi_real c0);

/* A set's positions, velocities, masses; DP^dim. */
fsi_real *pos(const struct fsi_particles *ps);
fsi_real *vel(const struct fsi_particles *ps);
fsi_real *mass(const struct fsi_particles *ps);
fsi_real dpow(int dim);

/* ---- tanks ----------------------------------------------------------------------------------- */

/* A fluid block of nx x ny (x nz) lattice points on [0, n DP] and, optionally, walls of three
 * layers around it: bottom and sides up to wall_top (open top), or closed (lid) when closed. */
struct tank {
    int dim;
    int nk[3];
    fsi_real W, H; /* fluid width and depth [m] */
    struct fsi_particles *fl, *wl;
    fsi_wcsph *w;
};

/* Fills @p t (fluid gids from 0, wall gids from 1000000); no model yet (t->w NULL). */
void tank_fill(struct tank *t, int dim, int nx, int ny, int nz, bool walls, bool closed,
               fsi_real wall_top);

/* Destroys the model (checking that destroy is NULL-safe) and both sets. */
void tank_free(struct tank *t);

/* Hydrostatic initial state: rho from the exact Tait profile at depth H - y, m = rho dp^dim. */
void set_hydrostatic(struct tank *t, const struct fsi_wcsph_params *p);

/* ---- the tests, by file (run in this order by main in test_fluid_sph.c) ---------------------- */

/* test_fluid_eos.c */
void test_eos(void **state);

/* test_fluid_rates.c */
void test_pairs(void **state);
void test_kernel_factors(void **state);
void test_pair_helpers(void **state);

/* test_fluid_equilibrium.c */
void test_rest(void **state);
void test_hydrostatic(void **state);

/* test_fluid_conservation.c */
void test_conservation(void **state);

/* test_fluid_neighbours.c */
void test_nlist(void **state);
void test_verlet(void **state);
void test_resort(void **state);

/* test_fluid_model.c */
void test_stable_dt(void **state);
void test_bad_arguments(void **state);
void test_probes(void **state);

/* test_fluid_integration.c */
void test_tank_smoke(void **state);

/* test_fluid_sensor.c */
void test_sensor(void **state);

/* test_fluid_wall_av.c */
void test_wall_av(void **state);
void test_solid_av(void **state);

#endif
