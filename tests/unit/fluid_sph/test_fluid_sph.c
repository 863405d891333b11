/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_sph.c - the WCSPH fluid with Adami walls (fluid_sph/wcsph.h).
 *
 * Sets are built as the app would build them: lattices from fsi_lattice_fill (spacing DP,
 * points at (k + 1/2) DP), h = 1.3 DP, fluid mass rho dp^dim, wall mass rho0 dp^dim. Expected
 * values come from the formulas in docs/fluid_sph.md evaluated by hand in this file, from O(N^2)
 * loops, or from exact invariants (pair antisymmetry). The last test integrates a hydrostatic
 * tank with kick-drift-kick. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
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

#define DP 0.01
#define HFAC 1.3
#define RHO0 1000.0
#define GRAV 9.81

/* ---- helpers --------------------------------------------------------------------------------- */

static void check_close(double a, double b, double tol, const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        fail_msg("%s:%d: %.17g differs from %.17g by more than %.3g", file, line, a, b, tol);
    }
}
#define assert_close(a, b, tol) check_close((a), (b), (tol), __FILE__, __LINE__)

static uint64_t rng_state = 88172645463325252ull;

static double urand(void) /* xorshift64, uniform in [0, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static double srand1(void) /* uniform in [-1, 1) */
{
    return 2.0 * urand() - 1.0;
}

static struct fsi_wcsph_params params(fsi_real c0)
{
    struct fsi_wcsph_params p;
    fsi_wcsph_params_default(&p);
    p.dp = DP;
    p.h = HFAC * DP;
    p.rho0 = RHO0;
    p.c0 = c0;
    return p;
}

/* A set of @p n points @p x (interleaved) with mass @p m each and gid = gid0 + i. */
static struct fsi_particles *make_set(int dim, const fsi_real *x, fsi_idx n, fsi_real m,
                                      fsi_gid gid0)
{
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(dim, n, &ps), FSI_OK);
    assert_int_equal(fsi_particles_add(ps, n, NULL), FSI_OK);
    if (n > 0) {
        memcpy(fsi_particles_real(ps, ps->f_x), x, sizeof(fsi_real) * (size_t)n * dim);
    }
    fsi_real *mm = fsi_particles_real(ps, ps->f_m);
    fsi_gid *g = fsi_particles_gid(ps, ps->f_gid);
    for (fsi_idx i = 0; i < n; i++) {
        mm[i] = m;
        g[i] = gid0 + i;
    }
    return ps;
}

static fsi_real *fld(const struct fsi_particles *ps, const char *name)
{
    int id = fsi_particles_find(ps, name);
    assert_true(id >= 0);
    return fsi_particles_real(ps, id);
}

static fsi_real *pos(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_x);
}

static fsi_real *vel(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_v);
}

static fsi_real *mass(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_m);
}

static fsi_real vnorm(int dim, const fsi_real *a)
{
    fsi_real s = 0;
    for (int d = 0; d < dim; d++) {
        s += a[d] * a[d];
    }
    return sqrt(s);
}

static fsi_real dpow(int dim)
{
    return dim == 2 ? DP * DP : DP * DP * DP;
}

/* A fluid block of nx x ny (x nz) lattice points on [0, n DP] and, optionally, walls of three
 * layers around it: bottom and sides up to wall_top (open top), or closed (lid) when closed. */
struct tank {
    int dim;
    int nk[3];
    fsi_real W, H; /* fluid width and depth [m] */
    struct fsi_particles *fl, *wl;
    fsi_wcsph *w;
};

static void tank_fill(struct tank *t, int dim, int nx, int ny, int nz, bool walls, bool closed,
                      fsi_real wall_top)
{
    memset(t, 0, sizeof *t);
    t->dim = dim;
    t->nk[0] = nx;
    t->nk[1] = ny;
    t->nk[2] = dim == 3 ? nz : 1;
    t->W = nx * DP;
    t->H = ny * DP;
    const fsi_real Z = nz * DP, L = 3 * DP, origin[3] = {0.5 * DP, 0.5 * DP, 0.5 * DP};
    struct fsi_shape box = {.kind = FSI_SHAPE_BOX, .a = {0, 0, 0}, .b = {t->W, t->H, Z}};
    fsi_real *x = NULL;
    fsi_idx n = 0;
    assert_int_equal(fsi_lattice_fill(dim, DP, &box, 1, origin, &x, &n), FSI_OK);
    assert_int_equal(n, t->nk[0] * t->nk[1] * t->nk[2]);
    t->fl = make_set(dim, x, n, RHO0 * dpow(dim), 0);
    fsi_free(x);
    if (!walls) {
        return;
    }
    const fsi_real top = closed ? t->H + L : wall_top;
    struct fsi_shape sh[2] = {
        {.kind = FSI_SHAPE_BOX, .a = {-L, -L, dim == 3 ? -L : 0}, .b = {t->W + L, top, Z + L}},
        {.kind = FSI_SHAPE_BOX,
         .subtract = true,
         .a = {0, 0, 0},
         .b = {t->W, closed ? t->H : top + 1.0, Z}},
    };
    if (dim == 2) {
        sh[0].b[2] = 0;
        sh[1].b[2] = 0;
    }
    assert_int_equal(fsi_lattice_fill(dim, DP, sh, 2, origin, &x, &n), FSI_OK);
    assert_true(n > 0);
    t->wl = make_set(dim, x, n, RHO0 * dpow(dim), 1000000);
    fsi_free(x);
}

static void tank_free(struct tank *t)
{
    fsi_wcsph_destroy(&t->w);
    assert_null(t->w);
    fsi_wcsph_destroy(&t->w); /* NULL-safe */
    fsi_wcsph_destroy(NULL);
    fsi_particles_destroy(&t->fl);
    fsi_particles_destroy(&t->wl);
}

/* Hydrostatic initial state: rho from the exact Tait profile at depth H - y, m = rho dp^dim. */
static void set_hydrostatic(struct tank *t, const struct fsi_wcsph_params *p)
{
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p->rho0, p->c0, p->gamma, p->p_b);
    const fsi_real *x = pos(t->fl);
    fsi_real *rho = fld(t->fl, FSI_WCSPH_F_RHO), *m = mass(t->fl);
    for (fsi_idx i = 0; i < t->fl->n_owned; i++) {
        rho[i] = fsi_wcsph_eos_hydrostatic_density(&eos, GRAV, t->H - x[(size_t)i * t->dim + 1]);
        m[i] = rho[i] * dpow(t->dim);
    }
}

/* ---- equation of state ---------------------------------------------------------------------- */

