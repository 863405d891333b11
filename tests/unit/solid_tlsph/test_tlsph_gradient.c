/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_gradient.c - TLSPH, the deformation gradient: exact for
 * affine motions and (gradient: quadratic) quadratic ones; F = R, no stress and no force under a
 * rigid rotation (program test_tlsph). */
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

/* x = A X + b with a non-symmetric A (det > 0): the corrected F equals A at every particle,
 * surface and corners included; P is the SVK law at A; the hourglass force vanishes (the
 * accelerations with hourglass 1 and 0 agree); the strain energy is N V0 W(A), the kinetic
 * energy 1/2 N m |u|^2 for a uniform velocity u and the hourglass energy is zero. */
void test_affine(void **state)
{
    (void)state;
    const fsi_real A2[4] = {1.1, 0.23, -0.17, 0.94};
    const fsi_real A3[9] = {1.05, 0.12, -0.07, -0.09, 0.97, 0.11, 0.04, -0.13, 1.08};
    const fsi_real c[3] = {0.3, -0.2, 0.1}, u[3] = {1.5, -2.0, 0.5};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        const fsi_real *A = dim == 2 ? A2 : A3;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            struct body b[2]; /* hourglass 1 and 0 */
            for (int hg = 0; hg < 2; hg++) {
                p.hourglass = hg == 0 ? 1.0 : 0.0;
                body_make(&b[hg], &p, dim, 9, 8, 7);
                set_affine(&b[hg], A, c, NULL);
                fsi_real *v = vel(&b[hg]);
                for (fsi_idx i = 0; i < b[hg].n; i++) {
                    memcpy(v + (size_t)i * dim, u, sizeof(fsi_real) * dim);
                }
                assert_int_equal(fsi_tlsph_compute_stress(b[hg].t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b[hg].t), FSI_OK);
            }
            const fsi_idx n = b[0].n;
            double A3c[9], E[9], S[9], Pref[9];
            complete3(dim, A, A3c);
            svk_ref(&p.mat, A3c, E, S, Pref);
            double pmax = 0;
            for (int k = 0; k < 9; k++) {
                pmax = fmax(pmax, fabs(Pref[k]));
            }
            const fsi_real *F = fld(&b[0], FSI_TLSPH_F_DEFGRAD), *P = fld(&b[0], FSI_TLSPH_F_PK1);
            for (fsi_idx i = 0; i < n; i++) {
                for (int r = 0; r < dim; r++) {
                    for (int q = 0; q < dim; q++) {
                        assert_true(fabs(F[(size_t)i * dd + r * dim + q] - A[r * dim + q]) < 1e-10);
                        assert_true(fabs(P[(size_t)i * dd + r * dim + q] - Pref[r * 3 + q]) <
                                    1e-10 * pmax);
                    }
                }
            }
            /* hourglass on or off: the same accelerations (the surface ones are not zero) */
            const fsi_real *a1 = fld(&b[0], FSI_TLSPH_F_ACC), *a0 = fld(&b[1], FSI_TLSPH_F_ACC);
            const fsi_real amax = max_acc(&b[1]);
            assert_true(amax > 1e-3 * acc_scale(&b[1], pmax));
            for (fsi_idx i = 0; i < n * dim; i++) {
                assert_true(fabs(a1[i] - a0[i]) <= 1e-9 * amax);
            }
            /* energies */
            const double V0 = pow(DP, dim);
            double W = 0.5 * p.mat.lambda * (E[0] + E[4] + E[8]) * (E[0] + E[4] + E[8]);
            for (int k = 0; k < 9; k++) {
                W += p.mat.mu * E[k] * E[k];
            }
            for (int hg = 0; hg < 2; hg++) {
                struct fsi_tlsph_energy e;
                fsi_tlsph_compute_energy(b[hg].t, &e);
                assert_true(fabs(e.strain - n * V0 * W) < 1e-10 * n * V0 * W);
                const double u2 = u[0] * u[0] + u[1] * u[1] + (dim == 3 ? u[2] * u[2] : 0);
                assert_true(fabs(e.kinetic - 0.5 * n * b[hg].m * u2) < 1e-12 * n * b[hg].m * u2);
                assert_true(e.hourglass >= 0 && e.hourglass < 1e-20 * YOUNG * n * V0);
            }
            body_free(&b[0]);
            body_free(&b[1]);
        }
    }
}

/* gradient: quadratic. For x = X + u(X) with u quadratic (a bending-like field), F_i equals the
 * exact I + grad u(X_i) at every particle, surfaces and edges included (the first-order L g is
 * off by O(h) there: checked too, so the test knows what it measures); the internal forces keep
 * momentum and angular momentum exact. */
