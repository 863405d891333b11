/* SPDX-License-Identifier: MIT
 * io/probe.h - CSV time series at OUT/probes/<name>.csv: a header line whose first column is `t`,
 * then one row per sample. Rows are flushed so a killed run keeps what it sampled. */
#ifndef FSI_PROBE_H
#define FSI_PROBE_H
#include "core/err.h"
#include "core/types.h"

typedef struct fsi_probe_file fsi_probe_file;

/** Create OUT/probes/<name>.csv with columns t, cols[0..ncol). */
fsi_err fsi_probe_file_open(const char *outdir, const char *name, int ncol, const char *const *cols,
                            fsi_probe_file **out);
/** Append one row: t then ncol values (printed with 17 significant digits). */
fsi_err fsi_probe_file_row(fsi_probe_file *f, fsi_real t, const fsi_real *vals);
/** Bytes written so far (header included): what a checkpoint records to resume the file. */
long fsi_probe_file_bytes(const fsi_probe_file *f);
/** Reopen OUT/probes/<name>.csv to continue a run from a checkpoint: cut it to its first @p bytes
 *  (rows written after the checkpoint go) and append from there. Fails when the file is missing
 *  or shorter than that. */
fsi_err fsi_probe_file_resume(const char *outdir, const char *name, int ncol, long bytes,
                              fsi_probe_file **out);
/** Close; NULL-safe; sets *f = NULL. */
void fsi_probe_file_close(fsi_probe_file **f);

#endif /* FSI_PROBE_H */
