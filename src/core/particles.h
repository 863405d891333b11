/* SPDX-License-Identifier: MIT
 * core/particles.h - a particle set: struct of fields with owned and ghost ranges and a field
 * registry.
 *
 * One set per system (each solid body, the fluid, a wall). Every field is one contiguous array
 * holding ncomp values per particle, interleaved: field[i*ncomp + c]. So a vector field of a 2D
 * set is x[2*i], x[2*i+1] and a tensor is row-major per particle, a[i*dim*dim + r*dim + c].
 * Interleaving keeps one particle's vector in one cache line and lets HDF5 write a field as an
 * (n, ncomp) dataset with no copy. Owned particles are [0, n_owned), ghosts (read-only halo
 * copies) are [n_owned, n_owned + n_ghost). Resize, sort, migration, output and restart are
 * generic loops over the registry. Field pointers go stale after resize or sort: fetch again. */
#ifndef FSI_PARTICLES_H
#define FSI_PARTICLES_H
#include "core/err.h"
#include "core/types.h"

#define FSI_MAX_FIELDS 48
#define FSI_FIELD_NAME 32

enum fsi_field_type { FSI_T_REAL = 0, FSI_T_INT = 1, FSI_T_GID = 2 };

enum fsi_field_flags {
    FSI_F_HALO = 1 << 0,    /* copied into ghosts by the halo exchange */
    FSI_F_OUTPUT = 1 << 1,  /* written in snapshots */
    FSI_F_RESTART = 1 << 2, /* written in checkpoints */
};

struct fsi_field {
    char name[FSI_FIELD_NAME]; /* snapshot dataset name, e.g. "velocity" */
    int type;                  /* enum fsi_field_type */
    int ncomp;                 /* values per particle */
    int flags;                 /* enum fsi_field_flags */
    const char *unit;          /* SI unit string, e.g. "m/s" (static storage) */
    void *data;                /* capacity * ncomp values */
};

struct fsi_particles {
    int dim;          /* 2 (plane strain) or 3 */
    fsi_idx n_owned;  /* [0, n_owned): integrated here */
    fsi_idx n_ghost;  /* [n_owned, n_owned + n_ghost): halo copies */
    fsi_idx capacity; /* allocated length of every field, in particles */
    int n_fields;
    struct fsi_field fields[FSI_MAX_FIELDS];
    /* ids of the fields every set has (registered by create) */
    int f_gid, f_x, f_v, f_m;
};

/** Create an empty set of dimension @p dim (2 or 3) with gid, x, v and m registered. */
fsi_err fsi_particles_create(int dim, fsi_idx capacity, struct fsi_particles **out);
/** Free the set and all its fields; NULL-safe; sets *ps = NULL. */
void fsi_particles_destroy(struct fsi_particles **ps);
/** Register a field (zero-filled); @p id receives its index. Names must be unique. */
fsi_err fsi_particles_register(struct fsi_particles *ps, const char *name, int type, int ncomp,
                               const char *unit, int flags, int *id);
/** Index of the field called @p name, or -1. */
int fsi_particles_find(const struct fsi_particles *ps, const char *name);
/** Ensure room for @p capacity particles in every field (never shrinks). */
fsi_err fsi_particles_reserve(struct fsi_particles *ps, fsi_idx capacity);
/** Append @p n owned particles (zeroed; ghosts are dropped); @p first receives the first index. */
fsi_err fsi_particles_add(struct fsi_particles *ps, fsi_idx n, fsi_idx *first);
/** Reorder owned particles: new[i] = old[perm[i]] for every field; ghosts are dropped (a re-sort
 *  is followed by a new halo). */
fsi_err fsi_particles_permute(struct fsi_particles *ps, const fsi_idx *perm);
/** Keep particles keep[0..n_owned) as the owned ones and keep[n_owned..n_owned+n_ghost) as
 *  ghosts, in that order (indices into the current owned + ghost range; any order, a subset). */
fsi_err fsi_particles_select(struct fsi_particles *ps, const fsi_idx *keep, fsi_idx n_owned,
                             fsi_idx n_ghost);
/** Bytes one particle's values of field @p f take (ncomp times the element size). */
size_t fsi_field_bytes(const struct fsi_field *f);
/** Bytes held by the fields. */
size_t fsi_particles_bytes(const struct fsi_particles *ps);

static inline fsi_real *fsi_particles_real(const struct fsi_particles *ps, int id)
{
    return (fsi_real *)ps->fields[id].data;
}
static inline int32_t *fsi_particles_int(const struct fsi_particles *ps, int id)
{
    return (int32_t *)ps->fields[id].data;
}
static inline fsi_gid *fsi_particles_gid(const struct fsi_particles *ps, int id)
{
    return (fsi_gid *)ps->fields[id].data;
}

#endif /* FSI_PARTICLES_H */
