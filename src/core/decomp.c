/* SPDX-License-Identifier: MIT
 * core/decomp.c - the bisection tree, migration and ghost selection (decomp.h). */
#include "core/decomp.h"

#include <math.h>
#include <string.h>

#include "core/halo.h"
#include "core/mem.h"
#include "core/particles.h"

/* Bisection steps on a cut coordinate: 2^-64 of the node's extent is below round-off, so the
 * interval stops shrinking well before (the steps then change nothing). */
#define DECOMP_BISECT 64

fsi_err fsi_decomp_init(fsi_decomp *d, MPI_Comm comm, int dim)
{
    FSI_CHECK(d && (dim == 2 || dim == 3), FSI_ERR_ARG, "bad arguments");
    memset(d, 0, sizeof(*d));
    d->comm = comm;
    d->dim = dim;
    MPI_Comm_rank(comm, &d->rank);
    MPI_Comm_size(comm, &d->nranks);
    const int P = d->nranks;
    d->node = fsi_malloc("decomp", (size_t)(2 * P - 1), sizeof(*d->node));
    d->lo = fsi_malloc("decomp", (size_t)P, sizeof(*d->lo));
    d->hi = fsi_malloc("decomp", (size_t)P, sizeof(*d->hi));
    d->node_int = fsi_malloc("decomp", (size_t)(2 * P - 1) * 4, sizeof(int32_t));
    d->node_cut = fsi_malloc("decomp", (size_t)(2 * P - 1), sizeof(fsi_real));
    if (!d->node || !d->lo || !d->hi || !d->node_int || !d->node_cut) {
        fsi_decomp_finalize(d);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate the decomposition of %d ranks", P);
    }
    /* until the first build: one leaf holding all space, rank 0's */
    d->n_nodes = 1;
    d->node[0] = (struct fsi_decomp_node){0, 0, {-1, -1}, 0};
    for (int p = 0; p < P; p++) {
        for (int a = 0; a < 3; a++) {
            d->lo[p][a] = p == 0 ? -HUGE_VAL : 0;
            d->hi[p][a] = p == 0 ? HUGE_VAL : 0;
        }
    }
    return FSI_OK;
}

void fsi_decomp_finalize(fsi_decomp *d)
{
    if (!d) {
        return;
    }
    fsi_free(d->node);
    fsi_free(d->lo);
    fsi_free(d->hi);
    fsi_free(d->node_int);
    fsi_free(d->node_cut);
    d->node_int = NULL;
    d->node_cut = NULL;
    d->node = NULL;
    d->lo = d->hi = NULL;
}

/* The regions of the leaves below @p k, whose region is [lo, hi). */
static void leaf_boxes(fsi_decomp *d, int k, const fsi_real *lo, const fsi_real *hi)
{
    const struct fsi_decomp_node *nd = &d->node[k];
    if (nd->part >= 0) {
        memcpy(d->lo[nd->part], lo, 3 * sizeof(fsi_real));
        memcpy(d->hi[nd->part], hi, 3 * sizeof(fsi_real));
        return;
    }
    fsi_real l1[3], h0[3];
    memcpy(l1, lo, sizeof l1);
    memcpy(h0, hi, sizeof h0);
    h0[nd->axis] = nd->cut;
    l1[nd->axis] = nd->cut;
    leaf_boxes(d, nd->child[0], lo, h0);
    leaf_boxes(d, nd->child[1], l1, hi);
}

/* One level of the build: the *n_act active nodes act[] (node id with parts [p0[id], p0[id] +
 * np[id])), the points' nodes nd[]. Cuts every active node, moves its points to its children and
 * leaves the next level's active nodes (two parts or more) in act[] and *n_act. */
struct build_ctx {
    fsi_decomp *d;
    fsi_idx n;
    const fsi_real *x;
    const int64_t *w;
    int *nd;              /* node of each point */
    int *slot;            /* [2P-1] position of a node in act[], -1 if not active */
    int *p0, *np;         /* [2P-1] first part and part count of each node */
    fsi_real *box, *ab;   /* [2 na dim] bounding boxes, [2 na] bisection interval */
    int64_t *wsum, *wt, *wab; /* [na] weight below mid, [na] total, [2 na] below a and b */
    int64_t *target;          /* [na] the weight the lower side should get */
    int *axis, *nxt;          /* [na] cut axis, [2 na] the next level's active nodes */
};

