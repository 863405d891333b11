/* SPDX-License-Identifier: MIT
 * contact/contact_impl.h - private: the contact layer's structs and the impulse helpers shared by
 * the Gauss-Seidel (contact.c) and PCG (contact_pcg.c) solvers. */
#ifndef FSI_CONTACT_IMPL_H
#define FSI_CONTACT_IMPL_H
#include <mpi.h>
#include <sundials/sundials_context.h>

#include "contact/contact.h"
#include "core/nlist.h"
#include "core/particles.h"

#define KEY_BODY 1099511627776.0 /* pinball keys: body * 2^40 + gid */

struct cbody {
    struct fsi_particles *ps;
    fsi_real dp, radius;
    uint8_t *rigid; /* [n] owned copy, 1 = infinite mass */
    fsi_idx *pin;   /* boundary particles */
    fsi_idx npin;
    int f_force;
    const void *bctx; /* bond queries (NULL: no self-contact) */
    fsi_contact_bonded_fn bonded;
    fsi_contact_intact_fn intact;
    fsi_contact_bonded_gid_fn bonded_gid; /* against ghost pinballs of other ranks */
    bool surface; /* pinballs from the generator's surface flags (fsi_contact_set_surface) */
    bool every; /* every owned particle is a pinball (a fluid) */
};

struct cplane {
    fsi_real p[3], n[3], v[3];
};

/* One candidate constraint: pinball a against pinball b or plane (b < 0: plane -b - 1). */
struct ccons {
    fsi_idx a, b;
    fsi_real n[3], g, w;
    fsi_real lam, lt[3];
};

struct fsi_contact {
    struct fsi_contact_params prm;
    int dim;
    int nb, np;
    bool fluids; /* a fluid body is in the layer: fluid-solid pairs only */
    MPI_Comm comm; /* decomposed bodies: the sweeps' convergence is agreed (contact_mpi.c) */
    /* decomposed bodies: owned pinballs [0, nloc), ghost pinballs of other ranks [nloc, npin),
     * rebuilt every step; a ghost carries a copy of its velocity and inverse mass, and the
     * impulse given to it since the last exchange */
    fsi_idx nloc;
    fsi_real *gv, *gw, *gJ; /* [nghost dim], [nghost], [nghost dim] */
    double *pkey;           /* [npin] body * 2^40 + gid: which rank keeps a pair */
    int *ex_n, *ex_off, *im_n, *im_off; /* per rank: pinballs sent (exported) and received */
    fsi_idx *ex_pin;        /* [n_ex] exported owned pinballs, by destination rank */
    fsi_real *ex_J;         /* [n_ex dim] impulse their ghosts received during this enforce */
    fsi_idx n_ex, n_im;
    size_t cap_ex;
    double *sbuf, *rbuf;
    size_t cap_sbuf, cap_rbuf;
    struct cbody *bodies;
    struct cplane *planes;
    /* pinball arrays, rebuilt every step */
    fsi_idx npin, cap_pin;
    fsi_real *px;   /* [npin dim] */
    int *pbody;     /* [npin] */
    fsi_idx *ppart; /* [npin] */
    struct fsi_cellgrid grid;
    struct fsi_nlist nl;
    struct ccons *cons;
    fsi_idx ncons, cap_cons;
    struct fsi_contact_stats st;
    SUNContext sunctx; /* PCG solver */
    fsi_real *dv;      /* [npin dim] PCG scratch */
    fsi_idx cap_dv;
};

static inline fsi_real inv_mass(const fsi_contact *c, fsi_idx pin)
{
    if (pin >= c->nloc) {
        return c->gw[pin - c->nloc];
    }
    const struct cbody *b = &c->bodies[c->pbody[pin]];
    const fsi_idx i = c->ppart[pin];
    if (b->rigid[i]) {
        return 0;
    }
    return 1.0 / fsi_particles_real(b->ps, b->ps->f_m)[i];
}

static inline fsi_real *vel_of(const fsi_contact *c, fsi_idx pin)
{
    if (pin >= c->nloc) {
        return c->gv + (size_t)(pin - c->nloc) * c->dim;
    }
    const struct cbody *b = &c->bodies[c->pbody[pin]];
    return fsi_particles_real(b->ps, b->ps->f_v) + (size_t)c->ppart[pin] * c->dim;
}

/* Relative velocity of constraint k (a minus b or plane). */
static inline void rel_vel(const fsi_contact *c, const struct ccons *k, fsi_real *w)
{
    const fsi_real *va = vel_of(c, k->a);
    const fsi_real *vb = k->b >= 0 ? vel_of(c, k->b) : c->planes[-k->b - 1].v;
    for (int d = 0; d < c->dim; d++) {
        w[d] = va[d] - vb[d];
    }
}

/* Apply the impulse vector J to a (+) and b (-). */
static inline void apply(const fsi_contact *c, const struct ccons *k, const fsi_real *J)
{
    const fsi_real ia = inv_mass(c, k->a), ib = k->b >= 0 ? inv_mass(c, k->b) : 0;
    fsi_real *va = vel_of(c, k->a);
    for (int d = 0; d < c->dim; d++) {
        va[d] += ia * J[d];
    }
    if (k->b >= 0) {
        fsi_real *vb = vel_of(c, k->b);
        for (int d = 0; d < c->dim; d++) {
            vb[d] -= ib * J[d];
        }
        if (k->b >= c->nloc) { /* a ghost: its owner gets the impulse at the next exchange */
            fsi_real *gj = c->gJ + (size_t)(k->b - c->nloc) * c->dim;
            for (int d = 0; d < c->dim; d++) {
                gj[d] -= J[d];
            }
        }
    }
}

/** Decomposed bodies (contact_mpi.c): append the ghost pinballs of other ranks within @p rc of
 *  this rank's pinballs (positions into px, velocities, inverse masses); collective. */
fsi_err contact_ghosts(fsi_contact *c, fsi_real rc);
/** Send the impulses given to ghosts since the last call to their owners (which apply them),
 *  then refresh the ghosts' velocities; collective. */
fsi_err contact_exchange(fsi_contact *c);
/** Complete a velocity change @p dv (dim per pinball, owned and ghost) made of this rank's
 *  constraints only: each ghost's share is added into its owner, and the owners' totals are
 *  copied back into the ghosts; collective. */
fsi_err contact_sum_ghost_dv(fsi_contact *c, fsi_real *dv);
/** Add the impulses the exported pinballs received through their ghosts, over @p dt, to the
 *  owners' force fields. */
void contact_ghost_forces(fsi_contact *c, fsi_real dt);
void contact_ghosts_free(fsi_contact *c);

/** Lagrange multipliers by an active-set loop around SUNDIALS PCG (frictionless). */
fsi_err contact_solve_pcg(fsi_contact *c, fsi_real dt);

#endif /* FSI_CONTACT_IMPL_H */
