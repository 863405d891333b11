/* SPDX-License-Identifier: MIT
 * app/deck_layers.c - the layers between bodies as the deck states them: contact, the
 * fluid-structure coupling, and the rules about two bodies (which kinds a layer joins, one
 * fluid and its walls, no two bodies in the same space). The one place body kinds are named. */
#include <math.h>
#include <string.h>

#include "app/deck_impl.h"
#include "app/integrator.h"
#include "core/mem.h"
#include "core/kernel.h"
#include "core/nlist.h"

/* Which solids a layer takes: TLSPH bodies, and for the coupling (@p fe) finite-element ones. */
static bool layer_takes(const struct fsi_body *b, bool fe)
{
    return b->ops == &fsi_body_tlsph_ops || (fe && b->ops == &fsi_body_fe_ops);
}

/* bodies: a sequence of body names in block @p node (default: every solid the layer takes),
 * flagged in use[0 .. n_bodies). @p what names the layer in messages. */
static fsi_err read_solid_set(const struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                              const char *what, bool fe, int *use)
{
    FSI_CALL(fsi_params_require(p, node, "bodies", c->n_bodies <= 256, "at most 256 bodies"));
    const fsi_pnode *bl = fsi_pnode_child(node, "bodies");
    if (!bl) {
        for (int b = 0; b < c->n_bodies; b++) {
            use[b] = layer_takes(&c->bodies[b], fe);
        }
        return FSI_OK;
    }
    FSI_CALL(fsi_params_seq(p, node, "bodies", &bl));
    for (int k = 0; k < fsi_pnode_seq_len(bl); k++) {
        const char *name = fsi_pnode_scalar(fsi_pnode_seq_at(bl, k));
        int found = -1;
        for (int b = 0; name && b < c->n_bodies; b++) {
            if (strcmp(c->bodies[b].name, name) == 0) {
                found = b;
            }
        }
        FSI_CALL(fsi_params_require(p, node, "bodies", found >= 0, "no body named '%s'",
                                    name ? name : "?"));
        FSI_CALL(fsi_params_require(p, node, "bodies", layer_takes(&c->bodies[found], fe),
                                    "'%s' is a %s: only %s bodies take part in %s", name,
                                    c->bodies[found].ops->kind,
                                    fe ? "tlsph_solid and fe_solid" : "tlsph_solid", what));
        use[found] = 1;
    }
    return FSI_OK;
}

/* Per particle of solid @p bd: 1 where a velocity component is prescribed (infinite mass in the
 * contact and pinball solves); *out to be freed by the caller. */
static fsi_err rigid_flags(const struct fsi_case *c, const struct fsi_body *bd, uint8_t **out)
{
    const fsi_idx n = bd->ps->n_owned;
    uint8_t *rigid = fsi_malloc("deck", (size_t)n + 1, 1);
    FSI_CHECK(rigid, FSI_ERR_MEM, "cannot allocate");
    for (fsi_idx i = 0; bd->cons && i < n; i++) {
        for (int d = 0; d < c->dim; d++) {
            rigid[i] |= bd->cons[(size_t)i * c->dim + d] != 0;
        }
    }
    *out = rigid;
    return FSI_OK;
}

/* contact: {method, friction, radius_factor, penalty_stiffness, iterations, tolerance, bodies,
 * planes} (docs/deck.md). */
