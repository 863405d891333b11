/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_rates.c - WCSPH, the rates: a fluid-fluid pair and a fluid
 * particle next to a moving wall particle recomputed by hand from docs/fluid_sph.md (both
 * kernels); the stages' kernel factors and the EOS's integer power against core/kernel.h and pow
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
#include "fluid_sph/wcsph_pair.h" /* the stages' pair terms */
#include "fluid_test.h"
#include "testutil.h"

/* Two fluid particles, then one fluid particle next to one moving wall particle; every rate is
 * recomputed here from the formulas (docs/fluid_sph.md) with core/kernel.h and the EOS, for
 * kernel @p kind (the stages are compiled once per kind). */
static void check_pairs(int kind)
{
    struct fsi_wcsph_params p = params(20.0);
    p.kernel = kind;
    p.alpha = 0.1;
    p.nu = 1e-3;
    p.p_b = 50.0;
    p.gravity[1] = -GRAV;
    p.resort_every = 0;
    const fsi_real h = p.h, r = 0.9 * h, eta2 = 0.01 * h * h;
    struct fsi_kernel ker = fsi_kernel_make(p.kernel, 2, h);
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    const fsi_real x[4] = {0, 0, 0.6 * r, 0.8 * r};
    struct fsi_particles *fl = tu_particle_set(2, 2, x, 0.1, 0);
    fsi_real *m = mass(fl), *v = vel(fl);
    m[1] = 0.095;
    const fsi_real vv[4] = {0.5, 0.4, -0.2, -0.1}, rr[2] = {1001.0, 998.0};
    memcpy(v, vv, sizeof vv);
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(&p, fl, NULL, &w), FSI_OK);
    memcpy(tu_field(fl, FSI_WCSPH_F_RHO), rr, sizeof rr);
    assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    {
        /* particle 0, neighbour 1: dx = x0 - x1, approaching (v01 . dx < 0) */
        const fsi_real dx[2] = {-0.6 * r, -0.8 * r}, dv[2] = {0.7, 0.5};
        const fsi_real f = fsi_kernel_dwdr(&ker, r) / r, vr = dv[0] * dx[0] + dv[1] * dx[1];
        assert_true(vr < 0 && f < 0);
        const fsi_real p0 = fsi_wcsph_eos_pressure(&eos, rr[0]);
        const fsi_real p1 = fsi_wcsph_eos_pressure(&eos, rr[1]);
        /* one neighbour: A is rank one, the renormalised gradient falls back to 0 */
        const fsi_real drho =
            m[1] * f * vr + p.delta * h * p.c0 * m[1] / rr[1] * f * (-2.0 * (rr[1] - rr[0]));
        const fsi_real mu = h * vr / (r * r + eta2);
        const fsi_real Pi = -p.alpha * p.c0 * mu / (0.5 * (rr[0] + rr[1]));
        const fsi_real coef = -m[1] * (p0 / (rr[0] * rr[0]) + p1 / (rr[1] * rr[1]) + Pi) * f;
        const fsi_real lam =
            m[1] * p.nu * (rr[0] + rr[1]) / (rr[0] * rr[1]) * r * r * f / (r * r + eta2);
        const fsi_real *a = tu_field(fl, FSI_WCSPH_F_ACC);
        const fsi_real *dr = tu_field(fl, FSI_WCSPH_F_DRHO);
        assert_close_rel(dr[0], drho, 1e-12);
        for (int d = 0; d < 2; d++) {
            const fsi_real ad = coef * dx[d] + lam * dv[d] + p.gravity[d];
            assert_close_rel(a[d], ad, 1e-12);
        }
        assert_close_rel(tu_field(fl, FSI_WCSPH_F_P)[1], p1, 1e-12);
        const fsi_real *g = tu_field(fl, FSI_WCSPH_F_GRADRHO);
        assert_true(g[0] == 0 && g[1] == 0);
    }
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);

    /* fluid particle above a moving wall particle */
    const fsi_real xf[2] = {0.1 * DP, 0.5 * DP}, xw[2] = {0.4 * DP, -0.5 * DP};
    fl = tu_particle_set(2, 1, xf, 0.1, 0);
    struct fsi_particles *wl = tu_particle_set(2, 1, xw, RHO0 * DP * DP, 7);
    const fsi_real vf[2] = {0.3, -0.6}, vw[2] = {0.1, 0.05}, aw[2] = {1.0, 2.0};
    memcpy(vel(fl), vf, sizeof vf);
    memcpy(vel(wl), vw, sizeof vw);
    assert_int_equal(fsi_wcsph_create(&p, fl, wl, &w), FSI_OK);
    memcpy(tu_field(wl, FSI_WCSPH_F_WALL_ACC), aw, sizeof aw);
    const fsi_real rho_f = 1003.0;
    tu_field(fl, FSI_WCSPH_F_RHO)[0] = rho_f;
    assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    {
        const fsi_real pf = fsi_wcsph_eos_pressure(&eos, rho_f);
        const fsi_real rwf[2] = {xw[0] - xf[0], xw[1] - xf[1]};
        /* single neighbour: W cancels, p_w = p_f + (g - a_w) . rho_f (x_w - x_f) */
        const fsi_real pw =
            pf + rho_f * ((p.gravity[0] - aw[0]) * rwf[0] + (p.gravity[1] - aw[1]) * rwf[1]);
        const fsi_real rw = fsi_wcsph_eos_density(&eos, pw);
        assert_close_rel(tu_field(wl, FSI_WCSPH_F_WALL_P)[0], pw, 1e-12);
        assert_close_rel(tu_field(wl, FSI_WCSPH_F_WALL_RHO)[0], rw, 1e-12);
        const fsi_real vext[2] = {2 * vw[0] - vf[0], 2 * vw[1] - vf[1]};
        for (int d = 0; d < 2; d++) {
            assert_close(tu_field(wl, FSI_WCSPH_F_WALL_VEXT)[d], vext[d], 1e-14);
        }
        const fsi_real dx[2] = {-rwf[0], -rwf[1]};
        const fsi_real rr2 = dx[0] * dx[0] + dx[1] * dx[1], rd = sqrt(rr2);
        const fsi_real f = fsi_kernel_dwdr(&ker, rd) / rd;
        const fsi_real ms = rw * RHO0 * DP * DP / RHO0;
        const fsi_real drho = ms * f * ((vf[0] - vw[0]) * dx[0] + (vf[1] - vw[1]) * dx[1]);
        const fsi_real dv[2] = {vf[0] - vext[0], vf[1] - vext[1]};
        const fsi_real vr = dv[0] * dx[0] + dv[1] * dx[1];
        assert_true(vr < 0); /* the extrapolated wall velocity approaches */
        const fsi_real mu = h * vr / (rr2 + eta2);
        const fsi_real Pi = -p.alpha * p.c0 * mu / (0.5 * (rho_f + rw));
        const fsi_real coef = -ms * (pf / (rho_f * rho_f) + pw / (rw * rw) + Pi) * f;
        const fsi_real lam = ms * p.nu * (rho_f + rw) / (rho_f * rw) * rr2 * f / (rr2 + eta2);
        assert_close_rel(tu_field(fl, FSI_WCSPH_F_DRHO)[0], drho, 1e-12);
        for (int d = 0; d < 2; d++) {
            const fsi_real ad = coef * dx[d] + lam * dv[d] + p.gravity[d];
            assert_close_rel(tu_field(fl, FSI_WCSPH_F_ACC)[d], ad, 1e-12);
        }
    }
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);
    fsi_particles_destroy(&wl);
}

