/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_stress_points.c - TLSPH, stress points (cell-centred
 * quadrature): count, exact energy under affine motion, no force under rigid motion, momentum
 * conserved, exclusive with fracture (program test_tlsph). */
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

/* Stress points sit at the centres of full lattice cells: (nx-1)(ny-1)(nz-1) of them in a box.
 * Their F is exact for affine motions and the quadrature weights sum to the body's volume, so
 * for x = A X + b the strain energy is N V0 W(A) exactly; a rigid motion gives no force; and a
 * random state conserves momentum and angular momentum to round-off. */
void test_stress_points(void **state)
{
    (void)state;
    uint64_t seed = 77;
    for (int dim = 2; dim <= 3; dim++) {
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
        p.stress_points = true;
        struct body b;
        body_make(&b, &p, dim, 9, 7, 5);
        const int nz = dim == 3 ? 4 : 1;
        assert_int_equal(fsi_tlsph_stress_point_count(b.t), 8 * 6 * nz);
        /* affine: energy = N V0 W(A) */
        const fsi_real A2[4] = {1.02, 0.03, -0.01, 0.97};
        const fsi_real A3[9] = {1.02, 0.03, 0.0, -0.01, 0.97, 0.02, 0.01, 0.0, 1.01};
        const fsi_real c[3] = {0.1, -0.2, 0.3};
        const fsi_real *A = dim == 2 ? A2 : A3;
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        double F3[9], E[9], S[9], P9[9];
        complete3(dim, A, F3);
        svk_ref(&p.mat, F3, E, S, P9);
        double trE = E[0] + E[4] + E[8], EE = 0;
        for (int k = 0; k < 9; k++) {
            EE += E[k] * E[k];
        }
        const double W = 0.5 * p.mat.lambda * trE * trE + p.mat.mu * EE;
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b.t, &e);
        const double V0 = pow(DP, dim);
        assert_true(fabs(e.strain - b.n * V0 * W) < 1e-10 * b.n * V0 * W);
        /* rigid rotation + translation: no force */
        const double ang = 0.5, co = cos(ang), si = sin(ang);
        const fsi_real R2[4] = {co, -si, si, co};
        const fsi_real R3[9] = {co, -si, 0, si, co, 0, 0, 0, 1};
        set_affine(&b, dim == 2 ? R2 : R3, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        assert_true(max_acc(&b) < 1e-9 * acc_scale(&b, YOUNG));
        /* random state: momentum and torque */
        fsi_real *x = pos(&b);
        const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
        for (fsi_idx i = 0; i < b.n * dim; i++) {
            x[i] = X[i] + 0.05 * DP * tu_lcg_srand1(&seed);
        }
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        double mom[3] = {0, 0, 0}, tq = 0, smom = 0, stq = 0;
        for (fsi_idx i = 0; i < b.n; i++) {
            double f[3] = {0, 0, 0};
            for (int d = 0; d < dim; d++) {
                f[d] = b.m * a[(size_t)i * dim + d];
                mom[d] += f[d];
            }
            tq += x[(size_t)i * dim] * f[1] - x[(size_t)i * dim + 1] * f[0];
            smom += tu_norm(3, f);
            stq += tu_norm(dim, x + (size_t)i * dim) * tu_norm(3, f);
        }
        assert_true(smom > 0);
        for (int d = 0; d < 3; d++) {
            assert_true(fabs(mom[d]) < 1e-12 * smom);
        }
        assert_true(fabs(tq) < 1e-10 * stq);
        body_free(&b);
    }
    /* stress points and fracture are exclusive */
    struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
    p.stress_points = true;
    p.crit_stretch = 0.1;
    struct body b;
    body_fill(&b, 2, 5, 5, 1);
    assert_int_equal(fsi_tlsph_create(&p, b.ps, &b.t), FSI_ERR_ARG);
    fsi_err_clear();
    fsi_particles_destroy(&b.ps);
}
