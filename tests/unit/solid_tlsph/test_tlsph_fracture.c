/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_fracture.c - TLSPH, fracture by bond breaking: which bonds
 * break, separated parts, detached and failed particles (program test_tlsph). */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/kernel.h"
#include "core/particles.h"
#include "materials/material.h"
#include "solid_tlsph/tlsph.h"
#include "testutil.h"
#include "tlsph_test.h"

/* Move the far part (X > x0) by 0.3 dp in x with crit_stretch 0.2: of the crossing bonds only
 * the axial nearest neighbours (stretch 0.3) break; the (1,1) diagonal is next with stretch
 * sqrt(2.69/2) - 1 = 0.1597 and stays, as do all bonds within a part (stretch 0). The count
 * equals the O(N^2) count and the cross-section ny (nz) of the cut; damage = lost / initial
 * bonds per particle; a second call breaks nothing more. */
void test_fracture_partial(void **state)
{
    (void)state;
    const double crit = 0.2;
    for (int dim = 2; dim <= 3; dim++) {
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
        p.hourglass = 1.0;
        p.crit_stretch = crit;
        struct body b;
        if (dim == 2) {
            body_make(&b, &p, 2, 12, 6, 1);
            g_cut = 6 * DP;
        } else {
            body_make(&b, &p, 3, 8, 5, 4);
            g_cut = 4 * DP;
        }
        const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
        const fsi_real sh[3] = {0.3 * DP, 0, 0};
        set_affine(&b, dim == 2 ? I2 : I, sh, far_side);
        fsi_idx *nb = malloc(sizeof(fsi_idx) * (size_t)b.n);
        fsi_idx *lost = malloc(sizeof(fsi_idx) * (size_t)b.n);
        assert_true(nb && lost);
        struct pair_count pc = count_pairs(&b, crit, nb, lost);
        assert_true(pc.margin > 1e-3);
        assert_int_equal(pc.broken, b.nk[1] * b.nk[2]);
        assert_true(fabs(pc.smax - (sqrt(2.69 / 2) - 1)) < 1e-12);

        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_broken_new, 2 * pc.broken); /* bond ends */
        assert_int_equal(st->n_broken_total, 2 * pc.broken);
        assert_true(fabs(st->max_stretch - pc.smax) < 1e-12);
        assert_int_equal(st->n_bad_det, 0);
        assert_int_equal(st->first_bad, -1);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE);
        for (fsi_idx i = 0; i < b.n; i++) {
            assert_true(fabs(dmg[i] - (double)lost[i] / nb[i]) < 1e-15);
        }
        /* nothing new on the next call; the bond count still includes the broken ones */
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(st->n_broken_new, 0);
        assert_int_equal(st->n_broken_total, 2 * pc.broken);
        int64_t npairs;
        fsi_tlsph_bond_counts(b.t, &npairs, NULL);
        assert_int_equal(npairs, pc.pairs);
        free(nb);
        free(lost);
        body_free(&b);
    }
}

/* Move the far part by 5 dp: every crossing bond exceeds the criterion (stretch > 1.3) and
 * breaks (O(N^2) count); the correction of the particles that lost bonds is recomputed, so
 * F = I on both sides and a = 0 everywhere to round-off. Then deform the near part by a
 * homogeneous A (stretch < crit) and rotate the far part rigidly: F = A on the near part
 * (new cut surface included, as for a free surface) and F = R on the far part, which feels no
 * force from the near one (a = 0 there). */