void test_pairs(void **state)
{
    (void)state;
    check_pairs(FSI_KERNEL_WENDLAND_C2);
    check_pairs(FSI_KERNEL_CUBIC);
}

/* The stages' kernel factors (wcsph_impl.h) against core/kernel.h: W and f = W'/r for both kinds
 * in 2D and 3D, both exactly zero from 2h on (what lets a Verlet list carry entries beyond the
 * support), f finite at r = 0 with its limit there. */
void test_kernel_factors(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        for (int dim = 2; dim <= 3; dim++) {
            const fsi_real h = 1.3 * DP;
            const struct fsi_kernel k = fsi_kernel_make(kind, dim, h);
            const struct wcsph_kfac kf = wcsph_kfac_make(&k);
            const fsi_real f0 = wcsph_kernel_f(kind, &kf, 0.0);
            for (int s = 1; s <= 300; s++) {
                const fsi_real r = 2.5 * h * s / 300.0;
                const fsi_real w = fsi_kernel_w(&k, r), f = fsi_kernel_dwdr(&k, r) / r;
                assert_close(wcsph_kernel_w(kind, &kf, r), w, 1e-14 * k.norm);
                assert_close(wcsph_kernel_f(kind, &kf, r), f, 1e-13 * fabs(f0));
                if (r >= 2 * h) {
                    assert_true(wcsph_kernel_w(kind, &kf, r) == 0.0);
                    assert_true(wcsph_kernel_f(kind, &kf, r) == 0.0);
                }
            }
            assert_true(isfinite(f0) && f0 < 0);
            const fsi_real re = 1e-7 * h;
            assert_close(f0, fsi_kernel_dwdr(&k, re) / re, 1e-6 * fabs(f0));
            assert_close(wcsph_kernel_w(kind, &kf, 0.0), fsi_kernel_w(&k, 0.0), 1e-14 * k.norm);
        }
    }
    /* the exact clamp (the kernel's is core/kernel.h's, tests/unit/core) */
    assert_true(wcsph_neg(-0.3) == -0.3 && wcsph_neg(0.3) == 0.0 && wcsph_neg(0.0) == 0.0);
    /* the integer power of the EOS against pow */
    for (int n = 1; n <= 16; n++) {
        for (fsi_real s = 0.5; s < 2.0; s += 0.0137) {
            assert_close(fsi_wcsph_eos_ipow(s, n), pow(s, n), 1e-14 * pow(s, n));
        }
    }
    const struct fsi_wcsph_eos e7 = fsi_wcsph_eos_make(RHO0, 20.0, 7.0, 0.0);
    const struct fsi_wcsph_eos e75 = fsi_wcsph_eos_make(RHO0, 20.0, 7.5, 0.0);
    assert_int_equal(e7.n_gamma, 7);
    assert_int_equal(e75.n_gamma, 0);
}

