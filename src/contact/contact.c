/* SPDX-License-Identifier: MIT
 * contact/contact.c - pinballs, their search every step, and the Lagrange-multiplier (projected
 * Gauss-Seidel) or penalty enforcement (see contact.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact/contact_impl.h"
#include "core/comm.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"

fsi_err fsi_contact_create(const struct fsi_contact_params *prm, int dim, fsi_contact **out)
{
    FSI_CHECK(prm && out && (dim == 2 || dim == 3), FSI_ERR_ARG, "bad arguments");
    FSI_CHECK(prm->method == FSI_CONTACT_LAGRANGE || prm->method == FSI_CONTACT_PENALTY,
              FSI_ERR_ARG, "unknown contact method %d", prm->method);
    FSI_CHECK(prm->friction >= 0 && prm->max_iter > 0 && prm->tol > 0, FSI_ERR_ARG,
              "friction >= 0, iterations > 0 and tolerance > 0 needed");
    FSI_CHECK(prm->method != FSI_CONTACT_PENALTY || prm->penalty_k > 0, FSI_ERR_ARG,
              "the penalty method needs a stiffness > 0");
    FSI_CHECK(
        prm->solver == FSI_CONTACT_PGS || (prm->solver == FSI_CONTACT_PCG && prm->friction == 0),
        FSI_ERR_ARG, "the PCG contact solver is frictionless: use Gauss-Seidel with friction");
    fsi_contact *c = fsi_malloc("contact", 1, sizeof(*c));
    FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate the contact layer");
    c->prm = *prm;
    c->dim = dim;
    c->comm = MPI_COMM_NULL;
    *out = c;
    return FSI_OK;
}

void fsi_contact_destroy(fsi_contact **cp)
{
    if (!cp || !*cp) {
        return;
    }
    fsi_contact *c = *cp;
    for (int k = 0; k < c->nb; k++) {
        fsi_free(c->bodies[k].rigid);
        fsi_free(c->bodies[k].pin);
    }
    fsi_free(c->bodies);
    fsi_free(c->planes);
    fsi_free(c->px);
    fsi_free(c->pbody);
    fsi_free(c->ppart);
    fsi_free(c->cons);
    contact_ghosts_free(c);
    fsi_cellgrid_finalize(&c->grid);
    fsi_nlist_finalize(&c->nl);
    fsi_free(c->dv);
    if (c->sunctx) {
        SUNContext_Free(&c->sunctx);
    }
    fsi_free(c);
    *cp = NULL;
}

static fsi_err register_force(const fsi_contact *c, struct cbody *b)
{
    const char *name = c->prm.force_field ? c->prm.force_field : FSI_CONTACT_F_FORCE;
    return fsi_particles_register(b->ps, name, FSI_T_REAL, c->dim, "N", FSI_F_OUTPUT, &b->f_force);
}

static fsi_err new_body(fsi_contact *c, struct fsi_particles *ps, struct cbody **out)
{
    struct cbody *nbp = fsi_realloc("contact", c->bodies, (size_t)c->nb + 1, sizeof(*nbp));
    FSI_CHECK(nbp, FSI_ERR_MEM, "cannot allocate");
    c->bodies = nbp;
    struct cbody *b = &c->bodies[c->nb];
    memset(b, 0, sizeof(*b));
    b->ps = ps;
    const fsi_idx n = ps->n_owned;
    b->rigid = fsi_malloc("contact", (size_t)n + 1, 1);
    b->pin = fsi_malloc("contact", (size_t)n + 1, sizeof(fsi_idx));
    FSI_CHECK(b->rigid && b->pin, FSI_ERR_MEM, "cannot allocate pinballs");
    *out = b;
    return FSI_OK;
}

fsi_err fsi_contact_set_comm(fsi_contact *c, MPI_Comm comm)
{
    FSI_CHECK(c, FSI_ERR_ARG, "NULL argument");
    c->comm = comm;
    return FSI_OK;
}

fsi_err fsi_contact_add_fluid(fsi_contact *c, struct fsi_particles *ps, fsi_real radius)
{
    FSI_CHECK(c && ps && ps->dim == c->dim && radius > 0, FSI_ERR_ARG, "bad arguments");
    struct cbody *b;
    FSI_CALL(new_body(c, ps, &b));
    b->dp = 2 * radius;
    b->radius = radius;
    b->every = true;
    c->fluids = true;
    b->npin = ps->n_owned;
    for (fsi_idx i = 0; i < b->npin; i++) {
        b->pin[i] = i;
    }
    FSI_CALL(register_force(c, b));
    c->nb++;
    return FSI_OK;
}

fsi_err fsi_contact_add_body(fsi_contact *c, struct fsi_particles *ps, fsi_real dp, fsi_real radius,
                             const uint8_t *rigid)
{
    FSI_CHECK(c && ps && ps->dim == c->dim && dp > 0 && radius > 0, FSI_ERR_ARG, "bad arguments");
    const int f_ref = fsi_particles_find(ps, "reference");
    FSI_CHECK(f_ref >= 0, FSI_ERR_ARG, "a contact body needs reference positions");
    struct cbody *b;
    FSI_CALL(new_body(c, ps, &b));
    b->dp = dp;
    b->radius = radius;
    const fsi_idx n = ps->n_owned;
    const int dim = c->dim, full = dim == 2 ? 8 : 26;
    if (rigid) {
        memcpy(b->rigid, rigid, (size_t)n);
    }
    /* boundary: an incomplete first lattice shell in the reference configuration, counted over
     * the ghosts too (a decomposed body's particles at a rank boundary are not on its surface) */
    const fsi_real *X = fsi_particles_real(ps, f_ref);
    const fsi_real rs = 1.01 * sqrt((fsi_real)dim) * dp;
    struct fsi_cellgrid g = {0};
    struct fsi_nlist nl = {0};
    fsi_err e = FSI_OK;
    FSI_CALL_GOTO(fsi_cellgrid_build(&g, dim, X, n + ps->n_ghost, rs), e, out);
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &g, X, n, X, rs, true), e, out);
    for (fsi_idx i = 0; i < n; i++) {
        if (nl.offset[i + 1] - nl.offset[i] < full) {
            b->pin[b->npin++] = i;
        }
    }
    FSI_CALL_GOTO(register_force(c, b), e, out);
    c->nb++;
