/* SPDX-License-Identifier: MIT
 * tests/unit/core_mpi/test_halo.c - recursive coordinate bisection and ghost exchange.
 *
 * RCB: every point gets a part; equal weights give parts whose counts differ by at most one per
 * level of cuts, weighted points parts whose weights are within that many largest weights of
 * W / P; the same input gives the same parts. Halo (on every rank count the test is run with):
 * a 2D lattice split by RCB, each rank owning its part and holding as ghosts every other point
 * within 2.6 spacings of one of its own; forward exchange must deliver every ghost's real and
 * int values exactly (bitwise) from its owner; backward_add must sum into each owner exactly
 * the contributions of the ranks that ghost it (counted by brute force) and clear the ghost
 * slots; asking a rank for a particle it does not own fails on every rank. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <mpi.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/halo.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "core/rcb.h"

static int g_rank, g_size;

#define NX 41
#define NY 29
#define N (NX * NY)
#define DP 0.01
#define RG (2.6 * DP)

static void lattice(fsi_real *x)
{
    for (int j = 0; j < NY; j++) {
        for (int i = 0; i < NX; i++) {
            x[2 * (j * NX + i)] = i * DP;
            x[2 * (j * NX + i) + 1] = j * DP + 0.3 * DP * sin(0.7 * i); /* not a plain grid */
        }
    }
}

static int levels(int p)
{
    int l = 0;
    while ((1 << l) < p) {
        l++;
    }
    return l;
}

static void test_rcb_balance(void **unused)
{
    (void)unused;
    static fsi_real x[2 * N], w[N];
    static int32_t part[N], again[N];
    lattice(x);
    for (int i = 0; i < N; i++) {
        w[i] = x[2 * i] < 0.2 ? 3.0 : 1.0;
    }
    const int counts[] = {1, 2, 3, 4, 5, 7, 8, 16};
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
        const int P = counts[c];
        for (int weighted = 0; weighted < 2; weighted++) {
            const fsi_real *wt = weighted ? w : NULL;
            assert_int_equal(fsi_rcb_partition(2, N, x, wt, P, part), FSI_OK);
            assert_int_equal(fsi_rcb_partition(2, N, x, wt, P, again), FSI_OK);
            assert_memory_equal(part, again, sizeof part);
            double sum[16] = {0}, total = 0, wmax = weighted ? 3.0 : 1.0;
            for (int i = 0; i < N; i++) {
                assert_true(part[i] >= 0 && part[i] < P);
                sum[part[i]] += weighted ? w[i] : 1.0;
                total += weighted ? w[i] : 1.0;
            }
            const double tol = (levels(P) + 1) * wmax;
            for (int q = 0; q < P; q++) {
                if (fabs(sum[q] - total / P) > tol) {
                    fail_msg("P = %d, weighted %d: part %d holds %g, ideal %g, tolerance %g", P,
                             weighted, q, sum[q], total / P, tol);
                }
            }
        }
    }
}

/* Ghosts of this rank: points of other parts within RG of an owned point (ascending gid). */
static fsi_idx ghosts_of(int rank, const fsi_real *x, const int32_t *part, fsi_gid *gid_out)
{
    struct fsi_cellgrid g = {0};
    struct fsi_nlist nl = {0};
    static fsi_real xo[2 * N];
    fsi_idx no = 0;
    for (int i = 0; i < N; i++) {
        if (part[i] == rank) {
            xo[2 * no] = x[2 * i];
            xo[2 * no + 1] = x[2 * i + 1];
            no++;
        }
    }
    assert_int_equal(fsi_cellgrid_build(&g, 2, xo, no, RG), FSI_OK);
    assert_int_equal(fsi_nlist_build(&nl, &g, x, N, xo, RG, false), FSI_OK);
    fsi_idx ng = 0;
    for (int i = 0; i < N; i++) {
        if (part[i] != rank && nl.offset[i + 1] > nl.offset[i]) {
            gid_out[ng++] = i;
        }
    }
    fsi_cellgrid_finalize(&g);
    fsi_nlist_finalize(&nl);
    return ng;
}

