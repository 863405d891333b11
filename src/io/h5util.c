/* SPDX-License-Identifier: MIT
 * io/h5util.c - HDF5 and file helpers shared by the snapshot and checkpoint writers. */
#define _POSIX_C_SOURCE 200809L /* fsync, O_DIRECTORY */
#include "io/h5util.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "core/halo.h"
#include "core/particles.h"

bool fsi_h5_path_fmt(char *dst, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(dst, n, fmt, ap);
    va_end(ap);
    return k >= 0 && (size_t)k < n;
}

size_t fsi_h5_type_size(int type)
{
    return type == FSI_T_INT   ? sizeof(int32_t)
           : type == FSI_T_GID ? sizeof(int64_t)
           : type == FSI_H5_U8 ? 1
                               : sizeof(double);
}

hid_t fsi_h5_file_type(int type)
{
    return type == FSI_T_INT   ? H5T_STD_I32LE
           : type == FSI_T_GID ? H5T_STD_I64LE
           : type == FSI_H5_U8 ? H5T_STD_U8LE
                               : H5T_IEEE_F64LE;
}

hid_t fsi_h5_mem_type(int type)
{
    return type == FSI_T_INT   ? H5T_NATIVE_INT32
           : type == FSI_T_GID ? H5T_NATIVE_INT64
           : type == FSI_H5_U8 ? H5T_NATIVE_UINT8
                               : H5T_NATIVE_DOUBLE;
}

/* fsync a directory so a rename in it is durable; best effort (not every file system allows
 * it, and the data itself is already synced). */
void fsi_h5_fsync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

/* Innermost message of the HDF5 error stack (the one naming the actual cause). */
static herr_t h5_walk(unsigned n, const H5E_error2_t *err, void *data)
{
    char *why = data;
    if (n == 0 && err && err->desc) {
        snprintf(why, 512, "%s", err->desc);
    }
    return 0;
}

/* Record an HDF5 failure: the caller's message followed by HDF5's own reason; clears the HDF5
 * error stack. Returns FSI_ERR_HDF5. */
fsi_err fsi_h5_fail(const char *file, int line, const char *func, const char *fmt, ...)
{
    char what[768];
    char why[512] = "";
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, h5_walk, why);
    H5Eclear2(H5E_DEFAULT);
    fsi_err_set(FSI_ERR_HDF5, file, line, func, "%s%s%s", what, why[0] ? ": " : "", why);
    return FSI_ERR_HDF5;
}



fsi_err fsi_h5_agree(MPI_Comm comm, const char *who, fsi_err e)
{
    return fsi_mpi_agree(comm, who, e);
}

fsi_err fsi_h5_bcast0(MPI_Comm comm, const char *who, fsi_err e)
{
    int code = (int)e, rank = 0;
    MPI_Comm_rank(comm, &rank);
    FSI_CHECK(MPI_Bcast(&code, 1, MPI_INT, 0, comm) == MPI_SUCCESS, FSI_ERR_MPI,
              "MPI_Bcast failed in the %s", who);
    if (code != FSI_OK && rank != 0) {
        fsi_err_set((fsi_err)code, __FILE__, __LINE__, __func__, "%s failed on rank 0", who);
    }
    return (fsi_err)code;
}

fsi_err fsi_h5_write_attr(hid_t obj, const char *name, hid_t ftype, hid_t mtype, const void *v,
                          const char *path, const char *where)
{
    fsi_err e = FSI_OK;
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5I_INVALID_HID;
    H5_CHECK_GOTO(space >= 0, e, out, "%s: %s: cannot create attribute '%s'", path, where, name);
    attr = H5Acreate2(obj, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT);
    H5_CHECK_GOTO(attr >= 0, e, out, "%s: %s: cannot create attribute '%s'", path, where, name);
    H5_CHECK_GOTO(H5Awrite(attr, mtype, v) >= 0, e, out, "%s: %s: cannot write attribute '%s'",
                  path, where, name);
out:
    if (attr >= 0) {
        H5Aclose(attr);
    }
    if (space >= 0) {
        H5Sclose(space);
    }
    return e;
}

fsi_err fsi_h5_write_str_attr(hid_t obj, const char *name, const char *s, const char *path,
                              const char *where)
{
    fsi_err e = FSI_OK;
    hid_t t = H5Tcopy(H5T_C_S1);
    H5_CHECK_GOTO(
        t >= 0 && H5Tset_size(t, strlen(s) + 1) >= 0 && H5Tset_strpad(t, H5T_STR_NULLTERM) >= 0, e,
        out, "%s: %s: cannot make the string type of attribute '%s'", path, where, name);
    e = fsi_h5_write_attr(obj, name, t, t, s, path, where);
out:
    if (t >= 0) {
        H5Tclose(t);
    }
    return e;
}


/* Create /<set>/<name> and write every rank's rows collectively. Not collective-safe on its
 * own: the caller agrees on the result. */
