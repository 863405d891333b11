/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_stress.c - TLSPH, stress: the interior in equilibrium under
 * a uniform stress, inverted particles, the plane-strain output fields, an initial stress
 * (program test_tlsph). */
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

/* Under a homogeneous affine F the stress P is uniform, so m_i a_i = 2 V0^2 P L sum_j g_ij = 0
 * wherever the particle and all its neighbours have the full lattice support (then L_j = L_i
 * and sum_j g_ij = 0 by symmetry). With support 2h = 2.6 dp a particle needs 2 layers to the
 * surface for a full support, so the equilibrium holds from depth 4 (4.5 dp from the surface);
 * shallower particles feel the truncated L_j of their neighbours. The surface layer carries
 * the unbalanced traction, so it is not in equilibrium. */
void test_interior_equilibrium(void **state)
{
    (void)state;
    const fsi_real A2[4] = {1.03, 0.02, -0.015, 0.985};
    const fsi_real A3[9] = {1.02, 0.01, -0.005, 0.008, 0.99, 0.012, -0.01, 0.004, 1.015};
    const fsi_real c[3] = {-0.1, 0.2, 0.05};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            p.hourglass = 1.0;
            struct body b;
            if (dim == 2) {
                body_make(&b, &p, 2, 12, 11, 1);
            } else {
                body_make(&b, &p, 3, 11, 10, 10);
            }
            set_affine(&b, dim == 2 ? A2 : A3, c, NULL);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *a = fld(&b, FSI_TLSPH_F_ACC);
            fsi_real pn = 0;
            for (int k = 0; k < dd; k++) {
                pn += P[k] * P[k];
            }
            const fsi_real scale = acc_scale(&b, sqrt(pn));
            int n_in = 0;
            fsi_real surf = 0;
            for (fsi_idx i = 0; i < b.n; i++) {
                const fsi_real ai = tu_norm(dim, a + (size_t)i * dim);
                if (depth(&b, i) >= 4) {
                    assert_true(ai < 1e-8 * scale);
                    n_in++;
                } else if (depth(&b, i) == 0) {
                    surf = fmax(surf, ai);
                }
            }
            assert_int_equal(n_in, dim == 2 ? 4 * 3 : 3 * 2 * 2);
            assert_true(surf > 1e-2 * scale);
            body_free(&b);
        }
    }
}

/* Mirror the body (2D: x -> -x of the first coordinate; 3D: x -> -x) so that F = diag(-1, 1..)
 * or -I: every particle has det F < 0, compute_stress returns FSI_ERR_NUMERIC with
 * first_bad = 0 and P = 0. Folding only the far part over the plane x0 gives bad particles
 * there only: n_bad_det and first_bad equal the count and the first index of det F <= 0. */
void test_inverted(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_NEOHOOKE);
        struct body b;
        body_make(&b, &p, dim, 8, 6, 5);
        fsi_real M2[4] = {-1, 0, 0, 1}, M3[9] = {-1, 0, 0, 0, -1, 0, 0, 0, -1};
        const fsi_real zero[3] = {0, 0, 0};
        set_affine(&b, dim == 2 ? M2 : M3, zero, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_ERR_NUMERIC);
        assert_true(strlen(fsi_err_message()) > 0);
        fsi_err_clear();
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_bad_det, b.n);
        assert_int_equal(st->first_bad, 0);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
        for (fsi_idx i = 0; i < b.n * dd; i++) {
            assert_true(P[i] == 0.0);
        }
        /* fold the far part: x -> 2 x0 - x there */
        g_cut = 4 * DP;
        const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
        set_affine(&b, dim == 2 ? I2 : I, zero, NULL);
        fsi_real Fold[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1}, Fold2[4] = {-1, 0, 0, 1};
        const fsi_real c[3] = {2 * g_cut, 0, 0};
        set_affine(&b, dim == 2 ? Fold2 : Fold, c, far_side);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_ERR_NUMERIC);
        fsi_err_clear();
        fsi_idx nbad = 0, first = -1;
        for (fsi_idx i = 0; i < b.n; i++) {
            double F3[9];
            complete3(dim, F + (size_t)i * dd, F3);
            if (!(det3(F3) > 0)) {
                first = nbad++ == 0 ? i : first;
                for (int k = 0; k < dd; k++) {
                    assert_true(P[(size_t)i * dd + k] == 0.0);
                }
            }
        }
        assert_true(nbad > 0 && nbad < b.n);
        assert_int_equal(st->n_bad_det, nbad);
        assert_int_equal(st->first_bad, first);
        /* the output marks inverted particles with density 0 */
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *rho = fld(&b, FSI_TLSPH_F_RHO);
        assert_true(rho[first] == 0.0);
        assert_true(rho[0] > 0.0); /* index 0 lies on the near side, unfolded */
        /* back to the reference: healthy again */
        set_affine(&b, dim == 2 ? I2 : I, zero, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(st->n_bad_det, 0);
        assert_int_equal(st->first_bad, -1);
        body_free(&b);
    }
}

/* 2D SVK, F = diag(1 + e, 1) (uniaxial plane strain), plus a translation c: E11 = e + e^2/2,
 * E22 = E33 = 0, S11 = (lambda + 2 mu) E11, S22 = S33 = lambda E11, J = 1 + e; Cauchy
 * sigma = F S F^T / J: sigma11 = (1 + e) S11, sigma22 = sigma33 = lambda E11 / (1 + e), no shear;
 * von Mises |sigma11 - sigma22|; displacement (e X + c1, c2); density rho0 / J; damage 0. */
