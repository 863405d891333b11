/* SPDX-License-Identifier: MIT
 * core/nlist.h - cell-linked-list neighbour search producing full CSR neighbour lists.
 *
 * For every query point i of set A the list holds every point j of set B with |x_i - y_j| < rc
 * (strictly), in the order of the cell scan (cells by increasing index, each cell's points by
 * increasing index), not sorted by j: callers must not rely on the order within a list. Points
 * are interleaved (x[i*dim + d]). When A and B are the same array and exclude_self is set,
 * j == i is left out. The owner computes: every pair is seen from both sides, so kernels write
 * only to i and need no atomics. */
#ifndef FSI_NLIST_H
#define FSI_NLIST_H
#include "core/err.h"
#include "core/types.h"

struct fsi_nlist {
    fsi_idx n;       /* number of query points */
    fsi_idx *offset; /* [n + 1]: neighbours of i are nbr[offset[i] .. offset[i+1]) */
    fsi_idx *nbr;    /* [offset[n]] */
    fsi_idx cap_n;   /* allocated length of offset minus one */
    fsi_idx cap_nbr; /* allocated length of nbr */
};

/** A grid of cubic cells of side >= rc over the points of set B, sorted by cell. */
struct fsi_cellgrid {
    int dim;
    fsi_real lo[FSI_MAXDIM]; /* lower corner of the grid [m] */
    fsi_real cell;           /* cell side [m] */
    int ncell[FSI_MAXDIM];   /* cells per dimension */
    fsi_idx n_cells;
    fsi_idx *start; /* [n_cells + 1]: points of cell c are idx[start[c] .. start[c+1]) */
    fsi_idx *idx;   /* [n points] sorted by cell, increasing index within a cell */
    fsi_idx cap_cells, cap_pts;
};

/** Bin @p n points @p x into cells of side >= @p rc (reuses the grid's storage). */
fsi_err fsi_cellgrid_build(struct fsi_cellgrid *g, int dim, const fsi_real *x, fsi_idx n,
                           fsi_real rc);
/** Free the grid's arrays (the struct itself is caller-owned). */
void fsi_cellgrid_finalize(struct fsi_cellgrid *g);

/** Neighbours in B (binned in @p g from @p xb) of each of the @p na points @p xa within @p rc. */
fsi_err fsi_nlist_build(struct fsi_nlist *nl, const struct fsi_cellgrid *g, const fsi_real *xa,
                        fsi_idx na, const fsi_real *xb, fsi_real rc, bool exclude_self);
/** Free the list's arrays (the struct itself is caller-owned). */
void fsi_nlist_finalize(struct fsi_nlist *nl);

/** Largest squared displacement of the @p n points @p x from @p xb (a Verlet list's build
 *  positions). */
fsi_real fsi_max_disp2(const fsi_real *restrict x, const fsi_real *restrict xb, fsi_idx n,
                       int dim);

#endif /* FSI_NLIST_H */
