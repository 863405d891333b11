/* SPDX-License-Identifier: MIT
 * app/deck.c - read and validate a deck into a fsi_case (schema by use, see io/params.h and
 * docs/deck.md). Every check that depends on the input reports file:line:col and key path;
 * nothing is written to disk here. */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <math.h>
#include <string.h>
#include <mpi.h>
#include <unistd.h>

#include "app/case.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/rcb.h"
#include "core/tensor.h"
#include "fluid_sph/wcsph_eos.h"

#define DECK_MAX_POLY (2 * FSI_POLY_MAX)
#define DECK_MIN_BYTES 100.0 /* the least memory a particle of any body takes [bytes] */
#ifndef FSI_DECK_MAX_POINTS
#define FSI_DECK_MAX_POINTS 2e9 /* lattice points one body may scan (the fuzz build lowers it) */
#endif
#define FSI_NAME_CHARS "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-."

static const char *const kernel_names[] = {"cubic", "wendland_c2"};
static const char *const integrator_names[] = {"leapfrog", "arkode_erk", "arkode_mri"};
static const char *const load_names[] = {"traction", "force", "body_force"};
/* in the order of enum fsi_probe_kind */
static const char *const probe_names[] = {"point",  "energy",   "reaction", "bonds",  "momentum",
                                          "stress", "pressure", "front",    "mass",   "contact",
                                          "coupling"};
static const char *const quantity_names[] = {"displacement", "velocity", "position"};
static const char *const body_kind_names[] = {"tlsph_solid", "fluid", "wall", "ul_solid"};
static const char *const stab_names[] = {"none", "conservative_smoothing", "artificial_stress",
                                         "corrected_gradient", "stress_points"};
static const char *const model_names[] = {"linear_elastic", "svk", "neo_hookean", "j2"};
static const char *const packing_names[] = {"lattice", "shells"}; /* enum fsi_packing */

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

static fsi_err read_shape(fsi_params *p, const fsi_pnode *node, int dim, bool region,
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
static fsi_err read_exprs(fsi_params *p, const fsi_pnode *map, const char *key, int dim,
                          fsi_expr **e)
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
static fsi_err initial_velocity(fsi_params *p, const fsi_pnode *init, struct fsi_particles *ps)
{
    if (!fsi_pnode_child(init, "velocity")) {
        return FSI_OK;
    }
    const int dim = ps->dim;
    fsi_expr *ve[FSI_MAXDIM] = {NULL, NULL, NULL};
    fsi_err e = read_exprs(p, init, "velocity", dim, ve);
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

static fsi_err region_ref(fsi_params *p, const fsi_pnode *map, const struct fsi_body *b,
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

static bool in_region(const struct fsi_body *b, int r, const fsi_real *X, int dim)
{
    return r < 0 || fsi_shape_contains(&b->regions[r].shape, dim, X, 1e-9 * b->dp);
}

static fsi_err read_material(fsi_params *p, const fsi_pnode *body, struct fsi_material *mat)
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
        p, node, "spacing", bound < FSI_DECK_MAX_POINTS && (mem <= 0 || bound * DECK_MIN_BYTES < mem),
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

/* A TLSPH body on several ranks (DESIGN.md section 8): every rank builds the whole lattice, so
 * every rank computes the same recursive bisection; each keeps its part as owned particles (in
 * global id order) and, as ghosts, every particle of another part within the kernel support of
 * one of its own in the reference configuration -- exactly the bond partners of its particles,
 * so ownership and ghosts never change (total-Lagrangian). Then the ghost exchange plan. */
static fsi_err decompose_body(struct fsi_case *c, struct fsi_body *b)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const struct fsi_kernel ker = fsi_kernel_make(b->kernel, dim, b->h);
    const fsi_real rc = fsi_kernel_support(&ker);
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
                   "%s: body '%s' has %d particles, too few for %d ranks", c->deck, b->name,
                   (int)n, c->nranks);
    FSI_CALL_GOTO(fsi_cellgrid_build(&g, dim, xo, no, rc), e, out);
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &g, x, n, xo, rc, false), e, out);
    fsi_idx ng = 0;
    /* a classic UL solid chooses its ghosts at every search (its neighbours change) */
    const bool fixed_ghosts = b->kind == FSI_BODY_TLSPH;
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

/* The body's geometry list, its particles (mass rho0 dp^dim on the lattice, rho0 times the
 * point's volume in shells) and the boundary flag. */
static fsi_err read_geometry(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                             struct fsi_body *b)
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
        e = read_shape(p, g, c->dim, false, &shapes[k]);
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
            e = fsi_params_require(p, sm, "packing", b->kind == FSI_BODY_TLSPH,
                                   "shells are for tlsph_solid bodies (body '%s')", b->name);
        }
        if (e == FSI_OK) {
            e = fsi_params_require(p, sm, "packing", !b->tp.stress_points,
                                   "shells cannot be combined with stress points (they need the "
                                   "lattice)");
        }
        if (e == FSI_OK) { /* new crack faces are found by a lattice test (contact.h) */
            e = fsi_params_require(p, sm, "packing", !(b->tp.crit_stretch > 0),
                                   "shells cannot be combined with fracture yet");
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
    if (c->nranks > 1 && fsi_body_is_solid(b)) {
        FSI_CALL(decompose_body(c, b));
    }
    return FSI_OK;
}

/* A weakly-compressible fluid (fluid_sph/wcsph.h). The model is created once every body is read
 * (it needs the wall set); here: parameters, particles, initial density and velocity. */