static fsi_err build_level(struct build_ctx *b, int *act, int *n_act, int *next_node)
{
    const int na = *n_act;
    fsi_decomp *d = b->d;
    const int dim = d->dim;
    for (int k = 0; k < na; k++) {
        b->slot[act[k]] = k;
        for (int a = 0; a < dim; a++) {
            b->box[(size_t)k * dim + a] = HUGE_VAL;                 /* min */
            b->box[(size_t)(na + k) * dim + a] = HUGE_VAL;          /* -max */
        }
        b->wt[k] = 0;
    }
    for (fsi_idx i = 0; i < b->n; i++) {
        const int k = b->nd[i] >= 0 ? b->slot[b->nd[i]] : -1;
        if (k < 0) {
            continue;
        }
        for (int a = 0; a < dim; a++) {
            const fsi_real xa = b->x[(size_t)i * dim + a];
            fsi_real *mn = &b->box[(size_t)k * dim + a], *mx = &b->box[(size_t)(na + k) * dim + a];
            *mn = xa < *mn ? xa : *mn;
            *mx = -xa < *mx ? -xa : *mx;
        }
        b->wt[k] += b->w ? b->w[i] : 1;
    }
    FSI_CHECK(MPI_Allreduce(MPI_IN_PLACE, b->box, 2 * na * dim, MPI_DOUBLE, MPI_MIN, d->comm) ==
                      MPI_SUCCESS &&
                  MPI_Allreduce(MPI_IN_PLACE, b->wt, na, MPI_INT64_T, MPI_SUM, d->comm) ==
                      MPI_SUCCESS,
              FSI_ERR_MPI, "MPI_Allreduce failed in the decomposition");
    /* the axis of longest extent; the interval [a, b) holds every point of the node */
    int *axis = b->axis;
    int64_t *target = b->target;
    for (int k = 0; k < na; k++) {
        int ax = 0;
        fsi_real ext = -1;
        for (int a = 0; a < dim; a++) {
            const fsi_real e = -b->box[(size_t)(na + k) * dim + a] - b->box[(size_t)k * dim + a];
            if (e > ext) {
                ext = e;
                ax = a;
            }
        }
        axis[k] = ax;
        fsi_real lo = b->box[(size_t)k * dim + ax], hi = -b->box[(size_t)(na + k) * dim + ax];
        if (!(lo <= hi)) { /* no point in the node (fewer points than parts) */
            lo = hi = 0;
        }
        b->ab[2 * k] = lo;
        b->ab[2 * k + 1] = nextafter(hi, HUGE_VAL);
        const int kn = b->np[act[k]];
        target[k] = b->wt[k] / kn * (kn / 2) + b->wt[k] % kn * (kn / 2) / kn;
        b->wab[2 * k] = 0;
        b->wab[2 * k + 1] = b->wt[k];
    }
    for (int it = 0; it < DECOMP_BISECT; it++) {
        for (int k = 0; k < na; k++) {
            b->wsum[k] = 0;
        }
        for (fsi_idx i = 0; i < b->n; i++) {
            const int k = b->nd[i] >= 0 ? b->slot[b->nd[i]] : -1;
            if (k >= 0 &&
                b->x[(size_t)i * dim + axis[k]] < 0.5 * (b->ab[2 * k] + b->ab[2 * k + 1])) {
                b->wsum[k] += b->w ? b->w[i] : 1;
            }
        }
        FSI_CHECK(MPI_Allreduce(MPI_IN_PLACE, b->wsum, na, MPI_INT64_T, MPI_SUM, d->comm) ==
                      MPI_SUCCESS,
                  FSI_ERR_MPI, "MPI_Allreduce failed in the decomposition");
        for (int k = 0; k < na; k++) {
            const int side = b->wsum[k] < target[k] ? 0 : 1; /* mid becomes a, or b */
            b->ab[2 * k + side] = 0.5 * (b->ab[2 * k] + b->ab[2 * k + 1]);
            b->wab[2 * k + side] = b->wsum[k];
        }
    }
    /* the cut: whichever end of the interval gives the closer share */
    int nact = 0, *nxt = b->nxt;
    for (int k = 0; k < na; k++) {
        const int id = act[k];
        struct fsi_decomp_node *nd = &d->node[id];
        const int64_t under = target[k] - b->wab[2 * k], over = b->wab[2 * k + 1] - target[k];
        nd->axis = axis[k];
        nd->cut = under <= over ? b->ab[2 * k] : b->ab[2 * k + 1];
        nd->part = -1;
        const int kl = b->np[id] / 2;
        for (int s = 0; s < 2; s++) {
            const int c = (*next_node)++;
            nd->child[s] = c;
            b->p0[c] = s == 0 ? b->p0[id] : b->p0[id] + kl;
            b->np[c] = s == 0 ? kl : b->np[id] - kl;
            d->node[c] = (struct fsi_decomp_node){0, 0, {-1, -1}, b->np[c] == 1 ? b->p0[c] : -1};
            if (b->np[c] > 1) {
                nxt[nact++] = c;
            }
        }
    }
    for (fsi_idx i = 0; i < b->n; i++) {
        const int k = b->nd[i] >= 0 ? b->slot[b->nd[i]] : -1;
        if (k >= 0) {
            const struct fsi_decomp_node *nd = &d->node[act[k]];
            b->nd[i] = nd->child[b->x[(size_t)i * dim + nd->axis] < nd->cut ? 0 : 1];
        }
    }
    for (int k = 0; k < na; k++) {
        b->slot[act[k]] = -1;
    }
    memcpy(act, nxt, sizeof(int) * (size_t)nact);
    *n_act = nact;
    return FSI_OK;
}