static void test_eos(void **state)
{
    (void)state;
    const fsi_real gammas[2] = {7.0, 1.0};
    for (int k = 0; k < 2; k++) {
        struct fsi_wcsph_eos e = fsi_wcsph_eos_make(RHO0, 20.0, gammas[k], 1234.5);
        assert_close(e.B, RHO0 * 400.0 / gammas[k], 1e-9);
        assert_close(fsi_wcsph_eos_pressure(&e, RHO0), 1234.5, 1e-9);
        assert_close(fsi_wcsph_eos_sound_speed(&e, RHO0), 20.0, 1e-12);
        assert_close(fsi_wcsph_eos_energy(&e, RHO0), 0.0, 1e-12);
        for (fsi_real rho = 950; rho <= 1050; rho += 12.5) {
            const fsi_real p = fsi_wcsph_eos_pressure(&e, rho);
            assert_close(fsi_wcsph_eos_density(&e, p), rho, 1e-10 * rho);
            /* c^2 = dp/drho and de/drho = p/rho^2, by central differences */
            const fsi_real eps = 1e-3;
            const fsi_real dpdr =
                (fsi_wcsph_eos_pressure(&e, rho + eps) - fsi_wcsph_eos_pressure(&e, rho - eps)) /
                (2 * eps);
            const fsi_real c = fsi_wcsph_eos_sound_speed(&e, rho);
            assert_close(dpdr, c * c, 1e-6 * c * c);
            const fsi_real dedr =
                (fsi_wcsph_eos_energy(&e, rho + eps) - fsi_wcsph_eos_energy(&e, rho - eps)) /
                (2 * eps);
            assert_close(dedr, p / (rho * rho), 1e-6 * fabs(p / (rho * rho)) + 1e-12);
        }
        /* hydrostatic profile: rho(0) = rho0 and dp/dz = rho g (z = depth) */
        assert_close(fsi_wcsph_eos_hydrostatic_density(&e, GRAV, 0), RHO0, 1e-12);
        for (fsi_real z = 0.1; z < 2.0; z += 0.3) {
            const fsi_real dz = 1e-4;
            const fsi_real pp =
                fsi_wcsph_eos_pressure(&e, fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z + dz));
            const fsi_real pm =
                fsi_wcsph_eos_pressure(&e, fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z - dz));
            const fsi_real rho = fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z);
            assert_close((pp - pm) / (2 * dz), rho * GRAV, 1e-6 * rho * GRAV);
        }
    }
    /* the inverse clamps strong tension to a small positive density */
    struct fsi_wcsph_eos e = fsi_wcsph_eos_make(RHO0, 20.0, 7.0, 0.0);
    const fsi_real rmin = fsi_wcsph_eos_density(&e, -10 * e.B);
    assert_true(rmin > 0 && rmin < 0.2 * RHO0);
    /* the model's c0 is the EOS's: B = rho0 c0^2 / gamma */
    struct fsi_wcsph_params p = params(30.0);
    struct fsi_wcsph_eos e2 = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    assert_close(e2.B, RHO0 * 900.0 / 7.0, 1e-9);
}

/* ---- hand-computed pairs -------------------------------------------------------------------- */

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
    struct fsi_particles *fl = make_set(2, x, 2, 0.1, 0);
    fsi_real *m = mass(fl), *v = vel(fl);
    m[1] = 0.095;
    const fsi_real vv[4] = {0.5, 0.4, -0.2, -0.1}, rr[2] = {1001.0, 998.0};
    memcpy(v, vv, sizeof vv);
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(&p, fl, NULL, &w), FSI_OK);
    memcpy(fld(fl, FSI_WCSPH_F_RHO), rr, sizeof rr);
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
        const fsi_real *a = fld(fl, FSI_WCSPH_F_ACC);
        const fsi_real *dr = fld(fl, FSI_WCSPH_F_DRHO);
        assert_close(dr[0], drho, 1e-12 * fabs(drho));
        for (int d = 0; d < 2; d++) {
            const fsi_real ad = coef * dx[d] + lam * dv[d] + p.gravity[d];
            assert_close(a[d], ad, 1e-12 * fabs(ad));
        }
        assert_close(fld(fl, FSI_WCSPH_F_P)[1], p1, 1e-12 * fabs(p1));
        const fsi_real *g = fld(fl, FSI_WCSPH_F_GRADRHO);
        assert_true(g[0] == 0 && g[1] == 0);
    }
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);

    /* fluid particle above a moving wall particle */
    const fsi_real xf[2] = {0.1 * DP, 0.5 * DP}, xw[2] = {0.4 * DP, -0.5 * DP};
    fl = make_set(2, xf, 1, 0.1, 0);
    struct fsi_particles *wl = make_set(2, xw, 1, RHO0 * DP * DP, 7);
    const fsi_real vf[2] = {0.3, -0.6}, vw[2] = {0.1, 0.05}, aw[2] = {1.0, 2.0};
    memcpy(vel(fl), vf, sizeof vf);
    memcpy(vel(wl), vw, sizeof vw);
    assert_int_equal(fsi_wcsph_create(&p, fl, wl, &w), FSI_OK);
    memcpy(fld(wl, FSI_WCSPH_F_WALL_ACC), aw, sizeof aw);
    const fsi_real rho_f = 1003.0;
    fld(fl, FSI_WCSPH_F_RHO)[0] = rho_f;
    assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    {
        const fsi_real pf = fsi_wcsph_eos_pressure(&eos, rho_f);
        const fsi_real rwf[2] = {xw[0] - xf[0], xw[1] - xf[1]};
        /* single neighbour: W cancels, p_w = p_f + (g - a_w) . rho_f (x_w - x_f) */
        const fsi_real pw =
            pf + rho_f * ((p.gravity[0] - aw[0]) * rwf[0] + (p.gravity[1] - aw[1]) * rwf[1]);
        const fsi_real rw = fsi_wcsph_eos_density(&eos, pw);
        assert_close(fld(wl, FSI_WCSPH_F_WALL_P)[0], pw, 1e-12 * fabs(pw));
        assert_close(fld(wl, FSI_WCSPH_F_WALL_RHO)[0], rw, 1e-12 * fabs(rw));
        const fsi_real vext[2] = {2 * vw[0] - vf[0], 2 * vw[1] - vf[1]};
        for (int d = 0; d < 2; d++) {
            assert_close(fld(wl, FSI_WCSPH_F_WALL_VEXT)[d], vext[d], 1e-14);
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
        assert_close(fld(fl, FSI_WCSPH_F_DRHO)[0], drho, 1e-12 * fabs(drho));
        for (int d = 0; d < 2; d++) {
            const fsi_real ad = coef * dx[d] + lam * dv[d] + p.gravity[d];
            assert_close(fld(fl, FSI_WCSPH_F_ACC)[d], ad, 1e-12 * fabs(ad));
        }
    }
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);
    fsi_particles_destroy(&wl);
}

static void test_pairs(void **state)
{
    (void)state;
    check_pairs(FSI_KERNEL_WENDLAND_C2);
    check_pairs(FSI_KERNEL_CUBIC);
}

/* The stages' kernel factors (wcsph_impl.h) against core/kernel.h: W and f = W'/r for both kinds
 * in 2D and 3D, both exactly zero from 2h on (what lets a Verlet list carry entries beyond the
 * support), f finite at r = 0 with its limit there. */
static void test_kernel_factors(void **state)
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

/* ---- fluid at rest -------------------------------------------------------------------------- */

