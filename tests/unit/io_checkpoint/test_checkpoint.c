/* SPDX-License-Identifier: MIT
 * tests/unit/io_checkpoint/test_checkpoint.c - exact-restart files (io/checkpoint.h).
 *
 * Round trip: a 2D set with real, int and gid fields plus a state list of every element type
 * (one of them empty) comes back bit for bit, non-finite values included, into a set built
 * afresh. Refusals: a set with another particle count, a field the file lacks or one more field,
 * a state item of another length, a missing file, a file that is not a checkpoint -- each an
 * FSI_ERR_IO naming the array or the file, with the destination left as it was. Atomicity: no
 * temporary file is left, and an abandoned write keeps the earlier checkpoint intact. Runs on any
 * number of ranks (rank r owns 4 + r particles). */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/err.h"
#include "core/particles.h"
#include "core/state.h"
#include "io/checkpoint.h"

static int g_rank, g_size;
static char g_dir[256];

#define EXPECT_ERR(call, code, text)                                                               \
    do {                                                                                           \
        fsi_err_clear();                                                                           \
        assert_int_equal((call), (code));                                                          \
        if (g_rank == 0 && !strstr(fsi_err_first(), (text))) {                                    \
            fail_msg("error message '%s' does not name '%s'", fsi_err_first(), (text));            \
        }                                                                                          \
        fsi_err_clear();                                                                           \
    } while (0)

/* A 2D set of @p n particles with extra fields "pressure" (real), "flag" (int); values from
 * @p seed (0: all zero). */
static struct fsi_particles *make_set(fsi_idx n, int seed, bool extra_field)
{
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(2, n, &ps), FSI_OK);
    int fp, ff, fe;
    assert_int_equal(fsi_particles_register(ps, "pressure", FSI_T_REAL, 1, "Pa", FSI_F_OUTPUT, &fp),
                     FSI_OK);
    assert_int_equal(fsi_particles_register(ps, "flag", FSI_T_INT, 1, "1", 0, &ff), FSI_OK);
    if (extra_field) {
        assert_int_equal(fsi_particles_register(ps, "extra", FSI_T_REAL, 4, "1", 0, &fe), FSI_OK);
    }
    fsi_idx first;
    assert_int_equal(fsi_particles_add(ps, n, &first), FSI_OK);
    if (seed) {
        fsi_real *x = fsi_particles_real(ps, ps->f_x), *v = fsi_particles_real(ps, ps->f_v);
        fsi_real *p = fsi_particles_real(ps, fp);
        int32_t *fl = fsi_particles_int(ps, ff);
        fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
        for (fsi_idx i = 0; i < n; i++) {
            x[2 * i] = seed * 0.1 * i + 1.0 / 3.0;
            x[2 * i + 1] = -seed * exp(-(double)i);
            v[2 * i] = i == 1 ? NAN : 1e-300 * i; /* bits, not values: NaN and denormals */
            v[2 * i + 1] = i == 2 ? -INFINITY : seed;
            p[i] = 101325.0 + g_rank;
            fl[i] = -i * seed;
            gid[i] = ((fsi_gid)1 << 40) + 1000 * g_rank + i;
        }
    }
    return ps;
}

static bool same_bits(const struct fsi_particles *a, const struct fsi_particles *b)
{
    if (a->n_fields != b->n_fields || a->n_owned != b->n_owned) {
        return false;
    }
    for (int k = 0; k < a->n_fields; k++) {
        const size_t sz = a->fields[k].type == FSI_T_INT ? 4 : 8;
        if (memcmp(a->fields[k].data, b->fields[k].data,
                   (size_t)a->n_owned * a->fields[k].ncomp * sz) != 0) {
            return false;
        }
    }
    return true;
}

struct model {
    double r[5];
    int32_t i[3];
    int64_t l;
    uint8_t u[7];
};

static void model_state(struct model *m, struct fsi_state *s, size_t nu)
{
    assert_int_equal(fsi_state_add(s, "m", "r", FSI_S_REAL, m->r, 5), FSI_OK);
    assert_int_equal(fsi_state_add(s, "m", "i", FSI_S_I32, m->i, 3), FSI_OK);
    assert_int_equal(fsi_state_add(s, "m.sub", "l", FSI_S_I64, &m->l, 1), FSI_OK);
    assert_int_equal(fsi_state_add(s, "m", "u", FSI_S_U8, m->u, nu), FSI_OK);
    assert_int_equal(fsi_state_add(s, "m", "empty", FSI_S_REAL, NULL, 0), FSI_OK);
}

static void write_one(const char *path, const struct fsi_particles *ps, struct model *m)
{
    struct fsi_state s = {0};
    model_state(m, &s, 7);
    fsi_checkpoint *ck = NULL;
    assert_int_equal(fsi_checkpoint_create(path, MPI_COMM_WORLD, 0.125, 42, &ck), FSI_OK);
    assert_int_equal(fsi_checkpoint_put_set(ck, "plate", ps), FSI_OK);
    assert_int_equal(fsi_checkpoint_put_state(ck, &s), FSI_OK);
    assert_int_equal(fsi_checkpoint_commit(&ck), FSI_OK);
    assert_null(ck);
    fsi_state_free(&s);
}

