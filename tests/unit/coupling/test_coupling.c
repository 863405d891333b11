/* SPDX-License-Identifier: MIT
 * tests/unit/coupling/test_coupling.c - solid particles as moving wall particles of the fluid
 * (coupling/coupling.h): exact action = reaction between the fluid and the mirrored solid, the
 * mirrors' masses, gids and interpolated state, the predicted hold, the pinball method's exact
 * momentum exchange and closed gaps, the multirate step choice, bad arguments. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdbool.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/err.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "coupling/coupling.h"
#include "fluid_sph/wcsph.h"
#include "testutil.h"

#define DP 0.01
#define RHO_F 1000.0
#define RHO_S 2500.0

/* A lattice block of nx x ny (x nz) points at spacing DP from corner @p lo, mass rho DP^dim,
 * gids from gid0; positions and velocities perturbed by @p jitter (fractions of DP, m/s). */
static struct fsi_particles *block(int dim, const int *nn, const fsi_real *lo, fsi_real rho,
                                   fsi_gid gid0, fsi_real jitter, fsi_real vj)
{
    const int nz = dim == 3 ? nn[2] : 1;
    const fsi_idx n = (fsi_idx)nn[0] * nn[1] * nz;
    struct fsi_particles *ps =
        tu_particle_set(dim, n, NULL, rho * (dim == 2 ? DP * DP : DP * DP * DP), gid0);
    fsi_real *x = fsi_particles_real(ps, ps->f_x), *v = fsi_particles_real(ps, ps->f_v);
    fsi_idx i = 0;
    for (int k = 0; k < nz; k++) {
        for (int b = 0; b < nn[1]; b++) {
            for (int a = 0; a < nn[0]; a++, i++) {
                const int ijk[3] = {a, b, k};
                for (int d = 0; d < dim; d++) {
                    x[i * dim + d] = lo[d] + (ijk[d] + 0.5 + jitter * tu_srand1()) * DP;
                    v[i * dim + d] = vj * tu_srand1();
                }
            }
        }
    }
    return ps;
}

struct rig {
    struct fsi_particles *fl, *walls, *solid;
    fsi_coupling *cp;
    fsi_wcsph *wc;
    int id;
    fsi_idx n_tank;
};

/* Fluid above a solid slab, a few fixed tank particles beside it, all in one wall set. */
static void rig_make(struct rig *r, int dim, int substeps, bool wall_acc)
{
    memset(r, 0, sizeof(*r));
    const int nf[3] = {8, 6, 4}, ns[3] = {10, 3, 6}, nt[3] = {2, 6, 4};
    const fsi_real lof[3] = {0, 0, 0}, los[3] = {-DP, -3 * DP, -DP}, lot[3] = {-3 * DP, 0, 0};
    r->fl = block(dim, nf, lof, RHO_F, 0, 0.1, 0.2);
    r->solid = block(dim, ns, los, RHO_S, 0, 0.05, 0.1);
    r->walls = block(dim, nt, lot, RHO_F, 100, 0, 0);
    r->n_tank = r->walls->n_owned;
    int f;
    assert_int_equal(fsi_particles_register(r->solid, "acceleration", FSI_T_REAL, dim, "m/s^2",
                                            0, &f),
                     FSI_OK);
    fsi_real *a = fsi_particles_real(r->solid, f);
    for (fsi_idx q = 0; q < r->solid->n_owned * dim; q++) {
        a[q] = 3.0 * tu_srand1();
    }
    /* densities above rho0 (positive pressures) differing from particle to particle */
    assert_int_equal(fsi_particles_register(r->fl, FSI_WCSPH_F_RHO, FSI_T_REAL, 1, "kg/m^3", 0,
                                            &f),
                     FSI_OK);
    fsi_real *rho = fsi_particles_real(r->fl, f);
    for (fsi_idx i = 0; i < r->fl->n_owned; i++) {
        rho[i] = RHO_F * (1.01 + 0.005 * tu_srand1());
    }
    struct fsi_coupling_params cpp;
    fsi_coupling_params_default(&cpp);
    cpp.impedance = 1.0; /* the acoustic response below is the term's */
    cpp.substeps = substeps;
    cpp.wall_acceleration = wall_acc;
    assert_int_equal(fsi_coupling_create(&cpp, r->walls, RHO_F, 20.0, &r->cp), FSI_OK);
    assert_int_equal(fsi_coupling_add_solid(r->cp, r->solid, RHO_S, DP, NULL, &r->id), FSI_OK);
    assert_int_equal(r->id, 0);
    struct fsi_wcsph_params wp;
    fsi_wcsph_params_default(&wp);
    wp.dp = DP;
    wp.h = 1.3 * DP;
    wp.rho0 = RHO_F;
    wp.c0 = 20;
    wp.nu = 1e-3; /* the viscous pair terms enter the reaction too */
    wp.gravity[1] = -9.81;
    assert_int_equal(fsi_wcsph_create(&wp, r->fl, r->walls, &r->wc), FSI_OK);
}

