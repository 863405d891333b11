/* SPDX-License-Identifier: MIT
 * core/nlist.c - cell grid (counting sort) and CSR neighbour lists.
 *
 * The grid spans the bounding box of set B. Its cell side is rc, enlarged when the box is so
 * sparse that the cell count would exceed a few cells per point (keeps memory O(n)). A query
 * point outside the box still finds its neighbours: cell coordinates are clamped and the
 * distance test is exact. A query scans, per row of its 3^dim cell block, one contiguous range
 * of the sorted points, with a branch-free append (no per-list sort). */
#include "core/nlist.h"

#include <math.h>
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

/* Append to @p out the points idx[s0 .. s1) of @p xb within rc of @p xi, other than @p self
 * (-1 for none); returns the count. Branch-free: every candidate is written, and the slot of a
 * rejected one is overwritten by the next (the caller reserves s1 - s0 slots). The squared
 * distance is summed in increasing d, as everywhere else. */
static inline fsi_idx scan_2d(const fsi_idx *restrict idx, fsi_idx s0, fsi_idx s1,
                              const fsi_real *restrict xb, const fsi_real *xi, fsi_real rc2,
                              fsi_idx self, fsi_idx *restrict out)
{
    fsi_idx k = 0;
    for (fsi_idx s = s0; s < s1; s++) {
        const fsi_idx j = idx[s];
        const fsi_real dx = xi[0] - xb[(size_t)j * 2], dy = xi[1] - xb[(size_t)j * 2 + 1];
        out[k] = j;
        k += (dx * dx + dy * dy < rc2) & (j != self);
    }
    return k;
}

static inline fsi_idx scan_3d(const fsi_idx *restrict idx, fsi_idx s0, fsi_idx s1,
                              const fsi_real *restrict xb, const fsi_real *xi, fsi_real rc2,
                              fsi_idx self, fsi_idx *restrict out)
{
    fsi_idx k = 0;
    for (fsi_idx s = s0; s < s1; s++) {
        const fsi_idx j = idx[s];
        const fsi_real *xj = xb + (size_t)j * 3;
        const fsi_real dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
        out[k] = j;
        k += (dx * dx + dy * dy + dz * dz < rc2) & (j != self);
    }
    return k;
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
    FSI_CALL(grow_idx(&nl->nbr, &nl->cap_nbr, 1, "nlist")); /* nbr + k is always valid */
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
        const fsi_idx self = exclude_self ? i : -1;
        for (int cz = lo[2]; cz <= hi[2]; cz++) {
            for (int cy = lo[1]; cy <= hi[1]; cy++) {
                if (lo[0] > hi[0]) {
                    continue;
                }
                /* cells lo[0] .. hi[0] of a row are consecutive: one contiguous range of idx */
                const fsi_idx c = ((fsi_idx)cz * g->ncell[1] + cy) * g->ncell[0];
                const fsi_idx s0 = g->start[c + lo[0]], s1 = g->start[c + hi[0] + 1];
                if (k + (s1 - s0) > nl->cap_nbr) {
                    FSI_CALL(grow_idx(&nl->nbr, &nl->cap_nbr, k + (s1 - s0), "nlist"));
                }
                k += dim == 2 ? scan_2d(g->idx, s0, s1, xb, xi, rc2, self, nl->nbr + k)
                              : scan_3d(g->idx, s0, s1, xb, xi, rc2, self, nl->nbr + k);
            }
        }
        nl->offset[i + 1] = k;
    }
    return FSI_OK;
}

fsi_real fsi_max_disp2(const fsi_real *restrict x, const fsi_real *restrict xb, fsi_idx n,
                       int dim)
{
    fsi_real m = 0;
    for (fsi_idx i = 0; i < n; i++) {
        fsi_real d2 = 0;
        for (int d = 0; d < dim; d++) {
            const fsi_real dx = x[(size_t)i * dim + d] - xb[(size_t)i * dim + d];
            d2 += dx * dx;
        }
        m = d2 > m ? d2 : m;
    }
    return m;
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
