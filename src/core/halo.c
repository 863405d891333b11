/* SPDX-License-Identifier: MIT
 * core/halo.c - ghost exchange plans (halo.h).
 *
 * The plan is a list of peers; with each peer p this rank sends the owned particles send_idx
 * [soff[p], soff[p+1]) (in the order p asked for them) and receives into the ghost slots
 * recv_slot [roff[p], roff[p+1]). Built with one MPI_Alltoall of request counts and
 * point-to-point messages carrying the requested gids. */
#include "core/halo.h"

#include <stdlib.h>
#include <string.h>

#include "core/mem.h"
#include "core/particles.h"
#include "core/timer.h"

struct fsi_halo {
    MPI_Comm comm;
    int rank, size;
    fsi_idx n_owned, n_ghost;
    int npeer;
    int *peer;          /* [npeer] ranks */
    fsi_idx *soff;      /* [npeer + 1] */
    fsi_idx *send_idx;  /* [soff[npeer]] owned local indices */
    fsi_idx *roff;      /* [npeer + 1] */
    fsi_idx *recv_slot; /* [roff[npeer]] ghost slots n_owned + k */
    char *sbuf, *rbuf;
    size_t cap_s, cap_r;
    MPI_Request *req; /* [2 npeer] */
};

struct gid_idx {
    fsi_gid gid;
    fsi_idx idx;
};

static int cmp_gid(const void *a, const void *b)
{
    const fsi_gid p = ((const struct gid_idx *)a)->gid, q = ((const struct gid_idx *)b)->gid;
    return (p > q) - (p < q);
}

fsi_err fsi_mpi_agree(MPI_Comm comm, const char *who, fsi_err e)
{
    int mine = (int)e, all = 0;
    FSI_CHECK(MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, comm) == MPI_SUCCESS, FSI_ERR_MPI,
              "MPI_Allreduce failed in the %s", who);
    if (all != FSI_OK && mine == FSI_OK) {
        fsi_err_set((fsi_err)all, __FILE__, __LINE__, __func__, "%s failed on another rank", who);
    }
    return (fsi_err)all;
}

/* The peers (every rank we receive from or send to, in rank order) and each one's offsets in the
 * send and receive lists, from the counts asked of each rank (@p nreq) and by it (@p nask). */
static fsi_err halo_peers(fsi_halo *h, const int *nreq, const int *nask)
{
    h->npeer = 0;
    for (int r = 0; r < h->size; r++) {
        h->npeer += nreq[r] > 0 || nask[r] > 0;
    }
    h->peer = fsi_malloc("halo", (size_t)h->npeer + 1, sizeof(int));
    h->soff = fsi_malloc("halo", (size_t)h->npeer + 1, sizeof(fsi_idx));
    h->roff = fsi_malloc("halo", (size_t)h->npeer + 1, sizeof(fsi_idx));
    h->req = fsi_malloc("halo", 2 * (size_t)h->npeer + 1, sizeof(MPI_Request));
    FSI_CHECK(h->peer && h->soff && h->roff && h->req, FSI_ERR_MEM, "cannot allocate");
    for (int r = 0, q = 0; r < h->size; r++) {
        if (nreq[r] > 0 || nask[r] > 0) {
            h->peer[q] = r;
            h->soff[q + 1] = h->soff[q] + nask[r];
            h->roff[q + 1] = h->roff[q] + nreq[r];
            q++;
        }
    }
    return FSI_OK;
}

/* The ghosts grouped by owner (stable: in slot order within an owner) into recv_slot and
 * @p want; each owner told the gids we want of it, into @p asked. */
