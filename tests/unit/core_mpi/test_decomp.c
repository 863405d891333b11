/* SPDX-License-Identifier: MIT
 * tests/unit/core_mpi/test_decomp.c - the dynamic decomposition (core/decomp.h) on the rank
 * count it is run with.
 *
 * Points: N pseudo-random points in a 2D box (distinct coordinates), global id = index. Each
 * test starts from a distribution of the points over the ranks that is not spatial.
 *  - build: the tree does not depend on which rank holds which point (two distributions give
 *    bitwise equal cuts); every part's count is within one per level of cuts of N / P (the
 *    weighted cut takes the closer of the two sides of the target); weights shift the cuts:
 *    every part's weight within (levels x largest weight) of W / P.
 *  - owner: every point of space (also far outside the points) has exactly one owner, the rank
 *    whose box holds it.
 *  - migrate: afterwards every owned point lies in its rank's box, no point is lost or doubled
 *    (count and sum of ids), and every field travels with its point (a real and an int field
 *    set from the id).
 *  - ghosts: each rank's ghosts are exactly the points of other ranks within r of its box
 *    (brute force over all points), their fields are their owners' values, and the halo plan
 *    built with them delivers a later change of the owners' values bitwise. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <mpi.h>
#include <stdlib.h>
#include <string.h>

#include "core/decomp.h"
#include "core/err.h"
#include "core/halo.h"
#include "core/particles.h"

static int g_rank, g_size;

#define N 3001
#define R_GHOST 0.037

/* point k of the set: a fixed pseudo-random sequence (LCG), the same on every rank */
static void point(int k, fsi_real *x)
{
    uint64_t s = 0x9E3779B97F4A7C15ull * (uint64_t)(k + 1);
    s ^= s >> 29;
    s *= 0xBF58476D1CE4E5B9ull;
    s ^= s >> 32;
    x[0] = (double)(s & 0xFFFFFF) / 16777216.0 * 2.0;          /* [0, 2) */
    x[1] = (double)((s >> 24) & 0xFFFFFF) / 16777216.0 * 0.7;  /* [0, 0.7) */
}

static int levels(int p)
{
    int l = 0;
    while ((1 << l) < p) {
        l++;
    }
    return l;
}

/* a set holding the points k with k % P == rank (round_robin) or the chunk [rank N/P, ...) */
static struct fsi_particles *make_set(bool round_robin, int *f_val, int *f_tag)
{
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(2, 16, &ps), FSI_OK);
    assert_int_equal(fsi_particles_register(ps, "val", FSI_T_REAL, 3, "1", FSI_F_HALO, f_val),
                     FSI_OK);
    assert_int_equal(fsi_particles_register(ps, "tag", FSI_T_INT, 1, "1", FSI_F_HALO, f_tag),
                     FSI_OK);
    for (int k = 0; k < N; k++) {
        const bool mine = round_robin ? k % g_size == g_rank
                                      : (int64_t)k * g_size / N == g_rank;
        if (!mine) {
            continue;
        }
        fsi_idx i = 0;
        assert_int_equal(fsi_particles_add(ps, 1, &i), FSI_OK);
        point(k, fsi_particles_real(ps, ps->f_x) + 2 * i);
        fsi_particles_gid(ps, ps->f_gid)[i] = k;
        for (int c = 0; c < 3; c++) {
            fsi_particles_real(ps, *f_val)[3 * i + c] = k + 0.25 * c;
        }
        fsi_particles_int(ps, *f_tag)[i] = k % 7;
    }
    return ps;
}

static bool in_box(const fsi_decomp *d, int p, const fsi_real *x)
{
    for (int a = 0; a < 2; a++) {
        if (!(x[a] >= d->lo[p][a] && x[a] < d->hi[p][a])) {
            return false;
        }
    }
    return true;
}

