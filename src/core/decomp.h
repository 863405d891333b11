/* SPDX-License-Identifier: MIT
 * core/decomp.h - dynamic domain decomposition for particles that move through space (the
 * fluid and its walls; docs/parallel.md).
 *
 * The domain is split into one region per rank by a recursive coordinate bisection tree built
 * collectively from the particles where they are now: each internal node cuts its region across
 * the longest extent of the points inside it, at the position that gives its two sides their
 * share of the points' weight (floor(k/2) and ceil(k/2) of its k parts). The cut is found by
 * bisection on the coordinate with integer weight sums reduced over the ranks, so it depends
 * only on the set of points and weights, not on which rank holds which point. Regions are
 * half-open boxes (a point on a cut belongs to the upper side), unbounded at the outside, so
 * every point of space has exactly one owner.
 *
 * With the tree, a particle set is migrated (every owned particle goes to the rank whose region
 * holds it, every registered field with it) and given ghosts (copies of the owned particles of
 * other ranks within a distance of this rank's region, with a halo plan that refreshes them).
 * Exchanges are MPI_Alltoall(v) over the communicator: fine for tens of ranks; a neighbour-only
 * pattern is for later. */
#ifndef FSI_DECOMP_H
#define FSI_DECOMP_H
#include <mpi.h>
#include <stdint.h>

#include "core/err.h"
#include "core/types.h"

struct fsi_particles;
struct fsi_halo;

struct fsi_decomp_node {
    int axis;      /* cut axis (internal nodes) */
    fsi_real cut;  /* points with x[axis] < cut go to child 0, the others to child 1 */
    int child[2];  /* node indices (internal nodes), -1 for a leaf */
    int part;      /* the rank of a leaf, -1 for an internal node */
};

typedef struct fsi_decomp {
    MPI_Comm comm; /* borrowed */
    int rank, nranks, dim;
    int n_nodes; /* 2 nranks - 1 */
    struct fsi_decomp_node *node;
    fsi_real (*lo)[3], (*hi)[3]; /* [nranks] the region of each rank (+-HUGE_VAL outside) */
    int64_t n_builds;            /* trees built so far */
    int32_t *node_int;           /* [4 n_nodes] axis, children, part of each node (checkpoints) */
    fsi_real *node_cut;          /* [n_nodes] cuts (checkpoints) */
} fsi_decomp;

/** An empty decomposition over @p comm (borrowed; it must outlive @p d): before the first
 *  fsi_decomp_build every point belongs to rank 0. */
fsi_err fsi_decomp_init(fsi_decomp *d, MPI_Comm comm, int dim);
void fsi_decomp_finalize(fsi_decomp *d);

/** Collective: build the tree from the points of every rank: this rank's @p n points @p x
 *  (interleaved, dim components) with positive integer weights @p w (NULL: 1 each). */
fsi_err fsi_decomp_build(fsi_decomp *d, fsi_idx n, const fsi_real *x, const int64_t *w);

/** The rank whose region holds point @p x. */
int fsi_decomp_owner(const fsi_decomp *d, const fsi_real *x);

/** Ranks other than this one whose regions come within @p r of point @p x (distance from the
 *  point to the box): up to @p cap of them in @p out, returns how many there are. */
int fsi_decomp_near(const fsi_decomp *d, const fsi_real *x, fsi_real r, int *out, int cap);

/** Collective: send every owned particle of @p ps to the rank whose region holds its position
 *  (every registered field moves). Owned particles that stay keep their order and come first,
 *  then the arrivals by source rank, each in its sender's order; ghosts are dropped. */
fsi_err fsi_decomp_migrate(const fsi_decomp *d, struct fsi_particles *ps);

/** Collective: replace the ghosts of @p ps by copies of every other rank's owned particles whose
 *  position is within @p r of this rank's region (all fields copied), ordered by source rank
 *  then the sender's order, and (re)build *@p halo, the plan that refreshes them
 *  (core/halo.h; an old plan is destroyed first). */
fsi_err fsi_decomp_ghosts(const fsi_decomp *d, struct fsi_particles *ps, fsi_real r,
                          struct fsi_halo **halo);

/** The same, choosing the particles to copy by the positions @p xsel (owned count x dim; the
 *  copies carry the set's current fields): a restart re-creates the ghosts of the last list
 *  build from its build positions. */
fsi_err fsi_decomp_ghosts_at(const fsi_decomp *d, struct fsi_particles *ps, const fsi_real *xsel,
                             fsi_real r, struct fsi_halo **halo);

/** Collective, without regions (particles with fixed owners that move a little, e.g. a classic
 *  UL solid split once): replace the ghosts of @p ps by copies of every other rank's owned
 *  particles within @p r of this rank's owned particles' bounding box (all-gathered), ordered
 *  by source rank then the sender's order, and (re)build *@p halo. */
fsi_err fsi_decomp_ghosts_boxes(MPI_Comm comm, struct fsi_particles *ps, fsi_real r,
                                struct fsi_halo **halo);

/** After node_int and node_cut were read back (a checkpoint of the same rank count): rebuild the
 *  tree and the regions from them. */
fsi_err fsi_decomp_unpack_nodes(fsi_decomp *d);

/** Keep the share [rank n / P, (rank + 1) n / P) of the first @p n_whole particles of @p ps, which
 *  every rank holds whole (a lattice every rank built from the deck), and all the particles after
 *  them (this rank's own, e.g. the mirrors of its solid particles), as the start of a
 *  decomposition. */
fsi_err fsi_decomp_take_share(const fsi_decomp *d, struct fsi_particles *ps, fsi_idx n_whole);

#endif /* FSI_DECOMP_H */