fsi_err fsi_deck_contact(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *cn = fsi_pnode_child(fsi_params_root(p), "contact");
    if (!cn) {
        return FSI_OK;
    }
    static const char *const methods[] = {"lagrange", "penalty"};
    struct fsi_contact_params cp = {0};
    FSI_CALL(fsi_params_map(p, fsi_params_root(p), "contact", &cn));
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "contact",
                                fsi_integrators[c->solver.integrator]->contact,
                                "contact is enforced by the leapfrog integrator only"));
    FSI_CALL(fsi_params_enum_opt(p, cn, "method", methods, 2, FSI_CONTACT_LAGRANGE, &cp.method));
    FSI_CALL(fsi_params_real_opt(p, cn, "friction", 0.0, &cp.friction));
    FSI_CALL(fsi_params_require(p, cn, "friction", cp.friction >= 0, "must be >= 0"));
    static const char *const solvers[] = {"gauss_seidel", "pcg"};
    FSI_CALL(fsi_params_enum_opt(p, cn, "solver", solvers, 2, FSI_CONTACT_PGS, &cp.solver));
    FSI_CALL(fsi_params_require(p, cn, "solver", cp.solver != FSI_CONTACT_PCG || cp.friction == 0,
                                "the pcg contact solver is frictionless; use gauss_seidel with "
                                "friction"));
    double it = 500;
    FSI_CALL(fsi_params_real_opt(p, cn, "iterations", 500, &it));
    FSI_CALL(fsi_params_require(p, cn, "iterations", it >= 1 && it <= 1e6 && it == floor(it),
                                "must be an integer in [1, 1e6]"));
    cp.max_iter = (int)it;
    double rf;
    FSI_CALL(fsi_params_real_opt(p, cn, "radius_factor", 0.5, &rf));
    FSI_CALL(fsi_params_require(p, cn, "radius_factor", rf > 0 && rf <= 2,
                                "must lie in (0, 2], got %g", rf));
    int use[256] = {0}, any = 0;
    FSI_CALL(read_solid_set(c, p, cn, "contact", false, use));
    fsi_real c0 = 0, estiff = 0, dpmin = INFINITY;
    for (int b = 0; b < c->n_bodies; b++) {
        if (use[b]) {
            any = 1;
            c0 = fmax(c0, c->bodies[b].mat->c0);
            estiff = fmax(estiff, c->bodies[b].mat->prm.young);
            dpmin = fmin(dpmin, c->bodies[b].dp);
        }
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "contact", any,
                                "no tlsph_solid body takes part in contact"));
    /* penalty stiffness: E dp^(dim-2) by default (a spring of one particle's face) */
    FSI_CALL(fsi_params_real_opt(p, cn, "penalty_stiffness", estiff * (c->dim == 3 ? dpmin : 1.0),
                                 &cp.penalty_k));
    FSI_CALL(fsi_params_require(p, cn, "penalty_stiffness", cp.penalty_k > 0, "must be > 0"));
    /* tolerance on the residual velocity: 1e-9 of the sound speed by default */
    FSI_CALL(fsi_params_real_opt(p, cn, "tolerance", 1e-9 * c0, &cp.tol));
    FSI_CALL(fsi_params_require(p, cn, "tolerance", cp.tol > 0, "must be > 0"));
    bool self;
    FSI_CALL(fsi_params_bool_opt(p, cn, "self_contact", true, &self));
    FSI_CALL(fsi_contact_create(&cp, c->dim, &c->contact));
    if (c->nranks > 1) {
        FSI_CALL(fsi_contact_set_comm(c->contact, MPI_COMM_WORLD));
    }
    for (int b = 0, q = 0; b < c->n_bodies; b++) {
        if (!use[b]) {
            continue;
        }
        struct fsi_body *bd = &c->bodies[b];
        uint8_t *rigid;
        FSI_CALL(rigid_flags(c, bd, &rigid));
        fsi_err e = fsi_contact_add_body(c->contact, bd->ps, bd->dp, rf * bd->dp, rigid);
        fsi_free(rigid);
        FSI_CALL(e);
        bd->contact_id = q++;
        if (bd->packing != FSI_PACK_LATTICE) { /* the generator flagged the surface */
            FSI_CALL(fsi_contact_set_surface(c->contact, bd->contact_id,
                                             fsi_particles_int(bd->ps, bd->f_boundary)));
        }
        FSI_CALL(bd->ops->contact_join(bd, c->contact, bd->contact_id, self));
    }
    const fsi_pnode *planes;
    FSI_CALL(fsi_params_seq_opt(p, cn, "planes", &planes));
    for (int k = 0; k < fsi_pnode_seq_len(planes); k++) {
        const fsi_pnode *pl = fsi_pnode_seq_at(planes, k);
        double pt[FSI_MAXDIM], nm[FSI_MAXDIM], vl[FSI_MAXDIM];
        const double zero[FSI_MAXDIM] = {0, 0, 0};
        FSI_CALL(fsi_params_vec(p, pl, "point", c->dim, pt));
        FSI_CALL(fsi_params_vec(p, pl, "normal", c->dim, nm));
        FSI_CALL(fsi_params_vec_opt(p, pl, "velocity", c->dim, zero, vl));
        double nn = 0;
        for (int d = 0; d < c->dim; d++) {
            nn += nm[d] * nm[d];
        }
        FSI_CALL(fsi_params_require(p, pl, "normal", nn > 0 && isfinite(nn), "must be non-zero"));
        FSI_CALL(fsi_contact_add_plane(c->contact, pt, nm, vl));
    }
    return FSI_OK;
}

/* coupling: {method, substeps, max_substeps, impedance, predict, wall_acceleration, tangential,
 * radius_factor, bodies} (docs/deck.md):
 * the solids' particles join the wall set *ws of fluid body @p fluid (a set of the coupling's own
 * when there is no wall). */