/* This rank's rows of the file dataspace (none when it has no rows, also in memory). */
static herr_t select_rows(hid_t fspace, hid_t mspace, const struct fsi_h5_dset *j,
                          const hsize_t *start, const hsize_t *count)
{
    if (j->n_local > 0) {
        return H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, NULL, count, NULL);
    }
    return H5Sselect_none(fspace) >= 0 ? H5Sselect_none(mspace) : -1;
}

fsi_err fsi_h5_write_dataset(hid_t group, hid_t dxpl, const struct fsi_h5_dset *j)
{
    static const double dummy = 0; /* buffer for ranks that write nothing */
    fsi_err e = FSI_OK;
    int rank = j->ncomp == 1 ? 1 : 2;
    hsize_t dims[2] = {(hsize_t)j->n_global, (hsize_t)j->ncomp};
    hsize_t start[2] = {(hsize_t)j->offset, 0};
    hsize_t count[2] = {(hsize_t)j->n_local, (hsize_t)j->ncomp};
    hid_t fspace = H5I_INVALID_HID, mspace = H5I_INVALID_HID, dcpl = H5I_INVALID_HID;
    hid_t dset = H5I_INVALID_HID;
    char where[256];
    snprintf(where, sizeof where, "/%s/%s", j->set, j->name);

    fspace = H5Screate_simple(rank, dims, NULL);
    H5_CHECK_GOTO(fspace >= 0, e, out, "%s: dataset %s: cannot create dataspace", j->path, where);
    dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5_CHECK_GOTO(dcpl >= 0 && H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER) >= 0, e, out,
                  "%s: dataset %s: cannot set creation properties", j->path, where);
    dset = H5Dcreate2(group, j->name, fsi_h5_file_type(j->type), fspace, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5_CHECK_GOTO(dset >= 0, e, out, "%s: cannot create dataset %s", j->path, where);
    if (j->n_global > 0) {
        mspace = H5Screate_simple(rank, count, NULL);
        H5_CHECK_GOTO(mspace >= 0, e, out, "%s: dataset %s: cannot create memory dataspace",
                      j->path, where);
        const herr_t sel = select_rows(fspace, mspace, j, start, count);
        H5_CHECK_GOTO(sel >= 0, e, out, "%s: dataset %s: cannot select rows", j->path, where);
        const void *buf = j->n_local > 0 ? j->data : (const void *)&dummy;
        H5_CHECK_GOTO(H5Dwrite(dset, fsi_h5_mem_type(j->type), mspace, fspace, dxpl, buf) >= 0, e, out,
                      "%s: cannot write dataset %s", j->path, where);
    }
    if (j->unit) {
        e = fsi_h5_write_str_attr(dset, "unit", j->unit, j->path, where);
    }
out:
    if (dset >= 0) {
        H5Dclose(dset);
    }
    if (dcpl >= 0) {
        H5Pclose(dcpl);
    }
    if (mspace >= 0) {
        H5Sclose(mspace);
    }
    if (fspace >= 0) {
        H5Sclose(fspace);
    }
    return e;
}


/* Move the closed temporary file into place: fsync it, rename it, fsync the folder. Rank 0. */
fsi_err fsi_h5_commit_file(const char *tmp, const char *path, const char *dir)
{
    int fd = open(tmp, O_RDONLY);
    FSI_CHECK(fd >= 0, FSI_ERR_IO, "cannot reopen '%s': %s", tmp, strerror(errno));
    int rc = fsync(fd);
    int err = errno;
    close(fd);
    FSI_CHECK(rc == 0, FSI_ERR_IO, "cannot sync '%s': %s", tmp, strerror(err));
    FSI_CHECK(rename(tmp, path) == 0, FSI_ERR_IO, "cannot rename '%s' to '%s': %s", tmp, path,
              strerror(errno));
    fsi_h5_fsync_dir(dir);
    return FSI_OK;
}


fsi_err fsi_h5_read_attr(hid_t obj, const char *name, hid_t mtype, void *v, const char *path,
                         const char *where)
{
    fsi_err e = FSI_OK;
    hid_t attr = H5I_INVALID_HID;
    FSI_CHECK(H5Aexists(obj, name) > 0, FSI_ERR_HDF5, "%s: %s: no attribute '%s'", path, where,
              name);
    attr = H5Aopen(obj, name, H5P_DEFAULT);
    H5_CHECK_GOTO(attr >= 0, e, out, "%s: %s: cannot open attribute '%s'", path, where, name);
    H5_CHECK_GOTO(H5Aread(attr, mtype, v) >= 0, e, out, "%s: %s: cannot read attribute '%s'", path,
                  where, name);
out:
    if (attr >= 0) {
        H5Aclose(attr);
    }
    return e;
}

