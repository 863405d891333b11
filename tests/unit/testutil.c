/* SPDX-License-Identifier: MIT
 * tests/unit/testutil.c - the shared unit-test helpers (testutil.h). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "core/geometry.h"
#include "core/mem.h"
#include "testutil.h"

/* ---- close-to assertions --------------------------------------------------------------------- */

void tu_check_close(double got, double want, double tol, const char *expr, const char *file,
                    int line)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s = %.17g, expected %.17g (|diff| %.3g > tol %.3g)\n", expr, got, want,
                    fabs(got - want), tol);
        _fail(file, line);
    }
}

void tu_check_close_rel(double got, double want, double rel, const char *expr, const char *file,
                        int line)
{
    if (!(fabs(got - want) <= rel * fabs(want))) {
        print_error("%s = %.17g, expected %.17g (relative diff %.3g > %.3g)\n", expr, got, want,
                    fabs(got - want) / fabs(want), rel);
        _fail(file, line);
    }
}

void tu_check_close_n(const double *got, const double *want, int n, double tol, const char *expr,
                      const char *file, int line)
{
    for (int k = 0; k < n; k++) {
        if (!(fabs(got[k] - want[k]) <= tol)) {
            print_error("%s[%d] = %.17g, expected %.17g (|diff| %.3g > tol %.3g)\n", expr, k,
                        got[k], want[k], fabs(got[k] - want[k]), tol);
            _fail(file, line);
        }
    }
}

/* ---- seeded random numbers ------------------------------------------------------------------- */

uint64_t tu_rng_state = TU_SEED;

void tu_rng_seed(uint64_t seed)
{
    tu_rng_state = seed;
}

double tu_urand_r(uint64_t *state)
{
    uint64_t s = *state;
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    *state = s;
    return (double)(s >> 11) * (1.0 / 9007199254740992.0);
}

double tu_urand(void)
{
    return tu_urand_r(&tu_rng_state);
}

double tu_srand1(void)
{
    return 2.0 * tu_urand() - 1.0;
}

double tu_lcg_srand1(uint64_t *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

/* ---- lattices and particle sets -------------------------------------------------------------- */

fsi_real *tu_box_lattice(int dim, fsi_real dp, const int *nk, fsi_idx *n)
{
    struct fsi_shape box = {.kind = FSI_SHAPE_BOX};
    fsi_idx want = 1;
    for (int d = 0; d < dim; d++) {
        box.b[d] = nk[d] * dp;
        want *= nk[d];
    }
    fsi_real *x = NULL;
    assert_int_equal(fsi_lattice_fill(dim, dp, &box, 1, NULL, &x, n), FSI_OK);
    assert_int_equal(*n, want);
    return x;
}

struct fsi_particles *tu_particle_set(int dim, fsi_idx n, const fsi_real *x, fsi_real m,
                                      fsi_gid gid0)
{
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(dim, n, &ps), FSI_OK);
    assert_int_equal(fsi_particles_add(ps, n, NULL), FSI_OK);
    if (x && n > 0) {
        memcpy(fsi_particles_real(ps, ps->f_x), x, sizeof(fsi_real) * (size_t)n * dim);
    }
    fsi_real *pm = fsi_particles_real(ps, ps->f_m);
    fsi_gid *g = fsi_particles_gid(ps, ps->f_gid);
    for (fsi_idx i = 0; i < n; i++) {
        pm[i] = m;
        if (gid0 != TU_NO_GID) {
            g[i] = gid0 + i;
        }
    }
    return ps;
}

struct fsi_particles *tu_lattice_set(int dim, fsi_real dp, const int *nk, fsi_real m, fsi_gid gid0)
{
    fsi_idx n = 0;
    fsi_real *x = tu_box_lattice(dim, dp, nk, &n);
    struct fsi_particles *ps = tu_particle_set(dim, n, x, m, gid0);
    fsi_free(x);
    return ps;
}

/* ---- fields ---------------------------------------------------------------------------------- */

fsi_real *tu_field(const struct fsi_particles *ps, const char *name)
{
    const int id = fsi_particles_find(ps, name);
    assert_true(id >= 0);
    return fsi_particles_real(ps, id);
}

fsi_real tu_norm(int n, const fsi_real *a)
{
    fsi_real s = 0;
    for (int d = 0; d < n; d++) {
        s += a[d] * a[d];
    }
    return sqrt(s);
}

/* ---- running --------------------------------------------------------------------------------- */

void tu_test_filter(int argc, char **argv)
{
    if (argc > 1) {
        cmocka_set_test_filter(argv[1]);
    }
}
