/* SPDX-License-Identifier: MIT
 * core/nlist.c - cell grid (counting sort) and CSR neighbour lists.
 *
 * The grid spans the bounding box of set B. Its cell side is rc, enlarged when the box is so
 * sparse that the cell count would exceed a few cells per point (keeps memory O(n)). A query
 * point outside the box still finds its neighbours: cell coordinates are clamped and the
 * distance test is exact. */
#include "core/nlist.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/mem.h"

static fsi_err grow_idx(fsi_idx **p, fsi_idx *cap, fsi_idx need, const char *label)
{
    if (need <= *cap) {
        return FSI_OK;
    }
    fsi_idx c = *cap > 0 ? *cap : 64;
    while (c < need) {
        FSI_CHECK(c < INT32_MAX / 2, FSI_ERR_MEM, "%s: %d entries exceed the index range", label,
                  (int)need);
        c *= 2;
    }
    fsi_idx *q = fsi_realloc(label, *p, (size_t)c, sizeof(fsi_idx));
    FSI_CHECK(q, FSI_ERR_MEM, "%s: cannot allocate %d entries", label, (int)c);
    *p = q;
    *cap = c;
    return FSI_OK;
}

static inline int clampi(int v, int lo, int hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static inline fsi_idx cell_of(const struct fsi_cellgrid *g, const fsi_real *x)
{
    fsi_idx c = 0;
    for (int d = g->dim - 1; d >= 0; d--) {
        int k = clampi((int)floor((x[d] - g->lo[d]) / g->cell), 0, g->ncell[d] - 1);
        c = c * g->ncell[d] + k;
    }
    return c;
}

fsi_err fsi_cellgrid_build(struct fsi_cellgrid *g, int dim, const fsi_real *x, fsi_idx n,
                           fsi_real rc)
{
    FSI_CHECK(g && (x || n == 0), FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(dim == 2 || dim == 3, FSI_ERR_ARG, "dimension %d", dim);
    FSI_CHECK(rc > 0 && isfinite(rc), FSI_ERR_ARG, "search radius %g must be positive", rc);
    g->dim = dim;
    fsi_real lo[FSI_MAXDIM] = {0, 0, 0}, hi[FSI_MAXDIM] = {0, 0, 0};
    for (int d = 0; d < dim; d++) {
        lo[d] = n > 0 ? x[d] : 0;
        hi[d] = lo[d];
    }
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            fsi_real v = x[i * dim + d];
            FSI_CHECK(isfinite(v), FSI_ERR_NUMERIC, "point %d has a non-finite coordinate", (int)i);
            lo[d] = v < lo[d] ? v : lo[d];
            hi[d] = v > hi[d] ? v : hi[d];
        }
    }
    fsi_real cell = rc;
    double limit = 4.0 * (double)n + 64.0;
    for (;;) {
        double total = 1;
        for (int d = 0; d < dim; d++) {
            total *= floor((hi[d] - lo[d]) / cell) + 1;
        }
        if (total <= limit) {
            break;
        }
        cell *= 1.5;
    }
    g->cell = cell;
    g->n_cells = 1;
    for (int d = 0; d < dim; d++) {
        g->lo[d] = lo[d];
        g->ncell[d] = (int)floor((hi[d] - lo[d]) / cell) + 1;
        g->n_cells *= g->ncell[d];
    }
    for (int d = dim; d < FSI_MAXDIM; d++) {
        g->ncell[d] = 1;
        g->lo[d] = 0;
    }
    FSI_CALL(grow_idx(&g->start, &g->cap_cells, g->n_cells + 1, "cellgrid"));
    FSI_CALL(grow_idx(&g->idx, &g->cap_pts, n > 0 ? n : 1, "cellgrid"));
    memset(g->start, 0, sizeof(fsi_idx) * (size_t)(g->n_cells + 1));
    for (fsi_idx i = 0; i < n; i++) {
        g->start[cell_of(g, x + (size_t)i * dim) + 1]++;
    }
    for (fsi_idx c = 0; c < g->n_cells; c++) {
        g->start[c + 1] += g->start[c];
    }
    /* stable counting sort: use idx slots as a running fill position per cell */
    for (fsi_idx i = 0; i < n; i++) {
        fsi_idx c = cell_of(g, x + (size_t)i * dim);
        g->idx[g->start[c]++] = i;
    }
    for (fsi_idx c = g->n_cells; c > 0; c--) {
        g->start[c] = g->start[c - 1];
    }
    g->start[0] = 0;
    return FSI_OK;
}

