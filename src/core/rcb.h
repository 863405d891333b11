/* SPDX-License-Identifier: MIT
 * core/rcb.h - recursive coordinate bisection: split weighted points into parts of nearly equal
 * weight, each a box of space (docs/parallel.md).
 *
 * A set of points and a number of parts k is cut across its longest extent at the weighted
 * position that gives the two sides floor(k/2) and ceil(k/2) parts' worth of weight, and each
 * side is cut again until every part is one box. Points are ordered by (coordinate, index) along
 * the cut axis, so the result depends only on the input: every rank computing it from the same
 * points gets the same parts, without communication. */
#ifndef FSI_RCB_H
#define FSI_RCB_H
#include "core/err.h"
#include "core/types.h"

/** Assign each of the @p n points @p x (interleaved, @p dim components) to a part in
 *  [0, @p nparts): @p part receives n values. @p w: a positive weight per point (NULL: all 1),
 *  e.g. the neighbour count as the cost of a point. */
fsi_err fsi_rcb_partition(int dim, fsi_idx n, const fsi_real *x, const fsi_real *w, int nparts,
                          int32_t *part);

#endif /* FSI_RCB_H */
