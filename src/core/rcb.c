/* SPDX-License-Identifier: MIT
 * core/rcb.c - recursive coordinate bisection (rcb.h). */
#include "core/rcb.h"

#include <math.h>
#include <stdlib.h>

#include "core/mem.h"

struct rcb {
    int dim;
    const fsi_real *x, *w;
};

/* qsort has no context argument: sort (axis key, index) records instead. */
struct rec {
    fsi_real key;
    fsi_idx i;
};

static int cmp_rec(const void *a, const void *b)
{
    const struct rec *p = a, *q = b;
    if (p->key != q->key) {
        return p->key < q->key ? -1 : 1;
    }
    return (p->i > q->i) - (p->i < q->i);
}

/* Split idx[0, n) into parts [first, first + k); @p tmp: n records of scratch. */
static void split(const struct rcb *r, fsi_idx *idx, fsi_idx n, int first, int k, int32_t *part,
                  struct rec *tmp)
{
    if (k == 1 || n == 0) {
        for (fsi_idx q = 0; q < n; q++) {
            part[idx[q]] = first;
        }
        return;
    }
    /* the longest extent */
    fsi_real lo[FSI_MAXDIM], hi[FSI_MAXDIM];
    for (int d = 0; d < r->dim; d++) {
        lo[d] = INFINITY;
        hi[d] = -INFINITY;
    }
    for (fsi_idx q = 0; q < n; q++) {
        for (int d = 0; d < r->dim; d++) {
            const fsi_real v = r->x[(size_t)idx[q] * r->dim + d];
            lo[d] = v < lo[d] ? v : lo[d];
            hi[d] = v > hi[d] ? v : hi[d];
        }
    }
    int axis = 0;
    for (int d = 1; d < r->dim; d++) {
        if (hi[d] - lo[d] > hi[axis] - lo[axis]) {
            axis = d;
        }
    }
    for (fsi_idx q = 0; q < n; q++) {
        tmp[q].key = r->x[(size_t)idx[q] * r->dim + axis];
        tmp[q].i = idx[q];
    }
    qsort(tmp, (size_t)n, sizeof(*tmp), cmp_rec);
    double total = 0;
    for (fsi_idx q = 0; q < n; q++) {
        total += r->w ? r->w[tmp[q].i] : 1.0;
    }
    const int kl = k / 2;
    const double target = total * kl / k;
    /* the first cut where the left weight reaches the target, and at least one point a side */
    fsi_idx cut = 0;
    double acc = 0;
    while (cut < n - 1 && acc + 0.5 * (r->w ? r->w[tmp[cut].i] : 1.0) < target) {
        acc += r->w ? r->w[tmp[cut].i] : 1.0;
        cut++;
    }
    if (cut == 0) {
        cut = 1;
    }
    for (fsi_idx q = 0; q < n; q++) {
        idx[q] = tmp[q].i;
    }
    split(r, idx, cut, first, kl, part, tmp);
    split(r, idx + cut, n - cut, first + kl, k - kl, part, tmp + cut);
}

fsi_err fsi_rcb_partition(int dim, fsi_idx n, const fsi_real *x, const fsi_real *w, int nparts,
                          int32_t *part)
{
    FSI_CHECK(dim >= 1 && dim <= FSI_MAXDIM && n >= 0 && nparts >= 1 && (n == 0 || (x && part)),
              FSI_ERR_ARG, "bad arguments");
    for (fsi_idx i = 0; w && i < n; i++) {
        FSI_CHECK(w[i] > 0 && isfinite(w[i]), FSI_ERR_ARG, "weight %g of point %d", w[i], (int)i);
    }
    if (n == 0) {
        return FSI_OK;
    }
    fsi_idx *idx = fsi_malloc("rcb", (size_t)n, sizeof(fsi_idx));
    struct rec *tmp = fsi_malloc("rcb", (size_t)n, sizeof(struct rec));
    if (!idx || !tmp) {
        fsi_free(idx);
        fsi_free(tmp);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate the bisection of %d points", (int)n);
    }
    for (fsi_idx i = 0; i < n; i++) {
        idx[i] = i;
    }
    const struct rcb r = {dim, x, w};
    split(&r, idx, n, 0, nparts, part, tmp);
    fsi_free(idx);
    fsi_free(tmp);
    return FSI_OK;
}
