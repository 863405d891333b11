/* SPDX-License-Identifier: MIT
 * io/checkpoint.c - exact-restart files (layout in checkpoint.h).
 *
 * Every array is one collective dataset: each rank's rows at the offset MPI_Exscan gives, the
 * same scheme as the snapshots. Each array also has a row count per rank in /counts, which the
 * reader compares with the sizes its own deck built before it reads anything. */
#define _POSIX_C_SOURCE 200809L
#include "io/checkpoint.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "core/mem.h"
#include "core/particles.h"
#include "io/h5util.h"

#define FORMAT "sphfsi-checkpoint"
#define VERSION 1
#define WHO "checkpoint"

/* Reading on another rank count: where each owned particle of a set was in the file. */
#define CK_MAX_SETS 64
struct setmap {
    char name[FSI_PATH_LEN];
    int64_t n_file; /* rows of every writer rank */
    int64_t *row;   /* [n_owned] file row of each owned particle */
    fsi_idx n_local;
};

struct fsi_checkpoint {
    MPI_Comm comm; /* duplicated */
    int rank, size;
    int file_ranks; /* ranks that wrote the file (reading) */
    bool redist;    /* reading on another rank count */
    int n_maps;
    struct setmap maps[CK_MAX_SETS];
    bool writing;
    char path[FSI_PATH_LEN], tmp[FSI_PATH_LEN];
    hid_t file, dxpl;
    hid_t g_sets, g_state, g_counts;
};

static int state_h5_type(int t)
{
    return t == FSI_S_REAL ? FSI_T_REAL : t == FSI_S_I32 ? FSI_T_INT : t == FSI_S_I64 ? FSI_T_GID
                                                                                      : FSI_H5_U8;
}

/* '/' in a name becomes ':' (one flat group per kind). */
static void flat_name(char *dst, size_t n, const char *prefix, const char *name)
{
    snprintf(dst, n, "%s%s", prefix, name);
    for (char *c = dst; *c; c++) {
        if (*c == '/') {
            *c = ':';
        }
    }
}

static fsi_err alloc_handle(const char *path, MPI_Comm comm, bool writing, fsi_checkpoint **out)
{
    FSI_CHECK(path && path[0] && out, FSI_ERR_ARG, "NULL or empty checkpoint path");
    *out = NULL;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    fsi_checkpoint *ck = fsi_malloc("checkpoint", 1, sizeof(*ck));
    FSI_CHECK(ck, FSI_ERR_MEM, "cannot allocate the checkpoint handle");
    ck->file = ck->dxpl = ck->g_sets = ck->g_state = ck->g_counts = H5I_INVALID_HID;
    ck->writing = writing;
    if (MPI_Comm_dup(comm, &ck->comm) != MPI_SUCCESS) {
        fsi_free(ck);
        FSI_CHECK(0, FSI_ERR_MPI, "MPI_Comm_dup failed");
    }
    MPI_Comm_rank(ck->comm, &ck->rank);
    MPI_Comm_size(ck->comm, &ck->size);
    if (!fsi_h5_path_fmt(ck->path, sizeof ck->path, "%s", path) ||
        !fsi_h5_path_fmt(ck->tmp, sizeof ck->tmp, "%s.tmp", path)) {
        fsi_checkpoint_close(&ck);
        FSI_CHECK(0, FSI_ERR_ARG, "checkpoint path too long: '%s'", path);
    }
    *out = ck;
    return FSI_OK;
}

/* File access and transfer properties for MPI-IO. */
static hid_t mpio_fapl(MPI_Comm comm)
{
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl >= 0 && (H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL) < 0 ||
                      H5Pset_coll_metadata_write(fapl, true) < 0)) {
        H5Pclose(fapl);
        return H5I_INVALID_HID;
    }
    return fapl;
}