static fsi_err read_fluid(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                          struct fsi_body *b)
{
    const int dim = c->dim;
    struct fsi_wcsph_params *wp = &b->wp;
    fsi_wcsph_params_default(wp);
    wp->dp = b->dp;
    wp->h = b->h;
    wp->kernel = b->kernel;
    const fsi_pnode *m;
    FSI_CALL(fsi_params_map(p, node, "material", &m));
    FSI_CALL(fsi_params_real(p, m, "density", &wp->rho0));
    FSI_CALL(fsi_params_require(p, m, "density", wp->rho0 > 0, "must be > 0, got %g", wp->rho0));
    FSI_CALL(fsi_params_real(p, m, "sound_speed", &wp->c0));
    FSI_CALL(fsi_params_require(p, m, "sound_speed", wp->c0 > 0, "must be > 0, got %g", wp->c0));
    FSI_CALL(fsi_params_real_opt(p, m, "gamma", 7.0, &wp->gamma));
    FSI_CALL(fsi_params_require(p, m, "gamma", wp->gamma >= 1, "must be >= 1, got %g", wp->gamma));
    FSI_CALL(fsi_params_real_opt(p, m, "background_pressure", 0.0, &wp->p_b));
    FSI_CALL(fsi_params_require(p, m, "background_pressure", wp->p_b >= 0, "must be >= 0"));
    FSI_CALL(fsi_params_real_opt(p, m, "viscosity", 0.0, &wp->nu));
    FSI_CALL(fsi_params_require(p, m, "viscosity", wp->nu >= 0, "must be >= 0 [m^2/s]"));
    FSI_CALL(fsi_params_real_opt(p, node, "artificial_viscosity", 0.02, &wp->alpha));
    FSI_CALL(fsi_params_require(p, node, "artificial_viscosity", wp->alpha >= 0, "must be >= 0"));
    FSI_CALL(fsi_params_real_opt(p, node, "delta_sph", 0.1, &wp->delta));
    FSI_CALL(fsi_params_require(p, node, "delta_sph", wp->delta >= 0, "must be >= 0"));
    FSI_CALL(fsi_params_real_opt(p, node, "cfl", 0.25, &wp->cfl));
    FSI_CALL(fsi_params_require(p, node, "cfl", wp->cfl > 0 && wp->cfl <= 1, "must lie in (0, 1]"));
    for (int d = 0; d < dim; d++) {
        wp->gravity[d] = c->gravity[d];
    }
    b->rho0 = wp->rho0;
    FSI_CALL(read_geometry(c, p, node, b));
    struct fsi_particles *ps = b->ps;
    int f_rho;
    FSI_CALL(fsi_particles_register(ps, FSI_WCSPH_F_RHO, FSI_T_REAL, 1, "kg/m^3",
                                    FSI_F_OUTPUT | FSI_F_RESTART | FSI_F_HALO, &f_rho));
    FSI_CALL(fsi_particles_register(ps, "v_start", FSI_T_REAL, dim, "m/s", 0, &b->f_v0));
    FSI_CALL(fsi_particles_register(ps, "rho_start", FSI_T_REAL, 1, "kg/m^3", 0, &b->f_rho0));
    /* initial density: hydrostatic below the highest particle (+ dp/2) along gravity, or rho0 */
    const fsi_pnode *init;
    FSI_CALL(fsi_params_map_opt(p, node, "initial", &init));
    fsi_real g = 0;
    for (int d = 0; d < dim; d++) {
        g += c->gravity[d] * c->gravity[d];
    }
    g = sqrt(g);
    bool hydro;
    FSI_CALL(fsi_params_bool_opt(p, init, "hydrostatic", g > 0, &hydro));
    FSI_CALL(fsi_params_require(p, init, "hydrostatic", !hydro || g > 0,
                                "a hydrostatic start needs gravity"));
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    fsi_real *rho = fsi_particles_real(ps, f_rho), *mass = fsi_particles_real(ps, ps->f_m);
    const fsi_real vol = dim == 2 ? b->dp * b->dp : b->dp * b->dp * b->dp;
    fsi_real top = -INFINITY;
    for (fsi_idx i = 0; hydro && i < ps->n_owned; i++) {
        fsi_real up = 0;
        for (int d = 0; d < dim; d++) {
            up -= x[(size_t)i * dim + d] * c->gravity[d] / g;
        }
        top = fmax(top, up);
    }
    const struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(wp->rho0, wp->c0, wp->gamma, wp->p_b);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        rho[i] = wp->rho0;
        if (hydro) {
            fsi_real up = 0;
            for (int d = 0; d < dim; d++) {
                up -= x[(size_t)i * dim + d] * c->gravity[d] / g;
            }
            rho[i] = fsi_wcsph_eos_hydrostatic_density(&eos, g, top + 0.5 * b->dp - up);
        }
        mass[i] = rho[i] * vol;
    }
    FSI_CALL(initial_velocity(p, init, ps));
    return FSI_OK;
}

/* Fixed wall particles (dummy particles for the fluids, Adami et al. 2012). */
static fsi_err read_wall(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                         struct fsi_body *b)
{
    b->rho0 = 1; /* set to the fluid's density when the fluid model is built */
    FSI_CALL(read_geometry(c, p, node, b));
    return FSI_OK;
}

/* UL solids: stabilisation: {type: none | conservative_smoothing | artificial_stress |
 * corrected_gradient | stress_points, alpha, eta, n, corrected_gradient: bool} (seed sections
 * 3.1-3.5; the bool joins the corrected gradient to none, smoothing or artificial stress). */
static fsi_err read_stabilisation(fsi_params *p, const fsi_pnode *node, struct fsi_ulsph_params *up)
{
    const fsi_pnode *st;
    FSI_CALL(fsi_params_map_opt(p, node, "stabilisation", &st));
    FSI_CALL(fsi_params_enum_opt(p, st, "type", stab_names, 5, FSI_UL_NONE, &up->stab));
    FSI_CALL(fsi_params_bool_opt(p, st, "corrected_gradient", false, &up->corrected));
    FSI_CALL(fsi_params_require(p, st, "corrected_gradient",
                                !up->corrected || up->stab != FSI_UL_STRESS_POINTS,
                                "does not join type stress_points"));
    if (up->stab == FSI_UL_CONSERVATIVE_SMOOTHING) {
        FSI_CALL(fsi_params_real_opt(p, st, "alpha", 0.1, &up->cs_alpha));
        FSI_CALL(fsi_params_require(p, st, "alpha", up->cs_alpha > 0 && up->cs_alpha <= 1,
                                    "must lie in (0, 1], got %g", up->cs_alpha));
    }
    if (up->stab == FSI_UL_ARTIFICIAL_STRESS) {
        FSI_CALL(fsi_params_real_opt(p, st, "eta", 0.3, &up->as_eta));
        FSI_CALL(fsi_params_real_opt(p, st, "n", 4, &up->as_n));
        FSI_CALL(fsi_params_require(p, st, "eta", up->as_eta > 0 && up->as_eta <= 2,
                                    "must lie in (0, 2], got %g", up->as_eta));
        FSI_CALL(fsi_params_require(p, st, "n", up->as_n > 0 && up->as_n <= 16,
                                    "must lie in (0, 16], got %g", up->as_n));
    }
    return FSI_OK;
}

/* A solid model the deck's values could not build (FSI_ERR_ARG: e.g. stress points in a body
 * thinner than one lattice cell): a deck error at the body's geometry with the model's reason. */
static fsi_err model_created(fsi_params *p, const fsi_pnode *node, const struct fsi_body *b,
                             fsi_err e)
{
    if (e != FSI_ERR_ARG) {
        return e;
    }
    char why[256];
    snprintf(why, sizeof why, "%s", fsi_err_first());
    fsi_err_clear();
    return fsi_params_require(p, node, "geometry", 0, "body '%s': %s", b->name, why);
}

