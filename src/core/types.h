/* SPDX-License-Identifier: MIT
 * core/types.h - basic scalar and index types shared by every module. */
#ifndef FSI_TYPES_H
#define FSI_TYPES_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef double fsi_real; /* all state is double; static-asserted equal to sunrealtype in app */
typedef int32_t fsi_idx; /* local particle / list index */
typedef int64_t fsi_gid; /* global particle id: survives sort, migration and restart */

#define FSI_MAXDIM 3

/* What limits a body's stable time step (a model's stable_dt, reported by `sphfsi check`). */
struct fsi_dt_limit {
    const char *criterion; /* e.g. "acoustic: cfl h / (c + |v|max)" */
    fsi_idx index;         /* the local particle (or element) that sets it (-1: a uniform bound) */
    bool element;          /* index names an element (finite elements), not a particle */
};

#endif /* FSI_TYPES_H */