/* Uniform density, zero velocity, no gravity. With p_b = 0 every pressure is 0 and every term
 * vanishes identically: the rates are exactly zero (open tank). With p_b > 0 in a closed box the
 * pressure term sums 2 p_b/rho0 sum_j V_j grad W over a full lattice support (walls fill it),
 * which vanishes by symmetry up to round-off. */
/* The pair helpers of wcsph_pair.h, 2D and 3D: the gradient-sum layout is a permutation of
 * its WCSPH_NGSUM slots, a pair's terms land in it as (f dx_a) dx_b and (rho_j - rho_i) f dx_a
 * bit for bit, the matrix is -S symmetric, and the dot product sums from component 0. */
static void test_pair_helpers(void **state)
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

static void test_rest(void **state)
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
            const fsi_real *a = fld(t.fl, FSI_WCSPH_F_ACC), *dr = fld(t.fl, FSI_WCSPH_F_DRHO);
            const fsi_real scale = fmax(p.p_b, 1.0) / (RHO0 * p.h); /* a of one pair term */
            fsi_real amax = 0, dmax = 0;
            for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
                amax = fmax(amax, vnorm(dim, a + (size_t)i * dim));
                dmax = fmax(dmax, fabs(dr[i]));
            }
            if (!closed) {
                assert_true(amax == 0 && dmax == 0);
            } else {
                assert_true(amax < 1e-12 * scale);
                assert_true(dmax == 0);
            }
            /* walls take p_b and rho0 */
            const fsi_real *pw = fld(t.wl, FSI_WCSPH_F_WALL_P);
            const fsi_real *rw = fld(t.wl, FSI_WCSPH_F_WALL_RHO);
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