static fsi_err read_body(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, int id)
{
    struct fsi_body *b = &c->bodies[id];
    const int dim = c->dim;
    const char *s;
    b->id = id;
    FSI_CALL(fsi_params_string(p, node, "name", &s));
    FSI_CALL(fsi_params_require(p, node, "name", strlen(s) > 0 && strlen(s) < FSI_NAME,
                                "must have 1 to %d characters", FSI_NAME - 1));
    FSI_CALL(fsi_params_require(p, node, "name", strspn(s, FSI_NAME_CHARS) == strlen(s),
                                "'%s': a body name uses letters, digits, _ - . only", s));
    for (int k = 0; k < id; k++) {
        FSI_CALL(fsi_params_require(p, node, "name", strcmp(c->bodies[k].name, s) != 0,
                                    "body name '%s' is used twice", s));
    }
    snprintf(b->name, sizeof b->name, "%s", s);
    FSI_CALL(fsi_params_enum_opt(p, node, "kind", body_kind_names, 4, FSI_BODY_TLSPH, &b->kind));
    b->wall = -1;
    b->contact_id = -1;
    b->coupling_id = -1;
    FSI_CALL(fsi_params_real(p, node, "spacing", &b->dp));
    FSI_CALL(fsi_params_require(p, node, "spacing", b->dp > 0, "must be > 0, got %g", b->dp));
    if (b->kind == FSI_BODY_WALL) {
        return read_wall(c, p, node, b);
    }
    double hf;
    FSI_CALL(fsi_params_real_opt(p, node, "h_factor", 1.3, &hf));
    FSI_CALL(fsi_params_require(p, node, "h_factor", hf >= 0.6 && hf <= 3,
                                "must lie in [0.6, 3], got %g", hf));
    b->h = hf * b->dp;
    FSI_CALL(fsi_params_enum_opt(p, node, "kernel", kernel_names, 2, FSI_KERNEL_WENDLAND_C2,
                                 &b->kernel));
    if (b->kind == FSI_BODY_FLUID) {
        return read_fluid(c, p, node, b);
    }
    struct fsi_tlsph_params *tp = &b->tp;
    tp->dp = b->dp;
    tp->h = b->h;
    tp->kernel = b->kernel;
    FSI_CALL(read_material(p, node, &tp->mat));
    b->rho0 = tp->mat.prm.rho0;
    const bool ul = b->kind == FSI_BODY_UL;
    FSI_CALL(fsi_params_require(p, fsi_pnode_child(node, "material"), "model",
                                !ul || tp->mat.prm.model == FSI_MAT_LINEAR_ELASTIC,
                                "a ul_solid is hypoelastic (Jaumann rate, E and nu): use model "
                                "linear_elastic"));
    if (!ul) {
        FSI_CALL(fsi_params_real_opt(p, node, "hourglass", 0.05, &tp->hourglass));
        FSI_CALL(fsi_params_require(p, node, "hourglass", tp->hourglass >= 0, "must be >= 0"));
    }
    const fsi_pnode *visc;
    FSI_CALL(fsi_params_map_opt(p, node, "viscosity", &visc));
    FSI_CALL(fsi_params_real_opt(p, visc, "alpha", 0.0, &tp->av_alpha));
    FSI_CALL(fsi_params_real_opt(p, visc, "beta", 0.0, &tp->av_beta));
    FSI_CALL(fsi_params_require(p, visc, "alpha", tp->av_alpha >= 0, "must be >= 0"));
    FSI_CALL(fsi_params_require(p, visc, "beta", tp->av_beta >= 0, "must be >= 0"));
    const fsi_pnode *frac;
    FSI_CALL(fsi_params_map_opt(p, node, "fracture", &frac));
    FSI_CALL(fsi_params_real_opt(p, frac, "critical_stretch", 0.0, &tp->crit_stretch));
    FSI_CALL(fsi_params_require(p, frac, "critical_stretch", tp->crit_stretch >= 0,
                                "must be >= 0 (0 = no fracture)"));
    if (!ul) {
        FSI_CALL(fsi_params_bool_opt(p, node, "stress_points", false, &tp->stress_points));
        FSI_CALL(fsi_params_require(p, node, "stress_points",
                                    !(tp->stress_points && tp->crit_stretch > 0),
                                    "stress points cannot be combined with fracture yet"));
        static const char *const grad_names[] = {"linear", "quadratic"};
        int grad = 0;
        FSI_CALL(fsi_params_enum_opt(p, node, "gradient", grad_names, 2, 0, &grad));
        tp->quadratic = grad == 1;
        FSI_CALL(fsi_params_require(p, node, "gradient", !(tp->quadratic && tp->stress_points),
                                    "quadratic gradients cannot be combined with stress points"));
        /* refused before the body is decomposed and its model built */
        FSI_CALL(fsi_params_require(p, node, "stress_points", c->nranks == 1 || !tp->stress_points,
                                    "stress points run on one rank only so far"));
        FSI_CALL(fsi_params_require(p, node, "gradient", c->nranks == 1 || !tp->quadratic,
                                    "quadratic gradients run on one rank only so far"));
    } else {
        FSI_CALL(read_stabilisation(p, node, &b->up));
    }

    FSI_CALL(read_geometry(c, p, node, b));

    /* regions */
    const fsi_pnode *regs;
    FSI_CALL(fsi_params_map_opt(p, node, "regions", &regs));
    b->n_regions = fsi_pnode_map_len(regs);
    b->regions = fsi_malloc("deck", (size_t)b->n_regions + 1, sizeof(*b->regions));
    FSI_CHECK(b->regions, FSI_ERR_MEM, "cannot allocate regions");
    for (int r = 0; r < b->n_regions; r++) {
        const char *rname = fsi_pnode_map_key(regs, r);
        const fsi_pnode *rn;
        FSI_CALL(fsi_params_map(p, regs, rname, &rn));
        snprintf(b->regions[r].name, FSI_NAME, "%s", rname);
        FSI_CALL(read_shape(p, rn, dim, true, &b->regions[r].shape));
        fsi_idx cnt = 0;
        const fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            cnt += in_region(b, r, x + (size_t)i * dim, dim);
        }
        if (c->nranks > 1) {
            fsi_idx local = cnt;
            MPI_Allreduce(&local, &cnt, 1, MPI_INT32_T, MPI_SUM, MPI_COMM_WORLD);
        }
        FSI_CALL(
            fsi_params_require(p, regs, rname, cnt > 0, "region '%s' selects no particle", rname));
    }

    /* constraints */
    const fsi_pnode *cons;
    FSI_CALL(fsi_params_seq_opt(p, node, "constraints", &cons));
    b->n_constraints = fsi_pnode_seq_len(cons);
    b->constraints = fsi_malloc("deck", (size_t)b->n_constraints + 1, sizeof(*b->constraints));
    b->cons = fsi_malloc("constraints", (size_t)b->ps->n_owned * dim, sizeof(int32_t));
    b->reaction = fsi_malloc("constraints", (size_t)b->ps->n_owned * dim, sizeof(fsi_real));
    FSI_CHECK(b->constraints && b->cons && b->reaction, FSI_ERR_MEM, "cannot allocate");
    for (int k = 0; k < b->n_constraints; k++) {
        const fsi_pnode *cn = fsi_pnode_seq_at(cons, k);
        struct fsi_constraint *ct = &b->constraints[k];
        FSI_CALL(region_ref(p, cn, b, false, &ct->region));
        const fsi_pnode *fx = fsi_pnode_child(cn, "fixed");
        const fsi_pnode *vl = fsi_pnode_child(cn, "velocity");
        FSI_CALL(fsi_params_require(p, cn, NULL, (fx != NULL) != (vl != NULL),
                                    "a constraint needs exactly one of 'fixed' or 'velocity'"));
        if (fx) {
            if (fsi_pnode_is_scalar(fx)) {
                bool all;
                FSI_CALL(fsi_params_bool(p, cn, "fixed", &all));
                for (int d = 0; d < dim; d++) {
                    ct->fixed[d] = all;
                }
            } else {
                double f3[FSI_MAXDIM];
                FSI_CALL(fsi_params_vec(p, cn, "fixed", dim, f3));
                for (int d = 0; d < dim; d++) {
                    FSI_CALL(fsi_params_require(p, cn, "fixed", f3[d] == 0 || f3[d] == 1,
                                                "components are 0 (free) or 1 (fixed)"));
                    ct->fixed[d] = f3[d] != 0;
                }
            }
        } else {
            FSI_CALL(read_exprs(p, cn, "velocity", dim, ct->vel));
        }
        const fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            if (!in_region(b, ct->region, x + (size_t)i * dim, dim)) {
                continue;
            }
            for (int d = 0; d < dim; d++) {
                if (ct->fixed[d] || ct->vel[d]) {
                    b->cons[(size_t)i * dim + d] = k + 1;
                }
            }
        }
    }

    /* loads */
    const fsi_pnode *loads;
    FSI_CALL(fsi_params_seq_opt(p, node, "loads", &loads));
    b->n_loads = fsi_pnode_seq_len(loads);
    b->loads = fsi_malloc("deck", (size_t)b->n_loads + 1, sizeof(*b->loads));
    FSI_CHECK(b->loads, FSI_ERR_MEM, "cannot allocate loads");
    for (int k = 0; k < b->n_loads; k++) {
        const fsi_pnode *ln = fsi_pnode_seq_at(loads, k);
        struct fsi_load *ld = &b->loads[k];
        FSI_CALL(fsi_params_enum(p, ln, "type", load_names, 3, &ld->kind));
        FSI_CALL(region_ref(p, ln, b, ld->kind == FSI_LOAD_BODY, &ld->region));
        FSI_CALL(fsi_params_vec(p, ln, "value", dim, ld->value));
        const char *ramp;
        FSI_CALL(fsi_params_string_opt(p, ln, "ramp", "1", &ramp));
        fsi_err err = fsi_expr_create(ramp, &ld->ramp);
        if (err != FSI_OK) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s", fsi_err_first());
            fsi_err_clear();
            FSI_CALL(fsi_params_require(p, ln, "ramp", 0, "%s", msg));
        }
        FSI_CALL(fsi_params_require(p, ln, "ramp", fsi_expr_is_uniform(ld->ramp),
                                    "a ramp depends on t only"));
        const fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            ld->count += in_region(b, ld->region, x + (size_t)i * dim, dim);
        }
        if (c->nranks > 1) { /* a total force is shared by the region's particles on all ranks */
            fsi_idx local = ld->count;
            MPI_Allreduce(&local, &ld->count, 1, MPI_INT32_T, MPI_SUM, MPI_COMM_WORLD);
        }
    }

    /* initial state */
    const fsi_pnode *init;
    FSI_CALL(fsi_params_map_opt(p, node, "initial", &init));
    double S6[6] = {0, 0, 0, 0, 0, 0};
    FSI_CALL(fsi_params_vec_opt(p, init, "stress", 6, S6, S6));
    const int voigt[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    for (int k = 0; k < 6; k++) {
        tp->S0[voigt[k][0] * 3 + voigt[k][1]] = S6[k];
        tp->S0[voigt[k][1] * 3 + voigt[k][0]] = S6[k];
    }
    if (ul) {
        struct fsi_ulsph_params *up = &b->up;
        up->kernel = tp->kernel;
        up->dp = tp->dp;
        up->h = tp->h;
        up->mat = tp->mat;
        up->av_alpha = tp->av_alpha;
        up->av_beta = tp->av_beta;
        up->crit_stretch = tp->crit_stretch;
        up->skin = FSI_ULSPH_SKIN;
        memcpy(up->S0, tp->S0, sizeof up->S0);
        FSI_CALL(fsi_params_require(p, fsi_pnode_child(node, "stabilisation"), "type",
                                    c->nranks == 1 || up->stab != FSI_UL_STRESS_POINTS,
                                    "a ul_solid's stress points run on one rank only so far "
                                    "(this run has %d ranks)",
                                    c->nranks));
        FSI_CALL(model_created(p, node, b, fsi_ulsph_create(up, b->ps, &b->ul)));
        if (c->nranks > 1) { /* its own particles (split at its geometry), ghosts per search */
            FSI_CALL(fsi_ulsph_decompose(b->ul, MPI_COMM_WORLD));
        }
    } else {
        FSI_CALL(model_created(p, node, b, fsi_tlsph_create(tp, b->ps, &b->tl)));
        if (b->halo) {
            fsi_tlsph_set_halo(b->tl, b->halo);
        }
    }
    FSI_CALL(initial_velocity(p, init, b->ps));
    /* a displacement of the particles of one region (perturbation studies, seed fig. 5/11) */
    const fsi_pnode *pert = fsi_pnode_child(init, "perturb");
    if (pert) {
        int r;
        double du[FSI_MAXDIM];
        FSI_CALL(region_ref(p, pert, b, false, &r));
        FSI_CALL(fsi_params_vec(p, pert, "displacement", dim, du));
        fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        const fsi_real *X = fsi_particles_real(b->ps, fsi_particles_find(b->ps, FSI_TLSPH_F_REF));
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            if (in_region(b, r, X + (size_t)i * dim, dim)) {
                for (int d = 0; d < dim; d++) {
                    x[(size_t)i * dim + d] += du[d];
                }
            }
        }
    }
    return FSI_OK;
}

