/* SPDX-License-Identifier: MIT
 * tests/unit/core_mpi/test_comm.c - the checked MPI wrappers (core/comm.h), on every rank count
 * the test is run with (1, and 2 and 3 under mpirun): each reduction, gather and exchange gives
 * what the ranks' contributions say (integers exactly, and the real sums of small integers
 * exactly too), and a failing MPI call - an invalid communicator, an invalid root - comes back
 * as FSI_ERR_MPI with MPI's message once MPI_ERRORS_RETURN is set (fsi_comm_return_errors). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <mpi.h>
#include <string.h>

#include "core/comm.h"
#include "core/err.h"
#include "core/mem.h"

static int g_rank, g_size;

static void test_rank_size(void **state)
{
    (void)state;
    int r = -1, s = -1;
    assert_int_equal(fsi_comm_rank(MPI_COMM_WORLD, &r), FSI_OK);
    assert_int_equal(fsi_comm_size(MPI_COMM_WORLD, &s), FSI_OK);
    assert_int_equal(r, g_rank);
    assert_int_equal(s, g_size);
    assert_int_equal(fsi_comm_barrier(MPI_COMM_WORLD), FSI_OK);
}

static void test_reductions(void **state)
{
    (void)state;
    const int P = g_size, r = g_rank;
    fsi_real s[3], mn[3], mx[3];
    for (int k = 0; k < 3; k++) {
        s[k] = (k + 1) * (r + 1);
        mn[k] = mx[k] = (k - 1) * (r + 1); /* negative, zero and positive columns */
    }
    assert_int_equal(fsi_comm_sum_real(MPI_COMM_WORLD, s, 3), FSI_OK);
    assert_int_equal(fsi_comm_min_real(MPI_COMM_WORLD, mn, 3), FSI_OK);
    assert_int_equal(fsi_comm_max_real(MPI_COMM_WORLD, mx, 3), FSI_OK);
    for (int k = 0; k < 3; k++) {
        assert_true(s[k] == (k + 1) * P * (P + 1) / 2.0);
        assert_true(mn[k] == (k - 1) * (k < 1 ? P : 1));
        assert_true(mx[k] == (k - 1) * (k < 1 ? 1 : P));
    }
    fsi_idx ni[2] = {r, 1};
    assert_int_equal(fsi_comm_sum_idx(MPI_COMM_WORLD, ni, 2), FSI_OK);
    assert_int_equal(ni[0], P * (P - 1) / 2);
    assert_int_equal(ni[1], P);
    int64_t big[2] = {((int64_t)1 << 40) * (r + 1), -(int64_t)r}, low[1] = {INT64_MAX - r};
    assert_int_equal(fsi_comm_sum_i64(MPI_COMM_WORLD, big, 2), FSI_OK);
    assert_int_equal(fsi_comm_min_i64(MPI_COMM_WORLD, low, 1), FSI_OK);
    assert_true(big[0] == ((int64_t)1 << 40) * P * (P + 1) / 2);
    assert_true(big[1] == -(int64_t)P * (P - 1) / 2);
    assert_true(low[0] == INT64_MAX - (P - 1));
    int m[2] = {r, -r};
    assert_int_equal(fsi_comm_max_int(MPI_COMM_WORLD, m, 2), FSI_OK);
    assert_int_equal(m[0], P - 1);
    assert_int_equal(m[1], 0);
    int all[2] = {1, r == 0}, any[2] = {0, r == P - 1};
    assert_int_equal(fsi_comm_and_int(MPI_COMM_WORLD, all, 2), FSI_OK);
    assert_int_equal(fsi_comm_or_int(MPI_COMM_WORLD, any, 2), FSI_OK);
    assert_int_equal(all[0], 1);
    assert_int_equal(all[1], P == 1);
    assert_int_equal(any[0], 0);
    assert_int_equal(any[1], 1);
    /* the generic form, not in place */
    const double mine = r + 0.5;
    double lo = 0;
    assert_int_equal(fsi_comm_allreduce(MPI_COMM_WORLD, &mine, &lo, 1, MPI_DOUBLE, MPI_MIN),
                     FSI_OK);
    assert_true(lo == 0.5);
}

