/* SPDX-License-Identifier: MIT
 * app/deck_geometry.c - the deck's shapes, expressions, regions and materials, and a body's
 * particles from its geometry (lattice or shells), boundary flags and, on several ranks, a
 * solid's share of them. */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "app/deck_impl.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/rcb.h"

#define DECK_MAX_POLY (2 * FSI_POLY_MAX)
#define DECK_MIN_BYTES 100.0 /* the least memory a particle of any body takes [bytes] */

static const char *const model_names[] = {"linear_elastic", "svk", "neo_hookean", "j2"};
static const char *const packing_names[] = {"lattice", "shells"}; /* enum fsi_packing */

/* The single shape key of @p node (one of names), or -1 with an error. */
/* The single shape key of @p node (one of names), or -1 with an error. */
static fsi_err which_key(const fsi_params *p, const fsi_pnode *node, const char *const *names,
                         int n, const char *what, int *out)
{
    FSI_CALL(
        fsi_params_require(p, node, NULL, fsi_pnode_is_map(node), "%s must be a mapping", what));
    int found = -1, count = 0;
    for (int k = 0; k < fsi_pnode_map_len(node); k++) {
        const char *key = fsi_pnode_map_key(node, k);
        for (int s = 0; s < n; s++) {
            if (strcmp(key, names[s]) == 0) {
                found = s;
                count++;
            }
        }
    }
    char list[256] = "";
    for (int s = 0; s < n; s++) {
        strncat(list, names[s], sizeof list - strlen(list) - 3);
        if (s + 1 < n) {
            strncat(list, ", ", sizeof list - strlen(list) - 1);
        }
    }
    FSI_CALL(
        fsi_params_require(p, node, NULL, count == 1, "%s needs exactly one of: %s", what, list));
    *out = found;
    return FSI_OK;
}

fsi_err fsi_deck_shape(fsi_params *p, const fsi_pnode *node, int dim, bool region,
                       struct fsi_shape *s)
{
    static const char *const names[] = {"box",  "sphere",  "disc",  "cylinder",
                                        "ring", "polygon", "plane", "all"};
    const int n_names = region ? 8 : 6;
    int k;
    FSI_CALL(which_key(p, node, names, n_names, region ? "a region" : "a geometry entry", &k));
    memset(s, 0, sizeof(*s));
    const fsi_pnode *m = NULL;
    if (k != 7) {
        FSI_CALL(fsi_params_map(p, node, names[k], &m));
    }
    switch (k) {
    case 0:
        s->kind = FSI_SHAPE_BOX;
        FSI_CALL(fsi_params_vec(p, m, "min", dim, s->a));
        FSI_CALL(fsi_params_vec(p, m, "max", dim, s->b));
        for (int d = 0; d < dim; d++) {
            FSI_CALL(fsi_params_require(p, m, "max", s->b[d] > s->a[d],
                                        "max[%d] = %g must exceed min[%d] = %g", d, s->b[d], d,
                                        s->a[d]));
        }
        break;
    case 1:
    case 2:
        FSI_CALL(fsi_params_require(p, node, names[k], k == 1 || dim == 2,
                                    "a disc exists in 2D only (use sphere or cylinder)"));
        s->kind = FSI_SHAPE_SPHERE;
        FSI_CALL(fsi_params_vec(p, m, "center", dim, s->a));
        FSI_CALL(fsi_params_real(p, m, "radius", &s->r0));
        FSI_CALL(fsi_params_require(p, m, "radius", s->r0 > 0, "must be > 0, got %g", s->r0));
        if (!region) {
            FSI_CALL(fsi_params_enum_opt(p, m, "packing", packing_names, 2, FSI_PACK_LATTICE,
                                         &s->packing));
        }
        break;
    case 3:
        FSI_CALL(fsi_params_require(p, node, names[k], dim == 3,
                                    "a cylinder exists in 3D only (use disc in 2D)"));
        s->kind = FSI_SHAPE_CYLINDER;
        FSI_CALL(fsi_params_vec(p, m, "from", dim, s->a));
        FSI_CALL(fsi_params_vec(p, m, "to", dim, s->b));
        FSI_CALL(fsi_params_real(p, m, "radius", &s->r0));
        FSI_CALL(fsi_params_require(p, m, "radius", s->r0 > 0, "must be > 0, got %g", s->r0));
        break;
    case 4:
        s->kind = FSI_SHAPE_RING;
        FSI_CALL(fsi_params_vec(p, m, "center", dim, s->a));
        if (dim == 3) {
            FSI_CALL(fsi_params_vec(p, m, "to", dim, s->b));
        }
        FSI_CALL(fsi_params_real(p, m, "inner", &s->r0));
        FSI_CALL(fsi_params_real(p, m, "outer", &s->r1));
        FSI_CALL(fsi_params_require(p, m, "inner", s->r0 >= 0, "must be >= 0, got %g", s->r0));
        FSI_CALL(fsi_params_require(p, m, "outer", s->r1 > s->r0, "must exceed inner = %g, got %g",
                                    s->r0, s->r1));
        break;
    case 5: {
        FSI_CALL(fsi_params_require(p, node, names[k], dim == 2, "polygons exist in 2D only"));
        s->kind = FSI_SHAPE_POLYGON;
        double pts[DECK_MAX_POLY];
        int np = 0;
        FSI_CALL(fsi_params_realseq(p, m, "points", DECK_MAX_POLY, pts, &np));
        FSI_CALL(fsi_params_require(p, m, "points", np >= 6 && np % 2 == 0,
                                    "needs x, y pairs of at least 3 vertices, got %d numbers", np));
        s->npoly = np / 2;
        for (int v = 0; v < s->npoly; v++) {
            s->poly[v][0] = pts[2 * v];
            s->poly[v][1] = pts[2 * v + 1];
        }
        break;
    }
    case 6: {
        s->kind = FSI_SHAPE_HALFSPACE;
        FSI_CALL(fsi_params_vec(p, m, "point", dim, s->a));
        FSI_CALL(fsi_params_vec(p, m, "normal", dim, s->b));
        fsi_real nn = 0;
        for (int d = 0; d < dim; d++) {
            nn += s->b[d] * s->b[d];
        }
        FSI_CALL(fsi_params_require(p, m, "normal", nn > 0, "must be a non-zero vector"));
        break;
    }
    default: {
        bool all;
        FSI_CALL(fsi_params_bool(p, node, "all", &all));
        FSI_CALL(fsi_params_require(p, node, "all", all, "write 'all: true' or leave it out"));
        s->kind = FSI_SHAPE_ALL;
    }
    }
    if (!region) {
        FSI_CALL(fsi_params_bool_opt(p, node, "subtract", false, &s->subtract));
    }
    return FSI_OK;
}

