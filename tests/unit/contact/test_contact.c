/* SPDX-License-Identifier: MIT
 * tests/unit/contact/test_contact.c - the pinball contact layer (contact/contact.h).
 *
 * Exact checks: boundary detection counts on lattices, and from a generator's surface flags; a
 * head-on pair of pinballs ends with the
 * common velocity of a plastic collision and the exact momentum; a pinball ends its step exactly
 * on a plane; Coulomb friction takes mu times the normal impulse, or all the slip if less; a
 * pinball pressed on three rigid ones (redundant constraints) stops without penetrating (both
 * solvers: Gauss-Seidel and the PCG active set); the
 * penalty method pushes by k g dt; bad arguments are refused. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "contact/contact.h"
#include "core/particles.h"
#include "testutil.h"

/* A set of n particles at x (interleaved), mass m, velocity v (same for all). */
static struct fsi_particles *make_set(int dim, fsi_idx n, const double *x, double m,
                                      const double *v)
{
    struct fsi_particles *ps = tu_particle_set(dim, n, x, m, TU_NO_GID);
    int f_ref;
    assert_int_equal(fsi_particles_register(ps, "reference", FSI_T_REAL, dim, "m", 0, &f_ref),
                     FSI_OK);
    fsi_real *X = fsi_particles_real(ps, f_ref), *pv = fsi_particles_real(ps, ps->f_v);
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            X[i * dim + d] = x[i * dim + d];
            pv[i * dim + d] = v ? v[d] : 0;
        }
    }
    return ps;
}

static struct fsi_contact_params lm(void)
{
    struct fsi_contact_params p = {.method = FSI_CONTACT_LAGRANGE, .solver = FSI_CONTACT_PGS,
                                   .penalty_k = 1.0, .max_iter = 1000, .tol = 1e-14};
    return p;
}

static void test_boundary_counts(void **state)
{
    (void)state;
    double x[3 * 200];
    fsi_idx n = 0;
    for (int j = 0; j < 6; j++) {
        for (int i = 0; i < 10; i++, n++) {
            x[2 * n] = 0.01 * i;
            x[2 * n + 1] = 0.01 * j;
        }
    }
    struct fsi_particles *ps = make_set(2, n, x, 1, NULL);
    struct fsi_contact_params p = lm();
    fsi_contact *c = NULL;
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, ps, 0.01, 0.005, NULL), FSI_OK);
    assert_int_equal(fsi_contact_body_pinballs(c, 0), 2 * 10 + 2 * 6 - 4);
    fsi_contact_destroy(&c);
    fsi_particles_destroy(&ps);
    n = 0;
    for (int k = 0; k < 3; k++) {
        for (int j = 0; j < 4; j++) {
            for (int i = 0; i < 5; i++, n++) {
                x[3 * n] = 0.01 * i;
                x[3 * n + 1] = 0.01 * j;
                x[3 * n + 2] = 0.01 * k;
            }
        }
    }
    ps = make_set(3, n, x, 1, NULL);
    assert_int_equal(fsi_contact_create(&p, 3, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, ps, 0.01, 0.005, NULL), FSI_OK);
    assert_int_equal(fsi_contact_body_pinballs(c, 0), 60 - 3 * 2 * 1);
    fsi_contact_destroy(&c);
    fsi_particles_destroy(&ps);
}

static bool no_bond(const void *ctx, fsi_idx i, fsi_idx j)
{
    (void)ctx;
    (void)i;
    (void)j;
    return false;
}

static fsi_idx no_intact(const void *ctx, fsi_idx i, fsi_real r)
{
    (void)ctx;
    (void)i;
    (void)r;
    return 0;
}

/* Surface flags (a packing that is not a lattice) replace the lattice test: exactly the flagged
 * particles are pinballs; such a body's pinballs cannot be refreshed from bonds; bad arguments. */