static fsi_err halo_ask(fsi_halo *h, fsi_idx n_ghost, const fsi_gid *ghost_gid,
                        const int *ghost_rank, fsi_gid *want, fsi_gid *asked, MPI_Request *rq)
{
    fsi_idx *fill = fsi_malloc("halo", (size_t)h->npeer + 1, sizeof(fsi_idx));
    FSI_CHECK(fill, FSI_ERR_MEM, "cannot allocate");
    for (fsi_idx k = 0; k < n_ghost; k++) {
        int q = 0;
        while (h->peer[q] != ghost_rank[k]) {
            q++;
        }
        const fsi_idx pos = h->roff[q] + fill[q]++;
        h->recv_slot[pos] = h->n_owned + k;
        want[pos] = ghost_gid[k];
    }
    fsi_free(fill);
    int nr = 0;
    for (int q = 0; q < h->npeer; q++) {
        const int ns = (int)(h->soff[q + 1] - h->soff[q]), nw = (int)(h->roff[q + 1] - h->roff[q]);
        if (ns > 0) {
            MPI_Irecv(asked + h->soff[q], ns, MPI_INT64_T, h->peer[q], 7, h->comm, &rq[nr++]);
        }
        if (nw > 0) {
            MPI_Isend(want + h->roff[q], nw, MPI_INT64_T, h->peer[q], 7, h->comm, &rq[nr++]);
        }
    }
    FSI_CHECK(MPI_Waitall(nr, rq, MPI_STATUSES_IGNORE) == MPI_SUCCESS, FSI_ERR_MPI,
              "halo set-up messages failed");
    return FSI_OK;
}

/* The gids asked of us as local indices into send_idx (@p own: scratch for n_owned). */
static fsi_err halo_send_index(fsi_halo *h, const fsi_gid *owned_gid, const fsi_gid *asked,
                               struct gid_idx *own)
{
    const fsi_idx n_owned = h->n_owned;
    for (fsi_idx i = 0; i < n_owned; i++) {
        own[i].gid = owned_gid[i];
        own[i].idx = i;
    }
    qsort(own, (size_t)n_owned, sizeof(*own), cmp_gid);
    for (fsi_idx s = 0; s < h->soff[h->npeer]; s++) {
        const struct gid_idx key = {asked[s], 0};
        const struct gid_idx *hit =
            n_owned > 0 ? bsearch(&key, own, (size_t)n_owned, sizeof(*own), cmp_gid) : NULL;
        FSI_CHECK(hit, FSI_ERR_ARG, "rank %d was asked for particle %lld, which it does not own",
                  h->rank, (long long)asked[s]);
        h->send_idx[s] = hit->idx;
    }
    return FSI_OK;
}

