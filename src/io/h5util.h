/* SPDX-License-Identifier: MIT
 * io/h5util.h - private to io/: the HDF5 and file helpers the snapshot and checkpoint writers
 * share. Collective ones say so; "agree" keeps the ranks on one error path: after a collective
 * stage every rank returns the worst code, and a rank that did not fail itself records why it
 * gives up. */
#ifndef FSI_H5UTIL_H
#define FSI_H5UTIL_H
#include <hdf5.h>
#include <mpi.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/err.h"

#define FSI_PATH_LEN 4096

/** snprintf into @p dst; false when it did not fit. */
bool fsi_h5_path_fmt(char *dst, size_t n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Element type codes: enum fsi_field_type (FSI_T_REAL, FSI_T_INT, FSI_T_GID), and bytes. */
#define FSI_H5_U8 3
/** Bytes, file type and memory type of an element type code. */
size_t fsi_h5_type_size(int type);
hid_t fsi_h5_file_type(int type);
hid_t fsi_h5_mem_type(int type);
/** fsync a directory so a rename in it is durable; best effort. */
void fsi_h5_fsync_dir(const char *dir);
/** Record an HDF5 failure: the caller's message, then HDF5's innermost reason; clears the HDF5
 *  error stack. Returns FSI_ERR_HDF5. */
fsi_err fsi_h5_fail(const char *file, int line, const char *func, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Jump to @p label with FSI_ERR_HDF5 in @p var when @p ok is false (HDF5 reason appended). */
#define H5_CHECK_GOTO(ok, var, label, ...)                                                         \
    do {                                                                                           \
        if (!(ok)) {                                                                               \
            (var) = fsi_h5_fail(__FILE__, __LINE__, __func__, __VA_ARGS__);                        \
            goto label;                                                                            \
        }                                                                                          \
    } while (0)

/** Collective: the worst error code over @p comm (@p who names the writer in messages). */
fsi_err fsi_h5_agree(MPI_Comm comm, const char *who, fsi_err e);
/** Collective: agree on a code only rank 0 knows. */
fsi_err fsi_h5_bcast0(MPI_Comm comm, const char *who, fsi_err e);

/** Scalar attribute @p name on @p obj (@p path, @p where: for messages). */
fsi_err fsi_h5_write_attr(hid_t obj, const char *name, hid_t ftype, hid_t mtype, const void *v,
                          const char *path, const char *where);
fsi_err fsi_h5_write_str_attr(hid_t obj, const char *name, const char *s, const char *path,
                              const char *where);
/** Read scalar attribute @p name of @p obj. */
fsi_err fsi_h5_read_attr(hid_t obj, const char *name, hid_t mtype, void *v, const char *path,
                         const char *where);

/* What one collective dataset write (or read) needs. */
struct fsi_h5_dset {
    const char *path; /* file, for messages */
    const char *set;  /* group name, for messages */
    const char *name; /* dataset name in the group */
    const char *unit; /* "unit" attribute (write only; NULL: none) */
    int type;         /* enum fsi_field_type */
    int ncomp;        /* components in the file (1: a 1-D dataset) */
    const void *data; /* n_local * ncomp values of this rank, file layout */
    int64_t n_local;  /* rows of this rank */
    int64_t n_global; /* rows of all ranks */
    int64_t offset;   /* first row of this rank */
};

/** Create <group>/<name> and write every rank's rows collectively. The caller agrees. */
fsi_err fsi_h5_write_dataset(hid_t group, hid_t dxpl, const struct fsi_h5_dset *j);
/** Read this rank's rows [offset, offset + n_local) of <group>/<name> into @p out, checking
 *  that the dataset has n_global rows of ncomp values. Collective (@p dxpl). */
fsi_err fsi_h5_read_dataset(hid_t group, hid_t dxpl, const struct fsi_h5_dset *j, void *out);
/** Collective: whether the file system holding @p path has room for @p bytes more plus a margin
 *  for HDF5's metadata (rank 0 asks statvfs, all agree). HDF5 1.10 cannot recover from a write
 *  that runs out of space (the failed H5Fclose leaves a broken file object that crashes at exit),
 *  so the writers ask before each dataset instead of finding out. FSI_ERR_IO naming the file,
 *  the bytes needed and the bytes free when there is no room. */
fsi_err fsi_h5_check_space(MPI_Comm comm, const char *path, double bytes, const char *who);
/** Move the closed temporary file into place: fsync it, rename it, fsync the folder. */
fsi_err fsi_h5_commit_file(const char *tmp, const char *path, const char *dir);

#endif /* FSI_H5UTIL_H */