static void rig_free(struct rig *r)
{
    fsi_wcsph_destroy(&r->wc);
    fsi_coupling_destroy(&r->cp);
    fsi_particles_destroy(&r->fl);
    fsi_particles_destroy(&r->walls);
    fsi_particles_destroy(&r->solid);
}

/* The mirrors: masses rho_f V_s, gids after the tank's, state at mid-step and at the end. */
static void test_mirrors(void **state)
{
    (void)state;
    for (int run = 0; run < 4; run++) {
        const int dim = 2 + run % 2;
        const bool wacc = run >= 2;
        struct rig r;
        rig_make(&r, dim, 0, wacc);
        fsi_idx first, n;
        fsi_coupling_mirrors(r.cp, r.id, &first, &n);
        assert_int_equal(first, r.n_tank);
        assert_int_equal(n, r.solid->n_owned);
        assert_int_equal(r.walls->n_owned, r.n_tank + n);
        const fsi_real *mw = fsi_particles_real(r.walls, r.walls->f_m);
        const fsi_real *ms = fsi_particles_real(r.solid, r.solid->f_m);
        const fsi_gid *gw = fsi_particles_gid(r.walls, r.walls->f_gid);
        for (fsi_idx i = 0; i < n; i++) {
            assert_true(fabs(mw[first + i] - RHO_F / RHO_S * ms[i]) <= 1e-15 * mw[first + i]);
            for (fsi_idx j = 0; j < first + i; j++) {
                assert_true(gw[j] != gw[first + i]);
            }
        }
        /* one solid "step": x1 = x0 + dt v + dt^2 a/2, v1 = v0 + dt a */
        const fsi_real dt = 1e-3;
        fsi_coupling_begin(r.cp);
        fsi_real *x = fsi_particles_real(r.solid, r.solid->f_x);
        fsi_real *v = fsi_particles_real(r.solid, r.solid->f_v);
        const fsi_real *a = tu_field(r.solid, "acceleration");
        const size_t nd = (size_t)n * dim;
        fsi_real x0[nd], v0[nd];
        memcpy(x0, x, sizeof x0);
        memcpy(v0, v, sizeof v0);
        for (size_t q = 0; q < nd; q++) {
            x[q] += dt * v[q] + 0.5 * dt * dt * a[q];
            v[q] += dt * a[q];
        }
        const fsi_real fr[2] = {0.5, 1.0};
        for (int s = 0; s < 2; s++) {
            fsi_coupling_sync(r.cp, dt, fr[s]);
            const fsi_real *xw = fsi_particles_real(r.walls, r.walls->f_x) + (size_t)first * dim;
            const fsi_real *vw = fsi_particles_real(r.walls, r.walls->f_v) + (size_t)first * dim;
            const fsi_real *aw = tu_field(r.walls, FSI_WCSPH_F_WALL_ACC) + (size_t)first * dim;
            for (size_t q = 0; q < nd; q++) {
                assert_true(fabs(xw[q] - (x0[q] + fr[s] * (x[q] - x0[q]))) <= 1e-15);
                /* mean velocity v0 + dt a/2, mean acceleration a (exact for this motion) */
                assert_true(fabs(vw[q] - (v0[q] + 0.5 * dt * a[q])) <= 1e-12);
                assert_true(fabs(aw[q] - (wacc ? a[q] : 0)) <= 1e-9);
            }
        }
        /* the tank's own walls are untouched */
        const fsi_real *vw = fsi_particles_real(r.walls, r.walls->f_v);
        for (size_t q = 0; q < (size_t)r.n_tank * dim; q++) {
            assert_true(vw[q] == 0);
        }
        rig_free(&r);
    }
}

/* Action = reaction: the force of the fluid on the solid (the coupling force summed) is minus the
 * wall force on the fluid, sum m_i (a_i - g), to round-off; the tank walls take the rest. */