fsi_err fsi_checkpoint_create(const char *path, MPI_Comm comm, double t, long step,
                              fsi_checkpoint **out)
{
    fsi_checkpoint *ck;
    FSI_CALL(alloc_handle(path, comm, true, &ck));
    fsi_err e = FSI_OK;
    hid_t fapl = mpio_fapl(ck->comm);
    ck->dxpl = H5Pcreate(H5P_DATASET_XFER);
    H5_CHECK_GOTO(fapl >= 0 && ck->dxpl >= 0 && H5Pset_dxpl_mpio(ck->dxpl, H5FD_MPIO_COLLECTIVE) >= 0,
                  e, out, "%s: cannot set up MPI-IO properties", ck->tmp);
    ck->file = H5Fcreate(ck->tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5_CHECK_GOTO(ck->file >= 0, e, out, "cannot create checkpoint file '%s'", ck->tmp);
    const int64_t step64 = step, ranks = ck->size, version = VERSION;
    FSI_CALL_GOTO(fsi_h5_write_str_attr(ck->file, "format", FORMAT, ck->tmp, "/"), e, out);
    FSI_CALL_GOTO(fsi_h5_write_attr(ck->file, "version", H5T_STD_I64LE, H5T_NATIVE_INT64, &version,
                                    ck->tmp, "/"),
                  e, out);
    FSI_CALL_GOTO(fsi_h5_write_attr(ck->file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &t,
                                    ck->tmp, "/"),
                  e, out);
    FSI_CALL_GOTO(fsi_h5_write_attr(ck->file, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step64,
                                    ck->tmp, "/"),
                  e, out);
    FSI_CALL_GOTO(fsi_h5_write_attr(ck->file, "ranks", H5T_STD_I64LE, H5T_NATIVE_INT64, &ranks,
                                    ck->tmp, "/"),
                  e, out);
    ck->g_sets = H5Gcreate2(ck->file, "sets", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ck->g_state = H5Gcreate2(ck->file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ck->g_counts = H5Gcreate2(ck->file, "counts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5_CHECK_GOTO(ck->g_sets >= 0 && ck->g_state >= 0 && ck->g_counts >= 0, e, out,
                  "%s: cannot create the checkpoint groups", ck->tmp);
out:
    if (fapl >= 0) {
        H5Pclose(fapl);
    }
    e = fsi_h5_agree(ck->comm, WHO, e);
    if (e != FSI_OK) {
        fsi_checkpoint_close(&ck);
        return e;
    }
    *out = ck;
    return FSI_OK;
}

/* All ranks' rows and this rank's first row, in rank order. Collective. */
static fsi_err row_layout(const fsi_checkpoint *ck, int64_t n_local, int64_t *n_global,
                          int64_t *offset)
{
    *offset = 0;
    FSI_CHECK(MPI_Allreduce(&n_local, n_global, 1, MPI_INT64_T, MPI_SUM, ck->comm) ==
                      MPI_SUCCESS &&
                  MPI_Exscan(&n_local, offset, 1, MPI_INT64_T, MPI_SUM, ck->comm) == MPI_SUCCESS,
              FSI_ERR_MPI, "MPI reduction of checkpoint row counts failed");
    if (ck->rank == 0) {
        *offset = 0; /* MPI_Exscan leaves rank 0 undefined */
    }
    return FSI_OK;
}

/* Write @p n_local rows of @p ncomp values as <group>/<name>, and this rank's row count as
 * /counts/<cname>. Collective; agreed. */
static fsi_err put_rows(fsi_checkpoint *ck, hid_t group, const char *gname, const char *name,
                        const char *cname, int type, int ncomp, const void *data, int64_t n_local)
{
    int64_t n_global = 0, offset = 0;
    FSI_CALL(row_layout(ck, n_local, &n_global, &offset));
    FSI_CALL(fsi_h5_check_space(ck->comm, ck->tmp,
                                (double)n_global * ncomp * fsi_h5_type_size(type) +
                                    8.0 * ck->size + 8192,
                                WHO));
    struct fsi_h5_dset j = {ck->tmp, gname, name, NULL, type, ncomp, data,
                            n_local, n_global, offset};
    fsi_err e = fsi_h5_write_dataset(group, ck->dxpl, &j);
    FSI_CALL(fsi_h5_agree(ck->comm, WHO, e));
    struct fsi_h5_dset jc = {ck->tmp, "counts", cname, NULL, FSI_T_GID, 1, &n_local,
                             1, ck->size, ck->rank};
    e = fsi_h5_write_dataset(ck->g_counts, ck->dxpl, &jc);
    return fsi_h5_agree(ck->comm, WHO, e);
}

fsi_err fsi_checkpoint_put_set(fsi_checkpoint *ck, const char *name,
                               const struct fsi_particles *ps)
{
    FSI_CHECK(ck && ck->writing && name && ps, FSI_ERR_ARG, "bad arguments");
    char gname[FSI_PATH_LEN], cname[FSI_PATH_LEN];
    flat_name(gname, sizeof gname, "", name);
    flat_name(cname, sizeof cname, "sets:", name);
    fsi_err e = FSI_OK;
    hid_t g = H5Gcreate2(ck->g_sets, gname, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) {
        e = fsi_h5_fail(__FILE__, __LINE__, __func__, "%s: cannot create group /sets/%s", ck->tmp,
                        gname);
    }
    FSI_CALL(fsi_h5_agree(ck->comm, WHO, e));
    const int dim = ps->dim;
    e = fsi_h5_write_attr(g, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, &dim, ck->tmp, gname);
    FSI_CALL_GOTO(fsi_h5_agree(ck->comm, WHO, e), e, out);
    for (int k = 0; k < ps->n_fields; k++) {
        const struct fsi_field *f = &ps->fields[k];
        char cn[2 * FSI_PATH_LEN];
        snprintf(cn, sizeof cn, "%s:%s", cname, f->name);
        FSI_CALL_GOTO(put_rows(ck, g, gname, f->name, cn, f->type, f->ncomp, f->data, ps->n_owned),
                      e, out);
    }
out:
    H5Gclose(g);
    return e;
}

fsi_err fsi_checkpoint_put_state(fsi_checkpoint *ck, const struct fsi_state *s)
{
    FSI_CHECK(ck && ck->writing && s, FSI_ERR_ARG, "bad arguments");
    for (int k = 0; k < s->n; k++) {
        const struct fsi_state_item *it = &s->items[k];
        char dn[FSI_PATH_LEN];
        flat_name(dn, sizeof dn, "", it->name);
        FSI_CALL(put_rows(ck, ck->g_state, "state", dn, dn, state_h5_type(it->type), 1, it->data,
                          (int64_t)it->count));
    }
    return FSI_OK;
}

static void close_ids(fsi_checkpoint *ck, fsi_err *e)
{
    hid_t *g[] = {&ck->g_sets, &ck->g_state, &ck->g_counts, &ck->dxpl};
    for (int k = 0; k < 4; k++) {
        if (*g[k] >= 0) {
            if (k < 3) {
                H5Gclose(*g[k]);
            } else {
                H5Pclose(*g[k]);
            }
            *g[k] = H5I_INVALID_HID;
        }
    }
    if (ck->file >= 0) {
        if (H5Fclose(ck->file) < 0 && e && *e == FSI_OK) {
            *e = fsi_h5_fail(__FILE__, __LINE__, __func__, "cannot close checkpoint file '%s'",
                             ck->writing ? ck->tmp : ck->path);
        }
        ck->file = H5I_INVALID_HID;
    }
}

fsi_err fsi_checkpoint_commit(fsi_checkpoint **pck)
{
    FSI_CHECK(pck && *pck && (*pck)->writing, FSI_ERR_ARG, "no checkpoint being written");
    fsi_checkpoint *ck = *pck;
    fsi_err e = FSI_OK;
    close_ids(ck, &e);
    e = fsi_h5_agree(ck->comm, WHO, e);
    if (e == FSI_OK && ck->rank == 0) {
        char dir[FSI_PATH_LEN];
        snprintf(dir, sizeof dir, "%s", ck->path);
        char *slash = strrchr(dir, '/');
        if (slash) {
            *slash = '\0';
        } else {
            snprintf(dir, sizeof dir, ".");
        }
        e = fsi_h5_commit_file(ck->tmp, ck->path, dir);
    }
    e = fsi_h5_bcast0(ck->comm, WHO, e);
    if (e == FSI_OK) {
        ck->writing = false; /* nothing left to remove */
    }
    fsi_checkpoint_close(pck);
    return e;
}

/* --- reading ---------------------------------------------------------------------------------- */

fsi_err fsi_checkpoint_open(const char *path, MPI_Comm comm, fsi_checkpoint **out, double *t,
                            long *step)
{
    fsi_checkpoint *ck;
    FSI_CALL(alloc_handle(path, comm, false, &ck));
    fsi_err e = FSI_OK;
    hid_t fapl = H5I_INVALID_HID, tstr = H5I_INVALID_HID, attr = H5I_INVALID_HID;
    if (access(path, R_OK) != 0) {
        fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__, "cannot read checkpoint '%s'",
                    path);
        e = FSI_ERR_IO;
        goto out;
    }
    fapl = mpio_fapl(ck->comm);
    ck->dxpl = H5Pcreate(H5P_DATASET_XFER);
    H5_CHECK_GOTO(fapl >= 0 && ck->dxpl >= 0 && H5Pset_dxpl_mpio(ck->dxpl, H5FD_MPIO_COLLECTIVE) >= 0,
                  e, out, "%s: cannot set up MPI-IO properties", path);
    ck->file = H5Fopen(path, H5F_ACC_RDONLY, fapl);
    if (ck->file < 0) {
        e = fsi_h5_fail(__FILE__, __LINE__, __func__, "'%s' is not an HDF5 file", path);
        e = FSI_ERR_IO;
        goto out;
    }
    char fmt[64] = "";
    attr = H5Aexists(ck->file, "format") > 0 ? H5Aopen(ck->file, "format", H5P_DEFAULT) : -1;
    tstr = H5Tcopy(H5T_C_S1);
    if (attr < 0 || tstr < 0 || H5Tset_size(tstr, sizeof fmt) < 0 ||
        H5Tset_strpad(tstr, H5T_STR_NULLTERM) < 0 || H5Aread(attr, tstr, fmt) < 0 ||
        strcmp(fmt, FORMAT) != 0) {
        H5Eclear2(H5E_DEFAULT);
        fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                    "'%s' is not an sphfsi checkpoint (no format = \"" FORMAT "\" attribute)",
                    path);
        e = FSI_ERR_IO;
        goto out;
    }
    int64_t version = 0, ranks = 0, step64 = 0;
    double tt = 0;
    FSI_CALL_GOTO(fsi_h5_read_attr(ck->file, "version", H5T_NATIVE_INT64, &version, path, "/"), e,
                  out);
    FSI_CHECK_GOTO(version == VERSION, e, FSI_ERR_IO, out,
                   "%s: checkpoint format version %lld, this sphfsi reads version %d", path,
                   (long long)version, VERSION);
    FSI_CALL_GOTO(fsi_h5_read_attr(ck->file, "ranks", H5T_NATIVE_INT64, &ranks, path, "/"), e,
                  out);
    FSI_CHECK_GOTO(ranks >= 1 && ranks <= (1 << 24), e, FSI_ERR_IO, out,
                   "%s: written on %lld ranks", path, (long long)ranks);
    ck->file_ranks = (int)ranks;
    ck->redist = ranks != ck->size;
    FSI_CALL_GOTO(fsi_h5_read_attr(ck->file, "time", H5T_NATIVE_DOUBLE, &tt, path, "/"), e, out);
    FSI_CALL_GOTO(fsi_h5_read_attr(ck->file, "step", H5T_NATIVE_INT64, &step64, path, "/"), e,
                  out);
    ck->g_sets = H5Gopen2(ck->file, "sets", H5P_DEFAULT);
    ck->g_state = H5Gopen2(ck->file, "state", H5P_DEFAULT);
    ck->g_counts = H5Gopen2(ck->file, "counts", H5P_DEFAULT);
    H5_CHECK_GOTO(ck->g_sets >= 0 && ck->g_state >= 0 && ck->g_counts >= 0, e, out,
                  "%s: the checkpoint groups are missing", path);
    if (t) {
        *t = tt;
    }
    if (step) {
        *step = (long)step64;
    }
out:
    if (attr >= 0) {
        H5Aclose(attr);
    }
    if (tstr >= 0) {
        H5Tclose(tstr);
    }
    if (fapl >= 0) {
        H5Pclose(fapl);
    }
    e = fsi_h5_agree(ck->comm, WHO, e);
    if (e != FSI_OK) {
        fsi_checkpoint_close(&ck);
        return e;
    }
    *out = ck;
    return FSI_OK;
}

/* FSI_ERR_IO naming @p what unless /counts/<cname> exists (not agreed: the caller does). */
static fsi_err has_counts(const fsi_checkpoint *ck, const char *cname, const char *what)
{
    if (H5Lexists(ck->g_counts, cname, H5P_DEFAULT) > 0) {
        return FSI_OK;
    }
    fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                "%s: the checkpoint has no %s: it was not written by this deck", ck->path, what);
    return FSI_ERR_IO;
}