out:
    fsi_cellgrid_finalize(&g);
    fsi_nlist_finalize(&nl);
    return e;
}

fsi_err fsi_contact_set_bonds(fsi_contact *c, int k, const void *ctx, fsi_contact_bonded_fn bonded,
                              fsi_contact_intact_fn intact)
{
    FSI_CHECK(c && k >= 0 && k < c->nb && ctx && bonded && intact, FSI_ERR_ARG, "bad arguments");
    c->bodies[k].bctx = ctx;
    c->bodies[k].bonded = bonded;
    c->bodies[k].intact = intact;
    return FSI_OK;
}

fsi_err fsi_contact_set_bonded_gid(fsi_contact *c, int k, fsi_contact_bonded_gid_fn bonded_gid)
{
    FSI_CHECK(c && k >= 0 && k < c->nb && bonded_gid, FSI_ERR_ARG, "bad arguments");
    c->bodies[k].bonded_gid = bonded_gid;
    return FSI_OK;
}

fsi_err fsi_contact_refresh(fsi_contact *c, int k)
{
    FSI_CHECK(c && k >= 0 && k < c->nb, FSI_ERR_ARG, "bad arguments");
    struct cbody *b = &c->bodies[k];
    if (!b->intact) {
        return FSI_OK;
    }
    /* the test below assumes a lattice; shells refuse fracture (deck.c), so a generator's
     * surface is never refreshed (a packing-independent crack-face test is not written) */
    FSI_CHECK(!b->surface, FSI_ERR_ARG,
              "contact body %d's pinballs are its generator's surface flags: refreshing them "
              "from bonds (fracture of a shell-packed body) is not supported",
              k);
    const int dim = c->dim, full = dim == 2 ? 8 : 26;
    const fsi_real rs = 1.01 * sqrt((fsi_real)dim) * b->dp;
    b->npin = 0;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        if (b->intact(b->bctx, i, rs) < full) {
            b->pin[b->npin++] = i;
        }
    }
    return FSI_OK;
}