fsi_err fsi_deck_coupling(struct fsi_case *c, fsi_params *p, int fluid, struct fsi_particles **ws,
                          const fsi_real *gravity, fsi_real c0)
{
    const fsi_pnode *cn = fsi_pnode_child(fsi_params_root(p), "coupling");
    if (!cn) {
        return FSI_OK;
    }
    static const char *const methods[] = {"wall", "pinball"};
    struct fsi_coupling_params cp;
    fsi_coupling_params_default(&cp);
    FSI_CALL(fsi_params_map(p, fsi_params_root(p), "coupling", &cn));
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "coupling",
                                fsi_integrators[c->solver.integrator]->coupling,
                                "fluid-structure coupling runs with leapfrog or arkode_mri"));
    FSI_CALL(fsi_params_enum_opt(p, cn, "method", methods, 2, FSI_COUPLING_WALL, &cp.method));
    FSI_CALL(fsi_params_require(p, cn, "method",
                                cp.method != FSI_COUPLING_PINBALL ||
                                    fsi_integrators[c->solver.integrator]->pinball,
                                "the pinball coupling runs with leapfrog or arkode_mri"));
    FSI_CALL(fsi_params_int_opt(p, cn, "substeps", 0, &cp.substeps));
    FSI_CALL(fsi_params_require(p, cn, "substeps", cp.substeps >= 0 && cp.substeps <= 100000,
                                "must lie in [0, 100000] (0 = automatic, 1 = single rate)"));
    FSI_CALL(fsi_params_int_opt(p, cn, "max_substeps", 1000, &cp.max_substeps));
    FSI_CALL(fsi_params_require(p, cn, "max_substeps",
                                cp.max_substeps >= 1 && cp.max_substeps <= 100000,
                                "must lie in [1, 100000]"));
    FSI_CALL(fsi_params_real_opt(p, cn, "impedance", 0.0, &cp.impedance));
    FSI_CALL(fsi_params_require(p, cn, "impedance", cp.impedance >= 0 && cp.impedance <= 10,
                                "must lie in [0, 10] (1 = the fluid's rho0 c0, 0 = off)"));
    FSI_CALL(fsi_params_bool_opt(p, cn, "wall_acceleration", false, &cp.wall_acceleration));
    static const char *const tangential[] = {"no_slip", "slip"};
    FSI_CALL(fsi_params_enum_opt(p, cn, "tangential", tangential, 2, FSI_COUPLING_NO_SLIP,
                                 &cp.tangential));
    FSI_CALL(fsi_params_real_opt(p, cn, "radius_factor", 0.25, &cp.radius_factor));
    FSI_CALL(fsi_params_require(p, cn, "radius_factor",
                                cp.radius_factor > 0 && cp.radius_factor <= 1,
                                "must lie in (0, 1] (pinball radius / spacing)"));
    int use[256] = {0}, any = 0;
    FSI_CALL(read_solid_set(c, p, cn, "coupling", true, use));
    for (int b = 0; b < c->n_bodies; b++) {
        any |= use[b];
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "coupling", any,
                                "no tlsph_solid or fe_solid body to couple with the fluid"));
    /* the predicted force is off by default with a finite-element body: the quadrilateral gate
     * blows up with it (docs/coupling.md) */
    bool skins = false;
    for (int b = 0; b < c->n_bodies; b++) {
        skins |= use[b] && c->bodies[b].ops->coupling_skin != NULL;
    }
    FSI_CALL(fsi_params_bool_opt(p, cn, "predict", !skins, &cp.predict));
    if (!*ws) {
        FSI_CALL(fsi_particles_create(c->dim, 0, &c->coupling_walls));
        *ws = c->coupling_walls;
    }
    const struct fsi_body *fb = &c->bodies[fluid];
    memcpy(cp.gravity, gravity, sizeof cp.gravity);
    FSI_CALL(fsi_coupling_create(&cp, *ws, fb->rho0, c0, &c->coupling));
    FSI_CALL(fsi_coupling_add_fluid(c->coupling, fb->ps, fb->dp));
    c->fluid_body = fluid;
    for (int b = 0; b < c->n_bodies; b++) {
        if (use[b] && c->bodies[b].ops->coupling_skin) { /* wall particles on its faces */
            struct fsi_body *bd = &c->bodies[b];
            FSI_CALL(fsi_params_require(p, cn, "method", cp.method == FSI_COUPLING_WALL,
                                        "'%s' is a %s: it couples by method wall", bd->name,
                                        bd->ops->kind));
            struct fsi_particles *skin;
            FSI_CALL(bd->ops->coupling_skin(bd, fb->dp, fb->rho0, FSI_KERNEL_SUPPORT * fb->h,
                                            &skin));
            FSI_CALL(fsi_coupling_add_solid(c->coupling, skin, fb->rho0, fb->dp, NULL,
                                            &bd->coupling_id));
        } else if (use[b]) {
            struct fsi_body *bd = &c->bodies[b];
            uint8_t *rigid;
            FSI_CALL(rigid_flags(c, bd, &rigid));
            fsi_err e = fsi_coupling_add_solid(c->coupling, bd->ps, bd->rho0, bd->dp, rigid,
                                               &bd->coupling_id);
            fsi_free(rigid);
            FSI_CALL(e);
            FSI_CALL(fsi_coupling_name_solid(c->coupling, bd->coupling_id, bd->name));
        }
    }
    return FSI_OK;
}