/* Read this rank's @p n_local rows of <group>/<name> after checking /counts/<cname> says the
 * writer had as many on this rank. Collective; agreed. @p what names the array in messages. */
static fsi_err get_rows(fsi_checkpoint *ck, hid_t group, const char *gname, const char *name,
                        const char *cname, int type, int ncomp, void *data, int64_t n_local,
                        const char *what)
{
    int64_t had = -1;
    fsi_err e = has_counts(ck, cname, what);
    if (e == FSI_OK) {
        struct fsi_h5_dset jc = {ck->path, "counts", cname, NULL, FSI_T_GID, 1, NULL,
                                 1, ck->size, ck->rank};
        e = fsi_h5_read_dataset(ck->g_counts, ck->dxpl, &jc, &had);
        if (e == FSI_OK && had != n_local) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s: %s holds %lld values on rank %d, the deck builds %lld: it was not "
                        "written by this deck",
                        ck->path, what, (long long)had, ck->rank, (long long)n_local);
            e = FSI_ERR_IO;
        }
    }
    FSI_CALL(fsi_h5_agree(ck->comm, WHO, e));
    int64_t n_global = 0, offset = 0;
    FSI_CALL(row_layout(ck, n_local, &n_global, &offset));
    struct fsi_h5_dset j = {ck->path, gname, name, NULL, type, ncomp, NULL,
                            n_local, n_global, offset};
    e = fsi_h5_read_dataset(group, ck->dxpl, &j, data);
    if (e != FSI_OK) {
        e = FSI_ERR_IO;
    }
    return fsi_h5_agree(ck->comm, WHO, e);
}