fsi_err fsi_contact_restored(fsi_contact *c)
{
    FSI_CHECK(c, FSI_ERR_ARG, "NULL argument");
    for (int k = 0; k < c->nb; k++) {
        if (c->bodies[k].intact && !c->bodies[k].surface) {
            FSI_CALL(fsi_contact_refresh(c, k));
        }
    }
    return FSI_OK;
}

fsi_err fsi_contact_set_surface(fsi_contact *c, int k, const int32_t *surface)
{
    FSI_CHECK(c && k >= 0 && k < c->nb && surface, FSI_ERR_ARG, "bad arguments");
    struct cbody *b = &c->bodies[k];
    b->npin = 0;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        if (surface[i]) {
            b->pin[b->npin++] = i;
        }
    }
    b->surface = true;
    return FSI_OK;
}

fsi_err fsi_contact_add_plane(fsi_contact *c, const fsi_real *point, const fsi_real *normal,
                              const fsi_real *vel)
{
    FSI_CHECK(c && point && normal, FSI_ERR_ARG, "bad arguments");
    fsi_real nn = 0;
    for (int d = 0; d < c->dim; d++) {
        nn += normal[d] * normal[d];
    }
    FSI_CHECK(nn > 0 && isfinite(nn), FSI_ERR_ARG, "a plane needs a non-zero normal");
    struct cplane *np = fsi_realloc("contact", c->planes, (size_t)c->np + 1, sizeof(*np));
    FSI_CHECK(np, FSI_ERR_MEM, "cannot allocate");
    c->planes = np;
    struct cplane *pl = &c->planes[c->np++];
    memset(pl, 0, sizeof(*pl));
    for (int d = 0; d < c->dim; d++) {
        pl->p[d] = point[d];
        pl->n[d] = normal[d] / sqrt(nn);
        pl->v[d] = vel ? vel[d] : 0;
    }
    return FSI_OK;
}

void fsi_contact_advance(fsi_contact *c, fsi_real dt)
{
    for (int k = 0; k < c->np; k++) {
        for (int d = 0; d < c->dim; d++) {
            c->planes[k].p[d] += dt * c->planes[k].v[d];
        }
    }
}

const struct fsi_contact_stats *fsi_contact_get_stats(const fsi_contact *c)
{
    return &c->st;
}

fsi_idx fsi_contact_body_pinballs(const fsi_contact *c, int k)
{
    return k >= 0 && k < c->nb ? c->bodies[k].npin : 0;
}

static fsi_err push_cons(fsi_contact *c, const struct ccons *k)
{
    if (c->ncons == c->cap_cons) {
        fsi_idx cap = c->cap_cons ? 2 * c->cap_cons : 256;
        struct ccons *nc = fsi_realloc("contact", c->cons, (size_t)cap, sizeof(*nc));
        FSI_CHECK(nc, FSI_ERR_MEM, "cannot allocate contact constraints");
        c->cons = nc;
        c->cap_cons = cap;
    }
    c->cons[c->ncons++] = *k;
    return FSI_OK;
}

/* Pinball positions into px, then the candidate constraints. */
/* Pinballs a and b (a owned; b owned or a ghost) form no candidate pair: each pair once and none
 * between two ghosts; a ghost's owner keeps the pair; a layer with a fluid pairs fluid with
 * solid only; within a body, only unbonded pinballs (self-contact). */