/* A list of dim expressions (numbers or strings of x, y, z, t) under @p key. */
fsi_err fsi_deck_exprs(fsi_params *p, const fsi_pnode *map, const char *key, int dim, fsi_expr **e)
{
    const fsi_pnode *seq = NULL;
    FSI_CALL(fsi_params_seq(p, map, key, &seq));
    FSI_CALL(fsi_params_require(p, map, key, fsi_pnode_seq_len(seq) == dim,
                                "needs %d components, got %d", dim, fsi_pnode_seq_len(seq)));
    for (int d = 0; d < dim; d++) {
        const fsi_pnode *item = fsi_pnode_seq_at(seq, d);
        const char *text = fsi_pnode_scalar(item);
        FSI_CALL(fsi_params_require(p, map, key, text != NULL && text[0] != '\0',
                                    "component %d must be a number or an expression", d));
        fsi_err err = fsi_expr_create(text, &e[d]);
        if (err != FSI_OK) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s", fsi_err_first());
            fsi_err_clear();
            FSI_CALL(fsi_params_require(p, map, key, 0, "component %d: %s", d, msg));
        }
    }
    return FSI_OK;
}

/* initial.velocity: dim expressions of the reference coordinates (x, y, z), if given. */
fsi_err fsi_deck_initial_velocity(fsi_params *p, const fsi_pnode *init, struct fsi_particles *ps)
{
    if (!fsi_pnode_child(init, "velocity")) {
        return FSI_OK;
    }
    const int dim = ps->dim;
    fsi_expr *ve[FSI_MAXDIM] = {NULL, NULL, NULL};
    fsi_err e = fsi_deck_exprs(p, init, "velocity", dim, ve);
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (fsi_idx i = 0; e == FSI_OK && i < ps->n_owned; i++) {
        const fsi_real *xi = x + (size_t)i * dim;
        for (int d = 0; d < dim; d++) {
            v[(size_t)i * dim + d] = fsi_expr_eval(ve[d], xi[0], xi[1], dim == 3 ? xi[2] : 0, 0);
        }
    }
    for (int d = 0; d < dim; d++) {
        fsi_expr_destroy(&ve[d]);
    }
    return e;
}