/* The particle nearest @p pt in the reference configuration: the lowest global id among the
 * nearest over all ranks (so the choice does not depend on the rank count); *out is its local
 * index on the rank that owns it and -1 on the others. */
static fsi_err nearest_particle(const struct fsi_case *c, const struct fsi_body *b,
                                const fsi_real *pt, fsi_idx *out)
{
    const int dim = b->ps->dim;
    const fsi_real *X = fsi_particles_real(b->ps, fsi_particles_find(b->ps, FSI_TLSPH_F_REF));
    const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
    fsi_real best = INFINITY;
    *out = -1;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            fsi_real dx = X[(size_t)i * dim + d] - pt[d];
            r2 += dx * dx;
        }
        if (r2 < best || (r2 == best && gid[i] < gid[*out])) {
            best = r2;
            *out = i;
        }
    }
    if (c->nranks > 1) {
        fsi_real all;
        MPI_Allreduce(&best, &all, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
        int64_t mine = best == all && *out >= 0 ? gid[*out] : INT64_MAX, pick;
        MPI_Allreduce(&mine, &pick, 1, MPI_INT64_T, MPI_MIN, MPI_COMM_WORLD);
        if (mine != pick) {
            *out = -1;
        }
    }
    return FSI_OK;
}

static bool bonded_cb(const void *ctx, fsi_idx i, fsi_idx j)
{
    return fsi_tlsph_bonded((const fsi_tlsph *)ctx, i, j);
}

static bool bonded_gid_cb(const void *ctx, fsi_idx i, fsi_gid gid)
{
    return fsi_tlsph_bonded_gid((const fsi_tlsph *)ctx, i, gid);
}