/* Every writer rank's row count of /counts/<cname> into counts[file_ranks] (each rank reads all);
 * FSI_ERR_IO naming @p what when the array is absent. Collective; agreed. */
static fsi_err all_counts(fsi_checkpoint *ck, const char *cname, const char *what, int64_t *counts)
{
    fsi_err e = has_counts(ck, cname, what);
    if (e == FSI_OK) {
        struct fsi_h5_dset jc = {ck->path, "counts", cname, NULL, FSI_T_GID, 1, NULL,
                                 ck->file_ranks, ck->file_ranks, 0};
        e = fsi_h5_read_dataset(ck->g_counts, ck->dxpl, &jc, counts);
    }
    return fsi_h5_agree(ck->comm, WHO, e);
}

/* Rows [first, first + n) of a dataset of @p n_file rows into @p out, on every rank. */
static fsi_err some_rows(fsi_checkpoint *ck, hid_t group, const char *gname, const char *name,
                         int type, int ncomp, int64_t n_file, int64_t first, int64_t n, void *out)
{
    struct fsi_h5_dset j = {ck->path, gname, name, NULL, type, ncomp, NULL, n, n_file, first};
    fsi_err e = fsi_h5_read_dataset(group, ck->dxpl, &j, out);
    return fsi_h5_agree(ck->comm, WHO, e != FSI_OK ? FSI_ERR_IO : FSI_OK);
}