static bool pair_skipped(const fsi_contact *c, fsi_idx a, fsi_idx b)
{
    if (b <= a || a >= c->nloc) {
        return true; /* each pair once; none between two ghosts */
    }
    if (b >= c->nloc && !(c->pkey[a] < c->pkey[b])) {
        return true; /* the ghost's owner keeps this pair */
    }
    if (c->fluids && !c->bodies[c->pbody[a]].every && !c->bodies[c->pbody[b]].every) {
        return true; /* a layer with a fluid forms fluid-solid pairs only */
    }
    if (c->pbody[a] == c->pbody[b]) { /* self-contact: unbonded pairs only */
        const struct cbody *bd = &c->bodies[c->pbody[a]];
        if (!bd->bonded) {
            return true;
        }
        if (b >= c->nloc) { /* a ghost: asked by its global id */
            const fsi_gid gb = (fsi_gid)(c->pkey[b] - c->pbody[b] * KEY_BODY);
            if (!bd->bonded_gid || bd->bonded_gid(bd->bctx, c->ppart[a], gb)) {
                return true;
            }
        } else if (bd->bonded(bd->bctx, c->ppart[a], c->ppart[b])) {
            return true;
        }
    }
    return false;
}

/* The pinballs of every body (owned particles; a decomposed fluid's list follows its particles)
 * into px, pkey, pbody, ppart; *rmax the largest radius. */
static fsi_err gather_pinballs(fsi_contact *c, fsi_real *rmax_out)
{
    const int dim = c->dim;
    fsi_idx np = 0;
    fsi_real rmax = 0;
    for (int k = 0; k < c->nb; k++) {
        struct cbody *b = &c->bodies[k];
        if (b->every && b->npin != b->ps->n_owned) { /* a decomposed fluid's particles moved */
            const fsi_idx n = b->ps->n_owned;
            fsi_idx *pin = fsi_realloc("contact", b->pin, (size_t)n + 1, sizeof(fsi_idx));
            uint8_t *rg = pin ? fsi_realloc("contact", b->rigid, (size_t)n + 1, 1) : NULL;
            b->pin = pin ? pin : b->pin;
            b->rigid = rg ? rg : b->rigid;
            FSI_CHECK(pin && rg, FSI_ERR_MEM, "cannot allocate %d fluid pinballs", (int)n);
            for (fsi_idx i = 0; i < n; i++) {
                b->pin[i] = i;
                b->rigid[i] = 0;
            }
            b->npin = n;
        }
        np += b->npin;
        rmax = fmax(rmax, b->radius);
    }
    if (np > c->cap_pin) {
        fsi_free(c->px);
        fsi_free(c->pbody);
        fsi_free(c->ppart);
        fsi_free(c->pkey);
        c->px = fsi_malloc("contact", (size_t)np * dim, sizeof(fsi_real));
        c->pbody = fsi_malloc("contact", (size_t)np, sizeof(int));
        c->ppart = fsi_malloc("contact", (size_t)np, sizeof(fsi_idx));
        c->pkey = fsi_malloc("contact", (size_t)np, sizeof(double));
        FSI_CHECK(c->px && c->pbody && c->ppart && c->pkey, FSI_ERR_MEM,
                  "cannot allocate pinballs");
        c->cap_pin = np;
    }
    c->npin = 0;
    for (int k = 0; k < c->nb; k++) {
        const struct cbody *b = &c->bodies[k];
        const fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
        for (fsi_idx q = 0; q < b->npin; q++) {
            const fsi_idx i = b->pin[q];
            memcpy(c->px + (size_t)c->npin * dim, x + (size_t)i * dim, dim * sizeof(fsi_real));
            c->pkey[c->npin] = k * KEY_BODY + (double)gid[i]; /* body, then gid */
            c->pbody[c->npin] = k;
            c->ppart[c->npin++] = i;
        }
    }
    *rmax_out = rmax;
    return FSI_OK;
}