static void test_surface_flags(void **state)
{
    (void)state;
    double x[3 * 60];
    int32_t flag[60];
    fsi_idx n = 0;
    for (int k = 0; k < 3; k++) {
        for (int j = 0; j < 4; j++) {
            for (int i = 0; i < 5; i++, n++) {
                x[3 * n] = 0.01 * i;
                x[3 * n + 1] = 0.01 * j;
                x[3 * n + 2] = 0.01 * k;
                flag[n] = k == 0 || (i == 2 && j == 2); /* the bottom face and one inside */
            }
        }
    }
    struct fsi_particles *ps = make_set(3, n, x, 1, NULL);
    struct fsi_contact_params p = lm();
    fsi_contact *c = NULL;
    assert_int_equal(fsi_contact_create(&p, 3, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, ps, 0.01, 0.005, NULL), FSI_OK);
    assert_int_equal(fsi_contact_set_surface(c, 0, flag), FSI_OK);
    assert_int_equal(fsi_contact_body_pinballs(c, 0), 20 + 2);
    assert_int_equal(fsi_contact_set_bonds(c, 0, flag, no_bond, no_intact), FSI_OK);
    assert_int_equal(fsi_contact_refresh(c, 0), FSI_ERR_ARG);
    assert_int_equal(fsi_contact_body_pinballs(c, 0), 20 + 2);
    assert_int_equal(fsi_contact_set_surface(c, 1, flag), FSI_ERR_ARG);
    assert_int_equal(fsi_contact_set_surface(c, 0, NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_contact_set_surface(NULL, 0, flag), FSI_ERR_ARG);
    fsi_err_clear();
    fsi_contact_destroy(&c);
    fsi_particles_destroy(&ps);
}

/* Head-on: gap 0 at the step start, closing: afterwards the normal relative velocity is 0, so
 * both move with the centre-of-mass velocity; momentum exact. */
static void head_on(int solver)
{
    const double xa[2] = {0, 0}, xb[2] = {0.01, 0}, va[2] = {3, 0.5}, vb[2] = {-1, 0};
    struct fsi_particles *a = make_set(2, 1, xa, 2.0, va), *b = make_set(2, 1, xb, 3.0, vb);
    struct fsi_contact_params p = lm();
    p.solver = solver;
    fsi_contact *c = NULL;
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, a, 0.01, 0.005, NULL), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, b, 0.01, 0.005, NULL), FSI_OK);
    assert_int_equal(fsi_contact_enforce(c, 1e-4), FSI_OK);
    const fsi_real *wa = fsi_particles_real(a, a->f_v), *wb = fsi_particles_real(b, b->f_v);
    const double vcm = (2.0 * 3 + 3.0 * -1) / 5.0;
    assert_close(wa[0], vcm, 1e-12);
    assert_close(wb[0], vcm, 1e-12);
    assert_close(wa[1], 0.5, 0); /* frictionless: tangential untouched */
    assert_close(2.0 * wa[0] + 3.0 * wb[0], 2.0 * 3 + 3.0 * -1, 1e-13);
    const struct fsi_contact_stats *st = fsi_contact_get_stats(c);
    assert_int_equal(st->n_active, 1);
    /* the force on a is the impulse over dt: 2 (vcm - 3) / dt */
    const fsi_real *fa = fsi_particles_real(a, fsi_particles_find(a, FSI_CONTACT_F_FORCE));
    assert_close(fa[0], 2.0 * (vcm - 3) / 1e-4, 1e-6);
    fsi_contact_destroy(&c);
    fsi_particles_destroy(&a);
    fsi_particles_destroy(&b);
}

/* A pinball 1 um above a plane moving down at 2 m/s ends the step exactly on it; friction takes
 * mu times the normal impulse from the slip (or all of a small slip). */
static void test_plane_and_friction(void **state)
{
    (void)state;
    const double dt = 1e-5, r = 0.005;
    for (int k = 0; k < 3; k++) {
        const double mu = k == 0 ? 0 : k == 1 ? 0.1 : 10;
        const double x[2] = {0, r + 1e-6}, v[2] = {1.0, -2.0};
        struct fsi_particles *a = make_set(2, 1, x, 1.5, v);
        struct fsi_contact_params p = lm();
        p.friction = mu;
        fsi_contact *c = NULL;
        assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_OK);
        assert_int_equal(fsi_contact_add_body(c, a, 0.01, r, NULL), FSI_OK);
        const double pt[2] = {0, 0}, nm[2] = {0, 2}; /* normalised inside */
        assert_int_equal(fsi_contact_add_plane(c, pt, nm, NULL), FSI_OK);
        assert_int_equal(fsi_contact_enforce(c, dt), FSI_OK);
        const fsi_real *w = fsi_particles_real(a, a->f_v);
        assert_close(w[1], -1e-6 / dt, 1e-12);
        const double dvn = w[1] - (-2.0);
        const double vt = mu * dvn >= 1.0 ? 0.0 : 1.0 - mu * dvn;
        assert_close(w[0], vt, 1e-12);
        fsi_contact_destroy(&c);
        fsi_particles_destroy(&a);
    }
}

