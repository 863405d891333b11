/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_equilibrium.c - WCSPH, fluid at rest (exactly zero rates
 * with p_b = 0, round-off with p_b > 0 in a closed box) and the hydrostatic column (interior
 * accelerations, Adami wall pressure, pressure probes) (program test_fluid_sph). */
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

/* Uniform density, zero velocity, no gravity. With p_b = 0 every pressure is 0 and every term
 * vanishes identically: the rates are exactly zero (open tank). With p_b > 0 in a closed box the
 * pressure term sums 2 p_b/rho0 sum_j V_j grad W over a full lattice support (walls fill it),
 * which vanishes by symmetry up to round-off. */
void test_rest(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int closed = 0; closed <= 1; closed++) {
            struct tank t;
            const int n = dim == 2 ? 12 : 6;
            tank_fill(&t, dim, n, n, n, true, closed, n * DP + 4 * DP);
            struct fsi_wcsph_params p = params(20.0);
            p.p_b = closed ? 1.0e4 : 0.0;
            p.nu = 1e-3;
            assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
            assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
            const fsi_real *a = tu_field(t.fl, FSI_WCSPH_F_ACC),
                           *dr = tu_field(t.fl, FSI_WCSPH_F_DRHO);
            const fsi_real scale = fmax(p.p_b, 1.0) / (RHO0 * p.h); /* a of one pair term */
            fsi_real amax = 0, dmax = 0;
            for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
                amax = fmax(amax, tu_norm(dim, a + (size_t)i * dim));
                dmax = fmax(dmax, fabs(dr[i]));
            }
            if (!closed) {
                assert_true(amax == 0 && dmax == 0);
            } else {
                assert_true(amax < 1e-12 * scale);
                assert_true(dmax == 0);
            }
            /* walls take p_b and rho0 */
            const fsi_real *pw = tu_field(t.wl, FSI_WCSPH_F_WALL_P);
            const fsi_real *rw = tu_field(t.wl, FSI_WCSPH_F_WALL_RHO);
            for (fsi_idx i = 0; i < t.wl->n_owned; i++) {
                assert_close(pw[i], p.p_b, 1e-9 * fmax(p.p_b, 1));
                assert_close(rw[i], RHO0, 1e-9);
            }
            printf("rest %dD %s: max|a| = %.3g (scale %.3g), max|drho| = %.3g\n", dim,
                   closed ? "closed, p_b = 1e4" : "open, p_b = 0", amax, scale, dmax);
            tank_free(&t);
        }
    }
}

/* 20 x 40 fluid particles on a three-layer bottom with side walls, gravity, density from the
 * exact hydrostatic Tait profile, v = 0. */
void test_hydrostatic(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 20, 40, 1, true, false, 45 * DP);
    const fsi_real H = t.H, W = t.W;
    struct fsi_wcsph_params p = params(10.0 * sqrt(GRAV * H));
    p.gravity[1] = -GRAV;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
    set_hydrostatic(&t, &p);
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    /* accelerations away from the free surface (depth > 2h) */
    const fsi_real *x = pos(t.fl), *a = tu_field(t.fl, FSI_WCSPH_F_ACC);
    fsi_real asum = 0, amax = 0, asurf = 0;
    int nin = 0, nsurf = 0;
    for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
        const fsi_real an = tu_norm(2, a + 2 * (size_t)i);
        if (H - x[2 * (size_t)i + 1] > 2 * p.h) {
            asum += an;
            amax = fmax(amax, an);
            nin++;
        } else {
            asurf += an;
            nsurf++;
        }
    }
    printf("hydrostatic t = 0: interior mean |a|/g = %.4f, max %.4f (%d particles); top 2h mean "
           "%.4f\n",
           asum / nin / GRAV, amax / GRAV, nin, asurf / nsurf / GRAV);
    assert_true(asum / nin < 0.05 * GRAV);
    /* Adami wall pressure on the bottom layers (away from the corners) */
    const fsi_real *xw = pos(t.wl), *pw = tu_field(t.wl, FSI_WCSPH_F_WALL_P);
    fsi_real p1 = 0, p2 = 0, e1 = 0;
    int n1 = 0, n2 = 0;
    for (fsi_idx i = 0; i < t.wl->n_owned; i++) {
        const fsi_real xi = xw[2 * (size_t)i], yi = xw[2 * (size_t)i + 1];
        if (xi < 2 * p.h || xi > W - 2 * p.h) {
            continue;
        }
        if (fabs(yi + 0.5 * DP) < 1e-9) {
            p1 += pw[i];
            e1 +=
                fsi_wcsph_eos_pressure(&eos, fsi_wcsph_eos_hydrostatic_density(&eos, GRAV, H - yi));
            n1++;
        } else if (fabs(yi + 1.5 * DP) < 1e-9) {
            p2 += pw[i];
            n2++;
        }
    }
    assert_true(n1 > 0 && n2 == n1);
    p1 /= n1;
    p2 /= n2;
    e1 /= n1;
    const fsi_real pref = RHO0 * GRAV * H, psurf = 1.5 * p1 - 0.5 * p2;
    printf("hydrostatic wall: first layer p/(rho0 g H) = %.4f (exact at its depth %.4f, "
           "ratio %.4f), at y = 0 (from two layers) %.4f\n",
           p1 / pref, e1 / pref, p1 / e1, psurf / pref);
    assert_true(fabs(p1 / e1 - 1) < 0.02);
    assert_true(fabs(p1 / pref - 1) < 0.02);
    assert_true(fabs(psurf / pref - 1) < 0.02);
    /* pressure probes */
    const fsi_real probes[3][2] = {{0.5 * W, 0.5 * H}, {0.3 * W, 0.2 * H}, {0.5 * W, 0.9 * H}};
    for (int k = 0; k < 3; k++) {
        const fsi_real pp = fsi_wcsph_probe_pressure(t.w, probes[k]);
        const fsi_real pe = fsi_wcsph_eos_pressure(
            &eos, fsi_wcsph_eos_hydrostatic_density(&eos, GRAV, H - probes[k][1]));
        printf("hydrostatic probe (%.3f, %.3f): p = %.2f Pa, hydrostatic %.2f (rel %.2e)\n",
               probes[k][0], probes[k][1], pp, pe, pp / pe - 1);
        assert_true(fabs(pp / pe - 1) < 0.02);
    }
    const fsi_real far[2] = {0.5 * W, H + 3 * p.h};
    assert_true(fsi_wcsph_probe_pressure(t.w, far) == 0.0);
    tank_free(&t);
}