static void test_action_reaction(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        struct rig r;
        rig_make(&r, dim, 0, false);
        fsi_coupling_begin(r.cp);
        fsi_coupling_sync(r.cp, 1e-3, 0.5);
        assert_int_equal(fsi_wcsph_compute_rates(r.wc), FSI_OK);
        fsi_coupling_gather(r.cp, fsi_particles_real(r.fl, r.fl->f_x),
                            fsi_wcsph_get_nlist(r.wc, FSI_WCSPH_LIST_FW));
        const struct fsi_coupling_stats *st = fsi_coupling_get_stats(r.cp);
        const fsi_real *acc = tu_field(r.fl, FSI_WCSPH_F_ACC),
                       *m = fsi_particles_real(r.fl, r.fl->f_m);
        const fsi_real *fw = tu_field(r.walls, FSI_WCSPH_F_WALL_FORCE);
        const fsi_real g[3] = {0, -9.81, 0};
        fsi_idx first, n;
        fsi_coupling_mirrors(r.cp, r.id, &first, &n);
        fsi_real fext[3 * 400];
        assert_true((size_t)n * dim <= sizeof fext / sizeof fext[0]);
        memset(fext, 0, sizeof fext);
        /* the solid moves as the fluid saw it (no acoustic response term) */
        fsi_real *vs = fsi_particles_real(r.solid, r.solid->f_v);
        const fsi_real *vw = fsi_particles_real(r.walls, r.walls->f_v) + (size_t)first * dim;
        memcpy(vs, vw, sizeof(fsi_real) * (size_t)n * dim);
        fsi_coupling_add_force(r.cp, r.id, fext);
        for (int d = 0; d < dim; d++) {
            fsi_real on_fluid = 0, scale = 0, on_tank = 0, on_solid = 0;
            for (fsi_idx i = 0; i < r.fl->n_owned; i++) {
                on_fluid += m[i] * (acc[(size_t)i * dim + d] - g[d]);
                scale += fabs(m[i] * (acc[(size_t)i * dim + d] - g[d]));
            }
            for (fsi_idx j = 0; j < r.n_tank; j++) {
                on_tank += fw[(size_t)j * dim + d];
            }
            for (fsi_idx i = 0; i < n; i++) {
                on_solid += fext[(size_t)i * dim + d];
            }
            assert_true(scale > 0);
            assert_true(fabs(on_solid - st->force[d]) <= 1e-13 * scale);
            assert_true(fabs(on_fluid + on_tank + on_solid) <= 1e-12 * scale);
        }
        /* acoustic response: the slab moving up at u into the fluid feels -Z A u more, A the
         * wetted width (8 DP in 2D, 8 x 4 DP^2 in 3D) to within the lattice's edge effects */
        const fsi_real u = 0.01, Z = RHO_F * 20.0;
        for (fsi_idx i = 0; i < n; i++) {
            vs[(size_t)i * dim + 1] += u;
        }
        fsi_real fext2[3 * 400];
        memset(fext2, 0, sizeof fext2);
        fsi_coupling_add_force(r.cp, r.id, fext2);
        fsi_real dfy = 0;
        for (fsi_idx i = 0; i < n; i++) {
            dfy += fext2[(size_t)i * dim + 1] - fext[(size_t)i * dim + 1];
        }
        const fsi_real area = dim == 2 ? 8 * DP : 32 * DP * DP;
        printf("dim %d: acoustic response %.4g of Z A u\n", dim, -dfy / (Z * area * u));
        assert_true(-dfy > 0.7 * Z * area * u && -dfy < 1.3 * Z * area * u);
        /* the fluid pushes the slab down (its weight and the pressure above it) */
        assert_true(st->force[1] < 0);
        assert_true(st->n_loaded > 0 && st->n_loaded <= n);
        assert_true(st->min_gap > 0.3 && st->min_gap < 2);
        assert_true(st->min_gap_interior == st->min_gap); /* no "boundary" field: all interior */
        rig_free(&r);
    }
}

/* Method pinball (the solid mirrored as by method wall, and pinball pairs): one constraint solve
 * on a jittered fluid block falling onto a solid slab.
 * Momentum is exchanged exactly (the fluid's and the solid's velocity changes sum to zero, and
 * so do the two force fields), every fluid-solid pinball pair ends with a non-negative predicted
 * gap (to the solver's tolerance), fluid particles away from the solid are untouched (no
 * fluid-fluid pairs), and the gather reports the force on the solid. */
