/* SPDX-License-Identifier: MIT
 * contact/contact_mpi.c - pinball pairs across ranks (contact.h, fsi_contact_set_comm).
 *
 * Every step each rank sends the pinballs it owns that lie within the search radius of another
 * rank's pinball box (the boxes are all-gathered; a layer with a fluid keeps a box per kind and
 * sends a fluid pinball only into a solid box and a solid one into a fluid box, the only pairs
 * it forms) to that rank, which appends them as ghosts: a
 * position, a velocity copy, an inverse mass and a key (body, gid). A pair of an owned pinball
 * and a ghost is seen by both ranks and kept by the one whose pinball has the smaller key, so
 * every pair is solved exactly once. The Gauss-Seidel sweeps run over each rank's pairs with the
 * ghosts' velocities of the last exchange; after each sweep the impulses given to ghosts go to
 * their owners, which apply them, and the ghosts' velocities are refreshed (projected
 * Gauss-Seidel within a rank, Jacobi between ranks). All ranks sweep until the largest residual
 * over all of them is below the tolerance. Messages are all-to-all (fine for a few ranks; a
 * neighbour-only pattern is for later). */
#include <math.h>
#include <string.h>

#include "contact/contact_impl.h"
#include "core/comm.h"
#include "core/mem.h"
#include "core/particles.h"


static fsi_err grow(void **p, size_t *cap, size_t need, size_t size, const char *what)
{
    if (need <= *cap) {
        return FSI_OK;
    }
    size_t cap2 = *cap ? *cap : 64;
    while (cap2 < need) {
        cap2 *= 2;
    }
    void *q = fsi_realloc("contact ghosts", *p, cap2, size);
    FSI_CHECK(q, FSI_ERR_MEM, "cannot allocate %s (%zu)", what, cap2);
    *p = q;
    *cap = cap2;
    return FSI_OK;
}

/* One all-to-all of doubles: @p per values for each of sn[q] items to rank q, rn[q] from it. */
static fsi_err alltoall(fsi_contact *c, const int *sn, const int *rn, int per)
{
    int size;
    FSI_CALL(fsi_comm_size(c->comm, &size));
    int *sc = fsi_malloc("contact ghosts", 4 * (size_t)size, sizeof(int));
    FSI_CHECK(sc, FSI_ERR_MEM, "cannot allocate");
    int *so = sc + size, *rc = so + size, *ro = rc + size;
    for (int q = 0, s = 0, r = 0; q < size; q++) {
        sc[q] = sn[q] * per;
        rc[q] = rn[q] * per;
        so[q] = s;
        ro[q] = r;
        s += sc[q];
        r += rc[q];
    }
    const fsi_err e = fsi_comm_alltoallv_real(c->comm, c->sbuf, sc, so, c->rbuf, rc, ro);
    fsi_free(sc);
    FSI_CALL(e);
    return FSI_OK;
}

