/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_model.c - TLSPH, the model's bookkeeping: bonds against an
 * O(N^2) count, the stable time step, the bytes, bad arguments (program test_tlsph). */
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

/* Bond pairs equal the O(N^2) count of reference pairs closer than 2h, mean = 2 pairs / N; the
 * time step is cfl h / (c0 sqrt(1 + hourglass) + vmax) with zero accelerations and
 * 0.25 sqrt(h / amax) once that is smaller; fsi_tlsph_bytes follows the documented layout,
 * with first-order and with quadratic weights. */
void test_bonds_and_dt(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            p.hourglass = 0.5;
            struct body b;
            body_make(&b, &p, dim, 7, 6, 5);
            g_cut = -1;
            struct pair_count pc = count_pairs(&b, 0, NULL, NULL);
            int64_t npairs = -1;
            fsi_real mean = -1;
            fsi_tlsph_bond_counts(b.t, &npairs, &mean);
            assert_int_equal(npairs, pc.pairs);
            assert_true(fabs(mean - 2.0 * pc.pairs / b.n) < 1e-12);
            fsi_tlsph_bond_counts(b.t, NULL, NULL);
            /* by lattice offsets o (0 < |o|^2 <= 6 in units of dp^2, i.e. |o| < 2.6 dp): each
             * offset of a half-space joins prod_d (n_d - |o_d|) pairs; a full support has 20
             * bonds in 2D and 80 in 3D */
            long lat_pairs = 0, full = 0;
            for (int ox = -2; ox <= 2; ox++) {
                for (int oy = -2; oy <= 2; oy++) {
                    for (int oz = (dim == 3 ? -2 : 0); oz <= (dim == 3 ? 2 : 0); oz++) {
                        const int r2 = ox * ox + oy * oy + oz * oz;
                        if (r2 == 0 || r2 > 6) {
                            continue;
                        }
                        full++;
                        const bool half = ox > 0 || (ox == 0 && (oy > 0 || (oy == 0 && oz > 0)));
                        if (half) {
                            lat_pairs += (long)(b.nk[0] - abs(ox)) * (b.nk[1] - abs(oy)) *
                                         (b.nk[2] - abs(oz));
                        }
                    }
                }
            }
            assert_int_equal(full, dim == 2 ? 20 : 80);
            assert_int_equal(pc.pairs, lat_pairs);
            const fsi_real h = HFAC * DP, cfl = 0.3;
            fsi_real *v = vel(&b);
            v[7 * dim] = 1.5;
            v[7 * dim + dim - 1] = 2.0; /* |v| = 2.5 */
            v[2 * dim] = -1.0;
            const fsi_real dt0 = cfl * h / (p.mat.c0 * sqrt(1.5) + 2.5);
            assert_true(fabs(fsi_tlsph_stable_dt(b.t, cfl) - dt0) < 1e-14 * dt0);
            fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
            a[3 * dim] = 6e5;
            a[3 * dim + 1] = -8e5; /* |a| = 1e6: 0.25 sqrt(h / 1e6) < dt0 */
            const fsi_real dt1 = 0.25 * sqrt(h / 1e6);
            assert_true(dt1 < dt0);
            assert_true(fabs(fsi_tlsph_stable_dt(b.t, cfl) - dt1) < 1e-14 * dt1);
            const size_t nb = (size_t)(2 * pc.pairs), n = (size_t)b.n;
            size_t bytes = (3 * n + 1) * sizeof(fsi_idx) +
                           nb * (sizeof(fsi_idx) + (size_t)(dim + 1) * sizeof(fsi_real) + 1) +
                           2 * (size_t)b.ps->capacity * (size_t)(dim * dim) * sizeof(fsi_real);
            assert_int_equal(fsi_tlsph_bytes(b.t), bytes);
            body_free(&b);
            /* quadratic weights: no g per bond, the two gamma vectors and the fits instead */
            p.quadratic = true;
            body_make(&b, &p, dim, 7, 6, 5);
            const size_t nq = (size_t)(dim + dim * (dim + 1) / 2) * dim;
            size_t qbytes = (3 * n + 1) * sizeof(fsi_idx) +
                            nb * (sizeof(fsi_idx) + sizeof(fsi_real) + 1) +
                            2 * (size_t)b.ps->capacity * (size_t)(dim * dim) * sizeof(fsi_real) +
                            2 * nb * (size_t)dim * sizeof(fsi_real) +
                            (size_t)b.ps->capacity * (nq * sizeof(fsi_real) + 1);
            assert_int_equal(fsi_tlsph_bytes(b.t), qbytes);
            body_free(&b);
        }
    }
}

static void expect_create_fails(const struct fsi_tlsph_params *p, struct fsi_particles *ps)
{
    fsi_tlsph *t = NULL;
    assert_int_equal(fsi_tlsph_create(p, ps, &t), FSI_ERR_ARG);
    assert_null(t);
    assert_true(strlen(fsi_err_message()) > 0);
    fsi_err_clear();
}

void test_bad_arguments(void **state)
{
    (void)state;
    struct fsi_tlsph_params p = params(FSI_KERNEL_CUBIC, FSI_MAT_SVK);
    struct body b;
    body_fill(&b, 2, 5, 4, 1);
    fsi_tlsph *t = NULL;
    expect_create_fails(NULL, b.ps);
    expect_create_fails(&p, NULL);
    assert_int_equal(fsi_tlsph_create(&p, b.ps, NULL), FSI_ERR_ARG);
    fsi_err_clear();
    struct fsi_tlsph_params q = p;
    q.h = 0.49 * DP;
    expect_create_fails(&q, b.ps);
    q = p;
    q.dp = 0;
    expect_create_fails(&q, b.ps);
    q = p;
    q.hourglass = -0.1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.av_alpha = -1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.av_beta = -1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.kernel = 7;
    expect_create_fails(&q, b.ps);
    q = p;
    memset(&q.mat, 0, sizeof q.mat); /* not initialised */
    expect_create_fails(&q, b.ps);
    /* a zero mass */
    fsi_real *m = fsi_particles_real(b.ps, b.ps->f_m);
    m[3] = 0;
    expect_create_fails(&p, b.ps);
    /* fixed, the same set builds (the fields registered by the failed call are reused) */
    m[3] = b.m;
    q = p;
    q.h = 0.5 * DP; /* the limit is allowed */
    assert_int_equal(fsi_tlsph_create(&q, b.ps, &t), FSI_OK);
    fsi_tlsph_destroy(&t);
    assert_null(t);
    fsi_particles_destroy(&b.ps);
    /* no particles */
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(3, 0, &ps), FSI_OK);
    expect_create_fails(&p, ps);
    fsi_particles_destroy(&ps);
    /* NULL model */
    assert_int_equal(fsi_tlsph_compute_stress(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_tlsph_compute_accel(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_tlsph_compute_output(NULL), FSI_ERR_ARG);
    fsi_err_clear();
}