static int cmp_pair(const void *a, const void *b)
{
    const int64_t *x = a, *y = b;
    return x[0] < y[0] ? -1 : x[0] > y[0];
}

static struct setmap *find_map(fsi_checkpoint *ck, const char *name)
{
    for (int k = 0; k < ck->n_maps; k++) {
        if (strcmp(ck->maps[k].name, name) == 0) {
            return &ck->maps[k];
        }
    }
    return NULL;
}

/* A set written on another rank count: every rank reads every writer's rows and keeps those of
 * the particles it owns now, found by gid; the map is kept for the state's per-particle items. */
static fsi_err get_set_redist(fsi_checkpoint *ck, hid_t g, const char *gname, const char *cname,
                              const char *name, struct fsi_particles *ps)
{
    FSI_CHECK(ck->n_maps < CK_MAX_SETS, FSI_ERR_ARG, "more than %d particle sets", CK_MAX_SETS);
    const struct fsi_field *gf = &ps->fields[ps->f_gid];
    char cn[2 * FSI_PATH_LEN], what[2 * FSI_PATH_LEN];
    snprintf(cn, sizeof cn, "%s:%s", cname, gf->name);
    snprintf(what, sizeof what, "field '%s' of set '%s'", gf->name, name);
    int64_t *counts = fsi_malloc("checkpoint", (size_t)ck->file_ranks, sizeof(int64_t));
    FSI_CHECK(counts, FSI_ERR_MEM, "cannot allocate");
    fsi_err e = all_counts(ck, cn, what, counts);
    int64_t n_file = 0, n_now = ps->n_owned, n_all = 0;
    for (int r = 0; e == FSI_OK && r < ck->file_ranks; r++) {
        n_file += counts[r];
    }
    fsi_free(counts);
    FSI_CALL(e);
    FSI_CHECK(MPI_Allreduce(&n_now, &n_all, 1, MPI_INT64_T, MPI_SUM, ck->comm) == MPI_SUCCESS,
              FSI_ERR_MPI, "MPI_Allreduce failed");
    FSI_CHECK(n_all == n_file, FSI_ERR_IO,
              "%s: set '%s' holds %lld particles, the deck builds %lld: it was not written by "
              "this deck",
              ck->path, name, (long long)n_file, (long long)n_all);
    struct setmap *m = &ck->maps[ck->n_maps++];
    memset(m, 0, sizeof(*m));
    snprintf(m->name, sizeof m->name, "%s", name);
    m->n_file = n_file;
    m->n_local = ps->n_owned;
    m->row = fsi_malloc("checkpoint", (size_t)ps->n_owned + 1, sizeof(int64_t));
    int64_t *pairs = fsi_malloc("checkpoint", 2 * (size_t)n_file + 2, sizeof(int64_t));
    fsi_gid *gids = fsi_malloc("checkpoint", (size_t)n_file + 1, sizeof(fsi_gid));
    void *buf = NULL;
    e = m->row && pairs && gids ? FSI_OK : FSI_ERR_MEM;
    FSI_CHECK_GOTO(e == FSI_OK, e, FSI_ERR_MEM, out, "cannot allocate the map of set '%s'", name);
    FSI_CALL_GOTO(some_rows(ck, g, gname, gf->name, FSI_T_GID, 1, n_file, 0, n_file, gids), e,
                  out);
    for (int64_t r = 0; r < n_file; r++) {
        pairs[2 * r] = gids[r];
        pairs[2 * r + 1] = r;
    }
    qsort(pairs, (size_t)n_file, 2 * sizeof(int64_t), cmp_pair);
    const fsi_gid *mine = fsi_particles_gid(ps, ps->f_gid);
    fsi_err miss = FSI_OK;
    for (fsi_idx i = 0; i < ps->n_owned && miss == FSI_OK; i++) {
        const int64_t key[2] = {mine[i], 0};
        const int64_t *hit = bsearch(key, pairs, (size_t)n_file, 2 * sizeof(int64_t), cmp_pair);
        if (!hit) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s: set '%s' has no particle of gid %lld: it was not written by this "
                        "deck",
                        ck->path, name, (long long)mine[i]);
            miss = FSI_ERR_IO;
            break;
        }
        m->row[i] = hit[1];
    }
    FSI_CALL_GOTO(fsi_h5_agree(ck->comm, WHO, miss), e, out);
    for (int k = 0; k < ps->n_fields; k++) {
        const struct fsi_field *f = &ps->fields[k];
        const size_t es = fsi_h5_type_size(f->type) * (size_t)f->ncomp;
        fsi_free(buf);
        buf = fsi_malloc("checkpoint", (size_t)n_file + 1, es);
        FSI_CHECK_GOTO(buf, e, FSI_ERR_MEM, out, "cannot allocate field '%s'", f->name);
        FSI_CALL_GOTO(some_rows(ck, g, gname, f->name, f->type, f->ncomp, n_file, 0, n_file, buf),
                      e, out);
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            memcpy((char *)f->data + (size_t)i * es, (char *)buf + (size_t)m->row[i] * es, es);
        }
    }