static void test_pinball(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int nf[3] = {8, 5, 4}, ns[3] = {10, 3, 6};
        const fsi_real lof[3] = {0, 0, 0}, los[3] = {-DP, -3 * DP, -DP};
        struct fsi_particles *fl = block(dim, nf, lof, RHO_F, 0, 0.15, 0.2);
        struct fsi_particles *so = block(dim, ns, los, RHO_S, 0, 0, 0.1);
        struct fsi_particles *walls = block(dim, nf, lof, RHO_F, 0, 0, 0);
        int f;
        assert_int_equal(fsi_particles_register(so, "acceleration", FSI_T_REAL, dim, "m/s^2", 0, &f),
                         FSI_OK);
        assert_int_equal(fsi_particles_register(so, "reference", FSI_T_REAL, dim, "m", 0, &f),
                         FSI_OK);
        const size_t nfd = (size_t)fl->n_owned * dim, nsd = (size_t)so->n_owned * dim;
        memcpy(fsi_particles_real(so, f), fsi_particles_real(so, so->f_x), nsd * sizeof(fsi_real));
        /* what the fluid model would keep (no rates here: the mirrors carry no force) */
        assert_int_equal(fsi_particles_register(fl, FSI_FLD_ACC, FSI_T_REAL, dim, "m/s^2", 0, &f),
                         FSI_OK);
        assert_int_equal(fsi_particles_register(walls, FSI_FLD_FLUID_FORCE, FSI_T_REAL, dim, "N",
                                                0, &f),
                         FSI_OK);
        assert_int_equal(
            fsi_particles_register(walls, FSI_FLD_PRESSURE, FSI_T_REAL, 1, "Pa", 0, &f), FSI_OK);
        const fsi_idx n_walls = walls->n_owned;
        fsi_real *vf = fsi_particles_real(fl, fl->f_v), *vs = fsi_particles_real(so, so->f_v);
        for (size_t q = 1; q < nfd; q += dim) {
            vf[q] -= 0.5; /* falling onto the slab */
        }
        struct fsi_coupling_params cpp;
        fsi_coupling_params_default(&cpp);
        cpp.method = FSI_COUPLING_PINBALL;
        cpp.radius_factor = 0.5; /* pinballs meet at one spacing (the gap check below) */
        fsi_coupling *cp = NULL;
        const fsi_real c0 = 20, dt = 1e-4;
        assert_int_equal(fsi_coupling_create(&cpp, walls, RHO_F, c0, &cp), FSI_OK);
        int id = -1;
        assert_int_equal(fsi_coupling_add_solid(cp, so, RHO_S, DP, NULL, &id), FSI_ERR_ARG);
        assert_int_equal(fsi_coupling_add_fluid(cp, fl, DP), FSI_OK);
        assert_int_equal(fsi_coupling_add_solid(cp, so, RHO_S, DP, NULL, &id), FSI_OK);
        assert_int_equal(walls->n_owned, n_walls + so->n_owned); /* mirrored as by method wall */
        fsi_real vf0[8 * 5 * 4 * 3], vs0[10 * 3 * 6 * 3];
        memcpy(vf0, vf, nfd * sizeof(fsi_real));
        memcpy(vs0, vs, nsd * sizeof(fsi_real));
        fsi_coupling_begin(cp);
        assert_int_equal(fsi_coupling_constrain(cp, 0.5 * dt, dt), FSI_OK);
        const fsi_real *mf = fsi_particles_real(fl, fl->f_m), *ms = fsi_particles_real(so, so->f_m);
        const fsi_real *xf = fsi_particles_real(fl, fl->f_x), *xs = fsi_particles_real(so, so->f_x);
        const fsi_real *ff = tu_field(fl, FSI_COUPLING_F_FORCE),
                       *fs = tu_field(so, FSI_COUPLING_F_FORCE);
        fsi_real P[3] = {0, 0, 0}, J = 0, F[3] = {0, 0, 0}, Fs[3] = {0, 0, 0};
        for (size_t q = 0; q < nfd; q++) {
            P[q % dim] += mf[q / dim] * (vf[q] - vf0[q]);
            J += fabs(mf[q / dim] * (vf[q] - vf0[q]));
            F[q % dim] += ff[q];
        }
        for (size_t q = 0; q < nsd; q++) {
            P[q % dim] += ms[q / dim] * (vs[q] - vs0[q]);
            F[q % dim] += fs[q];
            Fs[q % dim] += fs[q];
        }
        assert_true(J > 0); /* some pairs were active */
        for (int d = 0; d < dim; d++) {
            assert_true(fabs(P[d]) <= 1e-12 * J);
            assert_true(fabs(F[d]) <= 1e-12 * J / dt);
        }
        /* gaps: every fluid particle against every top-layer solid particle (the pinballs) */
        const fsi_real drift = 0.5 * dt, tol = 1e-6 * c0;
        fsi_real worst = INFINITY;
        for (fsi_idx i = 0; i < fl->n_owned; i++) {
            bool near = false;
            for (fsi_idx j = 0; j < so->n_owned; j++) {
                fsi_real r2 = 0, n[3], u = 0;
                for (int d = 0; d < dim; d++) {
                    n[d] = xf[i * dim + d] - xs[j * dim + d];
                    r2 += n[d] * n[d];
                }
                const fsi_real r = sqrt(r2);
                near = near || r < 2.5 * DP;
                if (xs[j * dim + 1] < -0.6 * DP || r > 1.5 * DP) {
                    continue; /* not a pinball of the slab's top layer, or not near */
                }
                for (int d = 0; d < dim; d++) {
                    u += (vf[i * dim + d] - vs[j * dim + d]) * n[d] / r;
                }
                worst = fmin(worst, (r - DP + drift * u) / drift);
            }
            if (!near) { /* out of reach of the solid: untouched */
                for (int d = 0; d < dim; d++) {
                    assert_true(vf[i * dim + d] == vf0[i * dim + d]);
                }
            }
        }
        printf("pinball %dD: momentum %.2e, force %.2e of the impulse, worst gap rate %.2e m/s\n",
               dim, fabs(P[1]) / J, fabs(F[1]) * dt / J, worst);
        assert_true(worst >= -tol);
        assert_int_equal(fsi_coupling_gather(cp, xf, NULL), FSI_OK);
        const struct fsi_coupling_stats *st = fsi_coupling_get_stats(cp);
        for (int d = 0; d < dim; d++) {
            assert_true(fabs(st->force[d] - Fs[d]) <= 1e-12 * J / dt);
        }
        assert_true(Fs[1] < 0); /* the fluid pushes the slab down */
        assert_true(st->n_pinned > 0 && st->window_pinned >= st->n_pinned);
        assert_true(st->balance <= 1e-12); /* the multipliers' forces cancel in the balance */
        assert_non_null(fsi_coupling_contact_stats(cp));
        fsi_coupling_destroy(&cp);
        fsi_particles_destroy(&fl);
        fsi_particles_destroy(&so);
        fsi_particles_destroy(&walls);
    }
}