static void test_round_trip(void **unused)
{
    (void)unused;
    char path[512], tmp[600];
    snprintf(path, sizeof path, "%s/a.h5", g_dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    const fsi_idx n = 4 + g_rank;
    struct fsi_particles *ps = make_set(n, 3, false);
    struct model m = {{1.5, -0.0, NAN, 1e308, 5e-324}, {7, -8, 9}, INT64_MIN + 3,
                      {0, 1, 255, 3, 4, 5, 6}};
    write_one(path, ps, &m);
    assert_int_equal(access(tmp, F_OK), -1); /* renamed, nothing left behind */

    struct fsi_particles *back = make_set(n, 0, false);
    struct model mb;
    memset(&mb, 0xab, sizeof mb);
    struct fsi_state s = {0};
    model_state(&mb, &s, 7);
    fsi_checkpoint *ck = NULL;
    double t = 0;
    long step = 0;
    assert_int_equal(fsi_checkpoint_open(path, MPI_COMM_WORLD, &ck, &t, &step), FSI_OK);
    assert_true(t == 0.125 && step == 42);
    assert_int_equal(fsi_checkpoint_get_set(ck, "plate", back), FSI_OK);
    assert_int_equal(fsi_checkpoint_get_state(ck, &s), FSI_OK);
    fsi_checkpoint_close(&ck);
    assert_true(same_bits(ps, back));
    assert_memory_equal(m.r, mb.r, sizeof m.r);
    assert_memory_equal(m.i, mb.i, sizeof m.i);
    assert_true(m.l == mb.l);
    assert_memory_equal(m.u, mb.u, sizeof m.u);
    fsi_state_free(&s);
    fsi_particles_destroy(&back);
    fsi_particles_destroy(&ps);
}

static void test_refusals(void **unused)
{
    (void)unused;
    char path[512], junk[512];
    snprintf(path, sizeof path, "%s/b.h5", g_dir);
    snprintf(junk, sizeof junk, "%s/junk.h5", g_dir);
    const fsi_idx n = 4 + g_rank;
    struct fsi_particles *ps = make_set(n, 2, false);
    struct model m = {{1, 2, 3, 4, 5}, {1, 2, 3}, 4, {1, 2, 3, 4, 5, 6, 7}};
    write_one(path, ps, &m);
    fsi_checkpoint *ck = NULL;
    assert_int_equal(fsi_checkpoint_open(path, MPI_COMM_WORLD, &ck, NULL, NULL), FSI_OK);

    struct fsi_particles *more = make_set(n + 1, 0, false); /* another particle count */
    EXPECT_ERR(fsi_checkpoint_get_set(ck, "plate", more), FSI_ERR_IO, "field 'gid' of set 'plate'");
    struct fsi_particles *wider = make_set(n, 0, true); /* one more field */
    EXPECT_ERR(fsi_checkpoint_get_set(ck, "plate", wider), FSI_ERR_IO, "fields");
    EXPECT_ERR(fsi_checkpoint_get_set(ck, "beam", ps), FSI_ERR_IO, "no particle set 'beam'");
    struct model mb;
    memset(&mb, 0, sizeof mb);
    struct fsi_state s = {0};
    model_state(&mb, &s, 6); /* u is one shorter */
    EXPECT_ERR(fsi_checkpoint_get_state(ck, &s), FSI_ERR_IO, "state 'm/u'");
    fsi_state_free(&s);
    struct fsi_state s2 = {0};
    assert_int_equal(fsi_state_add(&s2, "m", "absent", FSI_S_REAL, mb.r, 1), FSI_OK);
    EXPECT_ERR(fsi_checkpoint_get_state(ck, &s2), FSI_ERR_IO, "state 'm/absent'");
    fsi_state_free(&s2);
    fsi_checkpoint_close(&ck);

    EXPECT_ERR(fsi_checkpoint_open(junk, MPI_COMM_WORLD, &ck, NULL, NULL), FSI_ERR_IO, junk);
    if (g_rank == 0) {
        FILE *f = fopen(junk, "w");
        assert_non_null(f);
        fputs("not hdf5\n", f);
        fclose(f);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    EXPECT_ERR(fsi_checkpoint_open(junk, MPI_COMM_WORLD, &ck, NULL, NULL), FSI_ERR_IO,
               "not an HDF5 file");
    assert_null(ck);

    /* an abandoned write leaves the earlier file as it was */
    assert_int_equal(fsi_checkpoint_create(path, MPI_COMM_WORLD, 9.0, 99, &ck), FSI_OK);
    assert_int_equal(fsi_checkpoint_put_set(ck, "other", more), FSI_OK);
    fsi_checkpoint_close(&ck);
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    MPI_Barrier(MPI_COMM_WORLD);
    assert_int_equal(access(tmp, F_OK), -1);
    double t;
    long step;
    assert_int_equal(fsi_checkpoint_open(path, MPI_COMM_WORLD, &ck, &t, &step), FSI_OK);
    assert_true(t == 0.125 && step == 42);
    struct fsi_particles *back = make_set(n, 0, false);
    assert_int_equal(fsi_checkpoint_get_set(ck, "plate", back), FSI_OK);
    assert_true(same_bits(ps, back));
    fsi_checkpoint_close(&ck);
    fsi_particles_destroy(&back);
    fsi_particles_destroy(&more);
    fsi_particles_destroy(&wider);
    fsi_particles_destroy(&ps);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    if (g_rank == 0) {
        snprintf(g_dir, sizeof g_dir, "/tmp/fsi_ckpt_XXXXXX");
        if (!mkdtemp(g_dir)) {
            return 1;
        }
    }
    MPI_Bcast(g_dir, sizeof g_dir, MPI_CHAR, 0, MPI_COMM_WORLD);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_refusals),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    MPI_Barrier(MPI_COMM_WORLD);
    if (g_rank == 0) {
        char cmd[300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
        if (system(cmd) != 0) {
            rc = rc ? rc : 1;
        }
    }
    MPI_Finalize();
    return rc;
}