static void test_exchanges(void **state)
{
    (void)state;
    const int P = g_size, r = g_rank;
    fsi_real mine[2] = {r, -2.0 * r};
    fsi_real *all = fsi_malloc("test", 2 * (size_t)P, sizeof(fsi_real));
    int *send = fsi_malloc("test", 6 * (size_t)P, sizeof(int));
    assert_non_null(all);
    assert_non_null(send);
    int *recv = send + P, *sc = recv + P, *sd = sc + P, *rc = sd + P, *rd = rc + P;
    assert_int_equal(fsi_comm_allgather_real(MPI_COMM_WORLD, mine, 2, all), FSI_OK);
    for (int q = 0; q < P; q++) {
        assert_true(all[2 * q] == q && all[2 * q + 1] == -2.0 * q);
        send[q] = 100 * r + q;
    }
    assert_int_equal(fsi_comm_alltoall_int(MPI_COMM_WORLD, send, recv), FSI_OK);
    for (int q = 0; q < P; q++) {
        assert_int_equal(recv[q], 100 * q + r);
    }
    /* q + 1 values r + q / 10 to rank q; from rank q come r + 1 values q + r / 10 */
    int ns = 0, nr = 0;
    for (int q = 0; q < P; q++) {
        sc[q] = q + 1;
        rc[q] = r + 1;
        sd[q] = ns;
        rd[q] = nr;
        ns += sc[q];
        nr += rc[q];
    }
    fsi_real *sb = fsi_malloc("test", (size_t)ns + (size_t)nr, sizeof(fsi_real)), *rb = sb + ns;
    assert_non_null(sb);
    for (int q = 0; q < P; q++) {
        for (int k = 0; k < sc[q]; k++) {
            sb[sd[q] + k] = r + q / 10.0;
        }
    }
    assert_int_equal(fsi_comm_alltoallv_real(MPI_COMM_WORLD, sb, sc, sd, rb, rc, rd), FSI_OK);
    for (int q = 0; q < P; q++) {
        for (int k = 0; k < rc[q]; k++) {
            assert_true(rb[rd[q] + k] == q + r / 10.0);
        }
    }
    int64_t b[2] = {r == 0 ? 42 : -1, r == 0 ? INT64_MIN : 0};
    assert_int_equal(fsi_comm_bcast(MPI_COMM_WORLD, b, 2, MPI_INT64_T, 0), FSI_OK);
    assert_true(b[0] == 42 && b[1] == INT64_MIN);
    fsi_free(sb);
    fsi_free(all);
    fsi_free(send);
}

/* A failing call is FSI_ERR_MPI naming the call and carrying MPI's message. */
static void check_mpi_error(fsi_err e, const char *call)
{
    assert_int_equal(e, FSI_ERR_MPI);
    const char *msg = fsi_err_first();
    if (!strstr(msg, call) || !strstr(msg, "failed")) {
        fail_msg("message '%s' lacks '%s ... failed'", msg, call);
    }
    fsi_err_clear();
}

static void test_errors(void **state)
{
    (void)state;
    fsi_err_clear();
    fsi_real x = 1;
    int v = 1;
    /* an invalid communicator: the error is raised on MPI_COMM_WORLD's handler */
    check_mpi_error(fsi_comm_sum_real(MPI_COMM_NULL, &x, 1), "MPI_Allreduce");
    check_mpi_error(fsi_comm_max_int(MPI_COMM_NULL, &v, 1), "MPI_Allreduce");
    check_mpi_error(fsi_comm_rank(MPI_COMM_NULL, &v), "MPI_Comm_rank");
    check_mpi_error(fsi_comm_barrier(MPI_COMM_NULL), "MPI_Barrier");
    check_mpi_error(fsi_comm_alltoall_int(MPI_COMM_NULL, &v, &v), "MPI_Alltoall");
    /* on a valid communicator every rank fails alike: a root that is no rank */
    check_mpi_error(fsi_comm_bcast(MPI_COMM_WORLD, &v, 1, MPI_INT, g_size), "MPI_Bcast");
    /* MPI's wording comes along */
    assert_int_equal(fsi_comm_sum_real(MPI_COMM_NULL, &x, 1), FSI_ERR_MPI);
    assert_non_null(strstr(fsi_err_first(), "MPI_ERR_COMM"));
    fsi_err_clear();
    /* arguments are checked before MPI sees them */
    assert_int_equal(fsi_comm_sum_real(MPI_COMM_WORLD, &x, -1), FSI_ERR_ARG);
    assert_int_equal(fsi_comm_rank(MPI_COMM_WORLD, NULL), FSI_ERR_ARG);
    fsi_err_clear();
    /* the communicator still works */
    x = 1;
    assert_int_equal(fsi_comm_sum_real(MPI_COMM_WORLD, &x, 1), FSI_OK);
    assert_true(x == g_size);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    if (fsi_comm_return_errors(MPI_COMM_WORLD) != FSI_OK) {
        return 1;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rank_size),
        cmocka_unit_test(test_reductions),
        cmocka_unit_test(test_exchanges),
        cmocka_unit_test(test_errors),
    };
    const int rc = cmocka_run_group_tests(tests, NULL, NULL);
    int all = 0;
    MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return all;
}