void test_quadratic_gradient(void **state)
{
    (void)state;
    uint64_t seed = 77;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            fsi_real err[2] = {0, 0};
            for (int quad = 0; quad < 2; quad++) {
                struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
                p.quadratic = quad == 1;
                struct body b;
                body_make(&b, &p, dim, 9, 6, 5);
                const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
                fsi_real *x = pos(&b);
                /* u_0 = -k X0 X1 + c X2^2, u_1 = k X0^2 / 2 + c X0 X2, u_2 = c X0 X1 (k, c in 1/m)
                 */
                const fsi_real k = 0.3, c = dim == 3 ? 0.2 : 0.0;
                for (fsi_idx i = 0; i < b.n; i++) {
                    const fsi_real *Xi = X + (size_t)i * dim;
                    const fsi_real X2 = dim == 3 ? Xi[2] : 0;
                    x[(size_t)i * dim + 0] = Xi[0] - k * Xi[0] * Xi[1] + c * X2 * X2;
                    x[(size_t)i * dim + 1] = Xi[1] + 0.5 * k * Xi[0] * Xi[0] + c * Xi[0] * X2;
                    if (dim == 3) {
                        x[(size_t)i * dim + 2] = Xi[2] + c * Xi[0] * Xi[1];
                    }
                }
                assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
                for (fsi_idx i = 0; i < b.n; i++) {
                    const fsi_real *Xi = X + (size_t)i * dim;
                    const fsi_real X2 = dim == 3 ? Xi[2] : 0;
                    fsi_real G[9] = {1 - k * Xi[1],      -k * Xi[0], 2 * c * X2,
                                     k * Xi[0] + c * X2, 1,          c * Xi[0],
                                     c * Xi[1],          c * Xi[0],  1};
                    for (int r = 0; r < dim; r++) {
                        for (int q = 0; q < dim; q++) {
                            err[quad] = fmax(err[quad],
                                             fabs(F[(size_t)i * dd + r * dim + q] - G[r * 3 + q]));
                        }
                    }
                }
                if (quad) {
                    /* momentum and angular momentum of the internal forces, perturbed state */
                    fsi_real *v = vel(&b);
                    for (fsi_idx i = 0; i < b.n * dim; i++) {
                        x[i] += 0.03 * DP * tu_lcg_srand1(&seed);
                        v[i] = 0;
                    }
                    assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                    assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                    assert_momentum_free(&b);
                }
                body_free(&b);
            }
            printf("dim %d kernel %d: max |F - F_exact| linear %.3e, quadratic %.3e\n", dim, kk,
                   err[0], err[1]);
            assert_true(err[1] < 1e-10);
            assert_true(err[0] > 1e-3); /* the first-order gradient misses at the surfaces */
        }
    }
}

/* x = R X + c (30 degrees in 2D, 40 degrees about (1, 2, 2)/3 in 3D): F = R, and both SVK and
 * Neo-Hookean give P = 0 and a = 0 to round-off, hourglass and viscosity on. */
void test_rigid_rotation(void **state)
{
    (void)state;
    const double th = PI / 6;
    const fsi_real R2[4] = {cos(th), -sin(th), sin(th), cos(th)};
    const double ax[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
    fsi_real R3[9];
    rotation3(ax, 40.0 * PI / 180, R3);
    const fsi_real c[3] = {0.7, -0.4, 0.25};
    const int models[2] = {FSI_MAT_SVK, FSI_MAT_NEOHOOKE};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        const fsi_real *R = dim == 2 ? R2 : R3;
        for (int kk = 0; kk < 2; kk++) {
            for (int mm = 0; mm < 2; mm++) {
                struct fsi_tlsph_params p = params(kernels[kk], models[mm]);
                p.hourglass = 1.0;
                p.av_alpha = 1.0;
                p.av_beta = 1.0;
                struct body b;
                body_make(&b, &p, dim, 8, 7, 6);
                set_affine(&b, R, c, NULL);
                assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD), *P = fld(&b, FSI_TLSPH_F_PK1);
                for (fsi_idx i = 0; i < b.n; i++) {
                    for (int k = 0; k < dd; k++) {
                        assert_true(fabs(F[(size_t)i * dd + k] - R[k]) < 1e-10);
                        assert_true(fabs(P[(size_t)i * dd + k]) < 1e-10 * YOUNG);
                    }
                }
                assert_true(max_acc(&b) < 1e-10 * acc_scale(&b, YOUNG));
                struct fsi_tlsph_energy e;
                fsi_tlsph_compute_energy(b.t, &e);
                /* Neo-Hookean: mu/2 (tr C - 3) cancels to round-off of tr C only */
                assert_true(fabs(e.strain) < 1e-13 * YOUNG * b.n * pow(DP, dim));
                body_free(&b);
            }
        }
    }
}