/* The pair helpers of wcsph_pair.h, 2D and 3D: the gradient-sum layout is a permutation of
 * its WCSPH_NGSUM slots, a pair's terms land in it as (f dx_a) dx_b and (rho_j - rho_i) f dx_a
 * bit for bit, the matrix is -S symmetric, and the dot product sums from component 0. */
void test_pair_helpers(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int ng = WCSPH_NGSUM(dim);
        int seen[9] = {0};
        for (int a = 0; a < dim; a++) {
            for (int b = a; b < dim; b++) {
                const int q = wcsph_gsum_index(dim, a, b);
                assert_true(q >= 0 && q < ng - dim);
                seen[q]++;
            }
        }
        for (int q = 0; q < ng - dim; q++) {
            assert_int_equal(seen[q], 1);
        }
        const fsi_real xi[3] = {0.31, -0.17, 0.05}, xj[3] = {0.29, -0.13, 0.071};
        const fsi_real f = -3.7e4, rho_diff = 1.9;
        fsi_real dx[3], fdx[3], sums[9] = {0}, a_mat[9];
        wcsph_sub(dim, xi, xj, dx);
        wcsph_scale(dim, f, dx, fdx);
        wcsph_gsum_add_pair(dim, 1.0, fdx, xi, xj, rho_diff, sums);
        for (int a = 0; a < dim; a++) {
            assert_true(fdx[a] == f * (xi[a] - xj[a]));
            assert_true(sums[ng - dim + a] == rho_diff * fdx[a]);
            for (int b = a; b < dim; b++) {
                assert_true(sums[wcsph_gsum_index(dim, a, b)] == fdx[a] * dx[b]);
            }
        }
        wcsph_gsum_matrix(dim, sums, a_mat);
        for (int a = 0; a < dim; a++) {
            for (int b = 0; b < dim; b++) {
                const int lo = a < b ? a : b, hi = a < b ? b : a;
                assert_true(a_mat[a * dim + b] == -(fdx[lo] * dx[hi]));
            }
        }
        fsi_real dot = dx[0] * dx[0] + dx[1] * dx[1];
        if (dim == 3) {
            dot += dx[2] * dx[2];
        }
        assert_true(wcsph_dot(dim, dx, dx) == dot);
    }
}
