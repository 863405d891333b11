/* SPDX-License-Identifier: MIT
 * io/checkpoint.h - exact-restart files: every registered field of every particle set and every
 * model's private state (core/state.h), in one parallel HDF5 file written atomically.
 *
 * Layout (docs/output.md): root attributes format = "sphfsi-checkpoint", version, time, step,
 * ranks; /sets/<set>/<field> for every registered field (owned rows, rank order, the field's
 * own component count, no padding); /state/<item> for every state item ('/' in item names
 * becomes ':'), rows rank-concatenated; /counts/sets:<set> and /counts/<item> hold each rank's
 * row count, so a restart on the same rank count finds its rows and proves it built the same
 * sizes. On another rank count every rank reads every writer's rows: a set's rows go to the
 * particles' new owners by gid, and each state item by its layout (core/state.h). The file is written as <path>.tmp, closed, fsync'ed and renamed, so a crash or a full
 * disk never leaves a half-written checkpoint under the final name.
 *
 * All functions taking a checkpoint are collective over its communicator; every rank passes
 * the same sets and state items (names, fields, types) in the same order. */
#ifndef FSI_CHECKPOINT_H
#define FSI_CHECKPOINT_H
#include <mpi.h>

#include "core/err.h"
#include "core/state.h"

struct fsi_particles; /* core/particles.h */
typedef struct fsi_checkpoint fsi_checkpoint;

/** Start writing the checkpoint of time @p t and step @p step to @p path (through
 *  <path>.tmp). */
fsi_err fsi_checkpoint_create(const char *path, MPI_Comm comm, double t, long step,
                              fsi_checkpoint **out);
/** Write every registered field of @p ps (owned particles) as set @p name. */
fsi_err fsi_checkpoint_put_set(fsi_checkpoint *ck, const char *name,
                               const struct fsi_particles *ps);
/** Write every item of @p s. */
fsi_err fsi_checkpoint_put_state(fsi_checkpoint *ck, const struct fsi_state *s);
/** Close, fsync and rename into place; frees the handle whatever happens (*ck = NULL). On
 *  failure the temporary file is removed and an earlier file of the same name is kept. */
fsi_err fsi_checkpoint_commit(fsi_checkpoint **ck);

/** Open @p path for reading; @p t and @p step receive its time and step (either may be NULL).
 *  Fails with FSI_ERR_IO when the file is missing or not a checkpoint of this format. A file of
 *  another rank count opens; reading a rank-local state item from it then fails. */
fsi_err fsi_checkpoint_open(const char *path, MPI_Comm comm, fsi_checkpoint **out, double *t,
                            long *step);
/** Whether the file was written on another rank count (read by redistribution). */
bool fsi_checkpoint_redistributed(const fsi_checkpoint *ck);
/** Read set @p name into @p ps: the file must hold exactly the fields @p ps registers (name,
 *  type, components) and as many owned particles on this rank (another rank count: as many in
 *  all, every owned gid among them). Read the sets before the state that refers to them. */
fsi_err fsi_checkpoint_get_set(fsi_checkpoint *ck, const char *name, struct fsi_particles *ps);
/** Read set @p name into @p ps, a set whose particles change ranks (a fluid, its walls): on the
 *  writer's rank count this rank's rows as written (the owned count becomes theirs), on another
 *  an even share of all rows in file order (the model then redistributes them). The same
 *  checks of fields and total count as fsi_checkpoint_get_set; ghosts are dropped. */
fsi_err fsi_checkpoint_get_set_moving(fsi_checkpoint *ck, const char *name,
                                      struct fsi_particles *ps);
/** Read every item of @p s back into its memory; each must exist with the same type and count. */
fsi_err fsi_checkpoint_get_state(fsi_checkpoint *ck, const struct fsi_state *s);
/** Close a checkpoint being read, or abandon one being written (its temporary file removed);
 *  NULL-safe; sets *ck = NULL. */
void fsi_checkpoint_close(fsi_checkpoint **ck);

#endif /* FSI_CHECKPOINT_H */