static void test_halo_exchange(void **unused)
{
    (void)unused;
    static fsi_real x[2 * N];
    static int32_t part[N];
    static fsi_gid gg[N];
    lattice(x);
    assert_int_equal(fsi_rcb_partition(2, N, x, NULL, g_size, part), FSI_OK);
    fsi_idx no = 0;
    for (int i = 0; i < N; i++) {
        no += part[i] == g_rank;
    }
    const fsi_idx ng = ghosts_of(g_rank, x, part, gg);
    if (g_size == 1) {
        assert_int_equal(ng, 0);
    }
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(2, no + ng, &ps), FSI_OK);
    int f_flag;
    assert_int_equal(fsi_particles_register(ps, "flag", FSI_T_INT, 1, "1", FSI_F_HALO, &f_flag),
                     FSI_OK);
    ps->fields[ps->f_x].flags |= FSI_F_HALO;
    assert_int_equal(fsi_particles_add(ps, no, NULL), FSI_OK);
    ps->n_ghost = ng;
    fsi_real *xp = fsi_particles_real(ps, ps->f_x);
    int32_t *flag = fsi_particles_int(ps, f_flag);
    fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    for (int i = 0, k = 0; i < N; i++) {
        if (part[i] == g_rank) {
            gid[k] = i;
            xp[2 * k] = x[2 * i];
            xp[2 * k + 1] = x[2 * i + 1];
            flag[k] = 7 * i - 3;
            k++;
        }
    }
    int *owner = malloc(sizeof(int) * (size_t)(ng + 1));
    for (fsi_idx k = 0; k < ng; k++) {
        gid[no + k] = gg[k];
        owner[k] = part[gg[k]];
        xp[2 * (no + k)] = xp[2 * (no + k) + 1] = NAN;
        flag[no + k] = -1;
    }
    fsi_halo *h = NULL;
    assert_int_equal(fsi_halo_create(MPI_COMM_WORLD, no, gid, ng, gid + no, owner, &h), FSI_OK);
    assert_int_equal(fsi_halo_forward_fields(h, ps), FSI_OK);
    for (fsi_idx k = 0; k < ng; k++) {
        const fsi_gid q = gid[no + k];
        assert_memory_equal(xp + 2 * (no + k), x + 2 * q, 2 * sizeof(fsi_real));
        assert_int_equal(flag[no + k], 7 * q - 3);
    }
    assert_int_equal(fsi_halo_send_count(h) > 0, g_size > 1);

    /* backward: each ghost adds (1, gid) to its owner */
    fsi_real *acc = fsi_malloc("test", 2 * (size_t)(no + ng) + 2, sizeof(fsi_real));
    for (fsi_idx k = 0; k < ng; k++) {
        acc[2 * (no + k)] = 1;
        acc[2 * (no + k) + 1] = (fsi_real)gid[no + k];
    }
    assert_int_equal(fsi_halo_backward_add(h, acc, 2), FSI_OK);
    static fsi_gid other[N];
    static int ghosted[N];
    memset(ghosted, 0, sizeof ghosted);
    for (int r = 0; r < g_size; r++) {
        const fsi_idx n = ghosts_of(r, x, part, other);
        for (fsi_idx k = 0; k < n; k++) {
            ghosted[other[k]]++;
        }
    }
    for (fsi_idx k = 0; k < no; k++) {
        assert_true(acc[2 * k] == ghosted[gid[k]]);
        assert_true(acc[2 * k + 1] == (fsi_real)ghosted[gid[k]] * (fsi_real)gid[k]);
    }
    for (fsi_idx k = 0; k < ng; k++) {
        assert_true(acc[2 * (no + k)] == 0 && acc[2 * (no + k) + 1] == 0);
    }
    fsi_free(acc);
    fsi_halo_destroy(&h);

    /* a wrong owner: rank 0 asks the last rank for one of its own particles */
    if (g_size > 1) {
        fsi_idx nbad = g_rank == 0 ? 1 : 0;
        const fsi_gid bad = gid[0];
        const int who = g_size - 1;
        fsi_err_clear();
        assert_int_equal(fsi_halo_create(MPI_COMM_WORLD, no, gid, nbad, &bad, &who, &h),
                         FSI_ERR_ARG);
        assert_null(h);
        fsi_err_clear();
    }
    free(owner);
    fsi_particles_destroy(&ps);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rcb_balance),
        cmocka_unit_test(test_halo_exchange),
    };
    const int rc = cmocka_run_group_tests(tests, NULL, NULL);
    int all = 0;
    MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return all;
}