/* Candidate pairs between pinballs within rc whose gap is below @p margin. */
static fsi_err pair_candidates(fsi_contact *c, bool self, fsi_real rc, fsi_real margin)
{
    const int dim = c->dim;
    if ((c->nb > 1 || self) && c->npin > 0) {
        FSI_CALL(fsi_cellgrid_build(&c->grid, dim, c->px, c->npin, rc));
        FSI_CALL(fsi_nlist_build(&c->nl, &c->grid, c->px, c->npin, c->px, rc, true));
        for (fsi_idx a = 0; a < c->npin; a++) {
            for (fsi_idx s = c->nl.offset[a]; s < c->nl.offset[a + 1]; s++) {
                const fsi_idx b = c->nl.nbr[s];
                if (pair_skipped(c, a, b)) {
                    continue;
                }
                struct ccons k = {.a = a, .b = b};
                fsi_real r2 = 0;
                for (int d = 0; d < dim; d++) {
                    k.n[d] = c->px[(size_t)a * dim + d] - c->px[(size_t)b * dim + d];
                    r2 += k.n[d] * k.n[d];
                }
                const fsi_real r = sqrt(r2);
                if (!(r > 0)) {
                    continue; /* coincident pinballs have no normal */
                }
                for (int d = 0; d < dim; d++) {
                    k.n[d] /= r;
                }
                k.g = r - c->bodies[c->pbody[a]].radius - c->bodies[c->pbody[b]].radius;
                if (k.g > margin) {
                    continue;
                }
                FSI_CALL(push_cons(c, &k));
            }
        }
    }
    return FSI_OK;
}

/* Candidates between the owned pinballs and the rigid planes. */
static fsi_err plane_candidates(fsi_contact *c, fsi_real margin)
{
    const int dim = c->dim;
    for (int p = 0; p < c->np; p++) {
        const struct cplane *pl = &c->planes[p];
        for (fsi_idx a = 0; a < c->nloc; a++) {
            fsi_real g = -c->bodies[c->pbody[a]].radius;
            for (int d = 0; d < dim; d++) {
                g += (c->px[(size_t)a * dim + d] - pl->p[d]) * pl->n[d];
            }
            if (g > margin) {
                continue;
            }
            struct ccons k = {.a = a, .b = -p - 1, .g = g};
            memcpy(k.n, pl->n, sizeof k.n);
            FSI_CALL(push_cons(c, &k));
        }
    }
    return FSI_OK;
}

static fsi_err search(fsi_contact *c)
{
    fsi_real rmax = 0;
    FSI_CALL(gather_pinballs(c, &rmax));
    c->nloc = c->npin;
    c->st.n_pinballs = c->npin;
    c->ncons = 0;
    c->st.max_penetration = 0;
    /* margin: a pair further apart than the radii plus one radius cannot close in one step
     * unless it moves faster than r / dt, which the CFL limit excludes */
    const fsi_real margin = rmax;
    bool self = false;
    for (int k = 0; k < c->nb; k++) {
        self = self || c->bodies[k].bonded;
    }
    const fsi_real rc = 2 * rmax + margin;
    if (c->comm != MPI_COMM_NULL && (c->nb > 1 || self)) {
        FSI_CALL(contact_ghosts(c, rc)); /* the other ranks' pinballs near mine */
    }
    FSI_CALL(pair_candidates(c, self, rc, margin));
    FSI_CALL(plane_candidates(c, margin));
    c->st.n_candidates = c->ncons;
    for (fsi_idx q = 0; q < c->ncons; q++) {
        /* not fmax: its sign for equal zeros is the compiler's, and a touching pair (g = 0)
         * printed -0 or 0 as the code around it changed */
        if (-c->cons[q].g > c->st.max_penetration) {
            c->st.max_penetration = -c->cons[q].g;
        }
    }
    return FSI_OK;
}

/* Decomposed bodies with pairs across ranks: deliver the impulses given to ghosts. */
static fsi_err sync_ghosts(fsi_contact *c)
{
    bool self = false;
    for (int k = 0; k < c->nb; k++) {
        self = self || c->bodies[k].bonded;
    }
    if (c->comm == MPI_COMM_NULL || (c->nb < 2 && !self)) {
        return FSI_OK;
    }
    return contact_exchange(c);
}

fsi_err fsi_contact_enforce(fsi_contact *c, fsi_real dt)
{
    return fsi_contact_enforce_step(c, dt, dt);
}

/* One projected Gauss-Seidel update of constraint k: the normal multiplier from the predicted
 * gap rate, then (mu > 0) the tangential one capped by the friction cone; the impulse applied;
 * *res the largest change so far. */