/* The predicted hold (params.predict, the default): after one gather the substeps hold F_1, after
 * a second F_2 + (F_2 - F_1)/2; without it F_2. The solid moves as the fluid saw it, so the
 * acoustic response adds nothing. */
static void test_predict(void **state)
{
    (void)state;
    const int dim = 2;
    struct rig r;
    rig_make(&r, dim, 0, false);
    fsi_idx first, n;
    fsi_coupling_mirrors(r.cp, r.id, &first, &n);
    static fsi_real f1[3 * 400], f2[3 * 400], held[3 * 400];
    assert_true((size_t)n * dim <= sizeof f1 / sizeof f1[0]);
    fsi_real *vs = fsi_particles_real(r.solid, r.solid->f_v);
    fsi_real *rho = fsi_particles_real(r.fl, fsi_particles_find(r.fl, FSI_WCSPH_F_RHO));
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1) { /* another fluid state: other pressures, another force */
            for (fsi_idx i = 0; i < r.fl->n_owned; i++) {
                rho[i] *= 1.003;
            }
        }
        fsi_coupling_begin(r.cp);
        fsi_coupling_sync(r.cp, 1e-3, 1.0);
        assert_int_equal(fsi_wcsph_compute_rates(r.wc), FSI_OK);
        assert_int_equal(fsi_coupling_gather(r.cp, fsi_particles_real(r.fl, r.fl->f_x),
                                             fsi_wcsph_get_nlist(r.wc, FSI_WCSPH_LIST_FW)),
                         FSI_OK);
        memcpy(pass ? f2 : f1, fsi_coupling_force(r.cp, r.id), sizeof(fsi_real) * n * dim);
        const fsi_real *vw = fsi_particles_real(r.walls, r.walls->f_v) + (size_t)first * dim;
        memcpy(vs, vw, sizeof(fsi_real) * (size_t)n * dim);
        memset(held, 0, sizeof held);
        fsi_coupling_add_force(r.cp, r.id, held);
        fsi_real worst = 0, scale = 0;
        for (size_t q = 0; q < (size_t)n * dim; q++) {
            const fsi_real want = pass ? 1.5 * f2[q] - 0.5 * f1[q] : f1[q];
            worst = fmax(worst, fabs(held[q] - want));
            scale = fmax(scale, fabs(want));
        }
        assert_true(scale > 0);
        assert_true(worst <= 1e-14 * scale);
    }
    fsi_real d = 0;
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        d = fmax(d, fabs(f2[q] - f1[q]));
    }
    assert_true(d > 0); /* the two gathers differ, so the prediction was tested */
    rig_free(&r);
}