/* Redundant constraints: a pinball pressed on three rigid pinballs (2 of them enough to stop
 * it) stops; no predicted gap is negative; the solve converges. */
static void redundant(int solver)
{
    const double dt = 1e-5, r = 0.005;
    const double xa[2] = {0, 2 * r * 0.8}, va[2] = {0, -3};
    const double xb[6] = {-0.6 * r, 0, 0, 0, 0.6 * r, 0};
    struct fsi_particles *a = make_set(2, 1, xa, 1.0, va), *b = make_set(2, 3, xb, 1.0, NULL);
    const uint8_t rigid[3] = {1, 1, 1};
    struct fsi_contact_params p = lm();
    p.solver = solver;
    fsi_contact *c = NULL;
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, a, 0.01, r, NULL), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, b, 0.01, r, rigid), FSI_OK);
    assert_int_equal(fsi_contact_enforce(c, dt), FSI_OK);
    const struct fsi_contact_stats *st = fsi_contact_get_stats(c);
    assert_true(st->iterations < 1000);
    const fsi_real *w = fsi_particles_real(a, a->f_v);
    for (int k = 0; k < 3; k++) {
        double n0 = xa[0] - xb[2 * k], n1 = xa[1] - xb[2 * k + 1], d = sqrt(n0 * n0 + n1 * n1);
        double g = d - 2 * r, u = (w[0] * n0 + w[1] * n1) / d;
        assert_true(g + dt * u >= -1e-12);
    }
    /* it started 0.4 r inside the middle one: pushed out to exactly touching it */
    assert_close(w[1], (2 * r - 1.6 * r) / dt, 1e-9);
    assert_close(w[0], 0, 1e-9);
    fsi_contact_destroy(&c);
    fsi_particles_destroy(&a);
    fsi_particles_destroy(&b);
}

static void test_head_on(void **state)
{
    (void)state;
    head_on(FSI_CONTACT_PGS);
    head_on(FSI_CONTACT_PCG);
}

static void test_redundant(void **state)
{
    (void)state;
    redundant(FSI_CONTACT_PGS);
    redundant(FSI_CONTACT_PCG);
}

static void test_penalty_and_args(void **state)
{
    (void)state;
    const double dt = 1e-5, r = 0.005, k = 1e6, m = 2.0;
    const double x[2] = {0, r - 1e-4}, v[2] = {0, 0};
    struct fsi_particles *a = make_set(2, 1, x, m, v);
    struct fsi_contact_params p = {.method = FSI_CONTACT_PENALTY, .penalty_k = k, .max_iter = 10,
                                   .tol = 1e-12};
    fsi_contact *c = NULL;
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_OK);
    assert_int_equal(fsi_contact_add_body(c, a, 0.01, r, NULL), FSI_OK);
    const double pt[2] = {0, 0}, nm[2] = {0, 1};
    assert_int_equal(fsi_contact_add_plane(c, pt, nm, NULL), FSI_OK);
    assert_int_equal(fsi_contact_enforce(c, dt), FSI_OK);
    assert_close(fsi_particles_real(a, a->f_v)[1], k * 1e-4 * dt / m, 1e-15);
    assert_close(fsi_contact_get_stats(c)->max_penetration, 1e-4, 1e-15);
    const double zero[2] = {0, 0};
    assert_int_equal(fsi_contact_add_plane(c, pt, zero, NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_contact_enforce(c, 0), FSI_ERR_ARG);
    fsi_contact_destroy(&c);
    p.penalty_k = 0;
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_ERR_ARG);
    p = lm();
    p.solver = FSI_CONTACT_PCG;
    p.friction = 0.1; /* PCG is frictionless */
    assert_int_equal(fsi_contact_create(&p, 2, &c), FSI_ERR_ARG);
    assert_null(c);
    fsi_err_clear();
    fsi_particles_destroy(&a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_boundary_counts), cmocka_unit_test(test_surface_flags),
        cmocka_unit_test(test_head_on),
        cmocka_unit_test(test_plane_and_friction), cmocka_unit_test(test_redundant),
        cmocka_unit_test(test_penalty_and_args),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