void test_fracture_separation(void **state)
{
    (void)state;
    const double crit = 0.5;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_NEOHOOKE);
            p.hourglass = 1.0;
            p.av_alpha = 1.0;
            p.av_beta = 1.0;
            p.crit_stretch = crit;
            struct body b;
            if (dim == 2) {
                body_make(&b, &p, 2, 12, 6, 1);
                g_cut = 5 * DP;
            } else {
                body_make(&b, &p, 3, 8, 5, 4);
                g_cut = 3 * DP;
            }
            const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
            const fsi_real *Id = dim == 2 ? I2 : I;
            const fsi_real sh[3] = {5 * DP, 0, 0};
            set_affine(&b, Id, sh, far_side);
            struct pair_count pc = count_pairs(&b, crit, NULL, NULL);
            assert_int_equal(pc.broken, pc.crossing);
            assert_true(pc.crossing > 0);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
            assert_int_equal(st->n_broken_new, 2 * pc.crossing); /* bond ends */
            assert_int_equal(st->n_broken_total, 2 * pc.crossing);
            const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
            for (fsi_idx i = 0; i < b.n; i++) {
                for (int k = 0; k < dd; k++) {
                    assert_true(fabs(F[(size_t)i * dd + k] - Id[k]) < 1e-12);
                }
            }
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real sc = acc_scale(&b, YOUNG);
            assert_true(max_acc(&b) < 1e-10 * sc);

            /* near part stretched, far part rotated rigidly about its reference centre */
            const fsi_real A2[4] = {1.04, 0.03, -0.02, 0.97};
            const fsi_real A3[9] = {1.04, 0.03, 0.01, -0.02, 0.97, 0.02, 0.015, -0.01, 1.03};
            const double th = 0.35, ax[3] = {0.6, 0.0, 0.8};
            fsi_real R2[4] = {cos(th), -sin(th), sin(th), cos(th)}, R3[9];
            rotation3(ax, th, R3);
            const fsi_real *A = dim == 2 ? A2 : A3, *R = dim == 2 ? R2 : R3;
            fsi_real ctr[3] = {(g_cut + b.nk[0] * DP) / 2, b.nk[1] * DP / 2, b.nk[2] * DP / 2};
            fsi_real cr[3] = {0, 0, 0}; /* x = R (X - ctr) + ctr + shift */
            for (int r = 0; r < dim; r++) {
                cr[r] = ctr[r] + sh[r];
                for (int k = 0; k < dim; k++) {
                    cr[r] -= R[r * dim + k] * ctr[k];
                }
            }
            const fsi_real zero[3] = {0, 0, 0};
            set_affine(&b, A, zero, near_side);
            set_affine(&b, R, cr, far_side);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            assert_int_equal(st->n_broken_new, 0);
            assert_int_equal(st->n_broken_total, 2 * pc.crossing);
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real *X = fld(&b, FSI_TLSPH_F_REF), *a = fld(&b, FSI_TLSPH_F_ACC);
            fsi_real anear = 0;
            for (fsi_idx i = 0; i < b.n; i++) {
                const bool far = far_side(X + (size_t)i * dim);
                const fsi_real *Fe = far ? R : A;
                for (int k = 0; k < dd; k++) {
                    assert_true(fabs(F[(size_t)i * dd + k] - Fe[k]) < 1e-10);
                }
                const fsi_real ai = tu_norm(dim, a + (size_t)i * dim);
                if (far) {
                    assert_true(ai < 1e-10 * sc);
                } else {
                    anear = fmax(anear, ai);
                }
            }
            assert_true(anear > 1e-4 * sc); /* the deformed near part does have forces */
            body_free(&b);
        }
    }
}

/* Pull the corner particle 0 10 dp away with crit_stretch 0.5: all its bonds break (7 in 2D,
 * 19 in 3D by the O(N^2) count) and it is a free particle: stress-free, not an inverted
 * particle, damage 1, and its acceleration is fext / m only. With fext = m g everywhere the
 * rest of the (undeformed) body accelerates at g too. */
static void detach_corner(struct body *b, int dim, int kernel, fsi_real hourglass)
{
    struct fsi_tlsph_params p = params(kernel, FSI_MAT_SVK);
    p.crit_stretch = 0.5;
    p.hourglass = hourglass;
    body_make(b, &p, dim, 6, 5, 4);
    assert_int_equal(lat(b, 0, 0) + lat(b, 0, 1) + (dim == 3 ? lat(b, 0, 2) : 0), 0);
    pos(b)[0] -= 10 * DP;
}