/* ---- conservation --------------------------------------------------------------------------- */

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
static void test_conservation(void **state)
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
                fsi_real *rho = fld(t.fl, FSI_WCSPH_F_RHO);
                const fsi_idx nf = t.fl->n_owned;
                for (fsi_idx i = 0; i < nf; i++) {
                    for (int d = 0; d < dim; d++) {
                        x[(size_t)i * dim + d] += 0.2 * DP * srand1();
                        v[(size_t)i * dim + d] = pass == 2 ? 0.0 : srand1();
                    }
                    rho[i] = RHO0 * (1.0 + 0.02 * srand1());
                    m[i] *= 1.0 + 0.1 * srand1();
                }
                assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
                const fsi_real *a = fld(t.fl, FSI_WCSPH_F_ACC), *dr = fld(t.fl, FSI_WCSPH_F_DRHO);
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
                    smom += vnorm(3, f);
                    stq += vnorm(3, xi) * vnorm(3, f);
                    vd += m[i] / rho[i] * dr[i];
                    svd += fabs(m[i] / rho[i] * dr[i]);
                }
                if (pass < 2) {
                    assert_true(smom > 0);
                    const double rel = vnorm(3, mom) / smom;
                    printf("conservation %dD nu = %g: |sum m a| / sum |m a| = %.3g", dim, p.nu,
                           rel);
                    assert_true(rel < 1e-12);
                    if (pass == 1) {
                        const double relt = vnorm(3, tq) / stq;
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

/* ---- hydrostatic column --------------------------------------------------------------------- */

/* 20 x 40 fluid particles on a three-layer bottom with side walls, gravity, density from the
 * exact hydrostatic Tait profile, v = 0. */
static void test_hydrostatic(void **state)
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
    const fsi_real *x = pos(t.fl), *a = fld(t.fl, FSI_WCSPH_F_ACC);
    fsi_real asum = 0, amax = 0, asurf = 0;
    int nin = 0, nsurf = 0;
    for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
        const fsi_real an = vnorm(2, a + 2 * (size_t)i);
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
    const fsi_real *xw = pos(t.wl), *pw = fld(t.wl, FSI_WCSPH_F_WALL_P);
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

/* ---- neighbour lists ------------------------------------------------------------------------ */

static int cmp_idx(const void *a, const void *b)
{
    const fsi_idx x = *(const fsi_idx *)a, y = *(const fsi_idx *)b;
    return (x > y) - (x < y);
}

/* The list equals an O(N^2) search within @p rc, as sets (the order within a list is not
 * specified). */
static void check_list(const struct fsi_nlist *nl, int dim, const fsi_real *xa, fsi_idx na,
                       const fsi_real *xb, fsi_idx nb, fsi_real rc, bool self)
{
    assert_non_null(nl);
    assert_int_equal(nl->n, na);
    fsi_idx *ref = malloc(sizeof(fsi_idx) * (size_t)(nb > 0 ? nb : 1));
    fsi_idx *got = malloc(sizeof(fsi_idx) * (size_t)(nb > 0 ? nb : 1));
    assert_non_null(ref);
    assert_non_null(got);
    int64_t total = 0;
    for (fsi_idx i = 0; i < na; i++) {
        fsi_idx m = 0;
        for (fsi_idx j = 0; j < nb; j++) {
            if (self && j == i) {
                continue;
            }
            fsi_real r2 = 0;
            for (int d = 0; d < dim; d++) {
                const fsi_real dx = xa[(size_t)i * dim + d] - xb[(size_t)j * dim + d];
                r2 += dx * dx;
            }
            if (r2 < rc * rc) {
                ref[m++] = j;
            }
        }
        const fsi_idx k0 = nl->offset[i], n_i = nl->offset[i + 1] - k0;
        assert_int_equal(n_i, m);
        memcpy(got, nl->nbr + k0, sizeof(fsi_idx) * (size_t)m);
        qsort(got, (size_t)m, sizeof(fsi_idx), cmp_idx);
        for (fsi_idx k = 0; k < m; k++) {
            assert_int_equal(got[k], ref[k]);
        }
        total += m;
    }
    assert_int_equal(nl->offset[na], total);
    free(ref);
    free(got);
}

static void test_nlist(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const fsi_idx nf = dim == 2 ? 400 : 500, nw = dim == 2 ? 150 : 200;
        const fsi_real Lb = dim == 2 ? 0.2 : 0.08;
        fsi_real *xf = calloc((size_t)nf * dim, sizeof(fsi_real));
        fsi_real *xw = calloc((size_t)nw * dim, sizeof(fsi_real));
        assert_non_null(xf);
        assert_non_null(xw);
        for (fsi_idx i = 0; i < nf * dim; i++) {
            xf[i] = Lb * urand();
        }
        for (fsi_idx i = 0; i < nw; i++) {
            for (int d = 0; d < dim; d++) {
                xw[(size_t)i * dim + d] = (1.2 * urand() - 0.1) * Lb;
            }
            xw[(size_t)i * dim + 1] = -0.02 * urand(); /* a slab below the fluid */
        }
        struct fsi_particles *fl = make_set(dim, xf, nf, RHO0 * dpow(dim), 0);
        struct fsi_particles *wl = make_set(dim, xw, nw, RHO0 * dpow(dim), 5000);
        free(xf);
        free(xw);
        struct fsi_wcsph_params p = params(20.0);
        p.resort_every = 1; /* the lists are of the re-sorted set */
        fsi_wcsph *w = NULL;
        assert_int_equal(fsi_wcsph_create(&p, fl, wl, &w), FSI_OK);
        assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
        const fsi_real rc = (2 + p.skin) * p.h; /* Verlet lists, built at this first call */
        check_list(fsi_wcsph_get_nlist(w, FSI_WCSPH_LIST_FF), dim, pos(fl), nf, pos(fl), nf, rc,
                   true);
        check_list(fsi_wcsph_get_nlist(w, FSI_WCSPH_LIST_FW), dim, pos(fl), nf, pos(wl), nw, rc,
                   false);
        check_list(fsi_wcsph_get_nlist(w, FSI_WCSPH_LIST_WF), dim, pos(wl), nw, pos(fl), nf, rc,
                   false);
        assert_null(fsi_wcsph_get_nlist(w, 7));
        const struct fsi_wcsph_stats *st = fsi_wcsph_get_stats(w);
        assert_int_equal(st->n_ff, fsi_wcsph_get_nlist(w, FSI_WCSPH_LIST_FF)->offset[nf]);
        assert_int_equal(st->n_fw, fsi_wcsph_get_nlist(w, FSI_WCSPH_LIST_FW)->offset[nf]);
        assert_true(st->n_ff > 0 && st->n_fw > 0);
        assert_int_equal(st->n_sorts, 1);
        assert_true(fsi_wcsph_bytes(w) > 0);
        printf("nlist %dD: %lld fluid-fluid and %lld fluid-wall entries match O(N^2)\n", dim,
               (long long)st->n_ff, (long long)st->n_fw);
        fsi_wcsph_destroy(&w);
        fsi_particles_destroy(&fl);
        fsi_particles_destroy(&wl);
    }
}

/* ---- Verlet lists ---------------------------------------------------------------------------- */

/* A persistent model (default skin, re-sort every 4 calls) follows a random walk of the fluid
 * and two shifts of the walls. At every call its rates equal those of a fresh model built on a
 * copy of the sets (lists exact at the current positions) to round-off, and it rebuilds its
 * lists exactly when some particle has moved more than skin h / 2 since the last build (tracked
 * here by gid, as the re-sorts permute the fluid) or when the fluid set grows. */
static void test_verlet(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        struct tank t;
        tank_fill(&t, dim, dim == 2 ? 14 : 6, dim == 2 ? 12 : 6, 6, true, false, 10 * DP);
        struct fsi_wcsph_params p = params(20.0);
        p.alpha = 0.1;
        p.nu = 1e-3;
        p.gravity[1] = -GRAV;
        p.resort_every = 4;
        assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
        fsi_idx nf = t.fl->n_owned;
        const fsi_idx nw = t.wl->n_owned;
        fsi_real *v = vel(t.fl), *m = mass(t.fl), *rho = fld(t.fl, FSI_WCSPH_F_RHO);
        for (fsi_idx i = 0; i < nf; i++) {
            for (int d = 0; d < dim; d++) {
                v[(size_t)i * dim + d] = srand1();
            }
            rho[i] = RHO0 * (1.0 + 0.02 * srand1());
            m[i] *= 1.0 + 0.1 * srand1();
        }
        const fsi_real h = p.h, half_skin = 0.5 * p.skin * h;
        fsi_real *xb = calloc((size_t)(nf + 1) * dim, sizeof(fsi_real)); /* by gid */
        fsi_real *xbw = calloc((size_t)nw * dim, sizeof(fsi_real));
        assert_non_null(xb);
        assert_non_null(xbw);
        int64_t builds = 0, expected = 0;
        const int ncall = 40;
        for (int call = 0; call < ncall; call++) {
            fsi_real *x = pos(t.fl), *xw = pos(t.wl);
            const fsi_gid *gid = fsi_particles_gid(t.fl, t.fl->f_gid);
            if (call == ncall - 5) { /* a new fluid particle: the sets changed, rebuild */
                assert_int_equal(fsi_particles_add(t.fl, 1, NULL), FSI_OK);
                x = pos(t.fl);
                gid = fsi_particles_gid(t.fl, t.fl->f_gid);
                fsi_gid *g = fsi_particles_gid(t.fl, t.fl->f_gid);
                g[nf] = nf;
                for (int d = 0; d < dim; d++) {
                    x[(size_t)nf * dim + d] = 0.5 * t.W;
                    vel(t.fl)[(size_t)nf * dim + d] = 0;
                }
                x[(size_t)nf * dim + 1] = 0.5 * t.H + 0.25 * DP;
                fld(t.fl, FSI_WCSPH_F_RHO)[nf] = RHO0;
                mass(t.fl)[nf] = RHO0 * dpow(dim);
                nf++;
                expected++;
            } else if (call > 0) {
                for (fsi_idx i = 0; i < nf * dim; i++) {
                    x[i] += 0.05 * h * srand1();
                }
                if (call == 10 || call == 20) { /* the walls move past half the skin */
                    for (fsi_idx i = 0; i < nw; i++) {
                        xw[(size_t)i * dim] += 0.2 * h;
                    }
                }
                fsi_real d2 = 0;
                for (fsi_idx i = 0; i < nf; i++) {
                    fsi_real s2 = 0;
                    for (int d = 0; d < dim; d++) {
                        const fsi_real dx = x[(size_t)i * dim + d] - xb[(size_t)gid[i] * dim + d];
                        s2 += dx * dx;
                    }
                    d2 = fmax(d2, s2);
                }
                for (fsi_idx i = 0; i < nw; i++) {
                    fsi_real s2 = 0;
                    for (int d = 0; d < dim; d++) {
                        const fsi_real dx = xw[(size_t)i * dim + d] - xbw[(size_t)i * dim + d];
                        s2 += dx * dx;
                    }
                    d2 = fmax(d2, s2);
                }
                expected += sqrt(d2) > half_skin;
            } else {
                expected++;
            }
            assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
            const struct fsi_wcsph_stats *st = fsi_wcsph_get_stats(t.w);
            x = pos(t.fl);
            gid = fsi_particles_gid(t.fl, t.fl->f_gid);
            if (st->n_builds > builds) {
                builds = st->n_builds;
                for (fsi_idx i = 0; i < nf; i++) {
                    memcpy(xb + (size_t)gid[i] * dim, x + (size_t)i * dim, sizeof(fsi_real) * dim);
                }
                memcpy(xbw, xw, sizeof(fsi_real) * (size_t)nw * dim);
            }
            assert_int_equal(st->n_builds, expected);
            /* reference: a fresh model on copies of the sets */
            struct fsi_particles *fl2 = make_set(dim, x, nf, 1.0, 0);
            struct fsi_particles *wl2 = make_set(dim, xw, nw, RHO0 * dpow(dim), 1000000);
            memcpy(vel(fl2), vel(t.fl), sizeof(fsi_real) * (size_t)nf * dim);
            memcpy(mass(fl2), mass(t.fl), sizeof(fsi_real) * (size_t)nf);
            int f_rho2 = -1;
            assert_int_equal(
                fsi_particles_register(fl2, FSI_WCSPH_F_RHO, FSI_T_REAL, 1, "kg/m^3", 0, &f_rho2),
                FSI_OK);
            memcpy(fsi_particles_real(fl2, f_rho2), fld(t.fl, FSI_WCSPH_F_RHO),
                   sizeof(fsi_real) * (size_t)nf);
            struct fsi_wcsph_params p2 = p;
            p2.resort_every = 0;
            fsi_wcsph *w2 = NULL;
            assert_int_equal(fsi_wcsph_create(&p2, fl2, wl2, &w2), FSI_OK);
            assert_int_equal(fsi_wcsph_compute_rates(w2), FSI_OK);
            const fsi_real *a = fld(t.fl, FSI_WCSPH_F_ACC), *a2 = fld(fl2, FSI_WCSPH_F_ACC);
            const fsi_real *dr = fld(t.fl, FSI_WCSPH_F_DRHO), *dr2 = fld(fl2, FSI_WCSPH_F_DRHO);
            fsi_real amax = 0, aerr = 0, dmax = 0, derr = 0;
            for (fsi_idx i = 0; i < nf; i++) {
                for (int d = 0; d < dim; d++) {
                    amax = fmax(amax, fabs(a2[(size_t)i * dim + d]));
                    aerr = fmax(aerr, fabs(a[(size_t)i * dim + d] - a2[(size_t)i * dim + d]));
                }
                dmax = fmax(dmax, fabs(dr2[i]));
                derr = fmax(derr, fabs(dr[i] - dr2[i]));
            }
            assert_true(aerr <= 1e-11 * amax);
            assert_true(derr <= 1e-11 * dmax);
            fsi_wcsph_destroy(&w2);
            fsi_particles_destroy(&fl2);
            fsi_particles_destroy(&wl2);
        }
        const struct fsi_wcsph_stats *st = fsi_wcsph_get_stats(t.w);
        printf("verlet %dD: %d calls, %lld list builds, %lld re-sorts, rates equal a fresh "
               "model's\n",
               dim, ncall, (long long)st->n_builds, (long long)st->n_sorts);
        assert_true(st->n_builds > 4 && st->n_builds < ncall);
        assert_true(st->n_sorts > 0 && st->n_sorts <= st->n_builds);
        free(xb);
        free(xbw);
        tank_free(&t);
    }
}