static void test_build(void **unused)
{
    (void)unused;
    int fv, ft;
    struct fsi_particles *a = make_set(false, &fv, &ft), *b = make_set(true, &fv, &ft);
    fsi_decomp da, db;
    assert_int_equal(fsi_decomp_init(&da, MPI_COMM_WORLD, 2), FSI_OK);
    assert_int_equal(fsi_decomp_init(&db, MPI_COMM_WORLD, 2), FSI_OK);
    assert_int_equal(fsi_decomp_build(&da, a->n_owned, fsi_particles_real(a, a->f_x), NULL),
                     FSI_OK);
    assert_int_equal(fsi_decomp_build(&db, b->n_owned, fsi_particles_real(b, b->f_x), NULL),
                     FSI_OK);
    assert_int_equal(da.n_nodes, 2 * g_size - 1);
    for (int k = 0; k < da.n_nodes; k++) {
        assert_int_equal(da.node[k].part, db.node[k].part);
        if (da.node[k].part < 0) {
            assert_int_equal(da.node[k].axis, db.node[k].axis);
            assert_true(da.node[k].cut == db.node[k].cut);
        }
    }
    /* counts per part from the whole point set */
    int *cnt = calloc((size_t)g_size, sizeof(int)), *wcnt = calloc((size_t)g_size, sizeof(int));
    int64_t *w = malloc(sizeof(int64_t) * (size_t)a->n_owned + 8);
    const fsi_gid *gid = fsi_particles_gid(a, a->f_gid);
    for (fsi_idx i = 0; i < a->n_owned; i++) {
        w[i] = 1 + gid[i] % 5; /* weights 1..5 */
    }
    fsi_decomp dw;
    assert_int_equal(fsi_decomp_init(&dw, MPI_COMM_WORLD, 2), FSI_OK);
    assert_int_equal(fsi_decomp_build(&dw, a->n_owned, fsi_particles_real(a, a->f_x), w), FSI_OK);
    int64_t wtot = 0;
    for (int k = 0; k < N; k++) {
        fsi_real x[2];
        point(k, x);
        const int p = fsi_decomp_owner(&da, x);
        assert_true(p >= 0 && p < g_size);
        assert_true(in_box(&da, p, x));
        cnt[p]++;
        wcnt[fsi_decomp_owner(&dw, x)] += 1 + k % 5;
        wtot += 1 + k % 5;
    }
    const int L = levels(g_size);
    for (int p = 0; p < g_size; p++) {
        assert_true(fabs(cnt[p] - (double)N / g_size) <= L + 1e-9);
        assert_true(fabs(wcnt[p] - (double)wtot / g_size) <= 5.0 * L + 1e-9);
    }
    /* every point of space has one owner: far outside the points too */
    const fsi_real far[4][2] = {{-100, -100}, {100, 0.3}, {1.0, 1e6}, {-1e300, 1e300}};
    for (int q = 0; q < 4; q++) {
        const int p = fsi_decomp_owner(&da, far[q]);
        int inside = 0;
        for (int r = 0; r < g_size; r++) {
            inside += in_box(&da, r, far[q]);
        }
        assert_int_equal(inside, 1);
        assert_true(in_box(&da, p, far[q]));
    }
    free(cnt);
    free(wcnt);
    free(w);
    fsi_decomp_finalize(&da);
    fsi_decomp_finalize(&db);
    fsi_decomp_finalize(&dw);
    fsi_particles_destroy(&a);
    fsi_particles_destroy(&b);
}

