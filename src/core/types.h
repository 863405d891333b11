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

#endif /* FSI_TYPES_H */