fsi_err contact_ghosts(fsi_contact *c, fsi_real rc)
{
    const int dim = c->dim;
    int size, rank;
    FSI_CALL(fsi_comm_size(c->comm, &size));
    FSI_CALL(fsi_comm_rank(c->comm, &rank));
    if (!c->ex_n) {
        c->ex_n = fsi_malloc("contact ghosts", 4 * (size_t)size, sizeof(int));
        FSI_CHECK(c->ex_n, FSI_ERR_MEM, "cannot allocate");
        c->ex_off = c->ex_n + size;
        c->im_n = c->ex_off + size;
        c->im_off = c->im_n + size;
    }
    /* every rank's pinball boxes, widened by the search radius: one over all its pinballs, or
     * (a layer with a fluid, which pairs fluid with solid only) one over its fluid pinballs and
     * one over its solid ones, so that a pinball goes only where the other kind is near */
    double box[12];
    for (int k = 0; k < 2; k++) {
        for (int d = 0; d < 3; d++) {
            box[6 * k + d] = INFINITY;
            box[6 * k + 3 + d] = -INFINITY;
        }
    }
    for (fsi_idx a = 0; a < c->nloc; a++) {
        const int k = c->fluids && c->bodies[c->pbody[a]].every; /* 1: a fluid pinball */
        for (int d = 0; d < dim; d++) {
            box[6 * k + d] = fmin(box[6 * k + d], c->px[(size_t)a * dim + d] - rc);
            box[6 * k + 3 + d] = fmax(box[6 * k + 3 + d], c->px[(size_t)a * dim + d] + rc);
        }
    }
    double *boxes = fsi_malloc("contact ghosts", 12 * (size_t)size, sizeof(double));
    FSI_CHECK(boxes, FSI_ERR_MEM, "cannot allocate");
    const fsi_err eg = fsi_comm_allgather_real(c->comm, box, 12, boxes);
    if (eg != FSI_OK) {
        fsi_free(boxes);
        FSI_CALL(eg);
    }
    /* exports: my pinballs inside another rank's box (of the other kind, with a fluid) */
    c->n_ex = 0;
    fsi_err e = FSI_OK;
    for (int q = 0; q < size; q++) {
        c->ex_off[q] = c->n_ex;
        c->ex_n[q] = 0;
        for (fsi_idx a = 0; q != rank && a < c->nloc; a++) {
            const int k = c->fluids && !c->bodies[c->pbody[a]].every; /* the box it may meet */
            const double *bq = boxes + 12 * (size_t)q + 6 * k;
            bool in = true;
            for (int d = 0; d < dim; d++) {
                const double x = c->px[(size_t)a * dim + d];
                in = in && x >= bq[d] && x <= bq[3 + d];
            }
            if (!in) {
                continue;
            }
            e = grow((void **)&c->ex_pin, &c->cap_ex, (size_t)c->n_ex + 1,
                     sizeof(fsi_idx), "exported pinballs");
            if (e != FSI_OK) {
                break;
            }
            c->ex_pin[c->n_ex++] = a;
            c->ex_n[q]++;
        }
    }
    fsi_free(boxes);
    FSI_CALL(e);
    FSI_CALL(fsi_comm_alltoall_int(c->comm, c->ex_n, c->im_n));
    c->n_im = 0;
    for (int q = 0; q < size; q++) {
        c->im_off[q] = c->n_im;
        c->n_im += c->im_n[q];
    }
    /* send x, v, inverse mass, key and body of each export */
    const int per = 2 * dim + 3;
    FSI_CALL(grow((void **)&c->sbuf, &c->cap_sbuf, (size_t)c->n_ex * per + 1, sizeof(double),
                  "ghost buffers"));
    FSI_CALL(grow((void **)&c->rbuf, &c->cap_rbuf, (size_t)c->n_im * per + 1, sizeof(double),
                  "ghost buffers"));
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        const fsi_idx a = c->ex_pin[k];
        double *o = c->sbuf + (size_t)k * per;
        const fsi_real *v = vel_of(c, a);
        for (int d = 0; d < dim; d++) {
            o[d] = c->px[(size_t)a * dim + d];
            o[dim + d] = v[d];
        }
        o[2 * dim] = inv_mass(c, a);
        o[2 * dim + 1] = c->pkey[a];
        o[2 * dim + 2] = c->pbody[a];
    }
    FSI_CALL(alltoall(c, c->ex_n, c->im_n, per));
    /* append the ghosts */
    const fsi_idx np = c->nloc + c->n_im;
    if (np > c->cap_pin) {
        c->px = fsi_realloc("contact", c->px, (size_t)np * dim, sizeof(fsi_real));
        c->pbody = fsi_realloc("contact", c->pbody, (size_t)np, sizeof(int));
        c->ppart = fsi_realloc("contact", c->ppart, (size_t)np, sizeof(fsi_idx));
        c->pkey = fsi_realloc("contact", c->pkey, (size_t)np, sizeof(double));
        FSI_CHECK(c->px && c->pbody && c->ppart && c->pkey, FSI_ERR_MEM,
                  "cannot allocate pinballs");
        c->cap_pin = np;
    }
    fsi_free(c->gv);
    fsi_free(c->gw);
    fsi_free(c->gJ);
    c->gv = fsi_malloc("contact ghosts", (size_t)c->n_im * dim + 1, sizeof(fsi_real));
    c->gw = fsi_malloc("contact ghosts", (size_t)c->n_im + 1, sizeof(fsi_real));
    c->gJ = fsi_malloc("contact ghosts", (size_t)c->n_im * dim + 1, sizeof(fsi_real));
    fsi_free(c->ex_J);
    c->ex_J = fsi_malloc("contact ghosts", (size_t)c->n_ex * dim + 1, sizeof(fsi_real));
    FSI_CHECK(c->gv && c->gw && c->gJ && c->ex_J, FSI_ERR_MEM, "cannot allocate ghosts");
    for (fsi_idx g = 0; g < c->n_im; g++) {
        const double *in = c->rbuf + (size_t)g * per;
        const fsi_idx p = c->nloc + g;
        for (int d = 0; d < dim; d++) {
            c->px[(size_t)p * dim + d] = in[d];
            c->gv[(size_t)g * dim + d] = in[dim + d];
        }
        c->gw[g] = in[2 * dim];
        c->pkey[p] = in[2 * dim + 1];
        c->pbody[p] = (int)in[2 * dim + 2];
        c->ppart[p] = -1;
    }
    c->npin = np;
    return FSI_OK;
}