static void test_migrate_ghosts(void **unused)
{
    (void)unused;
    int fv, ft;
    struct fsi_particles *ps = make_set(true, &fv, &ft);
    fsi_decomp d;
    assert_int_equal(fsi_decomp_init(&d, MPI_COMM_WORLD, 2), FSI_OK);
    assert_int_equal(fsi_decomp_build(&d, ps->n_owned, fsi_particles_real(ps, ps->f_x), NULL),
                     FSI_OK);
    assert_int_equal(fsi_decomp_migrate(&d, ps), FSI_OK);
    int64_t mine[2] = {ps->n_owned, 0}, all[2];
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        assert_int_equal(fsi_decomp_owner(&d, x + 2 * i), g_rank);
        fsi_real xr[2];
        point((int)gid[i], xr);
        assert_true(xr[0] == x[2 * i] && xr[1] == x[2 * i + 1]);
        assert_true(fsi_particles_real(ps, fv)[3 * i + 2] == gid[i] + 0.5);
        assert_int_equal(fsi_particles_int(ps, ft)[i], gid[i] % 7);
        mine[1] += gid[i];
    }
    MPI_Allreduce(mine, all, 2, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
    assert_int_equal(all[0], N);
    assert_int_equal(all[1], (int64_t)N * (N - 1) / 2);

    fsi_halo *h = NULL;
    assert_int_equal(fsi_decomp_ghosts(&d, ps, R_GHOST, &h), FSI_OK);
    assert_non_null(h);
    /* brute force: the points of other ranks within R_GHOST of this rank's box */
    int64_t want_n = 0, want_sum = 0;
    for (int k = 0; k < N; k++) {
        fsi_real p[2];
        point(k, p);
        if (fsi_decomp_owner(&d, p) == g_rank) {
            continue;
        }
        fsi_real d2 = 0;
        for (int a = 0; a < 2; a++) {
            const fsi_real lo = d.lo[g_rank][a] - p[a], hi = p[a] - d.hi[g_rank][a];
            const fsi_real gap = lo > 0 ? lo : hi > 0 ? hi : 0;
            d2 += gap * gap;
        }
        if (d2 <= R_GHOST * R_GHOST) {
            want_n++;
            want_sum += k;
        }
    }
    assert_int_equal(ps->n_ghost, want_n);
    gid = fsi_particles_gid(ps, ps->f_gid);
    x = fsi_particles_real(ps, ps->f_x);
    int64_t have_sum = 0;
    for (fsi_idx i = ps->n_owned; i < ps->n_owned + ps->n_ghost; i++) {
        have_sum += gid[i];
        assert_true(fsi_decomp_owner(&d, x + 2 * i) != g_rank);
        assert_true(fsi_particles_real(ps, fv)[3 * i + 1] == gid[i] + 0.25);
        assert_int_equal(fsi_particles_int(ps, ft)[i], gid[i] % 7);
    }
    assert_int_equal(have_sum, want_sum);
    if (g_size > 1) {
        int64_t ng = ps->n_ghost, sum_ng = 0;
        MPI_Allreduce(&ng, &sum_ng, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
        assert_true(sum_ng > 0); /* the test means something */
    }
    /* the plan refreshes the ghosts from their owners */
    fsi_real *val = fsi_particles_real(ps, fv);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        val[3 * i] = -3.0 * gid[i];
    }
    assert_int_equal(fsi_halo_forward(h, val, 3, sizeof(fsi_real)), FSI_OK);
    for (fsi_idx i = ps->n_owned; i < ps->n_owned + ps->n_ghost; i++) {
        assert_true(val[3 * i] == -3.0 * gid[i]);
    }
    /* ghosts by bounding boxes: exactly the other ranks' points within R_GHOST of this rank's
     * owned points' box */
    {
        fsi_halo *hb = NULL;
        const fsi_real *xo = fsi_particles_real(ps, ps->f_x);
        fsi_real lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            for (int a = 0; a < 2; a++) {
                lo[a] = fmin(lo[a], xo[2 * i + a]);
                hi[a] = fmax(hi[a], xo[2 * i + a]);
            }
        }
        assert_int_equal(fsi_decomp_ghosts_boxes(MPI_COMM_WORLD, ps, R_GHOST, &hb), FSI_OK);
        int64_t wn = 0, ws = 0, hs = 0;
        for (int k = 0; k < N; k++) {
            fsi_real p[2], d2 = 0;
            point(k, p);
            if (fsi_decomp_owner(&d, p) == g_rank) {
                continue;
            }
            for (int a = 0; a < 2; a++) {
                const fsi_real g = lo[a] - p[a] > 0 ? lo[a] - p[a] : p[a] - hi[a] > 0 ? p[a] - hi[a] : 0;
                d2 += g * g;
            }
            wn += d2 <= R_GHOST * R_GHOST;
            ws += d2 <= R_GHOST * R_GHOST ? k : 0;
        }
        const fsi_gid *gb = fsi_particles_gid(ps, ps->f_gid);
        for (fsi_idx i = ps->n_owned; i < ps->n_owned + ps->n_ghost; i++) {
            hs += gb[i];
        }
        assert_int_equal(ps->n_ghost, wn);
        assert_int_equal(hs, ws);
        fsi_halo_destroy(&hb);
    }
    /* a second migration after a move keeps every point once */
    fsi_real *xm = fsi_particles_real(ps, ps->f_x);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        xm[2 * i] = 2.0 - xm[2 * i]; /* mirror: most points change owner */
    }
    assert_int_equal(fsi_decomp_migrate(&d, ps), FSI_OK);
    assert_int_equal(ps->n_ghost, 0);
    mine[0] = ps->n_owned;
    mine[1] = 0;
    gid = fsi_particles_gid(ps, ps->f_gid);
    xm = fsi_particles_real(ps, ps->f_x);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        assert_int_equal(fsi_decomp_owner(&d, xm + 2 * i), g_rank);
        mine[1] += gid[i];
    }
    MPI_Allreduce(mine, all, 2, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
    assert_int_equal(all[0], N);
    assert_int_equal(all[1], (int64_t)N * (N - 1) / 2);
    fsi_halo_destroy(&h);
    fsi_decomp_finalize(&d);
    fsi_particles_destroy(&ps);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_build),
        cmocka_unit_test(test_migrate_ghosts),
    };
    const int rc = cmocka_run_group_tests(tests, NULL, NULL);
    int all = 0;
    MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return all;
}