static void test_substeps(void **state)
{
    (void)state;
    struct fsi_particles *w = NULL;
    assert_int_equal(fsi_particles_create(2, 0, &w), FSI_OK);
    struct fsi_coupling_params p;
    fsi_coupling_params_default(&p);
    fsi_coupling *cp = NULL;
    fsi_real dt;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_OK);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 3e-5, &dt), 4); /* ceil(3.33) */
    assert_true(dt == 1e-4);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 2.5e-5, &dt), 4); /* exact ratio */
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 2e-4, &dt), 1);   /* solid slower */
    assert_true(dt == 1e-4);
    fsi_coupling_destroy(&cp);
    p.max_substeps = 3;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_OK);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-3, 1e-5, &dt), 3);
    assert_true(fabs(dt - 3e-5) < 1e-20);
    fsi_coupling_destroy(&cp);
    p.substeps = 1; /* single rate */
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_OK);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 3e-5, &dt), 1);
    assert_true(dt == 3e-5);
    fsi_coupling_destroy(&cp);
    p.substeps = 2; /* fixed */
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_OK);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 3e-5, &dt), 2);
    assert_true(fabs(dt - 6e-5) < 1e-20);
    assert_int_equal(fsi_coupling_substeps(cp, 1e-4, 8e-5, &dt), 2);
    assert_true(dt == 1e-4);
    fsi_coupling_destroy(&cp);
    fsi_particles_destroy(&w);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    struct fsi_particles *w = NULL, *s3 = NULL, *s2 = NULL;
    assert_int_equal(fsi_particles_create(2, 0, &w), FSI_OK);
    assert_int_equal(fsi_particles_create(3, 0, &s3), FSI_OK);
    assert_int_equal(fsi_particles_create(2, 0, &s2), FSI_OK);
    struct fsi_coupling_params p;
    fsi_coupling_params_default(&p);
    fsi_coupling *cp = NULL;
    assert_int_equal(fsi_coupling_create(NULL, w, RHO_F, 20.0, &cp), FSI_ERR_ARG);
    assert_int_equal(fsi_coupling_create(&p, NULL, RHO_F, 20.0, &cp), FSI_ERR_ARG);
    assert_int_equal(fsi_coupling_create(&p, w, 0, 20.0, &cp), FSI_ERR_ARG);
    p.method = 7;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_ERR_ARG);
    p.method = FSI_COUPLING_WALL;
    p.substeps = -1;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_ERR_ARG);
    p.substeps = 0;
    p.max_substeps = 0;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_ERR_ARG);
    assert_null(cp);
    p.max_substeps = 10;
    assert_int_equal(fsi_coupling_create(&p, w, RHO_F, 20.0, &cp), FSI_OK);
    int id = -1;
    assert_int_equal(fsi_coupling_add_solid(cp, s3, RHO_S, DP, NULL, &id), FSI_ERR_ARG); /* 3D */
    assert_int_equal(fsi_coupling_add_solid(cp, s2, RHO_S, DP, NULL, &id), FSI_ERR_ARG); /* no acc. */
    int f;
    assert_int_equal(fsi_particles_register(s2, "acceleration", FSI_T_REAL, 2, "m/s^2", 0, &f),
                     FSI_OK);
    assert_int_equal(fsi_coupling_add_solid(cp, s2, -1, DP, NULL, &id), FSI_ERR_ARG);
    assert_int_equal(fsi_coupling_add_solid(cp, s2, RHO_S, DP, NULL, &id), FSI_OK);
    assert_int_equal(id, 0);
    fsi_err_clear();
    fsi_coupling_destroy(&cp);
    fsi_coupling_destroy(&cp); /* NULL-safe */
    fsi_particles_destroy(&w);
    fsi_particles_destroy(&s3);
    fsi_particles_destroy(&s2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mirrors),
        cmocka_unit_test(test_action_reaction),
        cmocka_unit_test(test_pinball),
        cmocka_unit_test(test_predict),
        cmocka_unit_test(test_substeps),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