fsi_err contact_exchange(fsi_contact *c)
{
    const int dim = c->dim;
    FSI_CALL(grow((void **)&c->sbuf, &c->cap_sbuf, (size_t)(c->n_ex + c->n_im) * dim + 1,
                  sizeof(double), "ghost buffers"));
    FSI_CALL(grow((void **)&c->rbuf, &c->cap_rbuf, (size_t)(c->n_ex + c->n_im) * dim + 1,
                  sizeof(double), "ghost buffers"));
    /* impulses on ghosts -> owners */
    for (fsi_idx g = 0; g < c->n_im; g++) {
        for (int d = 0; d < dim; d++) {
            c->sbuf[(size_t)g * dim + d] = c->gJ[(size_t)g * dim + d];
            c->gJ[(size_t)g * dim + d] = 0;
        }
    }
    FSI_CALL(alltoall(c, c->im_n, c->ex_n, dim));
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        const fsi_idx a = c->ex_pin[k];
        fsi_real *v = vel_of(c, a);
        const fsi_real w = inv_mass(c, a);
        for (int d = 0; d < dim; d++) {
            const fsi_real J = c->rbuf[(size_t)k * dim + d];
            v[d] += w * J;
            c->ex_J[(size_t)k * dim + d] += J;
        }
    }
    /* owners' velocities -> ghosts */
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        const fsi_real *v = vel_of(c, c->ex_pin[k]);
        for (int d = 0; d < dim; d++) {
            c->sbuf[(size_t)k * dim + d] = v[d];
        }
    }
    FSI_CALL(alltoall(c, c->ex_n, c->im_n, dim));
    memcpy(c->gv, c->rbuf, (size_t)c->n_im * dim * sizeof(fsi_real));
    return FSI_OK;
}

fsi_err contact_sum_ghost_dv(fsi_contact *c, fsi_real *dv)
{
    const int dim = c->dim;
    FSI_CALL(grow((void **)&c->sbuf, &c->cap_sbuf, (size_t)(c->n_ex + c->n_im) * dim + 1,
                  sizeof(double), "ghost buffers"));
    FSI_CALL(grow((void **)&c->rbuf, &c->cap_rbuf, (size_t)(c->n_ex + c->n_im) * dim + 1,
                  sizeof(double), "ghost buffers"));
    /* the ghosts' shares -> their owners, which add them */
    memcpy(c->sbuf, dv + (size_t)c->nloc * dim, (size_t)c->n_im * dim * sizeof(double));
    FSI_CALL(alltoall(c, c->im_n, c->ex_n, dim));
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        fsi_real *o = dv + (size_t)c->ex_pin[k] * dim;
        for (int d = 0; d < dim; d++) {
            o[d] += c->rbuf[(size_t)k * dim + d];
        }
    }
    /* the owners' totals -> the ghosts */
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        memcpy(c->sbuf + (size_t)k * dim, dv + (size_t)c->ex_pin[k] * dim, dim * sizeof(double));
    }
    FSI_CALL(alltoall(c, c->ex_n, c->im_n, dim));
    memcpy(dv + (size_t)c->nloc * dim, c->rbuf, (size_t)c->n_im * dim * sizeof(double));
    return FSI_OK;
}

void contact_ghost_forces(fsi_contact *c, fsi_real dt)
{
    const int dim = c->dim;
    for (fsi_idx k = 0; k < c->n_ex; k++) {
        const fsi_idx a = c->ex_pin[k];
        const struct cbody *b = &c->bodies[c->pbody[a]];
        fsi_real *f = fsi_particles_real(b->ps, b->f_force) + (size_t)c->ppart[a] * dim;
        for (int d = 0; d < dim; d++) {
            f[d] += c->ex_J[(size_t)k * dim + d] / dt;
        }
    }
}

void contact_ghosts_free(fsi_contact *c)
{
    fsi_free(c->gv);
    fsi_free(c->gw);
    fsi_free(c->gJ);
    fsi_free(c->pkey);
    fsi_free(c->ex_n);
    fsi_free(c->ex_pin);
    fsi_free(c->ex_J);
    fsi_free(c->sbuf);
    fsi_free(c->rbuf);
}