static fsi_idx intact_cb(const void *ctx, fsi_idx i, fsi_real r)
{
    return fsi_tlsph_intact_within((const fsi_tlsph *)ctx, i, r);
}

/* bodies: a sequence of body names in block @p node (default: every tlsph_solid), flagged in
 * use[0 .. n_bodies); only TLSPH bodies may be named. @p what names the layer in messages. */
static fsi_err read_tlsph_set(const struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                              const char *what, int *use)
{
    FSI_CALL(fsi_params_require(p, node, "bodies", c->n_bodies <= 256, "at most 256 bodies"));
    const fsi_pnode *bl = fsi_pnode_child(node, "bodies");
    if (!bl) {
        for (int b = 0; b < c->n_bodies; b++) {
            use[b] = c->bodies[b].kind == FSI_BODY_TLSPH;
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
        FSI_CALL(fsi_params_require(p, node, "bodies", c->bodies[found].kind == FSI_BODY_TLSPH,
                                    "'%s' is not a tlsph_solid: only TLSPH bodies take part in "
                                    "%s for now",
                                    name, what));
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
static fsi_err read_contact(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *cn = fsi_pnode_child(fsi_params_root(p), "contact");
    if (!cn) {
        return FSI_OK;
    }
    static const char *const methods[] = {"lagrange", "penalty"};
    struct fsi_contact_params cp = {0};
    FSI_CALL(fsi_params_map(p, fsi_params_root(p), "contact", &cn));
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "contact",
                                c->solver.integrator == FSI_INT_LEAPFROG,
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
    FSI_CALL(read_tlsph_set(c, p, cn, "contact", use));
    fsi_real c0 = 0, estiff = 0, dpmin = INFINITY;
    for (int b = 0; b < c->n_bodies; b++) {
        if (use[b]) {
            any = 1;
            c0 = fmax(c0, c->bodies[b].tp.mat.c0);
            estiff = fmax(estiff, c->bodies[b].tp.mat.prm.young);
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
        if (self) {
            FSI_CALL(fsi_contact_set_bonds(c->contact, bd->contact_id, bd->tl, bonded_cb, intact_cb));
            FSI_CALL(fsi_contact_set_bonded_gid(c->contact, bd->contact_id, bonded_gid_cb));
        }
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

static fsi_err read_probes(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *seq;
    FSI_CALL(fsi_params_seq_opt(p, fsi_params_root(p), "probes", &seq));
    c->n_probes = fsi_pnode_seq_len(seq);
    c->probes = fsi_malloc("deck", (size_t)c->n_probes + 1, sizeof(*c->probes));
    FSI_CHECK(c->probes, FSI_ERR_MEM, "cannot allocate probes");
    for (int k = 0; k < c->n_probes; k++) {
        const fsi_pnode *pn = fsi_pnode_seq_at(seq, k);
        struct fsi_probe *pr = &c->probes[k];
        const char *s;
        FSI_CALL(fsi_params_string(p, pn, "name", &s));
        bool ok = strlen(s) > 0 && strlen(s) < FSI_NAME && strspn(s, FSI_NAME_CHARS) == strlen(s) &&
                  s[0] != '.';
        FSI_CALL(fsi_params_require(p, pn, "name", ok,
                                    "a probe name is a file name: letters, digits, _ - ."));
        for (int q = 0; q < k; q++) {
            FSI_CALL(fsi_params_require(p, pn, "name", strcmp(c->probes[q].name, s) != 0,
                                        "probe name '%s' is used twice", s));
        }
        snprintf(pr->name, sizeof pr->name, "%s", s);
        FSI_CALL(fsi_params_enum(p, pn, "type", probe_names, 11, &pr->kind));
        if (pr->kind == FSI_PROBE_CONTACT) {
            FSI_CALL(fsi_params_require(p, pn, "type", c->contact != NULL,
                                        "a contact probe needs a contact block"));
            pr->body = -1;
            continue;
        }
        if (pr->kind == FSI_PROBE_COUPLING) {
            FSI_CALL(fsi_params_require(p, pn, "type", c->coupling != NULL,
                                        "a coupling probe needs a coupling block"));
            pr->body = -1;
            continue;
        }
        FSI_CALL(fsi_params_string(p, pn, "body", &s));
        pr->body = -1;
        for (int b = 0; b < c->n_bodies; b++) {
            if (strcmp(c->bodies[b].name, s) == 0) {
                pr->body = b;
            }
        }
        FSI_CALL(fsi_params_require(p, pn, "body", pr->body >= 0, "no body named '%s'", s));
        const struct fsi_body *b = &c->bodies[pr->body];
        const bool solid_only = pr->kind == FSI_PROBE_POINT || pr->kind == FSI_PROBE_STRESS ||
                                pr->kind == FSI_PROBE_REACTION || pr->kind == FSI_PROBE_BONDS;
        const bool fluid_only = pr->kind == FSI_PROBE_PRESSURE || pr->kind == FSI_PROBE_FRONT ||
                                pr->kind == FSI_PROBE_MASS;
        FSI_CALL(fsi_params_require(p, pn, "body", b->kind != FSI_BODY_WALL,
                                    "'%s' is a wall: walls have no probes", b->name));
        FSI_CALL(fsi_params_require(p, pn, "type", !solid_only || fsi_body_is_solid(b),
                                    "a %s probe needs a solid body; '%s' is not one",
                                    probe_names[pr->kind], b->name));
        FSI_CALL(fsi_params_require(p, pn, "type", !fluid_only || b->kind == FSI_BODY_FLUID,
                                    "a %s probe needs a fluid body; '%s' is not one",
                                    probe_names[pr->kind], b->name));
        if (pr->kind == FSI_PROBE_PRESSURE) {
            FSI_CALL(fsi_params_vec(p, pn, "point", c->dim, pr->point));
        }
        if (pr->kind == FSI_PROBE_FRONT) {
            const double ex[3] = {1, 0, 0};
            FSI_CALL(fsi_params_vec_opt(p, pn, "direction", c->dim, ex, pr->point));
        }
        pr->region = -1;
        if (pr->kind == FSI_PROBE_POINT || pr->kind == FSI_PROBE_STRESS) {
            FSI_CALL(fsi_params_vec(p, pn, "point", c->dim, pr->point));
            FSI_CALL(nearest_particle(c, b, pr->point, &pr->particle));
        }
        if (pr->kind == FSI_PROBE_POINT) {
            FSI_CALL(fsi_params_enum_opt(p, pn, "quantity", quantity_names, 3, 0, &pr->quantity));
        }
        if (pr->kind == FSI_PROBE_REACTION) {
            FSI_CALL(region_ref(p, pn, b, false, &pr->region));
        }
        if (pr->kind == FSI_PROBE_BONDS) {
            if (b->tl) {
                fsi_tlsph_set_track_stretch(b->tl, true);
            } else {
                fsi_ulsph_set_track_stretch(b->ul, true);
            }
        }
    }
    return FSI_OK;
}

/* coupling: {method, substeps, max_substeps, impedance, wall_acceleration, bodies} (docs/deck.md): the solids' particles join
 * the wall set *ws of fluid body @p fluid (a set of the coupling's own when there is no wall). */
static fsi_err read_coupling(struct fsi_case *c, fsi_params *p, int fluid,
                             struct fsi_particles **ws)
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
                                c->solver.integrator != FSI_INT_ARKODE_ERK,
                                "fluid-structure coupling runs with leapfrog or arkode_mri"));
    if (c->solver.integrator == FSI_INT_ARKODE_MRI) {
        c->bodies[fluid].wp.resort_every = 0; /* the MRIStep state keeps the particle order */
    }
    FSI_CALL(fsi_params_enum_opt(p, cn, "method", methods, 2, FSI_COUPLING_WALL, &cp.method));
    FSI_CALL(fsi_params_require(p, cn, "method",
                                cp.method != FSI_COUPLING_PINBALL ||
                                    c->solver.integrator == FSI_INT_LEAPFROG,
                                "the pinball coupling runs with the leapfrog integrator"));
    FSI_CALL(fsi_params_int_opt(p, cn, "substeps", 0, &cp.substeps));
    FSI_CALL(fsi_params_require(p, cn, "substeps", cp.substeps >= 0 && cp.substeps <= 100000,
                                "must lie in [0, 100000] (0 = automatic, 1 = single rate)"));
    FSI_CALL(fsi_params_int_opt(p, cn, "max_substeps", 1000, &cp.max_substeps));
    FSI_CALL(fsi_params_require(p, cn, "max_substeps",
                                cp.max_substeps >= 1 && cp.max_substeps <= 100000,
                                "must lie in [1, 100000]"));
    FSI_CALL(fsi_params_real_opt(p, cn, "impedance", 1.0, &cp.impedance));
    FSI_CALL(fsi_params_require(p, cn, "impedance", cp.impedance >= 0 && cp.impedance <= 10,
                                "must lie in [0, 10] (1 = the fluid's rho0 c0, 0 = off)"));
    FSI_CALL(fsi_params_bool_opt(p, cn, "wall_acceleration", false, &cp.wall_acceleration));
    int use[256] = {0}, any = 0;
    FSI_CALL(read_tlsph_set(c, p, cn, "coupling", use));
    for (int b = 0; b < c->n_bodies; b++) {
        any |= use[b];
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "coupling", any,
                                "no tlsph_solid body to couple with the fluid"));
    if (!*ws) {
        FSI_CALL(fsi_particles_create(c->dim, 0, &c->coupling_walls));
        *ws = c->coupling_walls;
    }
    const struct fsi_body *fb = &c->bodies[fluid];
    memcpy(cp.gravity, fb->wp.gravity, sizeof cp.gravity);
    FSI_CALL(fsi_coupling_create(&cp, *ws, fb->rho0, fb->wp.c0, &c->coupling));
    FSI_CALL(fsi_coupling_add_fluid(c->coupling, fb->ps, fb->dp));
    c->fluid_body = fluid;
    for (int b = 0; b < c->n_bodies; b++) {
        if (use[b]) {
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

/* The fluid models, once every body exists: each fluid takes the wall body as its wall set. One
 * fluid and one wall body per case for now (a wall set carries one fluid's extrapolated
 * pressure). */
static fsi_err build_fluids(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *bodies = fsi_pnode_child(fsi_params_root(p), "bodies");
    int nf = 0, nw = 0, wall = -1;
    for (int k = 0; k < c->n_bodies; k++) {
        nf += c->bodies[k].kind == FSI_BODY_FLUID;
        if (c->bodies[k].kind == FSI_BODY_WALL) {
            nw++;
            wall = k;
        }
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "bodies", nf <= 1 && nw <= 1,
                                "one fluid and one wall body per deck for now (got %d and %d)", nf,
                                nw));
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "bodies", nw == 0 || nf == 1,
                                "a wall body needs a fluid body"));
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (b->kind != FSI_BODY_FLUID) {
            continue;
        }
        struct fsi_particles *ws = NULL;
        if (wall >= 0) {
            struct fsi_body *w = &c->bodies[wall];
            FSI_CALL(fsi_params_require(p, fsi_pnode_seq_at(bodies, wall), "spacing",
                                        fabs(w->dp - b->dp) <= 1e-9 * b->dp,
                                        "a wall's spacing must equal its fluid's (%g)", b->dp));
            w->rho0 = b->rho0;
            fsi_real *m = fsi_particles_real(w->ps, w->ps->f_m);
            const fsi_real vol = c->dim == 2 ? w->dp * w->dp : w->dp * w->dp * w->dp;
            for (fsi_idx i = 0; i < w->ps->n_owned; i++) {
                m[i] = w->rho0 * vol;
            }
            ws = w->ps;
            b->wall = wall;
        }
        FSI_CALL(read_coupling(c, p, k, &ws));
        FSI_CALL(fsi_wcsph_create(&b->wp, b->ps, ws, &b->wc));
    }
    FSI_CALL(fsi_params_require(p, fsi_params_root(p), "coupling",
                                !fsi_pnode_child(fsi_params_root(p), "coupling") || nf == 1,
                                "fluid-structure coupling needs a fluid body"));
    FSI_CALL(fsi_params_require(p, fsi_pnode_child(fsi_params_root(p), "solver"), "integrator",
                                c->solver.integrator != FSI_INT_ARKODE_MRI || c->coupling,
                                "arkode_mri (fluid slow, solids fast) needs a coupling block"));
    return FSI_OK;
}

/* No two bodies may share space: a particle of body b closer than half the finer spacing to one
 * of an earlier body a is a deck error at b's geometry (before the coupling adds its mirrors). */
static fsi_err check_overlaps(const struct fsi_case *c, fsi_params *p, const fsi_pnode *bodies)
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

fsi_err fsi_case_create(const char *deck, int nsets, char *const *sets, struct fsi_case **out)
{
    FSI_CHECK(deck && out, FSI_ERR_ARG, "NULL argument");
    struct fsi_case *c = fsi_malloc("case", 1, sizeof(*c));
    FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate the case");
    c->fluid_body = -1;
    c->nranks = 1;
    int mpi_on = 0;
    MPI_Initialized(&mpi_on);
    if (mpi_on) {
        MPI_Comm_rank(MPI_COMM_WORLD, &c->rank);
        MPI_Comm_size(MPI_COMM_WORLD, &c->nranks);
    }
    snprintf(c->deck, sizeof c->deck, "%s", deck);
    fsi_err e;
    FSI_CALL_GOTO(fsi_params_load(deck, &c->params), e, fail);
    fsi_params *p = c->params;
    for (int k = 0; k < nsets; k++) {
        FSI_CALL_GOTO(fsi_params_set(p, sets[k]), e, fail);
    }
    const fsi_pnode *root = fsi_params_root(p);
    const char *title;
    FSI_CALL_GOTO(fsi_params_string_opt(p, root, "title", "", &title), e, fail);
    snprintf(c->title, sizeof c->title, "%s", title);
    FSI_CALL_GOTO(fsi_params_int(p, root, "dimension", &c->dim), e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, root, "dimension", c->dim == 2 || c->dim == 3,
                                     "must be 2 (plane strain) or 3, got %d", c->dim),
                  e, fail);
    const double g0[3] = {0, 0, 0};
    FSI_CALL_GOTO(fsi_params_vec_opt(p, root, "gravity", c->dim, g0, c->gravity), e, fail);

    const fsi_pnode *sol;
    FSI_CALL_GOTO(fsi_params_map(p, root, "solver", &sol), e, fail);
    FSI_CALL_GOTO(fsi_params_real(p, sol, "end_time", &c->solver.end_time), e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, sol, "end_time", c->solver.end_time > 0,
                                     "must be > 0, got %g", c->solver.end_time),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_enum_opt(p, sol, "integrator", integrator_names, 3, FSI_INT_LEAPFROG,
                                      &c->solver.integrator),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_real_opt(p, sol, "cfl", 0.3, &c->solver.cfl), e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, sol, "cfl", c->solver.cfl > 0 && c->solver.cfl <= 1,
                                     "must lie in (0, 1], got %g", c->solver.cfl),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_real_opt(p, sol, "dt", 0.0, &c->solver.dt), e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, sol, "dt", c->solver.dt >= 0,
                                     "must be >= 0 (0 = automatic), got %g", c->solver.dt),
                  e, fail);
    int max_steps;
    FSI_CALL_GOTO(fsi_params_int_opt(p, sol, "max_steps", 100000000, &max_steps), e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, sol, "max_steps", max_steps > 0, "must be > 0"), e, fail);
    c->solver.max_steps = max_steps;
    FSI_CALL_GOTO(fsi_params_int_opt(p, sol, "rebalance_every", 10, &c->solver.rebalance_every), e,
                  fail);
    FSI_CALL_GOTO(fsi_params_require(p, sol, "rebalance_every",
                                     c->solver.rebalance_every >= 0 &&
                                         c->solver.rebalance_every <= 1000000,
                                     "must lie in [0, 1e6] neighbour-list builds (0 = never)"),
                  e, fail);
    if (c->solver.integrator == FSI_INT_ARKODE_ERK) {
        FSI_CALL_GOTO(fsi_params_real_opt(p, sol, "rtol", 1e-6, &c->solver.rtol), e, fail);
        FSI_CALL_GOTO(fsi_params_real_opt(p, sol, "atol", 0.0, &c->solver.atol), e, fail);
        FSI_CALL_GOTO(fsi_params_int_opt(p, sol, "order", 3, &c->solver.order), e, fail);
        FSI_CALL_GOTO(fsi_params_require(p, sol, "rtol", c->solver.rtol > 0, "must be > 0"), e,
                      fail);
        FSI_CALL_GOTO(fsi_params_require(p, sol, "atol", c->solver.atol >= 0,
                                         "must be >= 0 (0 = scaled per component)"),
                      e, fail);
        FSI_CALL_GOTO(fsi_params_require(p, sol, "order",
                                         c->solver.order >= 2 && c->solver.order <= 5,
                                         "must lie in [2, 5]"),
                      e, fail);
    }

    const fsi_pnode *outn;
    FSI_CALL_GOTO(fsi_params_map_opt(p, root, "output", &outn), e, fail);
    FSI_CALL_GOTO(fsi_params_real_opt(p, outn, "snapshot_interval", c->solver.end_time / 20,
                                      &c->output.snapshot_interval),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_real_opt(p, outn, "probe_interval", c->solver.end_time / 1000,
                                      &c->output.probe_interval),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, outn, "snapshot_interval", c->output.snapshot_interval >= 0,
                                     "must be >= 0 (0 = no snapshots)"),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, outn, "probe_interval", c->output.probe_interval >= 0,
                                     "must be >= 0 (0 = every step)"),
                  e, fail);
    const char *base;
    FSI_CALL_GOTO(fsi_params_string_opt(p, outn, "base", "snapshot", &base), e, fail);
    snprintf(c->output.base, sizeof c->output.base, "%s", base);
    c->output.snapshots = c->output.snapshot_interval > 0;
    FSI_CALL_GOTO(fsi_params_int_opt(p, outn, "checkpoint_steps", 0, &c->output.checkpoint_steps),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, outn, "checkpoint_steps", c->output.checkpoint_steps >= 0,
                                     "must be >= 0 (0 = no periodic checkpoints)"),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_real_opt(p, outn, "checkpoint_wall", 0, &c->output.checkpoint_wall),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, outn, "checkpoint_wall", c->output.checkpoint_wall >= 0,
                                     "must be >= 0 seconds (0 = none by wall time)"),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_int_opt(p, outn, "checkpoint_keep", 2, &c->output.checkpoint_keep),
                  e, fail);
    FSI_CALL_GOTO(fsi_params_require(p, outn, "checkpoint_keep", c->output.checkpoint_keep >= 1,
                                     "must be >= 1"),
                  e, fail);
    if (c->solver.integrator != FSI_INT_LEAPFROG) {
        FSI_CALL_GOTO(fsi_params_require(p, outn, "checkpoint_steps",
                                         c->output.checkpoint_steps == 0,
                                         "checkpoints need solver.integrator: leapfrog (the "
                                         "ARKODE integrators keep step history a restart cannot "
                                         "restore)"),
                      e, fail);
        FSI_CALL_GOTO(fsi_params_require(p, outn, "checkpoint_wall",
                                         c->output.checkpoint_wall == 0,
                                         "checkpoints need solver.integrator: leapfrog"),
                      e, fail);
    }

    const fsi_pnode *bodies;
    FSI_CALL_GOTO(fsi_params_seq(p, root, "bodies", &bodies), e, fail);
    c->n_bodies = fsi_pnode_seq_len(bodies);
    FSI_CALL_GOTO(fsi_params_require(p, root, "bodies", c->n_bodies > 0, "needs at least one body"),
                  e, fail);
    c->bodies = fsi_malloc("case", (size_t)c->n_bodies, sizeof(*c->bodies));
    FSI_CHECK_GOTO(c->bodies, e, FSI_ERR_MEM, fail, "cannot allocate bodies");
    for (int b = 0; b < c->n_bodies; b++) {
        FSI_CALL_GOTO(read_body(c, p, fsi_pnode_seq_at(bodies, b), b), e, fail);
        FSI_CALL_GOTO(fsi_params_require(p, sol, "integrator",
                                         c->solver.integrator != FSI_INT_ARKODE_ERK ||
                                             c->bodies[b].kind == FSI_BODY_TLSPH,
                                         "arkode_erk integrates TLSPH bodies only; '%s' is not one",
                                         c->bodies[b].name),
                      e, fail);
        const struct fsi_tlsph_params *tp = &c->bodies[b].tp;
        /* ARKODE evaluates forces at trial stages: history (bonds, plastic strain) would be
         * committed at states the integrator may reject */
        FSI_CALL_GOTO(
            fsi_params_require(p, sol, "integrator",
                               c->solver.integrator != FSI_INT_ARKODE_ERK ||
                                   (tp->crit_stretch <= 0 && tp->mat.prm.model != FSI_MAT_J2),
                               "arkode_erk cannot integrate body '%s' (fracture or j2 "
                               "plasticity update history at every stage); use leapfrog",
                               c->bodies[b].name),
            e, fail);
    }
    FSI_CALL_GOTO(check_overlaps(c, p, bodies), e, fail);
    FSI_CALL_GOTO(build_fluids(c, p), e, fail);
    FSI_CALL_GOTO(read_contact(c, p), e, fail);
    FSI_CALL_GOTO(read_probes(c, p), e, fail);
    FSI_CALL_GOTO(fsi_params_check_unused(p), e, fail);
    {
        /* a run that cannot end within max_steps (a modulus or end time off by orders of
         * magnitude) is refused here rather than found out at max_steps */
        fsi_real dt_s, dt_f;
        const fsi_real dt = fsi_case_stable_dt_parts(c, &dt_s, &dt_f);
        const fsi_real dt_loop = c->coupling && isfinite(dt_f) ? dt_f : dt;
        const double steps = c->solver.end_time / dt_loop;
        FSI_CALL_GOTO(fsi_params_require(p, sol, "end_time",
                                         dt_loop > 0 && steps <= (double)c->solver.max_steps,
                                         "needs about %.3g steps of the stable dt %.3g s, more "
                                         "than solver.max_steps = %ld: check the units of "
                                         "end_time, the moduli, densities and sound speeds",
                                         steps, dt_loop, c->solver.max_steps),
                      e, fail);
    }
    if (c->nranks > 1) {
        /* what runs decomposed so far: TLSPH and classic UL solids (no stress points), WCSPH
         * fluids with their walls, the coupling by method wall, with the leapfrog integrator */
        FSI_CALL_GOTO(fsi_params_require(p, fsi_pnode_child(root, "coupling"), "method",
                                         !c->coupling ||
                                             fsi_coupling_get_params(c->coupling)->method ==
                                                 FSI_COUPLING_WALL,
                                         "the pinball coupling runs on one rank only so far "
                                         "(this run has %d ranks; method wall runs on any)",
                                         c->nranks),
                      e, fail);
        FSI_CALL_GOTO(fsi_params_require(p, sol, "integrator",
                                         c->solver.integrator == FSI_INT_LEAPFROG,
                                         "runs on several ranks need the leapfrog integrator"),
                      e, fail);
        for (int b = 0; b < c->n_bodies; b++) { /* each rank keeps a share, then by region */
            struct fsi_body *bd = &c->bodies[b];
            if (!bd->wc) {
                continue;
            }
            /* the wall set: the deck's whole lattice, then this rank's mirrors of its solids */
            const struct fsi_particles *ws = bd->wall >= 0 ? c->bodies[bd->wall].ps
                                                           : c->coupling_walls;
            fsi_idx n_whole = ws ? ws->n_owned : 0, first = 0, nm = 0;
            if (c->coupling && fsi_coupling_get_params(c->coupling)->method == FSI_COUPLING_WALL) {
                fsi_coupling_mirrors(c->coupling, 0, &first, &nm);
                n_whole = first;
            }
            FSI_CALL_GOTO(fsi_wcsph_decompose(bd->wc, MPI_COMM_WORLD, c->solver.rebalance_every,
                                              n_whole),
                          e, fail);
            if (c->coupling) {
                const int32_t *owners[256] = {0};
                for (int k = 0; k < c->n_bodies; k++) {
                    if (c->bodies[k].coupling_id >= 0) {
                        owners[c->bodies[k].coupling_id] = c->bodies[k].gid_owner;
                    }
                }
                FSI_CALL_GOTO(fsi_coupling_decompose(c->coupling, MPI_COMM_WORLD,
                                                     &fsi_wcsph_get_stats(bd->wc)->n_builds,
                                                     owners),
                              e, fail);
            }
        }
    }
    *out = c;
    return FSI_OK;