static void gs_update(fsi_contact *c, struct ccons *k, fsi_real mu, fsi_real drift, fsi_real *res)
{
    const int dim = c->dim;
    fsi_real w[3], u = 0;
    rel_vel(c, k, w);
    for (int d = 0; d < dim; d++) {
        u += w[d] * k->n[d];
    }
    const fsi_real r = k->g / drift + u; /* predicted gap rate: >= 0 wanted */
    const fsi_real lam = fmax(0.0, k->lam - r / k->w);
    const fsi_real dl = lam - k->lam;
    k->lam = lam;
    fsi_real J[3] = {0, 0, 0};
    for (int d = 0; d < dim; d++) {
        J[d] = dl * k->n[d];
    }
    if (mu > 0) {
        /* tangential relative velocity after the normal update */
        fsi_real un = u + dl * k->w, t[3], lt[3], nt = 0;
        for (int d = 0; d < dim; d++) {
            t[d] = w[d] + dl * k->w * k->n[d] - un * k->n[d];
            lt[d] = k->lt[d] - t[d] / k->w;
            nt += lt[d] * lt[d];
        }
        const fsi_real cap = mu * k->lam;
        const fsi_real s = nt > cap * cap ? cap / sqrt(nt) : 1.0;
        for (int d = 0; d < dim; d++) {
            lt[d] *= s;
            J[d] += lt[d] - k->lt[d];
            *res = fmax(*res, fabs(lt[d] - k->lt[d]) * k->w);
            k->lt[d] = lt[d];
        }
    }
    apply(c, k, J);
    *res = fmax(*res, fabs(dl) * k->w);
}

/* Penalty: each penetrating constraint's impulse k g dt along its normal. */
static fsi_err solve_penalty(fsi_contact *c, fsi_real dt)
{
    const int dim = c->dim;
    for (fsi_idx q = 0; q < c->ncons; q++) {
        struct ccons *k = &c->cons[q];
        if (k->g >= 0 || k->w == 0) {
            continue;
        }
        k->lam = c->prm.penalty_k * (-k->g) * dt;
        fsi_real J[3];
        for (int d = 0; d < dim; d++) {
            J[d] = k->lam * k->n[d];
        }
        apply(c, k, J);
    }
    FSI_CALL(sync_ghosts(c));
    return FSI_OK;
}

/* Lagrange multipliers by projected Gauss-Seidel sweeps until the largest change is below the
 * tolerance (every rank sweeps until all have converged). */
static fsi_err solve_gauss_seidel(fsi_contact *c, fsi_real drift)
{
    const fsi_real mu = c->prm.friction;
    int any = c->ncons > 0; /* ranks with no constraint sweep with the others */
    if (c->comm != MPI_COMM_NULL) {
        FSI_CALL(fsi_comm_max_int(c->comm, &any, 1));
    }
    for (int it = 0; it < c->prm.max_iter && any > 0; it++) {
        fsi_real res = 0;
        for (fsi_idx q = 0; q < c->ncons; q++) {
            struct ccons *k = &c->cons[q];
            if (k->w != 0) {
                gs_update(c, k, mu, drift, &res);
            }
        }
        FSI_CALL(sync_ghosts(c));       /* the ghosts' impulses to their owners */
        if (c->comm != MPI_COMM_NULL) { /* every rank sweeps until all have converged */
            FSI_CALL(fsi_comm_max_real(c->comm, &res, 1));
        }
        c->st.iterations = it + 1;
        c->st.residual = res;
        if (res < c->prm.tol) {
            break;
        }
    }
    return FSI_OK;
}

/* The multipliers' forces on the pinballs' particles (the ghosts' go to their owners later), the
 * planes' total push, the number of active constraints and the contact work. */