out:
    fsi_free(buf);
    fsi_free(pairs);
    fsi_free(gids);
    return e;
}

bool fsi_checkpoint_redistributed(const fsi_checkpoint *ck)
{
    return ck && ck->redist;
}

/* Open set @p name's group *@p g (flat names into gname, cname) after checking it holds as many
 * fields as @p ps registers. Collective; agreed. */
static fsi_err open_set(fsi_checkpoint *ck, const char *name, const struct fsi_particles *ps,
                        hid_t *g, char *gname, char *cname)
{
    flat_name(gname, FSI_PATH_LEN, "", name);
    flat_name(cname, FSI_PATH_LEN, "sets:", name);
    fsi_err e = FSI_OK;
    H5G_info_t info = {0};
    *g = H5I_INVALID_HID;
    if (H5Lexists(ck->g_sets, gname, H5P_DEFAULT) <= 0 ||
        (*g = H5Gopen2(ck->g_sets, gname, H5P_DEFAULT)) < 0 || H5Gget_info(*g, &info) < 0) {
        H5Eclear2(H5E_DEFAULT);
        fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                    "%s: no particle set '%s': the checkpoint was not written by this deck",
                    ck->path, name);
        e = FSI_ERR_IO;
    } else if (info.nlinks != (hsize_t)ps->n_fields) {
        fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                    "%s: set '%s' holds %llu fields, the deck's set registers %d: the checkpoint "
                    "was not written by this deck",
                    ck->path, name, (unsigned long long)info.nlinks, ps->n_fields);
        e = FSI_ERR_IO;
    }
    return fsi_h5_agree(ck->comm, WHO, e);
}

fsi_err fsi_checkpoint_get_set(fsi_checkpoint *ck, const char *name, struct fsi_particles *ps)
{
    FSI_CHECK(ck && !ck->writing && name && ps, FSI_ERR_ARG, "bad arguments");
    char gname[FSI_PATH_LEN], cname[FSI_PATH_LEN];
    hid_t g = H5I_INVALID_HID;
    fsi_err e = FSI_OK;
    FSI_CALL_GOTO(open_set(ck, name, ps, &g, gname, cname), e, out);
    if (ck->redist) {
        e = get_set_redist(ck, g, gname, cname, name, ps);
        goto out;
    }
    for (int k = 0; k < ps->n_fields; k++) {
        const struct fsi_field *f = &ps->fields[k];
        char cn[2 * FSI_PATH_LEN], what[2 * FSI_PATH_LEN];
        snprintf(cn, sizeof cn, "%s:%s", cname, f->name);
        snprintf(what, sizeof what, "field '%s' of set '%s'", f->name, name);
        FSI_CALL_GOTO(get_rows(ck, g, gname, f->name, cn, f->type, f->ncomp, f->data,
                               ps->n_owned, what),
                      e, out);
    }
out:
    if (g >= 0) {
        H5Gclose(g);
    }
    return e;
}