fail:
    fsi_case_destroy(&c);
    return e;
}

void fsi_case_destroy(struct fsi_case **cp)
{
    if (!cp || !*cp) {
        return;
    }
    struct fsi_case *c = *cp;
    for (int k = 0; c->bodies && k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        fsi_tlsph_destroy(&b->tl);
        fsi_ulsph_destroy(&b->ul);
        fsi_wcsph_destroy(&b->wc);
        fsi_particles_destroy(&b->ps);
        for (int q = 0; b->constraints && q < b->n_constraints; q++) {
            for (int d = 0; d < FSI_MAXDIM; d++) {
                fsi_expr_destroy(&b->constraints[q].vel[d]);
            }
        }
        for (int q = 0; b->loads && q < b->n_loads; q++) {
            fsi_expr_destroy(&b->loads[q].ramp);
        }
        fsi_free(b->regions);
        fsi_free(b->constraints);
        fsi_free(b->loads);
        fsi_free(b->cons);
        fsi_free(b->reaction);
        fsi_halo_destroy(&b->halo);
        fsi_free(b->gid_owner);
    }
    fsi_contact_destroy(&c->contact);
    fsi_coupling_destroy(&c->coupling);
    fsi_particles_destroy(&c->coupling_walls);
    fsi_free(c->bodies);
    fsi_free(c->probes);
    fsi_params_destroy(&c->params);
    fsi_free(c);
    *cp = NULL;
}