void fsi_cellgrid_finalize(struct fsi_cellgrid *g)
{
    if (!g) {
        return;
    }
    fsi_free(g->start);
    fsi_free(g->idx);
    memset(g, 0, sizeof(*g));
}

static int cmp_idx(const void *a, const void *b)
{
    fsi_idx x = *(const fsi_idx *)a, y = *(const fsi_idx *)b;
    return (x > y) - (x < y);
}

fsi_err fsi_nlist_build(struct fsi_nlist *nl, const struct fsi_cellgrid *g, const fsi_real *xa,
                        fsi_idx na, const fsi_real *xb, fsi_real rc, bool exclude_self)
{
    FSI_CHECK(nl && g && (xa || na == 0), FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(rc <= g->cell * (1 + 1e-12), FSI_ERR_ARG, "radius %g exceeds the cell size %g", rc,
              g->cell);
    const int dim = g->dim;
    const fsi_real rc2 = rc * rc;
    FSI_CALL(grow_idx(&nl->offset, &nl->cap_n, na + 1, "nlist"));
    nl->n = na;
    nl->offset[0] = 0;
    fsi_idx k = 0;
    for (fsi_idx i = 0; i < na; i++) {
        const fsi_real *xi = xa + (size_t)i * dim;
        int lo[FSI_MAXDIM] = {0, 0, 0}, hi[FSI_MAXDIM] = {0, 0, 0};
        for (int d = 0; d < dim; d++) {
            int c = (int)floor((xi[d] - g->lo[d]) / g->cell);
            lo[d] = clampi(c - 1, 0, g->ncell[d] - 1);
            hi[d] = clampi(c + 1, 0, g->ncell[d] - 1);
            if (c + 1 < 0 || c - 1 > g->ncell[d] - 1) { /* farther than one cell outside */
                lo[d] = 1;
                hi[d] = 0;
            }
        }
        fsi_idx first = k;
        for (int cz = lo[2]; cz <= hi[2]; cz++) {
            for (int cy = lo[1]; cy <= hi[1]; cy++) {
                for (int cx = lo[0]; cx <= hi[0]; cx++) {
                    fsi_idx c = ((fsi_idx)cz * g->ncell[1] + cy) * g->ncell[0] + cx;
                    for (fsi_idx s = g->start[c]; s < g->start[c + 1]; s++) {
                        fsi_idx j = g->idx[s];
                        if (exclude_self && j == i) {
                            continue;
                        }
                        const fsi_real *xj = xb + (size_t)j * dim;
                        fsi_real r2 = 0;
                        for (int d = 0; d < dim; d++) {
                            fsi_real dx = xi[d] - xj[d];
                            r2 += dx * dx;
                        }
                        if (r2 < rc2) {
                            if (k >= nl->cap_nbr) {
                                FSI_CALL(grow_idx(&nl->nbr, &nl->cap_nbr, k + 1, "nlist"));
                            }
                            nl->nbr[k++] = j;
                        }
                    }
                }
            }
        }
        if (k > first) {
            qsort(nl->nbr + first, (size_t)(k - first), sizeof(fsi_idx), cmp_idx);
        }
        nl->offset[i + 1] = k;
    }
    return FSI_OK;
}

void fsi_nlist_finalize(struct fsi_nlist *nl)
{
    if (!nl) {
        return;
    }
    fsi_free(nl->offset);
    fsi_free(nl->nbr);
    memset(nl, 0, sizeof(*nl));
}
