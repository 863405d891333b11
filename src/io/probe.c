/* SPDX-License-Identifier: MIT
 * io/probe.c - CSV probe files. */
#define _POSIX_C_SOURCE 200809L /* truncate */
#include "io/probe.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/mem.h"

struct fsi_probe_file {
    FILE *fp;
    int ncol;
    char path[4096];
};

fsi_err fsi_probe_file_open(const char *outdir, const char *name, int ncol, const char *const *cols,
                            fsi_probe_file **out)
{
    FSI_CHECK(outdir && name && out && ncol >= 0, FSI_ERR_ARG, "bad arguments");
    char dir[2048];
    snprintf(dir, sizeof dir, "%s/probes", outdir);
    FSI_CHECK(mkdir(dir, 0777) == 0 || errno == EEXIST, FSI_ERR_IO, "cannot create '%s': %s", dir,
              strerror(errno));
    fsi_probe_file *f = fsi_malloc("probe", 1, sizeof(*f));
    FSI_CHECK(f, FSI_ERR_MEM, "cannot allocate probe");
    snprintf(f->path, sizeof f->path, "%s/%s.csv", dir, name);
    f->fp = fopen(f->path, "w");
    if (!f->fp) {
        fsi_free(f);
        FSI_CHECK(0, FSI_ERR_IO, "cannot open '%s/%s.csv': %s", dir, name, strerror(errno));
    }
    f->ncol = ncol;
    fprintf(f->fp, "t");
    for (int c = 0; c < ncol; c++) {
        fprintf(f->fp, ",%s", cols[c]);
    }
    fprintf(f->fp, "\n");
    *out = f;
    return FSI_OK;
}

fsi_err fsi_probe_file_row(fsi_probe_file *f, fsi_real t, const fsi_real *vals)
{
    FSI_CHECK(f && f->fp, FSI_ERR_ARG, "probe file not open");
    fprintf(f->fp, "%.17g", t);
    for (int c = 0; c < f->ncol; c++) {
        fprintf(f->fp, ",%.17g", vals[c]);
    }
    FSI_CHECK(fprintf(f->fp, "\n") > 0 && fflush(f->fp) == 0, FSI_ERR_IO, "cannot write '%s': %s",
              f->path, strerror(errno));
    return FSI_OK;
}

long fsi_probe_file_bytes(const fsi_probe_file *f)
{
    return f && f->fp ? ftell(f->fp) : -1;
}

fsi_err fsi_probe_file_resume(const char *outdir, const char *name, int ncol, long bytes,
                              fsi_probe_file **out)
{
    FSI_CHECK(outdir && name && out && ncol >= 0 && bytes >= 0, FSI_ERR_ARG, "bad arguments");
    fsi_probe_file *f = fsi_malloc("probe", 1, sizeof(*f));
    FSI_CHECK(f, FSI_ERR_MEM, "cannot allocate probe");
    snprintf(f->path, sizeof f->path, "%s/probes/%s.csv", outdir, name);
    f->ncol = ncol;
    struct stat st;
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(stat(f->path, &st) == 0, e, FSI_ERR_IO, fail,
                   "cannot resume probe file '%s': %s", f->path, strerror(errno));
    FSI_CHECK_GOTO(st.st_size >= bytes, e, FSI_ERR_IO, fail,
                   "cannot resume probe file '%s': it holds %lld bytes, the checkpoint had "
                   "written %ld",
                   f->path, (long long)st.st_size, bytes);
    FSI_CHECK_GOTO(truncate(f->path, (off_t)bytes) == 0, e, FSI_ERR_IO, fail,
                   "cannot cut probe file '%s' to %ld bytes: %s", f->path, bytes, strerror(errno));
    f->fp = fopen(f->path, "a");
    FSI_CHECK_GOTO(f->fp && fseek(f->fp, 0, SEEK_END) == 0, e, FSI_ERR_IO, fail,
                   "cannot open '%s': %s", f->path, strerror(errno));
    *out = f;
    return FSI_OK;
fail:
    fsi_free(f);
    return e;
}

void fsi_probe_file_close(fsi_probe_file **f)
{
    if (!f || !*f) {
        return;
    }
    if ((*f)->fp) {
        fclose((*f)->fp);
    }
    fsi_free(*f);
    *f = NULL;
}