/* ---- stable step ---------------------------------------------------------------------------- */

static void test_stable_dt(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 6, 6, 1, false, false, 0);
    struct fsi_wcsph_params p = params(20.0);
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    const fsi_real h = p.h;
    /* at rest, no gravity: acoustic criterion only */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * h / 20.0, 1e-15);
    fsi_real *v = vel(t.fl), *a = fld(t.fl, FSI_WCSPH_F_ACC);
    v[8] = 3.0;
    v[9] = -4.0; /* |v|max = 5 */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * h / 25.0, 1e-15);
    a[3] = 1.0e5; /* force criterion 0.25 sqrt(h/a) = 9.0e-5 < 1.3e-4 */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * sqrt(h / 1.0e5), 1e-15);
    fsi_wcsph_destroy(&t.w);
    /* viscous criterion 0.125 h^2 / nu */
    p.nu = 0.5;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    assert_close(fsi_wcsph_stable_dt(t.w), 0.125 * h * h / 0.5, 1e-15);
    /* the cfl number scales the acoustic criterion */
    fsi_wcsph_destroy(&t.w);
    p.nu = 0;
    p.cfl = 0.1;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    a[3] = 0;
    assert_close(fsi_wcsph_stable_dt(t.w), 0.1 * h / 25.0, 1e-15);
    tank_free(&t);
}

/* ---- bad arguments -------------------------------------------------------------------------- */

static void expect_arg(const struct fsi_wcsph_params *p, struct fsi_particles *fl,
                       struct fsi_particles *wl)
{
    static int dummy;
    fsi_wcsph *w = (fsi_wcsph *)(void *)&dummy; /* create must reset it to NULL */
    assert_int_equal(fsi_wcsph_create(p, fl, wl, &w), FSI_ERR_ARG);
    assert_null(w);
    assert_true(strlen(fsi_err_message()) > 0);
    fsi_err_clear();
}

static void test_bad_arguments(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 4, 4, 1, true, true, 0);
    const struct fsi_wcsph_params good = params(20.0);
    struct fsi_wcsph_params p;
#define BAD(field, value)                                                                          \
    do {                                                                                           \
        p = good;                                                                                  \
        p.field = (value);                                                                         \
        expect_arg(&p, t.fl, t.wl);                                                                \
    } while (0)
    BAD(c0, 0.0);
    BAD(c0, -1.0);
    BAD(c0, NAN);
    BAD(rho0, 0.0);
    BAD(rho0, -1000.0);
    BAD(gamma, 0.99);
    BAD(gamma, 0.0);
    BAD(h, 0.49 * DP);
    BAD(h, NAN);
    BAD(dp, 0.0);
    BAD(p_b, -1.0);
    BAD(alpha, -0.1);
    BAD(nu, -1e-6);
    BAD(delta, -0.1);
    BAD(delta_form, 5);
    BAD(kernel, 9);
    BAD(cfl, 0.0);
    BAD(cfl, 1.5);
    BAD(resort_every, -1);
    BAD(skin, -0.1);
    BAD(skin, 11.0);
    BAD(skin, NAN);
    BAD(gravity[1], INFINITY);
#undef BAD
    /* zero-initialised parameters are rejected (dp, h, rho0, c0, gamma unset) */
    memset(&p, 0, sizeof p);
    expect_arg(&p, t.fl, t.wl);
    /* NULL arguments, mismatched sets, bad masses */
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(NULL, t.fl, t.wl, &w), FSI_ERR_ARG);
    assert_int_equal(fsi_wcsph_create(&good, NULL, t.wl, &w), FSI_ERR_ARG);
    assert_int_equal(fsi_wcsph_create(&good, t.fl, t.wl, NULL), FSI_ERR_ARG);
    expect_arg(&good, t.fl, t.fl);
    struct fsi_particles *w3 = NULL;
    assert_int_equal(fsi_particles_create(3, 4, &w3), FSI_OK);
    expect_arg(&good, t.fl, w3);
    fsi_particles_destroy(&w3);
    mass(t.fl)[2] = 0;
    expect_arg(&good, t.fl, t.wl);
    mass(t.fl)[2] = RHO0 * DP * DP;
    mass(t.wl)[0] = -1;
    expect_arg(&good, t.fl, t.wl);
    mass(t.wl)[0] = RHO0 * DP * DP;
    /* an existing field of the wrong shape */
    assert_int_equal(
        fsi_particles_register(t.wl, FSI_WCSPH_F_WALL_ACC, FSI_T_REAL, 1, "m/s^2", 0, NULL),
        FSI_OK);
    expect_arg(&good, t.fl, t.wl);
    assert_int_equal(fsi_wcsph_compute_rates(NULL), FSI_ERR_ARG);
    fsi_err_clear();
    /* a caller-filled density field is kept; a non-positive density is a numerical failure */
    assert_int_equal(fsi_wcsph_create(&good, t.fl, NULL, &t.w), FSI_OK);
    fld(t.fl, FSI_WCSPH_F_RHO)[5] = -1.0;
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_ERR_NUMERIC);
    assert_int_equal(fsi_wcsph_get_stats(t.w)->first_bad, 5);
    fsi_err_clear();
    fld(t.fl, FSI_WCSPH_F_RHO)[5] = 1010.0;
    fsi_wcsph_destroy(&t.w);
    assert_int_equal(fsi_wcsph_create(&good, t.fl, NULL, &t.w), FSI_OK);
    assert_true(fld(t.fl, FSI_WCSPH_F_RHO)[5] == 1010.0);
    assert_true(fld(t.fl, FSI_WCSPH_F_RHO)[4] == RHO0);
    /* a NaN velocity gives a non-finite rate */
    vel(t.fl)[2 * 6] = NAN;
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_ERR_NUMERIC);
    assert_true(fsi_wcsph_get_stats(t.w)->n_bad > 0);
    fsi_err_clear();
    assert_true(fsi_wcsph_get_params(t.w)->c0 == 20.0);
    tank_free(&t);
}

