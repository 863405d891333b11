/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_conservation.c - WCSPH, exact invariants of the pair terms:
 * momentum, angular momentum (nu = 0) and the delta-SPH volume-weighted density, 2D and 3D
 * (program test_fluid_sph). */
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
#include "core/geometry.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "fluid_sph/wcsph.h"
#include "fluid_sph/wcsph_eos.h"
#include "fluid_sph/wcsph_impl.h" /* the stages' kernel factors */
#include "fluid_test.h"
#include "testutil.h"

/* A jittered lattice with random density and velocity, no walls and no gravity.
 * Momentum: every fluid-fluid term of m_i a_i is m_i m_j c_ij grad_i W_ij with c_ij = c_ji
 * (pressure, artificial viscosity) or m_i m_j k_ij v_ij with k_ij = k_ji (Morris), and
 * grad_i W_ij = -grad_j W_ji, v_ij = -v_ji: sum_i m_i a_i = 0. Pressure and artificial viscosity
 * are central (along x_ij), so with nu = 0 also sum_i x_i x m_i a_i = 0.
 * delta-SPH: psi_ij = 2 (rho_j - rho_i) x_ji / r^2 - (G_i + G_j) is symmetric in (i, j) (both
 * factors of the first part change sign), grad_i W_ij antisymmetric, so the pair term
 * V_i V_j psi_ij . grad_i W_ij is antisymmetric and D_i = delta h c0 sum_j V_j psi_ij . grad W
 * satisfies sum_i V_i D_i = 0 (V_i = m_i/rho_i): the diffusion only moves "volume-weighted
 * density" between particles. With v = 0 the continuity rate is D_i alone. The continuity term
 * m_j v_ij . grad_i W_ij itself is symmetric and conserves nothing. */
void test_conservation(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int pass = 0; pass < 3; pass++) {
            /* pass 0: full model, momentum; 1: nu = 0, angular momentum; 2: v = 0, delta-SPH
             * (both forms) */
            for (int form = 0; form < (pass == 2 ? 2 : 1); form++) {
                struct tank t;
                const int n = dim == 2 ? 14 : 7;
                tank_fill(&t, dim, n, n, n, false, false, 0);
                struct fsi_wcsph_params p = params(20.0);
                p.alpha = 0.1;
                p.nu = pass == 0 ? 1e-2 : 0.0;
                p.p_b = 100.0;
                p.delta_form = form;
                assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
                fsi_real *x = pos(t.fl), *v = vel(t.fl), *m = mass(t.fl);
                fsi_real *rho = tu_field(t.fl, FSI_WCSPH_F_RHO);
                const fsi_idx nf = t.fl->n_owned;
                for (fsi_idx i = 0; i < nf; i++) {
                    for (int d = 0; d < dim; d++) {
                        x[(size_t)i * dim + d] += 0.2 * DP * tu_srand1();
                        v[(size_t)i * dim + d] = pass == 2 ? 0.0 : tu_srand1();
                    }
                    rho[i] = RHO0 * (1.0 + 0.02 * tu_srand1());
                    m[i] *= 1.0 + 0.1 * tu_srand1();
                }
                assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
                const fsi_real *a = tu_field(t.fl, FSI_WCSPH_F_ACC),
                               *dr = tu_field(t.fl, FSI_WCSPH_F_DRHO);
                double mom[3] = {0, 0, 0}, smom = 0, tq[3] = {0, 0, 0}, stq = 0, vd = 0, svd = 0;
                for (fsi_idx i = 0; i < nf; i++) {
                    double f[3] = {0, 0, 0}, xi[3] = {0, 0, 0};
                    for (int d = 0; d < dim; d++) {
                        f[d] = m[i] * a[(size_t)i * dim + d];
                        xi[d] = x[(size_t)i * dim + d];
                        mom[d] += f[d];
                    }
                    tq[0] += xi[1] * f[2] - xi[2] * f[1];
                    tq[1] += xi[2] * f[0] - xi[0] * f[2];
                    tq[2] += xi[0] * f[1] - xi[1] * f[0];
                    smom += tu_norm(3, f);
                    stq += tu_norm(3, xi) * tu_norm(3, f);
                    vd += m[i] / rho[i] * dr[i];
                    svd += fabs(m[i] / rho[i] * dr[i]);
                }
                if (pass < 2) {
                    assert_true(smom > 0);
                    const double rel = tu_norm(3, mom) / smom;
                    printf("conservation %dD nu = %g: |sum m a| / sum |m a| = %.3g", dim, p.nu,
                           rel);
                    assert_true(rel < 1e-12);
                    if (pass == 1) {
                        const double relt = tu_norm(3, tq) / stq;
                        printf(", |sum x x m a| / sum |x||m a| = %.3g", relt);
                        assert_true(relt < 1e-12);
                    }
                    printf("\n");
                } else {
                    assert_true(svd > 0);
                    printf("conservation %dD delta (%s): |sum V drho| / sum |V drho| = %.3g\n", dim,
                           form == 0 ? "Antuono" : "Molteni", fabs(vd) / svd);
                    assert_true(fabs(vd) < 1e-12 * svd);
                }
                tank_free(&t);
            }
        }
    }
}