fsi_err fsi_halo_create(MPI_Comm comm, fsi_idx n_owned, const fsi_gid *owned_gid, fsi_idx n_ghost,
                        const fsi_gid *ghost_gid, const int *ghost_rank, fsi_halo **out)
{
    FSI_CHECK(out && n_owned >= 0 && n_ghost >= 0 && (n_owned == 0 || owned_gid) &&
                  (n_ghost == 0 || (ghost_gid && ghost_rank)),
              FSI_ERR_ARG, "bad arguments");
    *out = NULL;
    fsi_halo *h = fsi_malloc("halo", 1, sizeof(*h));
    FSI_CHECK(h, FSI_ERR_MEM, "cannot allocate the halo");
    if (MPI_Comm_dup(comm, &h->comm) != MPI_SUCCESS) {
        fsi_free(h);
        FSI_CHECK(0, FSI_ERR_MPI, "MPI_Comm_dup failed");
    }
    MPI_Comm_rank(h->comm, &h->rank);
    MPI_Comm_size(h->comm, &h->size);
    h->n_owned = n_owned;
    h->n_ghost = n_ghost;
    const int P = h->size;
    fsi_err e = FSI_OK;
    int *nreq = fsi_malloc("halo", (size_t)P, sizeof(int)); /* ghosts asked of each rank */
    int *nask = fsi_malloc("halo", (size_t)P, sizeof(int)); /* asked of us by each rank */
    fsi_gid *want = fsi_malloc("halo", (size_t)n_ghost + 1, sizeof(fsi_gid));
    struct gid_idx *own = fsi_malloc("halo", (size_t)n_owned + 1, sizeof(*own));
    fsi_gid *asked = NULL;
    MPI_Request *rq = NULL;
    FSI_CHECK_GOTO(nreq && nask && want && own, e, FSI_ERR_MEM, out, "cannot allocate");
    for (fsi_idx k = 0; k < n_ghost; k++) {
        FSI_CHECK_GOTO(ghost_rank[k] >= 0 && ghost_rank[k] < P && ghost_rank[k] != h->rank, e,
                       FSI_ERR_ARG, out, "ghost %d: owner rank %d (this is rank %d of %d)", (int)k,
                       ghost_rank[k], h->rank, P);
        nreq[ghost_rank[k]]++;
    }
out:
    e = fsi_mpi_agree(h->comm, "halo set-up", e);
    if (e != FSI_OK) {
        goto done;
    }
    FSI_CHECK_GOTO(MPI_Alltoall(nreq, 1, MPI_INT, nask, 1, MPI_INT, h->comm) == MPI_SUCCESS, e,
                   FSI_ERR_MPI, done, "MPI_Alltoall failed");
    FSI_CALL_GOTO(halo_peers(h, nreq, nask), e, done);
    h->recv_slot = fsi_malloc("halo", (size_t)n_ghost + 1, sizeof(fsi_idx));
    h->send_idx = fsi_malloc("halo", (size_t)h->soff[h->npeer] + 1, sizeof(fsi_idx));
    asked = fsi_malloc("halo", (size_t)h->soff[h->npeer] + 1, sizeof(fsi_gid));
    rq = fsi_malloc("halo", 2 * (size_t)h->npeer + 1, sizeof(MPI_Request));
    FSI_CHECK_GOTO(h->recv_slot && h->send_idx && asked && rq, e, FSI_ERR_MEM, done,
                   "cannot allocate");
    FSI_CALL_GOTO(halo_ask(h, n_ghost, ghost_gid, ghost_rank, want, asked, rq), e, done);
    e = halo_send_index(h, owned_gid, asked, own);
    e = fsi_mpi_agree(h->comm, "halo set-up", e);
done:
    fsi_free(nreq);
    fsi_free(nask);
    fsi_free(want);
    fsi_free(own);
    fsi_free(asked);
    fsi_free(rq);
    if (e != FSI_OK) {
        fsi_halo_destroy(&h);
        return e;
    }
    *out = h;
    return FSI_OK;
}

void fsi_halo_destroy(fsi_halo **hp)
{
    if (!hp || !*hp) {
        return;
    }
    fsi_halo *h = *hp;
    fsi_free(h->peer);
    fsi_free(h->soff);
    fsi_free(h->roff);
    fsi_free(h->send_idx);
    fsi_free(h->recv_slot);
    fsi_free(h->sbuf);
    fsi_free(h->rbuf);
    fsi_free(h->req);
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && h->comm != MPI_COMM_NULL) {
        MPI_Comm_free(&h->comm);
    }
    fsi_free(h);
    *hp = NULL;
}

static fsi_err reserve(char **buf, size_t *cap, size_t bytes)
{
    if (bytes <= *cap) {
        return FSI_OK;
    }
    char *p = fsi_realloc("halo buffers", *buf, bytes, 1);
    FSI_CHECK(p, FSI_ERR_MEM, "cannot allocate %zu bytes of halo buffer", bytes);
    *buf = p;
    *cap = bytes;
    return FSI_OK;
}

/* Move rows: @p forward: owners' send_idx rows -> peers' recv slots; else recv slots -> owners,
 * handed to @p add (reals summed) row by row. */
static fsi_err move_rows(fsi_halo *h, char *data, size_t row, bool forward, int ncomp_add);

static fsi_err move(fsi_halo *h, char *data, size_t row, bool forward, int ncomp_add)
{
    fsi_timer_start(FSI_TIMER_HALO);
    const fsi_err e = move_rows(h, data, row, forward, ncomp_add);
    fsi_timer_stop(FSI_TIMER_HALO);
    return e;
}