/* No two bodies may share space: a particle of body b closer than half the finer spacing to one
 * of an earlier body a is a deck error at b's geometry (before the coupling adds its mirrors). */
fsi_err fsi_deck_overlaps(const struct fsi_case *c, fsi_params *p, const fsi_pnode *bodies)
{
    for (int b = 1; b < c->n_bodies; b++) {
        const struct fsi_body *B = &c->bodies[b];
        const fsi_real *xb = fsi_particles_real(B->ps, B->ps->f_x);
        for (int a = 0; a < b; a++) {
            const struct fsi_body *A = &c->bodies[a];
            const fsi_real *xa = fsi_particles_real(A->ps, A->ps->f_x);
            const fsi_real r = 0.5 * fmin(A->dp, B->dp);
            struct fsi_cellgrid g = {0};
            struct fsi_nlist nl = {0};
            fsi_err e = fsi_cellgrid_build(&g, c->dim, xa, A->ps->n_owned, r);
            if (e == FSI_OK) {
                e = fsi_nlist_build(&nl, &g, xb, B->ps->n_owned, xa, r, false);
            }
            fsi_idx hit = -1;
            for (fsi_idx i = 0; e == FSI_OK && i < B->ps->n_owned && hit < 0; i++) {
                if (nl.offset[i + 1] > nl.offset[i]) {
                    hit = i;
                }
            }
            fsi_cellgrid_finalize(&g);
            fsi_nlist_finalize(&nl);
            FSI_CALL(e);
            if (hit >= 0) {
                const fsi_real *q = xb + (size_t)hit * c->dim;
                char at[96];
                if (c->dim == 3) {
                    snprintf(at, sizeof at, "(%g, %g, %g)", q[0], q[1], q[2]);
                } else {
                    snprintf(at, sizeof at, "(%g, %g)", q[0], q[1]);
                }
                FSI_CALL(fsi_params_require(p, fsi_pnode_seq_at(bodies, b), "geometry", 0,
                                            "body '%s' overlaps body '%s': its particle at %s lies "
                                            "within %g m (half the finer spacing) of one of '%s'",
                                            B->name, A->name, at, r, A->name));
            }
        }
    }
    return FSI_OK;
}

/* One fluid and one wall body per deck (a wall set carries one fluid's extrapolated pressure);
 * a wall needs its fluid. */
fsi_err fsi_deck_fluid_rules(struct fsi_case *c, fsi_params *p, int *wall)
{
    int nf = 0, nw = 0;
    *wall = -1;
    for (int k = 0; k < c->n_bodies; k++) {
        nf += c->bodies[k].ops == &fsi_body_fluid_ops;
        if (c->bodies[k].ops == &fsi_body_wall_ops) {
            nw++;
            *wall = k;
        }
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "bodies", nf <= 1 && nw <= 1,
                                "one fluid and one wall body per deck (got %d and %d)", nf, nw));
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "bodies", nw == 0 || nf == 1,
                                "a wall body needs a fluid body"));
    return FSI_OK;
}

/* After the bodies are connected: a coupling block needs the fluid; MRIStep needs the
 * coupling (fluid slow, solids fast). */
fsi_err fsi_deck_coupling_rules(struct fsi_case *c, fsi_params *p)
{
    int nf = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        nf += c->bodies[k].ops == &fsi_body_fluid_ops;
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "coupling",
                                !fsi_pnode_child(fsi_params_root(p), "coupling") || nf == 1,
                                "fluid-structure coupling needs a fluid body"));
    FSI_CALL(
        fsi_params_require(p, fsi_pnode_child(fsi_params_root(p), "solver"), "integrator",
                           !fsi_integrators[c->solver.integrator]->needs_coupling || c->coupling,
                           "arkode_mri (fluid slow, solids fast) needs a coupling block"));
    return FSI_OK;
}