fsi_err fsi_h5_read_dataset(hid_t group, hid_t dxpl, const struct fsi_h5_dset *j, void *out)
{
    static double dummy; /* buffer for ranks that read nothing */
    fsi_err e = FSI_OK;
    const int rank = j->ncomp == 1 ? 1 : 2;
    hsize_t start[2] = {(hsize_t)j->offset, 0};
    hsize_t count[2] = {(hsize_t)j->n_local, (hsize_t)j->ncomp};
    hid_t dset = H5I_INVALID_HID, fspace = H5I_INVALID_HID, mspace = H5I_INVALID_HID;
    hid_t ftype = H5I_INVALID_HID;
    char where[256];
    snprintf(where, sizeof where, "/%s/%s", j->set, j->name);
    const htri_t there = H5Lexists(group, j->name, H5P_DEFAULT);
    FSI_CHECK(there > 0, FSI_ERR_HDF5, "%s: no dataset %s", j->path, where);
    dset = H5Dopen2(group, j->name, H5P_DEFAULT);
    H5_CHECK_GOTO(dset >= 0, e, out, "%s: cannot open dataset %s", j->path, where);
    fspace = H5Dget_space(dset);
    ftype = H5Dget_type(dset);
    H5_CHECK_GOTO(fspace >= 0 && ftype >= 0, e, out, "%s: dataset %s: cannot get its layout",
                  j->path, where);
    hsize_t dims[2] = {0, 1};
    const int nd = H5Sget_simple_extent_ndims(fspace);
    H5_CHECK_GOTO(nd == rank && H5Sget_simple_extent_dims(fspace, dims, NULL) == nd, e, out,
                  "%s: dataset %s has %d dimensions, expected %d", j->path, where, nd, rank);
    FSI_CHECK_GOTO(dims[0] == (hsize_t)j->n_global && (rank == 1 || dims[1] == (hsize_t)j->ncomp),
                   e, FSI_ERR_HDF5, out,
                   "%s: dataset %s holds %llu x %llu values, expected %lld x %d", j->path, where,
                   (unsigned long long)dims[0], (unsigned long long)(rank == 1 ? 1 : dims[1]),
                   (long long)j->n_global, j->ncomp);
    FSI_CHECK_GOTO(H5Tget_class(ftype) ==
                           (j->type == FSI_T_REAL ? H5T_FLOAT : H5T_INTEGER) &&
                       H5Tget_size(ftype) == fsi_h5_type_size(j->type),
                   e, FSI_ERR_HDF5, out, "%s: dataset %s has another number type", j->path, where);
    if (j->n_global > 0) {
        mspace = H5Screate_simple(rank, count, NULL);
        H5_CHECK_GOTO(mspace >= 0, e, out, "%s: dataset %s: cannot create memory dataspace",
                      j->path, where);
        const herr_t sel = select_rows(fspace, mspace, j, start, count);
        H5_CHECK_GOTO(sel >= 0, e, out, "%s: dataset %s: cannot select rows", j->path, where);
        void *buf = j->n_local > 0 ? out : (void *)&dummy;
        H5_CHECK_GOTO(H5Dread(dset, fsi_h5_mem_type(j->type), mspace, fspace, dxpl, buf) >= 0, e,
                      out, "%s: cannot read dataset %s", j->path, where);
    }
out:
    if (ftype >= 0) {
        H5Tclose(ftype);
    }
    if (mspace >= 0) {
        H5Sclose(mspace);
    }
    if (fspace >= 0) {
        H5Sclose(fspace);
    }
    if (dset >= 0) {
        H5Dclose(dset);
    }
    return e;
}

/* Room kept free for the metadata HDF5 writes when the file is closed [bytes]. */
#define SPACE_MARGIN (320.0 * 1024)

fsi_err fsi_h5_check_space(MPI_Comm comm, const char *path, double bytes, const char *who)
{
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    double avail = -1; /* unknown: go ahead */
    if (rank == 0) {
        char dir[FSI_PATH_LEN];
        snprintf(dir, sizeof dir, "%s", path);
        char *slash = strrchr(dir, '/');
        if (slash) {
            *slash = '\0';
        } else {
            snprintf(dir, sizeof dir, ".");
        }
        struct statvfs sv;
        if (statvfs(dir, &sv) == 0) {
            avail = (double)sv.f_bavail * (double)sv.f_frsize;
        }
    }
    FSI_CHECK(MPI_Bcast(&avail, 1, MPI_DOUBLE, 0, comm) == MPI_SUCCESS, FSI_ERR_MPI,
              "MPI_Bcast failed in the %s", who);
    FSI_CHECK(avail < 0 || bytes + SPACE_MARGIN <= avail, FSI_ERR_IO,
              "disk full: '%s' needs %.0f more bytes and its file system has %.0f free "
              "(No space left on device); earlier files are intact",
              path, bytes + SPACE_MARGIN, avail);
    return FSI_OK;
}
