/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/tlsph_test.h - what the test_tlsph_*.c files share: the bodies, the
 * checking helpers (tlsph_test.c) and the list of tests (main in test_tlsph.c).
 *
 * Bodies are built as the app builds them: a box lattice from fsi_lattice_fill (testutil.h),
 * masses rho0 dp^dim, h = 1.3 dp, then fsi_tlsph_create. Every expected value is derived by
 * hand from the formulation (solid_tlsph/tlsph.h) or from an O(N^2) loop over reference
 * pairs; the 3x3 algebra and the St Venant-Kirchhoff law used for checking are local to these
 * tests. Lattice index k_d of a particle is (X_d / dp - 1/2); the body surface lies dp/2
 * outside the outer layer. */
#ifndef TLSPH_TEST_H
#define TLSPH_TEST_H
#include <stdbool.h>
#include <stdint.h>

#include "core/particles.h"
#include "materials/material.h"
#include "solid_tlsph/tlsph.h"

#define DP 0.1
#define HFAC 1.3
#define RHO0 1000.0
#define YOUNG 1.0e7
#define NU 0.3
#define PI 3.14159265358979323846

/* ---- bodies and their fields ----------------------------------------------------------------- */

struct body {
    int dim;
    int nk[3];  /* lattice points per direction */
    fsi_idx n;  /* particles */
    fsi_real m; /* particle mass rho0 dp^dim */
    struct fsi_particles *ps;
    fsi_tlsph *t;
};

/* TLSPH parameters: @p kernel, material @p model (RHO0, YOUNG, NU, yield 1e5 Pa), dp = DP,
 * h = HFAC dp, everything else 0. */
struct fsi_tlsph_params params(int kernel, int model);

/* A particle set holding the box lattice nx x ny (x nz) with spacing DP; no model yet. */
void body_fill(struct body *b, int dim, int nx, int ny, int nz);

/* body_fill, then fsi_tlsph_create with @p p. */
void body_make(struct body *b, const struct fsi_tlsph_params *p, int dim, int nx, int ny, int nz);

/* Destroys the model (checking that destroy is NULL-safe) and the set. */
void body_free(struct body *b);

/* A field of the body by name (asserted to exist); its positions; its velocities. */
fsi_real *fld(const struct body *b, const char *name);
fsi_real *pos(const struct body *b);
fsi_real *vel(const struct body *b);

/* Lattice index of particle i along d, from its reference position. */
int lat(const struct body *b, fsi_idx i, int d);

/* Layers between particle i and the nearest surface (0 on the surface layer). */
int depth(const struct body *b, fsi_idx i);

/* x = A X + c for the particles with sel(X) (all if sel is NULL). */
void set_affine(struct body *b, const fsi_real *A, const fsi_real *c,
                bool (*sel)(const fsi_real *X));

/* Acceleration scale of a stress s: s dp^(dim-1) / m (force per particle / mass). */
fsi_real acc_scale(const struct body *b, fsi_real s);

/* The largest |a| over the particles. */
fsi_real max_acc(const struct body *b);

/* ---- checking algebra ------------------------------------------------------------------------ */

/* c = a b (3x3, row-major) */
void mul3(const double *a, const double *b, double *c);

/* 3x3 completion of an in-plane F (F33 = 1) */
void complete3(int dim, const double *F, double *F3);

/* det a (3x3) */
double det3(const double *a);

/* St Venant-Kirchhoff by hand: E = (F^T F - I)/2, S = lambda tr(E) I + 2 mu E, P = F S */
void svk_ref(const struct fsi_material *mat, const double *F, double *E, double *S, double *P);

/* Rotation by @p ang about the unit axis @p n (Rodrigues). */
void rotation3(const double *n, double ang, double *R);

/* the two kernels, cubic B-spline and Wendland C2 */
extern const int kernels[2];

/* ---- checks ---------------------------------------------------------------------------------- */

/* The internal forces m a of body @p b (no external force) sum to zero (1e-12 of sum |f|) and
 * so does their torque about the origin (1e-10 of sum |x| |f|). */
void assert_momentum_free(const struct body *b);

/* ---- a cut plane (fracture, folding) --------------------------------------------------------- */

extern fsi_real g_cut; /* x of the cut plane, between two lattice layers */

/* set_affine selectors: X beyond / before the cut plane x = g_cut */
bool far_side(const fsi_real *X);
bool near_side(const fsi_real *X);

struct pair_count {
    long pairs, crossing, broken; /* reference pairs within 2h; crossing the cut; s > crit */
    double smax;                  /* largest stretch among the unbroken pairs */
    double margin;                /* smallest |s - crit| */
};

/* O(N^2) over reference pairs within the support: the stretch of the current positions; the
 * lost bonds per particle (lost may be NULL) */
struct pair_count count_pairs(const struct body *b, double crit, fsi_idx *nb, fsi_idx *lost);

/* ---- the tests, by file (run in this order by main in test_tlsph.c) -------------------------- */

/* test_tlsph_gradient.c */
void test_affine(void **state);
void test_quadratic_gradient(void **state);
void test_rigid_rotation(void **state);

/* test_tlsph_stress.c */
void test_interior_equilibrium(void **state);
void test_inverted(void **state);
void test_plane_strain_output(void **state);
void test_prestress(void **state);

/* test_tlsph_forces.c */
void test_conservation(void **state);
void test_hourglass_viscosity(void **state);
void test_hourglass_energy_form(void **state);

/* test_tlsph_fracture.c */
void test_fracture_partial(void **state);
void test_fracture_separation(void **state);
void test_detached_particle(void **state);
int body_teardown(void **state);
void test_detached_particle_zero_strain_energy(void **state);
void test_failed_particle_no_hourglass_force(void **state);

/* test_tlsph_stress_points.c */
void test_stress_points(void **state);

/* test_tlsph_model.c */
void test_bonds_and_dt(void **state);
void test_bad_arguments(void **state);

#endif