void test_plane_strain_output(void **state)
{
    (void)state;
    for (int kk = 0; kk < 2; kk++) {
        struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
        p.hourglass = 1.0;
        struct body b;
        body_make(&b, &p, 2, 9, 7, 1);
        const double e = 0.05;
        const fsi_real A[4] = {1 + e, 0, 0, 1}, c[2] = {0.02, -0.01};
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const double E11 = e + 0.5 * e * e, lam = p.mat.lambda, mu = p.mat.mu;
        double sig[9] = {0};
        sig[0] = (1 + e) * (lam + 2 * mu) * E11;
        sig[4] = lam * E11 / (1 + e);
        sig[8] = lam * E11 / (1 + e);
        const double tol = 1e-9 * sig[0];
        const fsi_real *s = fld(&b, FSI_TLSPH_F_STRESS), *vm = fld(&b, FSI_TLSPH_F_VM);
        const fsi_real *u = fld(&b, FSI_TLSPH_F_DISP), *rho = fld(&b, FSI_TLSPH_F_RHO);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE), *X = fld(&b, FSI_TLSPH_F_REF);
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int k = 0; k < 9; k++) {
                assert_true(fabs(s[(size_t)i * 9 + k] - sig[k]) < tol);
            }
            assert_true(fabs(vm[i] - (sig[0] - sig[4])) < tol);
            assert_true(fabs(u[2 * i] - (e * X[2 * i] + c[0])) < 1e-13);
            assert_true(fabs(u[2 * i + 1] - c[1]) < 1e-13);
            assert_true(fabs(rho[i] - RHO0 / (1 + e)) < 1e-10 * RHO0);
            assert_true(dmg[i] == 0.0);
        }
        body_free(&b);
    }
}

/* An undeformed body with an initial stress S0 (symmetric 3x3): P = F S0 = S0 (in-plane part),
 * the output Cauchy stress is S0 (all 9 components, J = 1), the interior is in equilibrium
 * (depth >= 4, as in test_interior_equilibrium) while the surface is not. */
void test_prestress(void **state)
{
    (void)state;
    const fsi_real S0[9] = {2e5, 3e4, -1e4, 3e4, -1e5, 5e4, -1e4, 5e4, 7e4};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct fsi_tlsph_params p = params(FSI_KERNEL_CUBIC, FSI_MAT_SVK);
        memcpy(p.S0, S0, sizeof S0);
        struct body b;
        if (dim == 2) {
            body_make(&b, &p, 2, 10, 9, 1);
        } else {
            body_make(&b, &p, 3, 9, 9, 9);
        }
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *s = fld(&b, FSI_TLSPH_F_STRESS);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        const double tol = 1e-9 * 2e5, sc = acc_scale(&b, 2e5);
        fsi_real surf = 0;
        int n_in = 0;
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int r = 0; r < dim; r++) {
                for (int q = 0; q < dim; q++) {
                    assert_true(fabs(P[(size_t)i * dd + r * dim + q] - S0[r * 3 + q]) < tol);
                }
            }
            for (int k = 0; k < 9; k++) {
                assert_true(fabs(s[(size_t)i * 9 + k] - S0[k]) < tol);
            }
            const fsi_real ai = tu_norm(dim, a + (size_t)i * dim);
            if (depth(&b, i) >= 4) {
                assert_true(ai < 1e-8 * sc);
                n_in++;
            } else if (depth(&b, i) == 0) {
                surf = fmax(surf, ai);
            }
        }
        assert_int_equal(n_in, dim == 2 ? 2 : 1);
        assert_true(surf > 1e-2 * sc);
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b.t, &e);
        assert_true(fabs(e.strain) < 1e-9 * 2e5 * b.n * pow(DP, dim));
        /* homogeneous F = A: P = A (S_svk(E) + S0), energy N V0 (W(E) + S0 : E) */
        const fsi_real A2[4] = {1.03, 0.02, -0.015, 0.985};
        const fsi_real A3[9] = {1.02, 0.01, -0.005, 0.008, 0.99, 0.012, -0.01, 0.004, 1.015};
        const fsi_real *A = dim == 2 ? A2 : A3, c[3] = {0.01, 0.02, 0.03};
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        double F3[9], E[9], S[9], Pl[9], Pref[9];
        complete3(dim, A, F3);
        svk_ref(&p.mat, F3, E, S, Pl);
        for (int k = 0; k < 9; k++) {
            S[k] += S0[k];
        }
        mul3(F3, S, Pref);
        double W = 0.5 * p.mat.lambda * (E[0] + E[4] + E[8]) * (E[0] + E[4] + E[8]), pmax = 0;
        for (int k = 0; k < 9; k++) {
            W += p.mat.mu * E[k] * E[k] + S0[k] * E[k];
            pmax = fmax(pmax, fabs(Pref[k]));
        }
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int r = 0; r < dim; r++) {
                for (int q = 0; q < dim; q++) {
                    assert_true(fabs(P[(size_t)i * dd + r * dim + q] - Pref[r * 3 + q]) <
                                1e-10 * pmax);
                }
            }
        }
        fsi_tlsph_compute_energy(b.t, &e);
        const double Wtot = b.n * pow(DP, dim) * W;
        assert_true(fabs(e.strain - Wtot) < 1e-9 * fabs(Wtot));
        body_free(&b);
    }
}
