/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_neighbours.c - WCSPH, neighbour lists: equal to an O(N^2)
 * search, Verlet lists (rebuilt exactly when needed, rates equal a fresh model's), re-sorting
 * (fields follow their gid, cell order, rates unchanged) (program test_fluid_sph). */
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

void test_nlist(void **state)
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
            xf[i] = Lb * tu_urand();
        }
        for (fsi_idx i = 0; i < nw; i++) {
            for (int d = 0; d < dim; d++) {
                xw[(size_t)i * dim + d] = (1.2 * tu_urand() - 0.1) * Lb;
            }
            xw[(size_t)i * dim + 1] = -0.02 * tu_urand(); /* a slab below the fluid */
        }
        struct fsi_particles *fl = tu_particle_set(dim, nf, xf, RHO0 * dpow(dim), 0);
        struct fsi_particles *wl = tu_particle_set(dim, nw, xw, RHO0 * dpow(dim), 5000);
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

/* A persistent model (default skin, re-sort every 4 calls) follows a random walk of the fluid
 * and two shifts of the walls. At every call its rates equal those of a fresh model built on a
 * copy of the sets (lists exact at the current positions) to round-off, and it rebuilds its
 * lists exactly when some particle has moved more than skin h / 2 since the last build (tracked
 * here by gid, as the re-sorts permute the fluid) or when the fluid set grows. */
void test_verlet(void **state)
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
        fsi_real *v = vel(t.fl), *m = mass(t.fl), *rho = tu_field(t.fl, FSI_WCSPH_F_RHO);
        for (fsi_idx i = 0; i < nf; i++) {
            for (int d = 0; d < dim; d++) {
                v[(size_t)i * dim + d] = tu_srand1();
            }
            rho[i] = RHO0 * (1.0 + 0.02 * tu_srand1());
            m[i] *= 1.0 + 0.1 * tu_srand1();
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
                tu_field(t.fl, FSI_WCSPH_F_RHO)[nf] = RHO0;
                mass(t.fl)[nf] = RHO0 * dpow(dim);
                nf++;
                expected++;
            } else if (call > 0) {
                for (fsi_idx i = 0; i < nf * dim; i++) {
                    x[i] += 0.05 * h * tu_srand1();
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
            struct fsi_particles *fl2 = tu_particle_set(dim, nf, x, 1.0, 0);
            struct fsi_particles *wl2 = tu_particle_set(dim, nw, xw, RHO0 * dpow(dim), 1000000);
            memcpy(vel(fl2), vel(t.fl), sizeof(fsi_real) * (size_t)nf * dim);
            memcpy(mass(fl2), mass(t.fl), sizeof(fsi_real) * (size_t)nf);
            int f_rho2 = -1;
            assert_int_equal(
                fsi_particles_register(fl2, FSI_WCSPH_F_RHO, FSI_T_REAL, 1, "kg/m^3", 0, &f_rho2),
                FSI_OK);
            memcpy(fsi_particles_real(fl2, f_rho2), tu_field(t.fl, FSI_WCSPH_F_RHO),
                   sizeof(fsi_real) * (size_t)nf);
            struct fsi_wcsph_params p2 = p;
            p2.resort_every = 0;
            fsi_wcsph *w2 = NULL;
            assert_int_equal(fsi_wcsph_create(&p2, fl2, wl2, &w2), FSI_OK);
            assert_int_equal(fsi_wcsph_compute_rates(w2), FSI_OK);
            const fsi_real *a = tu_field(t.fl, FSI_WCSPH_F_ACC),
                           *a2 = tu_field(fl2, FSI_WCSPH_F_ACC);
            const fsi_real *dr = tu_field(t.fl, FSI_WCSPH_F_DRHO),
                           *dr2 = tu_field(fl2, FSI_WCSPH_F_DRHO);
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

/* Particles in a shuffled order, every field a function of gid (plus a caller field and an int
 * field). The set moves by more than half the Verlet skin before each call, so that every call
 * rebuilds the lists and the third (resort_every = 3) re-sorts. After the re-sort the gids are a
 * permutation, every field still matches its gid, particles are in cell order, and the rates
 * equal those of an unsorted model (by gid). */
static fsi_real fval(fsi_gid g, int c)
{
    return sin(0.37 * (fsi_real)g + 1.3 * c);
}

void test_resort(void **state)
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
        fsi_idx k = (fsi_idx)(tu_urand() * (i + 1)), tmp = perm[i];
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
    fsi_real *x = pos(t.fl), *v = vel(t.fl), *m = mass(t.fl),
             *rho = tu_field(t.fl, FSI_WCSPH_F_RHO);
    fsi_real *tag = fsi_particles_real(t.fl, f_tag);
    int32_t *itag = fsi_particles_int(t.fl, f_int);
    fsi_gid *gid = fsi_particles_gid(t.fl, t.fl->f_gid);
    fsi_real *vu = vel(u.fl), *mu = mass(u.fl), *rhou = tu_field(u.fl, FSI_WCSPH_F_RHO);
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
    const fsi_real *a = tu_field(t.fl, FSI_WCSPH_F_ACC), *dr = tu_field(t.fl, FSI_WCSPH_F_DRHO);
    const fsi_real *au = tu_field(u.fl, FSI_WCSPH_F_ACC), *dru = tu_field(u.fl, FSI_WCSPH_F_DRHO);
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