static fsi_err move_rows(fsi_halo *h, char *data, size_t row, bool forward, int ncomp_add)
{
    const fsi_idx ns = h->soff[h->npeer], nr = h->roff[h->npeer];
    const fsi_idx nout = forward ? ns : nr, nin = forward ? nr : ns;
    FSI_CALL(reserve(&h->sbuf, &h->cap_s, (size_t)nout * row + 1));
    FSI_CALL(reserve(&h->rbuf, &h->cap_r, (size_t)nin * row + 1));
    for (fsi_idx s = 0; s < nout; s++) {
        const fsi_idx src = forward ? h->send_idx[s] : h->recv_slot[s];
        memcpy(h->sbuf + (size_t)s * row, data + (size_t)src * row, row);
    }
    int nq = 0;
    for (int q = 0; q < h->npeer; q++) {
        const fsi_idx *oi = forward ? h->roff : h->soff, *oo = forward ? h->soff : h->roff;
        const size_t bi = (size_t)(oi[q + 1] - oi[q]) * row, bo = (size_t)(oo[q + 1] - oo[q]) * row;
        FSI_CHECK(bi < (size_t)1 << 31 && bo < (size_t)1 << 31, FSI_ERR_MPI,
                  "halo message of more than 2 GiB");
        if (bi > 0) {
            MPI_Irecv(h->rbuf + (size_t)oi[q] * row, (int)bi, MPI_BYTE, h->peer[q], 8, h->comm,
                      &h->req[nq++]);
        }
        if (bo > 0) {
            MPI_Isend(h->sbuf + (size_t)oo[q] * row, (int)bo, MPI_BYTE, h->peer[q], 8, h->comm,
                      &h->req[nq++]);
        }
    }
    FSI_CHECK(MPI_Waitall(nq, h->req, MPI_STATUSES_IGNORE) == MPI_SUCCESS, FSI_ERR_MPI,
              "halo exchange failed");
    for (fsi_idx s = 0; s < nin; s++) {
        if (forward) {
            memcpy(data + (size_t)h->recv_slot[s] * row, h->rbuf + (size_t)s * row, row);
        } else {
            fsi_real *dst = (fsi_real *)(data + (size_t)h->send_idx[s] * row);
            const fsi_real *src = (const fsi_real *)(h->rbuf + (size_t)s * row);
            for (int c = 0; c < ncomp_add; c++) {
                dst[c] += src[c];
            }
        }
    }
    return FSI_OK;
}

fsi_err fsi_halo_forward(fsi_halo *h, void *data, int ncomp, size_t elem_size)
{
    FSI_CHECK(h && (data || h->n_owned + h->n_ghost == 0) && ncomp > 0 && elem_size > 0,
              FSI_ERR_ARG, "bad arguments");
    return move(h, data, (size_t)ncomp * elem_size, true, 0);
}

fsi_err fsi_halo_backward_add(fsi_halo *h, fsi_real *data, int ncomp)
{
    FSI_CHECK(h && (data || h->n_owned + h->n_ghost == 0) && ncomp > 0, FSI_ERR_ARG,
              "bad arguments");
    FSI_CALL(move(h, (char *)data, (size_t)ncomp * sizeof(fsi_real), false, ncomp));
    memset(data + (size_t)h->n_owned * ncomp, 0, (size_t)h->n_ghost * ncomp * sizeof(fsi_real));
    return FSI_OK;
}

fsi_err fsi_halo_forward_fields(fsi_halo *h, struct fsi_particles *ps)
{
    FSI_CHECK(h && ps && ps->n_owned == h->n_owned && ps->n_ghost == h->n_ghost, FSI_ERR_ARG,
              "the set has %d + %d particles, the halo plan %d + %d", ps ? (int)ps->n_owned : -1,
              ps ? (int)ps->n_ghost : -1, h ? (int)h->n_owned : -1, h ? (int)h->n_ghost : -1);
    for (int k = 0; k < ps->n_fields; k++) {
        const struct fsi_field *f = &ps->fields[k];
        if (f->flags & FSI_F_HALO) {
            const size_t sz = f->type == FSI_T_INT ? sizeof(int32_t) : sizeof(fsi_real);
            FSI_CALL(fsi_halo_forward(h, f->data, f->ncomp, sz));
        }
    }
    return FSI_OK;
}

fsi_idx fsi_halo_send_count(const fsi_halo *h)
{
    return h ? h->soff[h->npeer] : 0;
}

int fsi_halo_neighbours(const fsi_halo *h)
{
    return h ? h->npeer : 0;
}

MPI_Comm fsi_halo_comm(const fsi_halo *h)
{
    return h->comm;
}