static void contact_forces(fsi_contact *c, fsi_real drift, fsi_real dt)
{
    const int dim = c->dim;
    c->st.n_active = 0;
    fsi_real F[3] = {0, 0, 0};
    for (fsi_idx q = 0; q < c->ncons; q++) {
        const struct ccons *k = &c->cons[q];
        if (k->lam <= 0) {
            continue;
        }
        c->st.n_active++;
        fsi_real J[3], w[3];
        rel_vel(c, k, w);
        for (int d = 0; d < dim; d++) {
            J[d] = k->lam * k->n[d] + k->lt[d];
            /* F . (x_{n+1} - x_n): the impulse as a force over the step, times the drift */
            c->st.work += J[d] * w[d] * (drift / dt);
        }
        const struct cbody *ba = &c->bodies[c->pbody[k->a]];
        fsi_real *fa = fsi_particles_real(ba->ps, ba->f_force) + (size_t)c->ppart[k->a] * dim;
        for (int d = 0; d < dim; d++) {
            fa[d] += J[d] / dt;
        }
        if (k->b >= c->nloc) {
            /* a ghost: its owner adds what it received (contact_ghost_forces) */
        } else if (k->b >= 0) {
            const struct cbody *bb = &c->bodies[c->pbody[k->b]];
            fsi_real *fb = fsi_particles_real(bb->ps, bb->f_force) + (size_t)c->ppart[k->b] * dim;
            for (int d = 0; d < dim; d++) {
                fb[d] -= J[d] / dt;
            }
        } else {
            for (int d = 0; d < dim; d++) {
                F[d] += J[d] / dt; /* the planes' push on the bodies */
            }
        }
    }
    for (int d = 0; d < 3; d++) {
        c->st.force[d] = F[d];
    }
}

fsi_err fsi_contact_enforce_step(fsi_contact *c, fsi_real drift, fsi_real dt)
{
    FSI_CHECK(c && dt > 0 && drift > 0, FSI_ERR_ARG, "bad arguments");
    const int dim = c->dim;
    FSI_CALL(search(c));
    for (int k = 0; k < c->nb; k++) {
        struct cbody *b = &c->bodies[k];
        memset(fsi_particles_real(b->ps, b->f_force), 0,
               (size_t)b->ps->n_owned * dim * sizeof(fsi_real));
    }
    for (fsi_idx q = 0; q < c->ncons; q++) {
        struct ccons *k = &c->cons[q];
        k->w = inv_mass(c, k->a) + (k->b >= 0 ? inv_mass(c, k->b) : 0);
        k->lam = 0;
        memset(k->lt, 0, sizeof k->lt);
    }
    c->st.iterations = 0;
    c->st.residual = 0;
    if (c->prm.method == FSI_CONTACT_PENALTY) {
        FSI_CALL(solve_penalty(c, dt));
    } else if (c->prm.solver == FSI_CONTACT_PCG) {
        FSI_CALL(contact_solve_pcg(c, drift));
        FSI_CALL(sync_ghosts(c)); /* the ghosts' impulses to their owners */
    } else {
        FSI_CALL(solve_gauss_seidel(c, drift));
    }
    contact_forces(c, drift, dt);
    if (c->n_ex > 0) {
        contact_ghost_forces(c, dt);
    }
    return FSI_OK;
}

fsi_err fsi_contact_state(fsi_contact *c, const char *prefix, struct fsi_state *s)
{
    FSI_CHECK(c && prefix && s, FSI_ERR_ARG, "NULL argument");
    for (int k = 0; k < c->nb; k++) {
        char name[32];
        /* the pinball lists are those of the deck, or (self-contact) of the last
         * fsi_contact_refresh from the intact bonds: on another rank count
         * fsi_contact_restored rebuilds them from the restored bonds */
        snprintf(name, sizeof name, "body%d_npin", k);
        FSI_CALL(fsi_state_add(s, prefix, name, FSI_S_I32, &c->bodies[k].npin, 1));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
        snprintf(name, sizeof name, "body%d_pin", k);
        FSI_CALL(fsi_state_add(s, prefix, name, FSI_S_I32, c->bodies[k].pin,
                               (size_t)c->bodies[k].ps->n_owned));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    }
    for (int k = 0; k < c->np; k++) {
        char name[32];
        snprintf(name, sizeof name, "plane%d_point", k);
        FSI_CALL(fsi_state_add(s, prefix, name, FSI_S_REAL, c->planes[k].p, 3));
        FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    }
    FSI_CALL(fsi_state_add(s, prefix, "work", FSI_S_REAL, &c->st.work, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SUM));
    return FSI_OK;
}