static int find_region(const struct fsi_body *b, const char *name)
{
    for (int r = 0; r < b->n_regions; r++) {
        if (strcmp(b->regions[r].name, name) == 0) {
            return r;
        }
    }
    return -1;
}

fsi_err fsi_deck_region_ref(fsi_params *p, const fsi_pnode *map, const struct fsi_body *b,
                            bool optional, int *r)
{
    const char *name = NULL;
    if (optional) {
        FSI_CALL(fsi_params_string_opt(p, map, "region", NULL, &name));
        if (!name) {
            *r = -1;
            return FSI_OK;
        }
    } else {
        FSI_CALL(fsi_params_string(p, map, "region", &name));
    }
    *r = find_region(b, name);
    FSI_CALL(fsi_params_require(p, map, "region", *r >= 0, "no region '%s' in body '%s'", name,
                                b->name));
    return FSI_OK;
}

bool fsi_deck_in_region(const struct fsi_body *b, int r, const fsi_real *X, int dim)
{
    return r < 0 || fsi_shape_contains(&b->regions[r].shape, dim, X, 1e-9 * b->dp);
}

fsi_err fsi_deck_material(fsi_params *p, const fsi_pnode *body, struct fsi_material *mat)
{
    const fsi_pnode *m;
    FSI_CALL(fsi_params_map(p, body, "material", &m));
    struct fsi_material_params mp = {0};
    FSI_CALL(fsi_params_enum(p, m, "model", model_names, 4, &mp.model));
    FSI_CALL(fsi_params_real(p, m, "density", &mp.rho0));
    FSI_CALL(fsi_params_require(p, m, "density", mp.rho0 > 0, "must be > 0, got %g", mp.rho0));
    FSI_CALL(fsi_params_real(p, m, "young", &mp.young));
    FSI_CALL(fsi_params_require(p, m, "young", mp.young > 0, "must be > 0, got %g", mp.young));
    FSI_CALL(fsi_params_real(p, m, "poisson", &mp.poisson));
    FSI_CALL(fsi_params_require(p, m, "poisson", mp.poisson > -1 && mp.poisson < 0.5,
                                "must lie in (-1, 0.5), got %g", mp.poisson));
    if (mp.model == FSI_MAT_J2) {
        FSI_CALL(fsi_params_real(p, m, "yield", &mp.yield));
        FSI_CALL(fsi_params_require(p, m, "yield", mp.yield > 0, "must be > 0, got %g", mp.yield));
        FSI_CALL(fsi_params_real_opt(p, m, "hardening", 0.0, &mp.hardening));
        FSI_CALL(fsi_params_require(p, m, "hardening", mp.hardening >= 0, "must be >= 0, got %g",
                                    mp.hardening));
    }
    FSI_CALL(fsi_material_init(&mp, mat));
    return FSI_OK;
}

static fsi_err build_particles(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                               struct fsi_body *b, const struct fsi_shape *shapes, int nshapes)
{
    const int dim = c->dim;
    fsi_real *x = NULL, *vol = NULL;
    int32_t *shell = NULL;
    fsi_idx n = 0;
    /* a spacing far too fine for the geometry (a units slip) is a deck error, found before
     * any memory is touched: at least DECK_MIN_BYTES per lattice point of the box scanned (an
     * upper bound of the shell packing's points too) */
    double bound = 0;
    FSI_CALL(fsi_lattice_bound(dim, b->dp, shapes, nshapes, &bound));
    const double mem = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    FSI_CALL(fsi_params_require(
        p, node, "spacing",
        bound < FSI_DECK_MAX_POINTS && (mem <= 0 || bound * DECK_MIN_BYTES < mem),
        "spacing %g m scans up to %.3g lattice points for body '%s' (at least %.3g GiB; this "
        "machine has %.3g GiB): check the spacing's units",
        b->dp, bound, b->name, bound * DECK_MIN_BYTES / 1073741824.0, mem / 1073741824.0));
    if (b->packing == FSI_PACK_SHELLS) {
        FSI_CALL(fsi_shells_fill(dim, b->dp, &shapes[0], &x, &vol, &shell, &n));
    } else {
        FSI_CALL(fsi_lattice_fill(dim, b->dp, shapes, nshapes, NULL, &x, &n));
    }
    fsi_err e;
    if (n == 0) {
        fsi_free(x);
        FSI_CALL(fsi_params_require(p, node, "geometry", 0,
                                    "body '%s' has no particles at spacing %g", b->name, b->dp));
    }
    FSI_CALL_GOTO(fsi_particles_create(dim, n, &b->ps), e, out);
    FSI_CALL_GOTO(fsi_particles_add(b->ps, n, NULL), e, out);
    FSI_CALL_GOTO(fsi_particles_register(b->ps, "body", FSI_T_INT, 1, "1",
                                         FSI_F_OUTPUT | FSI_F_HALO, &b->f_body),
                  e, out);
    FSI_CALL_GOTO(
        fsi_particles_register(b->ps, "boundary", FSI_T_INT, 1, "1", FSI_F_OUTPUT, &b->f_boundary),
        e, out);
    memcpy(fsi_particles_real(b->ps, b->ps->f_x), x, sizeof(fsi_real) * (size_t)n * dim);
    fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
    fsi_real *m = fsi_particles_real(b->ps, b->ps->f_m);
    int32_t *bid = fsi_particles_int(b->ps, b->f_body);
    int32_t *flag = fsi_particles_int(b->ps, b->f_boundary);
    const fsi_real lvol = dim == 2 ? b->dp * b->dp : b->dp * b->dp * b->dp;
    for (fsi_idx i = 0; i < n; i++) {
        gid[i] = i;
        m[i] = b->rho0 * (vol ? vol[i] : lvol);
        bid[i] = b->id;
        if (shell) {
            flag[i] = shell[i] == 0; /* the generator flags the surface (shell 0) */
        }
    }
    e = FSI_OK;
out:
    fsi_free(x);
    fsi_free(vol);
    fsi_free(shell);
    return e;
}