/* ---- re-sorting ----------------------------------------------------------------------------- */

/* Particles in a shuffled order, every field a function of gid (plus a caller field and an int
 * field). The set moves by more than half the Verlet skin before each call, so that every call
 * rebuilds the lists and the third (resort_every = 3) re-sorts. After the re-sort the gids are a
 * permutation, every field still matches its gid, particles are in cell order, and the rates
 * equal those of an unsorted model (by gid). */
static fsi_real fval(fsi_gid g, int c)
{
    return sin(0.37 * (fsi_real)g + 1.3 * c);
}

static void test_resort(void **state)
{
    (void)state;
    const int dim = 2, nx = 16, ny = 12;
    struct tank t, u;
    tank_fill(&t, dim, nx, ny, 1, false, false, 0);
    tank_fill(&u, dim, nx, ny, 1, false, false, 0);
    const fsi_idx n = t.fl->n_owned;
    /* shuffle t's order (Fisher-Yates on positions), gid = 100 + lattice index */
    fsi_idx *perm = malloc(sizeof(fsi_idx) * (size_t)n);
    assert_non_null(perm);
    for (fsi_idx i = 0; i < n; i++) {
        perm[i] = i;
    }
    for (fsi_idx i = n - 1; i > 0; i--) {
        fsi_idx k = (fsi_idx)(urand() * (i + 1)), tmp = perm[i];
        perm[i] = perm[k];
        perm[k] = tmp;
    }
    int f_tag = -1, f_int = -1;
    assert_int_equal(fsi_particles_register(t.fl, "tag", FSI_T_REAL, 3, "1", 0, &f_tag), FSI_OK);
    assert_int_equal(fsi_particles_register(t.fl, "itag", FSI_T_INT, 1, "1", 0, &f_int), FSI_OK);
    struct fsi_wcsph_params p = params(20.0);
    p.alpha = 0.1;
    p.nu = 1e-3;
    p.resort_every = 3;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    p.resort_every = 0;
    assert_int_equal(fsi_wcsph_create(&p, u.fl, NULL, &u.w), FSI_OK);
    const fsi_real *xu = pos(u.fl);
    fsi_real *x = pos(t.fl), *v = vel(t.fl), *m = mass(t.fl), *rho = fld(t.fl, FSI_WCSPH_F_RHO);
    fsi_real *tag = fsi_particles_real(t.fl, f_tag);
    int32_t *itag = fsi_particles_int(t.fl, f_int);
    fsi_gid *gid = fsi_particles_gid(t.fl, t.fl->f_gid);
    fsi_real *vu = vel(u.fl), *mu = mass(u.fl), *rhou = fld(u.fl, FSI_WCSPH_F_RHO);
    fsi_gid *gidu = fsi_particles_gid(u.fl, u.fl->f_gid);
    for (fsi_idx i = 0; i < n; i++) {
        /* u: lattice order; t: the same particles shuffled */
        const fsi_idx k = perm[i];
        const fsi_gid g = 100 + k;
        gidu[k] = g;
        gid[i] = g;
        for (int d = 0; d < dim; d++) {
            const fsi_real xd = xu[(size_t)k * dim + d] + 0.1 * DP * fval(g, 10 + d);
            x[(size_t)i * dim + d] = xd;
            v[(size_t)i * dim + d] = vu[(size_t)k * dim + d] = 0.5 * fval(g, d);
        }
        rho[i] = rhou[k] = RHO0 * (1 + 0.01 * fval(g, 5));
        m[i] = mu[k] = RHO0 * DP * DP * (1 + 0.05 * fval(g, 6));
        for (int c = 0; c < 3; c++) {
            tag[(size_t)i * 3 + c] = fval(g, 20 + c);
        }
        itag[i] = (int32_t)(3 * g);
    }
    fsi_real *xuw = pos(u.fl);
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            xuw[(size_t)perm[i] * dim + d] = x[(size_t)i * dim + d];
        }
    }
    /* a re-sort happens at a list rebuild: shift the set by more than half the skin before each
     * call after the first (both sets alike, so their positions stay equal bit for bit) */
    const fsi_real shift = 0.75 * p.skin * p.h;
    for (int call = 1; call <= 3; call++) {
        for (fsi_idx i = 0; call > 1 && i < n; i++) {
            x[(size_t)i * dim] += shift;
            xuw[(size_t)i * dim] += shift;
        }
        assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
        assert_int_equal(fsi_wcsph_get_stats(t.w)->n_sorts, call / 3);
        assert_int_equal(fsi_wcsph_get_stats(t.w)->n_builds, call);
    }
    assert_int_equal(fsi_wcsph_compute_rates(u.w), FSI_OK);
    assert_int_equal(t.fl->n_owned, n);
    /* gids are a permutation of 100 .. 100 + n - 1 and every field follows its gid */
    char *seen = calloc((size_t)n, 1);
    assert_non_null(seen);
    const fsi_real *a = fld(t.fl, FSI_WCSPH_F_ACC), *dr = fld(t.fl, FSI_WCSPH_F_DRHO);
    const fsi_real *au = fld(u.fl, FSI_WCSPH_F_ACC), *dru = fld(u.fl, FSI_WCSPH_F_DRHO);
    fsi_real amax = 0, dmax = 0, aerr = 0, derr = 0;
    for (fsi_idx i = 0; i < n; i++) {
        const fsi_gid g = gid[i];
        assert_true(g >= 100 && g < 100 + n);
        const fsi_idx k = (fsi_idx)(g - 100);
        assert_false(seen[k]);
        seen[k] = 1;
        assert_true(gidu[k] == g);
        for (int d = 0; d < dim; d++) {
            assert_true(x[(size_t)i * dim + d] == xuw[(size_t)k * dim + d]);
            assert_true(v[(size_t)i * dim + d] == 0.5 * fval(g, d));
            aerr = fmax(aerr, fabs(a[(size_t)i * dim + d] - au[(size_t)k * dim + d]));
            amax = fmax(amax, fabs(au[(size_t)k * dim + d]));
        }
        assert_true(rho[i] == RHO0 * (1 + 0.01 * fval(g, 5)));
        assert_true(m[i] == RHO0 * DP * DP * (1 + 0.05 * fval(g, 6)));
        for (int c = 0; c < 3; c++) {
            assert_true(tag[(size_t)i * 3 + c] == fval(g, 20 + c));
        }
        assert_int_equal(itag[i], 3 * g);
        derr = fmax(derr, fabs(dr[i] - dru[k]));
        dmax = fmax(dmax, fabs(dru[k]));
    }
    free(seen);
    free(perm);
    printf("resort: rates after the sort differ from the unsorted model by %.2e (a), %.2e (drho) "
           "relative\n",
           aerr / amax, derr / dmax);
    assert_true(aerr < 1e-10 * amax);
    assert_true(derr < 1e-10 * dmax);
    /* cell order: the cell index (row-major, x fastest, cells of side 2h from the lower corner)
     * never decreases */
    fsi_real lo[2] = {x[0], x[1]};
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            lo[d] = fmin(lo[d], x[(size_t)i * dim + d]);
        }
    }
    const fsi_real cell = 2 * p.h;
    fsi_real hi0 = x[0];
    for (fsi_idx i = 0; i < n; i++) {
        hi0 = fmax(hi0, x[(size_t)i * dim]);
    }
    const long ncx = (long)floor((hi0 - lo[0]) / cell) + 1;
    long prev = -1;
    for (fsi_idx i = 0; i < n; i++) {
        const long cx = (long)floor((x[(size_t)i * dim] - lo[0]) / cell);
        const long cy = (long)floor((x[(size_t)i * dim + 1] - lo[1]) / cell);
        const long c = cy * ncx + cx;
        assert_true(c >= prev);
        prev = c;
    }
    tank_free(&t);
    tank_free(&u);
}