fsi_err fsi_checkpoint_get_set_moving(fsi_checkpoint *ck, const char *name,
                                      struct fsi_particles *ps)
{
    FSI_CHECK(ck && !ck->writing && name && ps, FSI_ERR_ARG, "bad arguments");
    FSI_CHECK(ck->n_maps < CK_MAX_SETS, FSI_ERR_ARG, "more than %d particle sets", CK_MAX_SETS);
    char gname[FSI_PATH_LEN], cname[FSI_PATH_LEN], cn[2 * FSI_PATH_LEN], what[2 * FSI_PATH_LEN];
    hid_t g = H5I_INVALID_HID;
    fsi_err e = FSI_OK;
    int64_t *counts = fsi_malloc("checkpoint", (size_t)ck->file_ranks, sizeof(int64_t));
    FSI_CHECK(counts, FSI_ERR_MEM, "cannot allocate");
    FSI_CALL_GOTO(open_set(ck, name, ps, &g, gname, cname), e, out);
    const struct fsi_field *gf = &ps->fields[ps->f_gid];
    snprintf(cn, sizeof cn, "%s:%s", cname, gf->name);
    snprintf(what, sizeof what, "field '%s' of set '%s'", gf->name, name);
    FSI_CALL_GOTO(all_counts(ck, cn, what, counts), e, out);
    int64_t n_file = 0, first = 0, n_now = ps->n_owned, n_all = 0;
    for (int r = 0; r < ck->file_ranks; r++) {
        first += r < ck->rank ? counts[r] : 0;
        n_file += counts[r];
    }
    FSI_CHECK_GOTO(MPI_Allreduce(&n_now, &n_all, 1, MPI_INT64_T, MPI_SUM, ck->comm) ==
                       MPI_SUCCESS,
                   e, FSI_ERR_MPI, out, "MPI_Allreduce failed");
    FSI_CHECK_GOTO(n_all == n_file, e, FSI_ERR_IO, out,
                   "%s: set '%s' holds %lld particles, the deck builds %lld: it was not written "
                   "by this deck",
                   ck->path, name, (long long)n_file, (long long)n_all);
    /* the writer's rows on its rank count, an even share of them on another */
    int64_t n = ck->redist ? 0 : counts[ck->rank];
    if (ck->redist) {
        first = n_file * ck->rank / ck->size;
        n = n_file * (ck->rank + 1) / ck->size - first;
    }
    ps->n_ghost = 0;
    FSI_CALL_GOTO(fsi_particles_reserve(ps, (fsi_idx)n), e, out);
    ps->n_owned = (fsi_idx)n;
    for (int k = 0; k < ps->n_fields; k++) {
        const struct fsi_field *f = &ps->fields[k];
        FSI_CALL_GOTO(some_rows(ck, g, gname, f->name, f->type, f->ncomp, n_file, first, n,
                                f->data),
                      e, out);
    }
    if (ck->redist) {
        /* the share in gid order: on one rank that is the deck's own order (a lattice, then the
         * mirrors of the solids by solid gid), which index-mapped users of the set expect; per-
         * particle state of the set follows the same rows */
        struct setmap *m = &ck->maps[ck->n_maps++];
        memset(m, 0, sizeof(*m));
        snprintf(m->name, sizeof m->name, "%s", name);
        m->n_file = n_file;
        m->n_local = (fsi_idx)n;
        m->row = fsi_malloc("checkpoint", (size_t)n + 1, sizeof(int64_t));
        int64_t *pairs = fsi_malloc("checkpoint", 2 * (size_t)n + 2, sizeof(int64_t));
        fsi_idx *perm = fsi_malloc("checkpoint", (size_t)n + 1, sizeof(fsi_idx));
        if (!m->row || !pairs || !perm) {
            fsi_free(pairs);
            fsi_free(perm);
            FSI_CHECK_GOTO(0, e, FSI_ERR_MEM, out, "cannot allocate the map of set '%s'", name);
        }
        const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
        for (int64_t i = 0; i < n; i++) {
            pairs[2 * i] = gid[i];
            pairs[2 * i + 1] = i;
        }
        qsort(pairs, (size_t)n, 2 * sizeof(int64_t), cmp_pair);
        for (int64_t i = 0; i < n; i++) {
            perm[i] = (fsi_idx)pairs[2 * i + 1];
            m->row[i] = first + pairs[2 * i + 1];
        }
        e = fsi_particles_permute(ps, perm);
        fsi_free(pairs);
        fsi_free(perm);
        FSI_CALL_GOTO(e, e, out);
    }
out:
    fsi_free(counts);
    if (g >= 0) {
        H5Gclose(g);
    }
    return e;
}

/* Element-wise sum (kept on rank 0, zero elsewhere: @p keep) or maximum over the writer ranks'
 * rows of @p all into @p out. */
#define REDUCE_ROWS(T)                                                                            \
    do {                                                                                           \
        const T *a = all;                                                                          \
        for (size_t q = 0; q < n; q++) {                                                           \
            T v = sum ? 0 : a[q];                                                                  \
            for (int r = 0; r < nr; r++) {                                                         \
                const T x = a[(size_t)r * n + q];                                                  \
                v = sum ? (T)(v + x) : (x > v ? x : v);                                            \
            }                                                                                      \
            ((T *)out)[q] = keep ? v : 0;                                                          \
        }                                                                                          \
    } while (0)

static void reduce_rows(int type, bool sum, bool keep, const void *all, int nr, size_t n,
                        void *out)
{
    switch (type) {
    case FSI_S_REAL:
        REDUCE_ROWS(fsi_real);
        break;
    case FSI_S_I64:
        REDUCE_ROWS(int64_t);
        break;
    case FSI_S_I32:
        REDUCE_ROWS(int32_t);
        break;
    default: /* flags: never summed (fsi_state_mark refuses) */
        REDUCE_ROWS(uint8_t);
        break;
    }
}
#undef REDUCE_ROWS

/* One state item read by its layout: every writer rank's rows are read (on every rank) and
 * combined as enum fsi_state_layout says. */
