/* SPDX-License-Identifier: MIT
 * tests/unit/testutil.h - helpers shared by the cmocka unit tests (library fsi_testutil, linked
 * into every program that fsi_add_unit_test builds; include this after <cmocka.h>).
 *
 *   close-to assertions  assert_close(got, want, tol)         |got - want| <= tol
 *                        assert_close_rel(got, want, rel)     |got - want| <= rel |want|
 *                        assert_close_n(got, want, n, tol)    the same for n values of arrays
 *                        A failure names the caller's file:line, the expression, both values,
 *                        the difference and the tolerance. NaN never passes.
 *   random numbers       tu_urand() / tu_srand1(): uniform in [0, 1) / [-1, 1), xorshift64 on
 *                        the program's one stream, seeded TU_SEED at start (tu_rng_seed to
 *                        restart it). The stream runs through the tests in their order in
 *                        main(), so a test's numbers depend on what ran before it: a new test
 *                        that wants fixed numbers of its own keeps a local state and calls
 *                        tu_urand_r(&state) or tu_lcg_srand1(&state).
 *   lattices, sets       tu_box_lattice: the box lattice that fsi_lattice_fill makes (the app's
 *                        way); tu_particle_set: a particle set on given positions;
 *                        tu_lattice_set: both.
 *   fields               tu_field (asserts the field exists), tu_norm.
 *   running              tu_test_filter(argc, argv) in main: an argument runs only the tests
 *                        whose names match it ('*', '?'), e.g. test_tlsph 'test_fracture*'.
 *
 * Bit-for-bit promises (the tests that moved here keep their numbers): tu_srand1() is
 * 2 tu_urand() - 1, tu_box_lattice(dim, dp, nk) is fsi_lattice_fill of the box [0, nk dp] with
 * the default origin (points at (k + 1/2) dp, x fastest). */
#ifndef FSI_TESTUTIL_H
#define FSI_TESTUTIL_H
#include <stdint.h>

#include "core/particles.h"
#include "core/types.h"

/* ---- close-to assertions --------------------------------------------------------------------- */

void tu_check_close(double got, double want, double tol, const char *expr, const char *file,
                    int line);
void tu_check_close_rel(double got, double want, double rel, const char *expr, const char *file,
                        int line);
void tu_check_close_n(const double *got, const double *want, int n, double tol, const char *expr,
                      const char *file, int line);

#define assert_close(got, want, tol) tu_check_close((got), (want), (tol), #got, __FILE__, __LINE__)
#define assert_close_rel(got, want, rel)                                                           \
    tu_check_close_rel((got), (want), (rel), #got, __FILE__, __LINE__)
#define assert_close_n(got, want, n, tol)                                                          \
    tu_check_close_n((got), (want), (n), (tol), #got, __FILE__, __LINE__)

/* ---- seeded random numbers ------------------------------------------------------------------- */

#define TU_SEED 88172645463325252ull

/** The program's stream (starts at TU_SEED). */
extern uint64_t tu_rng_state;
void tu_rng_seed(uint64_t seed);
/** xorshift64 (13, 7, 17) on @p state: uniform in [0, 1), 53 bits. */
double tu_urand_r(uint64_t *state);
/** tu_urand_r on the program's stream: uniform in [0, 1) and [-1, 1). */
double tu_urand(void);
double tu_srand1(void);
/** A 64-bit LCG (Knuth's MMIX constants) on @p state: uniform in [-1, 1). */
double tu_lcg_srand1(uint64_t *state);

/* ---- lattices and particle sets -------------------------------------------------------------- */

/** Leave the gids at 0 (tu_particle_set). */
#define TU_NO_GID ((fsi_gid)-1)

/** The box lattice of nk[0] x nk[1] (x nk[2]) points at spacing @p dp filling [0, nk dp]^dim:
 *  fsi_lattice_fill's points (k + 1/2) dp, x fastest; asserts the count. Returns the positions
 *  (dim per point, fsi_free them), *n the count. */
fsi_real *tu_box_lattice(int dim, fsi_real dp, const int *nk, fsi_idx *n);
/** A set of @p n owned particles at @p x (interleaved; NULL: all at 0), mass @p m each, gids
 *  gid0 + i (TU_NO_GID: all 0, as fsi_particles_add leaves them); other fields zero. */
struct fsi_particles *tu_particle_set(int dim, fsi_idx n, const fsi_real *x, fsi_real m,
                                      fsi_gid gid0);
/** tu_particle_set on tu_box_lattice(dim, dp, nk). */
struct fsi_particles *tu_lattice_set(int dim, fsi_real dp, const int *nk, fsi_real m, fsi_gid gid0);

/* ---- fields ---------------------------------------------------------------------------------- */

/** The real field called @p name (asserts that it exists). */
fsi_real *tu_field(const struct fsi_particles *ps, const char *name);
/** Euclidean norm of the @p n values at @p a. */
fsi_real tu_norm(int n, const fsi_real *a);

/* ---- running --------------------------------------------------------------------------------- */

/** With an argument (argc > 1), run only the tests matching the pattern argv[1]
 *  (cmocka_set_test_filter: '*' any characters, '?' one). */
void tu_test_filter(int argc, char **argv);

#endif