fsi_idx fsi_case_particles(const struct fsi_case *c)
{
    fsi_idx n = 0;
    for (int b = 0; b < c->n_bodies; b++) {
        n += c->bodies[b].ps->n_owned;
    }
    if (c->nranks > 1) {
        fsi_idx all = 0;
        MPI_Allreduce(&n, &all, 1, MPI_INT32_T, MPI_SUM, MPI_COMM_WORLD);
        n = all;
    }
    return n;
}

fsi_real fsi_case_stable_dt_parts(const struct fsi_case *c, fsi_real *dt_solid,
                                   fsi_real *dt_fluid)
{
    fsi_real ds = INFINITY, df = INFINITY;
    for (int b = 0; b < c->n_bodies; b++) {
        if (c->bodies[b].tl) {
            ds = fmin(ds, fsi_tlsph_stable_dt(c->bodies[b].tl, c->solver.cfl));
        }
        if (c->bodies[b].ul) {
            ds = fmin(ds, fsi_ulsph_stable_dt(c->bodies[b].ul, c->solver.cfl));
        }
        if (c->bodies[b].wc) {
            df = fmin(df, fsi_wcsph_stable_dt(c->bodies[b].wc));
        }
    }
    if (c->nranks > 1) { /* one step for all ranks */
        fsi_real mine[2] = {ds, df}, all[2];
        MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
        ds = all[0];
        df = all[1];
    }
    if (c->solver.dt > 0) {
        ds = df = c->solver.dt;
    }
    if (dt_solid) {
        *dt_solid = ds;
    }
    if (dt_fluid) {
        *dt_fluid = df;
    }
    return fmin(ds, df);
}

fsi_real fsi_case_stable_dt(const struct fsi_case *c)
{
    return fsi_case_stable_dt_parts(c, NULL, NULL);
}