static fsi_err get_item_all(fsi_checkpoint *ck, const struct fsi_state_item *it, const char *dn,
                            const char *what)
{
    const int nr = ck->file_ranks;
    int64_t *counts = fsi_malloc("checkpoint", (size_t)nr, sizeof(int64_t));
    FSI_CHECK(counts, FSI_ERR_MEM, "cannot allocate");
    fsi_err e = all_counts(ck, dn, what, counts);
    int64_t total = 0;
    bool equal = true;
    for (int r = 0; e == FSI_OK && r < nr; r++) {
        total += counts[r];
        equal = equal && counts[r] == (int64_t)it->count;
    }
    const size_t es = fsi_state_type_size(it->type);
    void *all = NULL;
    if (e != FSI_OK) {
        goto out;
    }
    const struct setmap *m = it->layout == FSI_L_PARTICLE ? find_map(ck, it->set) : NULL;
    switch (it->layout) {
    case FSI_L_RANK:
        e = total == 0 && it->count == 0 ? FSI_OK : FSI_ERR_IO;
        if (e != FSI_OK) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s was written on %d ranks and this run has %d: %s is rank-local, so "
                        "restart on %d ranks",
                        ck->path, nr, ck->size, what, nr);
        }
        break;
    case FSI_L_DERIVED:
        break; /* rebuilt by a gathered item */
    case FSI_L_SAME:
        e = counts[0] == (int64_t)it->count ? FSI_OK : FSI_ERR_IO;
        if (e != FSI_OK) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s: %s holds %lld values on rank 0, the deck builds %zu: it was not "
                        "written by this deck",
                        ck->path, what, (long long)counts[0], it->count);
        }
        break;
    case FSI_L_SUM:
    case FSI_L_MAX:
        e = equal ? FSI_OK : FSI_ERR_IO;
        if (e != FSI_OK) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s: %s does not hold %zu values on every rank: it was not written by "
                        "this deck",
                        ck->path, what, it->count);
        }
        break;
    case FSI_L_PARTICLE:
        e = m && total == m->n_file * it->ncomp && m->n_local * it->ncomp == (int64_t)it->count
                ? FSI_OK
                : FSI_ERR_IO;
        if (e != FSI_OK) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__,
                        "%s: %s is not %d values per particle of set '%s': it was not written by "
                        "this deck",
                        ck->path, what, it->ncomp, it->set);
        }
        break;
    default:
        break;
    }
    e = fsi_h5_agree(ck->comm, WHO, e);
    if (e != FSI_OK || it->layout == FSI_L_RANK || it->layout == FSI_L_DERIVED) {
        goto out;
    }
    const int64_t n_read = it->layout == FSI_L_SAME ? counts[0] : total;
    all = fsi_malloc("checkpoint", (size_t)n_read + 1, es);
    FSI_CHECK_GOTO(all, e, FSI_ERR_MEM, out, "cannot allocate %s", what);
    FSI_CALL_GOTO(some_rows(ck, ck->g_state, "state", dn, state_h5_type(it->type), 1, total, 0,
                            n_read, all),
                  e, out);
    switch (it->layout) {
    case FSI_L_SAME:
        if (it->count > 0) {
            memcpy(it->data, all, it->count * es);
        }
        break;
    case FSI_L_SUM:
    case FSI_L_MAX:
        reduce_rows(it->type, it->layout == FSI_L_SUM, it->layout == FSI_L_MAX || ck->rank == 0,
                    all, nr, it->count, it->data);
        break;
    case FSI_L_PARTICLE: {
        const size_t row = es * (size_t)it->ncomp;
        for (fsi_idx i = 0; i < m->n_local; i++) {
            memcpy((char *)it->data + (size_t)i * row, (char *)all + (size_t)m->row[i] * row, row);
        }
        break;
    }
    case FSI_L_GATHER:
        e = it->restore(it->ctx, all, (size_t)total);
        FSI_CALL_GOTO(fsi_h5_agree(ck->comm, WHO, e), e, out);
        break;
    default:
        break;
    }
out:
    fsi_free(all);
    fsi_free(counts);
    return e;
}

fsi_err fsi_checkpoint_get_state(fsi_checkpoint *ck, const struct fsi_state *s)
{
    FSI_CHECK(ck && !ck->writing && s, FSI_ERR_ARG, "bad arguments");
    for (int k = 0; k < s->n; k++) {
        const struct fsi_state_item *it = &s->items[k];
        char dn[FSI_PATH_LEN], what[FSI_PATH_LEN];
        flat_name(dn, sizeof dn, "", it->name);
        snprintf(what, sizeof what, "state '%s'", it->name);
        if (ck->redist && it->layout == FSI_L_DERIVED) {
            continue; /* rebuilt by its model; the writer need not have had it (one rank) */
        }
        if (ck->redist || it->layout == FSI_L_GATHER) {
            FSI_CALL(get_item_all(ck, it, dn, what));
            continue;
        }
        FSI_CALL(get_rows(ck, ck->g_state, "state", dn, dn, state_h5_type(it->type), 1, it->data,
                          (int64_t)it->count, what));
    }
    return FSI_OK;
}

void fsi_checkpoint_close(fsi_checkpoint **pck)
{
    if (!pck || !*pck) {
        return;
    }
    fsi_checkpoint *ck = *pck;
    for (int k = 0; k < ck->n_maps; k++) {
        fsi_free(ck->maps[k].row);
    }
    close_ids(ck, NULL);
    if (ck->writing && ck->rank == 0) {
        unlink(ck->tmp);
    }
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && ck->comm != MPI_COMM_NULL) {
        MPI_Comm_free(&ck->comm);
    }
    fsi_free(ck);
    *pck = NULL;
}