/* Boundary flag: particles whose kernel support is incomplete, |sum_j V_j grad W_ij| large. */
static void flag_boundary(struct fsi_body *b)
{
    const struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    int32_t *flag = fsi_particles_int(ps, b->f_boundary);
    /* on a lattice, a particle with fewer than the full count of nearest neighbours at dp is on
     * the surface */
    const fsi_real dp = b->dp;
    struct fsi_cellgrid g = {0};
    struct fsi_nlist nl = {0};
    if (fsi_cellgrid_build(&g, dim, x, ps->n_owned, 1.01 * dp) == FSI_OK &&
        fsi_nlist_build(&nl, &g, x, ps->n_owned, x, 1.01 * dp, true) == FSI_OK) {
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            flag[i] = nl.offset[i + 1] - nl.offset[i] < 2 * dim;
        }
    }
    fsi_err_clear();
    fsi_nlist_finalize(&nl);
    fsi_cellgrid_finalize(&g);
}

/* A solid on several ranks: every rank builds the whole lattice, so every rank computes the same
 * recursive bisection; each keeps its part as owned particles (in global id order). With
 * @p fixed_ghosts (total-Lagrangian) it also keeps, as ghosts, every particle of another part
 * within the kernel support of one of its own in the reference configuration -- exactly the
 * bond partners of its particles, so ownership and ghosts never change -- and builds their
 * exchange plan; a classic UL solid chooses its ghosts at every search instead. */
fsi_err fsi_deck_decompose_solid(struct fsi_case *c, struct fsi_body *b, bool fixed_ghosts,
                                  fsi_real margin)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const struct fsi_kernel ker = fsi_kernel_make(b->kernel, dim, b->h);
    const fsi_real rc = fsi_kernel_support(&ker) + margin; /* the ghost band */
    int32_t *part = fsi_malloc("decomposition", (size_t)n, sizeof(int32_t));
    fsi_idx *keep = fsi_malloc("decomposition", (size_t)n, sizeof(fsi_idx));
    fsi_real *xo = fsi_malloc("decomposition", (size_t)n * dim, sizeof(fsi_real));
    int *owner = fsi_malloc("decomposition", (size_t)n, sizeof(int));
    struct fsi_cellgrid g = {0};
    struct fsi_nlist nl = {0};
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(part && keep && xo && owner, e, FSI_ERR_MEM, out, "cannot allocate");
    FSI_CALL_GOTO(fsi_rcb_partition(dim, n, x, NULL, c->nranks, part), e, out);
    fsi_idx no = 0;
    for (fsi_idx i = 0; i < n; i++) {
        if (part[i] == c->rank) {
            memcpy(xo + (size_t)no * dim, x + (size_t)i * dim, sizeof(fsi_real) * dim);
            keep[no++] = i;
        }
    }
    FSI_CHECK_GOTO(no > 0, e, FSI_ERR_CONFIG, out,
                   "%s: body '%s' has %d particles, too few for %d ranks", c->deck, b->name, (int)n,
                   c->nranks);
    FSI_CALL_GOTO(fsi_cellgrid_build(&g, dim, xo, no, rc), e, out);
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &g, x, n, xo, rc, false), e, out);
    fsi_idx ng = 0;
    for (fsi_idx i = 0; fixed_ghosts && i < n; i++) {
        if (part[i] != c->rank && nl.offset[i + 1] > nl.offset[i]) {
            owner[ng] = part[i];
            keep[no + ng++] = i;
        }
    }
    FSI_CALL_GOTO(fsi_particles_select(ps, keep, no, ng), e, out);
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    if (fixed_ghosts) {
        FSI_CALL_GOTO(fsi_halo_create(MPI_COMM_WORLD, no, gid, ng, gid + no, owner, &b->halo), e,
                      out);
    }
    b->gid_owner = part; /* gid = lattice index */
    part = NULL;