fsi_err fsi_decomp_build(fsi_decomp *d, fsi_idx n, const fsi_real *x, const int64_t *w)
{
    FSI_CHECK(d && d->node && n >= 0 && (n == 0 || x), FSI_ERR_ARG, "bad arguments");
    const int P = d->nranks, dim = d->dim, NN = 2 * P - 1;
    d->n_builds++;
    d->n_nodes = NN;
    d->node[0] = (struct fsi_decomp_node){0, 0, {-1, -1}, P == 1 ? 0 : -1};
    fsi_err e = FSI_OK;
    struct build_ctx b = {.d = d, .n = n, .x = x, .w = w};
    b.nd = fsi_malloc("decomp", (size_t)n + 1, sizeof(int));
    b.slot = fsi_malloc("decomp", (size_t)NN, sizeof(int));
    b.p0 = fsi_malloc("decomp", (size_t)NN, sizeof(int));
    b.np = fsi_malloc("decomp", (size_t)NN, sizeof(int));
    b.axis = fsi_malloc("decomp", (size_t)P, sizeof(int));
    b.nxt = fsi_malloc("decomp", (size_t)2 * P, sizeof(int));
    b.target = fsi_malloc("decomp", (size_t)P, sizeof(int64_t));
    int *act = fsi_malloc("decomp", (size_t)NN, sizeof(int));
    b.box = fsi_malloc("decomp", (size_t)2 * P * dim, sizeof(fsi_real));
    b.ab = fsi_malloc("decomp", (size_t)2 * P, sizeof(fsi_real));
    b.wsum = fsi_malloc("decomp", (size_t)P, sizeof(int64_t));
    b.wt = fsi_malloc("decomp", (size_t)P, sizeof(int64_t));
    b.wab = fsi_malloc("decomp", (size_t)2 * P, sizeof(int64_t));
    FSI_CHECK_GOTO(b.nd && b.slot && b.p0 && b.np && b.axis && b.nxt && b.target && act && b.box &&
                       b.ab && b.wsum && b.wt && b.wab,
                   e, FSI_ERR_MEM, out, "cannot allocate the decomposition scratch");
    for (fsi_idx i = 0; i < n; i++) {
        b.nd[i] = 0;
        FSI_CHECK_GOTO(!w || w[i] > 0, e, FSI_ERR_ARG, out, "weight %lld of point %d is not > 0",
                       (long long)w[i], (int)i);
    }
    for (int k = 0; k < NN; k++) {
        b.slot[k] = -1;
    }
    b.p0[0] = 0;
    b.np[0] = P;
    int na = P > 1 ? 1 : 0, next = 1;
    act[0] = 0;
    while (na > 0) {
        FSI_CALL_GOTO(build_level(&b, act, &na, &next), e, out);
    }
    const fsi_real lo[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, hi[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
    leaf_boxes(d, 0, lo, hi);
    for (int k = 0; k < NN; k++) {
        const struct fsi_decomp_node *nd = &d->node[k];
        const int32_t v[4] = {nd->axis, nd->child[0], nd->child[1], nd->part};
        memcpy(d->node_int + 4 * k, v, sizeof v);
        d->node_cut[k] = nd->cut;
    }
out:
    fsi_free(b.nd);
    fsi_free(b.slot);
    fsi_free(b.p0);
    fsi_free(b.np);
    fsi_free(b.axis);
    fsi_free(b.nxt);
    fsi_free(b.target);
    fsi_free(act);
    fsi_free(b.box);
    fsi_free(b.ab);
    fsi_free(b.wsum);
    fsi_free(b.wt);
    fsi_free(b.wab);
    return e;
}

fsi_err fsi_decomp_unpack_nodes(fsi_decomp *d)
{
    FSI_CHECK(d && d->node, FSI_ERR_ARG, "bad arguments");
    const int NN = 2 * d->nranks - 1;
    int leaves = 0;
    for (int k = 0; k < NN; k++) {
        const int32_t *v = d->node_int + 4 * k;
        const bool leaf = v[3] >= 0;
        FSI_CHECK(v[0] >= 0 && v[0] < d->dim && v[3] < d->nranks &&
                      (leaf || (v[1] > k && v[1] < NN && v[2] > k && v[2] < NN)),
                  FSI_ERR_IO, "node %d of the restored decomposition is not a tree node", k);
        d->node[k] = (struct fsi_decomp_node){v[0], d->node_cut[k], {v[1], v[2]}, v[3]};
        leaves += leaf;
    }
    FSI_CHECK(leaves == d->nranks, FSI_ERR_IO, "the restored decomposition has %d leaves for %d "
              "ranks", leaves, d->nranks);
    d->n_nodes = NN;
    const fsi_real lo[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, hi[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
    leaf_boxes(d, 0, lo, hi);
    return FSI_OK;
}

int fsi_decomp_owner(const fsi_decomp *d, const fsi_real *x)
{
    int k = 0;
    while (d->node[k].part < 0) {
        k = d->node[k].child[x[d->node[k].axis] < d->node[k].cut ? 0 : 1];
    }
    return d->node[k].part;
}

static void near_rec(const fsi_decomp *d, int k, const fsi_real *x, fsi_real r, int *out, int cap,
                     int *n)
{
    const struct fsi_decomp_node *nd = &d->node[k];
    if (nd->part >= 0) {
        if (nd->part == d->rank) {
            return;
        }
        fsi_real d2 = 0;
        for (int a = 0; a < d->dim; a++) {
            const fsi_real lo = d->lo[nd->part][a] - x[a], hi = x[a] - d->hi[nd->part][a];
            const fsi_real g = lo > 0 ? lo : hi > 0 ? hi : 0;
            d2 += g * g;
        }
        if (d2 <= r * r) {
            if (*n < cap) {
                out[*n] = nd->part;
            }
            (*n)++;
        }
        return;
    }
    if (x[nd->axis] - r < nd->cut) {
        near_rec(d, nd->child[0], x, r, out, cap, n);
    }
    if (x[nd->axis] + r >= nd->cut) {
        near_rec(d, nd->child[1], x, r, out, cap, n);
    }
}

int fsi_decomp_near(const fsi_decomp *d, const fsi_real *x, fsi_real r, int *out, int cap)
{
    int n = 0;
    near_rec(d, 0, x, r, out, cap, &n);
    return n;
}

/* Bytes of one particle's record (every field). */
static size_t record_bytes(const struct fsi_particles *ps)
{
    size_t r = 0;
    for (int f = 0; f < ps->n_fields; f++) {
        r += fsi_field_bytes(&ps->fields[f]);
    }
    return r;
}

static void pack(const struct fsi_particles *ps, fsi_idx i, char *buf)
{
    for (int f = 0; f < ps->n_fields; f++) {
        const size_t sz = fsi_field_bytes(&ps->fields[f]);
        memcpy(buf, (const char *)ps->fields[f].data + sz * (size_t)i, sz);
        buf += sz;
    }
}

static void unpack(struct fsi_particles *ps, fsi_idx i, const char *buf)
{
    for (int f = 0; f < ps->n_fields; f++) {
        const size_t sz = fsi_field_bytes(&ps->fields[f]);
        memcpy((char *)ps->fields[f].data + sz * (size_t)i, buf, sz);
        buf += sz;
    }
}

/* The exchange of records: @p sc[p] records to rank p, packed in rank order in @p sbuf; returns
 * the received records (rank order) in *@p rbuf and their count per source in @p rc. */
static fsi_err exchange(MPI_Comm comm, int P, size_t rec, const int *sc, const char *sbuf,
                        int *rc, char **rbuf, fsi_idx *nrecv)
{
    fsi_err e = FSI_OK;
    int *sd = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *rd = fsi_malloc("decomp", (size_t)P, sizeof(int));
    MPI_Datatype t = MPI_DATATYPE_NULL;
    *rbuf = NULL;
    FSI_CHECK_GOTO(sd && rd, e, FSI_ERR_MEM, out, "cannot allocate the exchange counts");
    FSI_CHECK_GOTO(MPI_Alltoall(sc, 1, MPI_INT, rc, 1, MPI_INT, comm) == MPI_SUCCESS, e,
                   FSI_ERR_MPI, out, "MPI_Alltoall failed");
    int64_t ns = 0, nr = 0;
    for (int p = 0; p < P; p++) {
        sd[p] = (int)ns;
        rd[p] = (int)nr;
        ns += sc[p];
        nr += rc[p];
    }
    FSI_CHECK_GOTO(ns < INT32_MAX && nr < INT32_MAX, e, FSI_ERR_MEM, out,
                   "more than 2^31 particles to move");
    *rbuf = fsi_malloc("decomp", (size_t)nr + 1, rec);
    FSI_CHECK_GOTO(*rbuf, e, FSI_ERR_MEM, out, "cannot allocate %lld received particles",
                   (long long)nr);
    FSI_CHECK_GOTO(MPI_Type_contiguous((int)rec, MPI_BYTE, &t) == MPI_SUCCESS &&
                       MPI_Type_commit(&t) == MPI_SUCCESS,
                   e, FSI_ERR_MPI, out, "cannot make the record type");
    FSI_CHECK_GOTO(MPI_Alltoallv(sbuf, sc, sd, t, *rbuf, rc, rd, t, comm) == MPI_SUCCESS, e,
                   FSI_ERR_MPI, out, "MPI_Alltoallv failed");
    *nrecv = (fsi_idx)nr;
out:
    if (t != MPI_DATATYPE_NULL) {
        MPI_Type_free(&t);
    }
    fsi_free(sd);
    fsi_free(rd);
    if (e != FSI_OK) {
        fsi_free(*rbuf);
        *rbuf = NULL;
    }
    return e;
}

fsi_err fsi_decomp_migrate(const fsi_decomp *d, struct fsi_particles *ps)
{
    FSI_CHECK(d && ps && ps->dim == d->dim, FSI_ERR_ARG, "bad arguments");
    const int P = d->nranks, dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    const size_t rec = record_bytes(ps);
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    fsi_err e = FSI_OK;
    int *dest = fsi_malloc("decomp", (size_t)n + 1, sizeof(int));
    int *sc = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *rc = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *pos = fsi_malloc("decomp", (size_t)P, sizeof(int));
    fsi_idx *keep = fsi_malloc("decomp", (size_t)n + 1, sizeof(fsi_idx));
    char *sbuf = NULL, *rbuf = NULL;
    FSI_CHECK_GOTO(dest && sc && rc && pos && keep, e, FSI_ERR_MEM, out, "cannot allocate");
    fsi_idx nkeep = 0, nsend = 0;
    for (fsi_idx i = 0; i < n; i++) {
        dest[i] = fsi_decomp_owner(d, x + (size_t)i * dim);
        if (dest[i] == d->rank) {
            keep[nkeep++] = i;
        } else {
            sc[dest[i]]++;
            nsend++;
        }
    }
    sbuf = fsi_malloc("decomp", (size_t)nsend + 1, rec);
    FSI_CHECK_GOTO(sbuf, e, FSI_ERR_MEM, out, "cannot allocate %d leaving particles", (int)nsend);
    for (int p = 0, o = 0; p < P; p++) {
        pos[p] = o;
        o += sc[p];
    }
    for (fsi_idx i = 0; i < n; i++) {
        if (dest[i] != d->rank) {
            pack(ps, i, sbuf + rec * (size_t)pos[dest[i]]++);
        }
    }
    fsi_idx nrecv = 0;
    FSI_CALL_GOTO(exchange(d->comm, P, rec, sc, sbuf, rc, &rbuf, &nrecv), e, out);
    FSI_CALL_GOTO(fsi_particles_select(ps, keep, nkeep, 0), e, out);
    fsi_idx first = 0;
    FSI_CALL_GOTO(fsi_particles_add(ps, nrecv, &first), e, out);
    for (fsi_idx k = 0; k < nrecv; k++) {
        unpack(ps, first + k, rbuf + rec * (size_t)k);
    }
out:
    fsi_free(dest);
    fsi_free(sc);
    fsi_free(rc);
    fsi_free(pos);
    fsi_free(keep);
    fsi_free(sbuf);
    fsi_free(rbuf);
    return e;
}

fsi_err fsi_decomp_ghosts(const fsi_decomp *d, struct fsi_particles *ps, fsi_real r,
                          struct fsi_halo **halo)
{
    FSI_CHECK(ps, FSI_ERR_ARG, "bad arguments");
    return fsi_decomp_ghosts_at(d, ps, fsi_particles_real(ps, ps->f_x), r, halo);
}

/* The ghost exchange once each owned particle's destinations are known: near(ctx, i, out)
 * writes the other ranks that want particle i and returns their count. */
typedef int (*near_fn)(const void *ctx, fsi_idx i, int *out);

static fsi_err ghosts_by(MPI_Comm comm, struct fsi_particles *ps, near_fn near_of,
                        const void *ctx, struct fsi_halo **halo)
{
    int P;
    MPI_Comm_size(comm, &P);
    ps->n_ghost = 0;
    const fsi_idx n = ps->n_owned;
    const size_t rec = record_bytes(ps);
    fsi_halo_destroy(halo);
    fsi_err e = FSI_OK;
    int *sc = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *rc = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *pos = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *near = fsi_malloc("decomp", (size_t)P, sizeof(int));
    int *src = NULL;
    fsi_gid *ggid = NULL;
    char *sbuf = NULL, *rbuf = NULL;
    FSI_CHECK_GOTO(sc && rc && pos && near, e, FSI_ERR_MEM, out, "cannot allocate");
    int64_t nsend = 0;
    for (fsi_idx i = 0; i < n; i++) {
        const int k = near_of(ctx, i, near);
        for (int q = 0; q < k; q++) {
            sc[near[q]]++;
        }
        nsend += k;
    }
    sbuf = fsi_malloc("decomp", (size_t)nsend + 1, rec);
    FSI_CHECK_GOTO(sbuf, e, FSI_ERR_MEM, out, "cannot allocate %lld ghost copies",
                   (long long)nsend);
    for (int p = 0, o = 0; p < P; p++) {
        pos[p] = o;
        o += sc[p];
    }
    for (fsi_idx i = 0; i < n; i++) {
        const int k = near_of(ctx, i, near);
        for (int q = 0; q < k; q++) {
            pack(ps, i, sbuf + rec * (size_t)pos[near[q]]++);
        }
    }
    fsi_idx nrecv = 0;
    FSI_CALL_GOTO(exchange(comm, P, rec, sc, sbuf, rc, &rbuf, &nrecv), e, out);
    FSI_CALL_GOTO(fsi_particles_reserve(ps, n + nrecv), e, out);
    src = fsi_malloc("decomp", (size_t)nrecv + 1, sizeof(int));
    ggid = fsi_malloc("decomp", (size_t)nrecv + 1, sizeof(fsi_gid));
    FSI_CHECK_GOTO(src && ggid, e, FSI_ERR_MEM, out, "cannot allocate the ghost lists");
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    for (int p = 0, k = 0; p < P; p++) {
        for (int q = 0; q < rc[p]; q++, k++) {
            unpack(ps, n + k, rbuf + rec * (size_t)k);
            src[k] = p;
            ggid[k] = gid[n + k];
        }
    }
    ps->n_ghost = nrecv;
    FSI_CALL_GOTO(fsi_halo_create(comm, n, gid, nrecv, ggid, src, halo), e, out);
out:
    fsi_free(sc);
    fsi_free(rc);
    fsi_free(pos);
    fsi_free(near);
    fsi_free(src);
    fsi_free(ggid);
    fsi_free(sbuf);
    fsi_free(rbuf);
    return e;
}

struct near_tree {
    const fsi_decomp *d;
    const fsi_real *x;
    fsi_real r;
};

static int near_tree_of(const void *ctx, fsi_idx i, int *out)
{
    const struct near_tree *t = ctx;
    return fsi_decomp_near(t->d, t->x + (size_t)i * t->d->dim, t->r, out, t->d->nranks);
}

fsi_err fsi_decomp_ghosts_at(const fsi_decomp *d, struct fsi_particles *ps, const fsi_real *xsel,
                             fsi_real r, struct fsi_halo **halo)
{
    FSI_CHECK(d && ps && halo && ps->dim == d->dim && r >= 0 && (xsel || ps->n_owned == 0),
              FSI_ERR_ARG, "bad arguments");
    const struct near_tree t = {d, xsel, r};
    return ghosts_by(d->comm, ps, near_tree_of, &t, halo);
}

struct near_boxes {
    const double *box; /* [P][6] lo, hi of each rank's owned particles */
    const fsi_real *x;
    fsi_real r;
    int P, rank, dim;
};

static int near_boxes_of(const void *ctx, fsi_idx i, int *out)
{
    const struct near_boxes *t = ctx;
    const fsi_real *x = t->x + (size_t)i * t->dim;
    int n = 0;
    for (int p = 0; p < t->P; p++) {
        if (p == t->rank) {
            continue;
        }
        fsi_real d2 = 0;
        for (int a = 0; a < t->dim; a++) {
            const fsi_real lo = t->box[6 * p + a] - x[a], hi = x[a] - t->box[6 * p + 3 + a];
            const fsi_real g = lo > 0 ? lo : hi > 0 ? hi : 0;
            d2 += g * g;
        }
        if (d2 <= t->r * t->r) {
            out[n++] = p;
        }
    }
    return n;
}

fsi_err fsi_decomp_ghosts_boxes(MPI_Comm comm, struct fsi_particles *ps, fsi_real r,
                                struct fsi_halo **halo)
{
    FSI_CHECK(ps && halo && r >= 0, FSI_ERR_ARG, "bad arguments");
    int P, rank;
    MPI_Comm_size(comm, &P);
    MPI_Comm_rank(comm, &rank);
    const int dim = ps->dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    double mine[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (int a = 0; a < dim; a++) {
            mine[a] = fmin(mine[a], x[(size_t)i * dim + a]);
            mine[3 + a] = fmax(mine[3 + a], x[(size_t)i * dim + a]);
        }
    }
    double *box = fsi_malloc("decomp", (size_t)6 * P, sizeof(double));
    FSI_CHECK(box, FSI_ERR_MEM, "cannot allocate");
    if (MPI_Allgather(mine, 6, MPI_DOUBLE, box, 6, MPI_DOUBLE, comm) != MPI_SUCCESS) {
        fsi_free(box);
        FSI_CHECK(0, FSI_ERR_MPI, "MPI_Allgather failed");
    }
    const struct near_boxes t = {box, x, r, P, rank, dim};
    fsi_err e = ghosts_by(comm, ps, near_boxes_of, &t, halo);
    fsi_free(box);
    return e;
}

fsi_err fsi_decomp_take_share(const fsi_decomp *d, struct fsi_particles *ps, fsi_idx n_whole)
{
    FSI_CHECK(d && ps && n_whole >= 0 && n_whole <= ps->n_owned, FSI_ERR_ARG, "bad arguments");
    const int64_t n = n_whole, P = d->nranks;
    const fsi_idx a = (fsi_idx)(n * d->rank / P), b = (fsi_idx)(n * (d->rank + 1) / P);
    const fsi_idx own = ps->n_owned - n_whole; /* this rank's own particles, kept */
    fsi_idx *keep = fsi_malloc("decomp", (size_t)(b - a + own) + 1, sizeof(fsi_idx));
    FSI_CHECK(keep, FSI_ERR_MEM, "cannot allocate");
    fsi_idx k = 0;
    for (fsi_idx i = a; i < b; i++) {
        keep[k++] = i;
    }
    for (fsi_idx i = n_whole; i < ps->n_owned; i++) {
        keep[k++] = i;
    }
    fsi_err e = fsi_particles_select(ps, keep, k, 0);
    fsi_free(keep);
    return e;
}
