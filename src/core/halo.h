/* SPDX-License-Identifier: MIT
 * core/halo.h - ghost exchange between ranks (docs/parallel.md).
 *
 * A particle set holds its owned particles in [0, n_owned) and read-only copies of particles
 * other ranks own in [n_owned, n_owned + n_ghost) (core/particles.h). A halo is the plan that
 * keeps the copies current: built once from the global ids this rank owns and the ids (and
 * owners) it needs as ghosts, it then moves any per-particle array forward (owners -> ghost
 * slots) or backward (ghost slots summed into their owners, for kernels that scatter). Messages
 * go only between ranks that share ghosts (nonblocking point-to-point), so the cost follows the
 * halo's size, not the rank count. */
#ifndef FSI_HALO_H
#define FSI_HALO_H
#include <mpi.h>
#include <stddef.h>

#include "core/err.h"
#include "core/types.h"

struct fsi_particles;
typedef struct fsi_halo fsi_halo;

/** Collective: the worst error code over @p comm; a rank that did not fail itself records that
 *  @p who failed on another rank, so every rank leaves with the same code and a message. */
fsi_err fsi_mpi_agree(MPI_Comm comm, const char *who, fsi_err e);

/** Build the plan: this rank owns the @p n_owned particles @p owned_gid; ghost k (slot
 *  n_owned + k) is the particle @p ghost_gid[k] owned by rank @p ghost_rank[k]. Collective over
 *  @p comm (duplicated). Fails on every rank if some rank asks for a gid its named owner does not
 *  own. */
fsi_err fsi_halo_create(MPI_Comm comm, fsi_idx n_owned, const fsi_gid *owned_gid, fsi_idx n_ghost,
                        const fsi_gid *ghost_gid, const int *ghost_rank, fsi_halo **out);
void fsi_halo_destroy(fsi_halo **h); /**< NULL-safe; sets *h = NULL. Collective. */

/** Forward: copy every owner's values into the ghost slots of @p data, an array of
 *  (n_owned + n_ghost) particles of @p ncomp elements of @p elem_size bytes. Collective. */
fsi_err fsi_halo_forward(fsi_halo *h, void *data, int ncomp, size_t elem_size);
/** Backward: add the ghost slots of @p data (ncomp reals per particle) into their owners, then
 *  zero the ghost slots. Collective. */
fsi_err fsi_halo_backward_add(fsi_halo *h, fsi_real *data, int ncomp);
/** Forward every field of @p ps flagged FSI_F_HALO (ps must have the plan's owned and ghost
 *  counts). Collective. */
fsi_err fsi_halo_forward_fields(fsi_halo *h, struct fsi_particles *ps);
/** Particles this rank sends per forward exchange (the halo's size, for the scaling model). */
fsi_idx fsi_halo_send_count(const fsi_halo *h);
/** The plan's communicator (its duplicate of the one it was built on). */
MPI_Comm fsi_halo_comm(const fsi_halo *h);
/** Ranks this rank exchanges with. */
int fsi_halo_neighbours(const fsi_halo *h);

#endif /* FSI_HALO_H */