out:
    fsi_cellgrid_finalize(&g);
    fsi_nlist_finalize(&nl);
    fsi_free(part);
    fsi_free(keep);
    fsi_free(xo);
    fsi_free(owner);
    return e;
}

fsi_err fsi_deck_geometry(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                          struct fsi_body *b, const struct fsi_deck_shells *sh)
{
    const fsi_pnode *geo;
    FSI_CALL(fsi_params_seq(p, node, "geometry", &geo));
    const int ns = fsi_pnode_seq_len(geo);
    FSI_CALL(fsi_params_require(p, node, "geometry", ns > 0, "needs at least one shape"));
    struct fsi_shape *shapes = fsi_malloc("deck", (size_t)ns, sizeof(*shapes));
    FSI_CHECK(shapes, FSI_ERR_MEM, "cannot allocate shapes");
    fsi_err e = FSI_OK;
    b->packing = FSI_PACK_LATTICE;
    for (int k = 0; k < ns && e == FSI_OK; k++) {
        const fsi_pnode *g = fsi_pnode_seq_at(geo, k);
        e = fsi_deck_shape(p, g, c->dim, false, &shapes[k]);
        if (e != FSI_OK || shapes[k].packing != FSI_PACK_SHELLS) {
            continue;
        }
        /* shells fit one sphere (disc) alone; a TLSPH solid's volumes come from the masses,
         * while the stress points sit on the lattice */
        const fsi_pnode *sm = fsi_pnode_child(g, fsi_pnode_child(g, "disc") ? "disc" : "sphere");
        e = fsi_params_require(p, sm, "packing", ns == 1,
                               "shells pack a sphere or disc alone: the body's geometry must be "
                               "this one entry (it has %d)",
                               ns);
        if (e == FSI_OK) {
            e = fsi_params_require(p, sm, "packing", sh->allowed,
                                   "shells are for tlsph_solid bodies (body '%s')", b->name);
        }
        if (e == FSI_OK) {
            e = fsi_params_require(p, sm, "packing", !sh->stress_points,
                                   "shells cannot be combined with stress points (they need the "
                                   "lattice)");
        }
        if (e == FSI_OK) { /* new crack faces are found by a lattice test (contact.h) */
            e = fsi_params_require(p, sm, "packing", !sh->fracture,
                                   "shells cannot be combined with fracture (new crack faces are "
                                   "found by a lattice test)");
        }
        b->packing = FSI_PACK_SHELLS;
    }
    if (e == FSI_OK) {
        e = build_particles(c, p, node, b, shapes, ns);
    }
    fsi_free(shapes);
    FSI_CALL(e);
    if (b->packing == FSI_PACK_LATTICE) {
        flag_boundary(b);
    }
    return FSI_OK;
}

fsi_err fsi_deck_smoothing(fsi_params *p, const fsi_pnode *node, struct fsi_body *b)
{
    static const char *const kernel_names[] = {"cubic", "wendland_c2"};
    double hf;
    FSI_CALL(fsi_params_real_opt(p, node, "h_factor", 1.3, &hf));
    FSI_CALL(fsi_params_require(p, node, "h_factor", hf >= 0.6 && hf <= 3,
                                "must lie in [0.6, 3], got %g", hf));
    b->h = hf * b->dp;
    FSI_CALL(fsi_params_enum_opt(p, node, "kernel", kernel_names, 2, FSI_KERNEL_WENDLAND_C2,
                                 &b->kernel));
    return FSI_OK;
}