/* ---- probes --------------------------------------------------------------------------------- */

static void test_probes(void **state)
{
    (void)state;
    struct fsi_wcsph_params p = params(20.0);
    p.gravity[0] = 1.0;
    p.gravity[1] = -GRAV;
    p.p_b = 10.0;
    const fsi_real x[6] = {0.0, 0.0, 0.5 * DP, 0.2 * DP, 3.0, 1.0};
    struct fsi_particles *fl = make_set(2, x, 3, 0.1, 0);
    fsi_real *m = mass(fl), *v = vel(fl);
    m[1] = 0.2;
    m[2] = 0.3;
    v[0] = 1.0;
    v[3] = -2.0;
    v[4] = 0.5;
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(&p, fl, NULL, &w), FSI_OK);
    fsi_real *rho = fld(fl, FSI_WCSPH_F_RHO);
    rho[0] = 1001;
    rho[1] = 1003;
    rho[2] = 999;
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    assert_close(fsi_wcsph_total_mass(w), 0.6, 1e-15);
    struct fsi_wcsph_energy e;
    fsi_wcsph_compute_energy(w, &e);
    assert_close(e.kinetic, 0.5 * 0.1 * 1.0 + 0.5 * 0.2 * 4.0 + 0.5 * 0.3 * 0.25, 1e-15);
    const fsi_real ep = -(0.2 * (1.0 * 0.5 * DP - GRAV * 0.2 * DP) + 0.3 * (3.0 - GRAV * 1.0));
    assert_close(e.potential, ep, 1e-14);
    const fsi_real ei = 0.1 * fsi_wcsph_eos_energy(&eos, 1001) +
                        0.2 * fsi_wcsph_eos_energy(&eos, 1003) +
                        0.3 * fsi_wcsph_eos_energy(&eos, 999);
    assert_close(e.internal, ei, 1e-12 * fabs(ei));
    /* surge front */
    assert_close(fsi_wcsph_front(w, NULL), 3.0, 0);
    const fsi_real dy[2] = {0, 2.0}, dd[2] = {1, 1}, dz[2] = {0, 0};
    assert_close(fsi_wcsph_front(w, dy), 1.0, 0);
    assert_close(fsi_wcsph_front(w, dd), 4.0 / sqrt(2.0), 1e-15);
    assert_true(fsi_wcsph_front(w, dz) == -HUGE_VAL);
    /* pressure probe: the lone particle 2 gives its own pressure anywhere in its support; a
     * point between 0 and 1 gives the Shepard average; far away 0 */
    const fsi_real q2[2] = {3.0 + 0.5 * p.h, 1.0};
    assert_close(fsi_wcsph_probe_pressure(w, q2), fsi_wcsph_eos_pressure(&eos, 999), 1e-10);
    struct fsi_kernel ker = fsi_kernel_make(p.kernel, 2, p.h);
    const fsi_real q[2] = {0.3 * DP, 0.0};
    const fsi_real w0 = 0.1 / 1001 * fsi_kernel_w(&ker, 0.3 * DP);
    const fsi_real w1 = 0.2 / 1003 * fsi_kernel_w(&ker, hypot(0.2 * DP, 0.2 * DP));
    const fsi_real pq =
        (w0 * fsi_wcsph_eos_pressure(&eos, 1001) + w1 * fsi_wcsph_eos_pressure(&eos, 1003)) /
        (w0 + w1);
    assert_close(fsi_wcsph_probe_pressure(w, q), pq, 1e-10 * pq);
    const fsi_real qf[2] = {1.5, 0.5};
    assert_true(fsi_wcsph_probe_pressure(w, qf) == 0.0);
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);
    /* an empty fluid set */
    struct fsi_particles *empty = NULL;
    assert_int_equal(fsi_particles_create(2, 0, &empty), FSI_OK);
    assert_int_equal(fsi_wcsph_create(&p, empty, NULL, &w), FSI_OK);
    assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    assert_true(fsi_wcsph_front(w, NULL) == -HUGE_VAL);
    assert_true(fsi_wcsph_total_mass(w) == 0);
    assert_true(fsi_wcsph_probe_pressure(w, qf) == 0.0);
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&empty);
}

/* ---- time integration ----------------------------------------------------------------------- */

/* Symplectic predictor-corrector of DualSPHysics (explicit midpoint on x, v, rho), two rate
 * evaluations per step:
 *   predictor  x' = x + dt/2 v,  v' = v + dt/2 a,  rho' = rho + dt/2 drho      (rates at n)
 *   corrector  v1 = v + dt a',   x1 = x' + dt/2 v1,  rho1 = rho + dt drho'   (rates at n+1/2)
 * The step-start copies (x0, v0, rho0) are registered fields, so the re-sorts inside
 * compute_rates move them with their particles. (Kick-drift-kick with rho kicked together with
 * v is unstable: the rho-v acoustic pair then sees two forward-Euler half steps, a growth of
 * 1 + (omega dt)^2/4 per step.) */
struct stepper {
    int f_x0, f_v0, f_r0;
};