void test_detached_particle(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct body b;
        detach_corner(&b, dim, FSI_KERNEL_WENDLAND_C2, 0.0);
        fsi_idx *nb = malloc(sizeof(fsi_idx) * (size_t)b.n);
        assert_non_null(nb);
        g_cut = -1;
        (void)count_pairs(&b, 0.5, nb, NULL); /* reference bonds per particle */
        assert_int_equal(nb[0], dim == 2 ? 7 : 19);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_broken_new, 2 * nb[0]); /* bond ends */
        assert_int_equal(st->n_bad_det, 0);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1);
        for (int k = 0; k < dd; k++) {
            assert_true(P[k] == 0.0);
        }
        const fsi_real g[3] = {0.3, -9.81, 0.5};
        fsi_real *fext = fld(&b, FSI_TLSPH_F_FEXT);
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int d = 0; d < dim; d++) {
                fext[(size_t)i * dim + d] = b.m * g[d];
            }
        }
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        for (int d = 0; d < dim; d++) {
            assert_true(fabs(a[d] - g[d]) < 1e-14);
        }
        for (fsi_idx i = 1; i < b.n; i++) {
            for (int d = 0; d < dim; d++) {
                assert_true(fabs(a[(size_t)i * dim + d] - g[d]) < 1e-10 * acc_scale(&b, YOUNG));
            }
        }
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE);
        assert_true(dmg[0] == 1.0);
        const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
        int n_nbr = 0;
        for (fsi_idx i = 1; i < b.n; i++) { /* the neighbours of 0 lost one bond each */
            double R2 = 0;
            for (int d = 0; d < dim; d++) {
                R2 += (X[(size_t)i * dim + d] - X[d]) * (X[(size_t)i * dim + d] - X[d]);
            }
            const bool nbr = R2 < 4 * HFAC * HFAC * DP * DP;
            n_nbr += nbr;
            assert_true(fabs(dmg[i] - (nbr ? 1.0 / nb[i] : 0.0)) < 1e-15);
        }
        assert_int_equal(n_nbr, nb[0]);
        free(nb);
        body_free(&b);
    }
}

/* The two tests below keep their body here, so that the teardown frees it when an assertion
 * fails (cmocka leaves the test function by longjmp). */
static struct body g_body;

int body_teardown(void **state)
{
    (void)state;
    fsi_tlsph_destroy(&g_body.t);
    fsi_particles_destroy(&g_body.ps);
    return 0;
}

/* The strain energy of an otherwise undeformed body with a detached particle is 0 (finite):
 * the particle's F is 0 (no bonds), which tlsph_stress treats as failed and stress-free, and
 * fsi_tlsph_compute_energy skips it too (regression: it evaluated the material energy there,
 * which is NaN for det F <= 0). */
void test_detached_particle_zero_strain_energy(void **state)
{
    (void)state;
    struct body *b = &g_body;
    for (int dim = 2; dim <= 3; dim++) {
        detach_corner(b, dim, FSI_KERNEL_CUBIC, 0.0);
        assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b->t, &e);
        assert_true(isfinite(e.strain));
        assert_true(fabs(e.strain) < 1e-12 * YOUNG * b->n * pow(DP, dim));
        body_free(b);
    }
}

/* No hourglass force acts on a failed particle at rest. Particle 0 (2D corner) is moved by
 * (-2, 2) dp with crit_stretch 0.25: six of its seven bonds stretch by more than 0.84 and
 * break, the one to X0 + (0, 2) dp keeps its length. Moved back, the whole body is in its
 * reference configuration, so every acceleration and the hourglass energy vanish. Particle 0
 * has failed (1 bond <= dim) and its fallback correction gives F_0 = dim e (x) e with
 * e = (0, 1) (regression, src/solid_tlsph/tlsph_stages.h tlsph_forces: the hourglass
 * prediction 1/2 (F_0 + I) R = 1.5 R then missed the bond by eps = |R|/2 = dp and pushed
 * particle 0 off). */
void test_failed_particle_no_hourglass_force(void **state)
{
    (void)state;
    struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
    p.crit_stretch = 0.25;
    p.hourglass = 1.0;
    struct body *b = &g_body;
    body_make(b, &p, 2, 6, 5, 1);
    fsi_real *x = pos(b);
    const fsi_real X0[2] = {x[0], x[1]};
    x[0] -= 2 * DP;
    x[1] += 2 * DP;
    assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_get_stats(b->t)->n_broken_new, 12); /* 6 pairs, 2 ends each */
    x[0] = X0[0];
    x[1] = X0[1];
    assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_compute_accel(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_compute_output(b->t), FSI_OK);
    assert_true(fabs(fld(b, FSI_TLSPH_F_DAMAGE)[0] - 6.0 / 7.0) < 1e-15);
    /* measured before the fix: a_0 = (0, -95.3) m/s^2, hourglass energy 47.6 J/m */
    assert_true(max_acc(b) < 1e-10 * acc_scale(b, YOUNG));
    struct fsi_tlsph_energy e;
    fsi_tlsph_compute_energy(b->t, &e);
    assert_true(e.hourglass < 1e-20 * YOUNG * b->n * DP * DP);
    body_free(b);
}