static void stepper_init(struct stepper *s, struct fsi_particles *fl)
{
    const int dim = fl->dim;
    assert_int_equal(fsi_particles_register(fl, "x0", FSI_T_REAL, dim, "m", 0, &s->f_x0), FSI_OK);
    assert_int_equal(fsi_particles_register(fl, "v0", FSI_T_REAL, dim, "m/s", 0, &s->f_v0), FSI_OK);
    assert_int_equal(fsi_particles_register(fl, "rho_n", FSI_T_REAL, 1, "kg/m^3", 0, &s->f_r0),
                     FSI_OK);
}

/* One step of dt; the rates of the step start must be current (they are on return). */
static void stepper_step(const struct stepper *s, fsi_wcsph *w, struct fsi_particles *fl,
                         fsi_real dt)
{
    const int dim = fl->dim;
    for (int stage = 0; stage < 2; stage++) {
        const fsi_idx n = fl->n_owned;
        fsi_real *x = pos(fl), *v = vel(fl), *rho = fld(fl, FSI_WCSPH_F_RHO);
        fsi_real *x0 = fsi_particles_real(fl, s->f_x0), *v0 = fsi_particles_real(fl, s->f_v0);
        fsi_real *r0 = fsi_particles_real(fl, s->f_r0);
        const fsi_real *a = fld(fl, FSI_WCSPH_F_ACC), *dr = fld(fl, FSI_WCSPH_F_DRHO);
        for (fsi_idx i = 0; i < n; i++) {
            for (int d = 0; d < dim; d++) {
                const size_t k = (size_t)i * dim + d;
                if (stage == 0) {
                    x0[k] = x[k];
                    v0[k] = v[k];
                    x[k] += 0.5 * dt * v[k];
                    v[k] += 0.5 * dt * a[k];
                } else {
                    v[k] = v0[k] + dt * a[k];
                    x[k] += 0.5 * dt * v[k];
                }
            }
            if (stage == 0) {
                r0[i] = rho[i];
                rho[i] += 0.5 * dt * dr[i];
            } else {
                rho[i] = r0[i] + dt * dr[i];
            }
        }
        assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    }
}

/* The 20 x 40 hydrostatic tank (walls on three sides), 2000 steps. */
static void test_tank_smoke(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 20, 40, 1, true, false, 50 * DP);
    const fsi_real H = t.H, W = t.W;
    struct fsi_wcsph_params p = params(10.0 * sqrt(GRAV * H));
    p.gravity[1] = -GRAV;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
    set_hydrostatic(&t, &p);
    struct stepper sp;
    stepper_init(&sp, t.fl);
    const fsi_idx n0 = t.fl->n_owned;
    const fsi_real mass0 = fsi_wcsph_total_mass(t.w);
    fsi_real *m_by_gid = malloc(sizeof(fsi_real) * (size_t)n0); /* fluid gids are 0 .. n0-1 */
    assert_non_null(m_by_gid);
    for (fsi_idx i = 0; i < n0; i++) {
        m_by_gid[fsi_particles_gid(t.fl, t.fl->f_gid)[i]] = mass(t.fl)[i];
    }
    const fsi_real pref = RHO0 * GRAV * H, probe[2] = {0.5 * W, 0.0};
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    struct fsi_wcsph_energy e0, e1;
    fsi_wcsph_compute_energy(t.w, &e0);
    const int nsteps = 2000, navg = 400;
    fsi_real time = 0, pavg = 0, ymin = HUGE_VAL, xmin = HUGE_VAL, xmax = -HUGE_VAL, dtmin = 1;
    fsi_real pmin = HUGE_VAL, pmax = -HUGE_VAL, vmax = 0;
    for (int step = 0; step < nsteps; step++) {
        const fsi_real dt = fsi_wcsph_stable_dt(t.w);
        dtmin = fmin(dtmin, dt);
        stepper_step(&sp, t.w, t.fl, dt);
        time += dt;
        const fsi_real *x = pos(t.fl), *v = vel(t.fl);
        for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
            xmin = fmin(xmin, x[2 * i]);
            xmax = fmax(xmax, x[2 * i]);
            ymin = fmin(ymin, x[2 * i + 1]);
            vmax = fmax(vmax, vnorm(2, v + 2 * i));
        }
        if (step >= nsteps - navg) {
            const fsi_real pp = fsi_wcsph_probe_pressure(t.w, probe);
            pavg += pp / navg;
            pmin = fmin(pmin, pp);
            pmax = fmax(pmax, pp);
        }
    }
    fsi_wcsph_compute_energy(t.w, &e1);
    const fsi_real pend = fsi_wcsph_probe_pressure(t.w, probe);
    const fsi_real etot0 = e0.kinetic + e0.potential + e0.internal;
    const fsi_real etot1 = e1.kinetic + e1.potential + e1.internal;
    printf("tank: %d steps, t = %.4f s, dt min %.3e s; bottom probe p/(rho g H): end %.4f, mean "
           "of last %d steps %.4f (range %.4f .. %.4f)\n",
           nsteps, time, dtmin, pend / pref, navg, pavg / pref, pmin / pref, pmax / pref);
    printf("tank: min y = %.3e m (wall top 0), x in [%.4f, %.4f] (walls at 0, %.2f); max |v| "
           "%.3e m/s; end E_k = %.3e J/m, E_k+E_p+E_int change %.3e J/m (m g H = %.3e); "
           "sorts %lld\n",
           ymin, xmin, xmax, W, vmax, e1.kinetic, etot1 - etot0, mass0 * GRAV * H,
           (long long)fsi_wcsph_get_stats(t.w)->n_sorts);
    /* mass: every particle keeps its mass exactly (compared by gid; the re-sorts change the
     * summation order of the total, hence the round-off tolerance there) */
    assert_int_equal(t.fl->n_owned, n0);
    char *seen = calloc((size_t)n0, 1);
    assert_non_null(seen);
    for (fsi_idx i = 0; i < n0; i++) {
        const fsi_gid g = fsi_particles_gid(t.fl, t.fl->f_gid)[i];
        assert_true(g >= 0 && g < n0 && !seen[g]);
        seen[g] = 1;
        assert_true(mass(t.fl)[i] == m_by_gid[g]);
    }
    free(seen);
    free(m_by_gid);
    assert_close(fsi_wcsph_total_mass(t.w), mass0, 1e-14 * mass0);
    assert_true(ymin > -0.5 * DP);
    assert_true(xmin > -0.5 * DP && xmax < W + 0.5 * DP);
    assert_true(fabs(pavg / pref - 1) < 0.05);
    assert_true(fabs(pend / pref - 1) < 0.05);
    tank_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eos),
        cmocka_unit_test(test_pairs),
        cmocka_unit_test(test_kernel_factors),
        cmocka_unit_test(test_pair_helpers),
        cmocka_unit_test(test_rest),
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_hydrostatic),
        cmocka_unit_test(test_nlist),
        cmocka_unit_test(test_verlet),
        cmocka_unit_test(test_stable_dt),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_resort),
        cmocka_unit_test(test_probes),
        cmocka_unit_test(test_tank_smoke),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
