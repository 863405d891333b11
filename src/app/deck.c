/* SPDX-License-Identifier: MIT
 * app/deck.c - read and validate a deck into a fsi_case (schema by use, see io/params.h and
 * docs/deck.md): the solver and output blocks, the bodies (each read by its kind, app/body.h),
 * the layers between them (deck_layers.c) and the probes (deck_probes.c). Every check that
 * depends on the input reports file:line:col and key path; nothing is written to disk here. */
#include <math.h>
#include <string.h>
#include <mpi.h>

#include "app/deck_impl.h"
#include "core/comm.h"
#include "app/integrator.h"
#include "core/mem.h"

/* The deck's `kind:` names, in this order (the default first). */
const struct fsi_body_ops *const fsi_body_kinds[] = {&fsi_body_tlsph_ops, &fsi_body_fluid_ops,
                                                     &fsi_body_wall_ops, &fsi_body_ulsph_ops,
                                                     &fsi_body_fe_ops, NULL};

static fsi_err read_solver(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *sol;
    FSI_CALL(fsi_params_map(p, fsi_params_root(p), "solver", &sol));
    FSI_CALL(fsi_params_real(p, sol, "end_time", &c->solver.end_time));
    FSI_CALL(fsi_params_require(p, sol, "end_time", c->solver.end_time > 0, "must be > 0, got %g",
                                c->solver.end_time));
    const char *integrator_names[8];
    int ni = 0;
    while (fsi_integrators[ni] && ni < 8) {
        integrator_names[ni] = fsi_integrators[ni]->name;
        ni++;
    }
    FSI_CALL(fsi_params_enum_opt(p, sol, "integrator", integrator_names, ni, FSI_INT_LEAPFROG,
                                 &c->solver.integrator));
    FSI_CALL(fsi_params_real_opt(p, sol, "cfl", 0.3, &c->solver.cfl));
    FSI_CALL(fsi_params_require(p, sol, "cfl", c->solver.cfl > 0 && c->solver.cfl <= 1,
                                "must lie in (0, 1], got %g", c->solver.cfl));
    FSI_CALL(fsi_params_real_opt(p, sol, "dt", 0.0, &c->solver.dt));
    FSI_CALL(fsi_params_require(p, sol, "dt", c->solver.dt >= 0,
                                "must be >= 0 (0 = automatic), got %g", c->solver.dt));
    int max_steps;
    FSI_CALL(fsi_params_int_opt(p, sol, "max_steps", 100000000, &max_steps));
    FSI_CALL(fsi_params_require(p, sol, "max_steps", max_steps > 0, "must be > 0"));
    c->solver.max_steps = max_steps;
    FSI_CALL(fsi_params_int_opt(p, sol, "rebalance_every", 10, &c->solver.rebalance_every));
    FSI_CALL(
        fsi_params_require(p, sol, "rebalance_every",
                           c->solver.rebalance_every >= 0 && c->solver.rebalance_every <= 1000000,
                           "must lie in [0, 1e6] neighbour-list builds (0 = never)"));
    if (c->solver.integrator == FSI_INT_ARKODE_ERK) {
        FSI_CALL(fsi_params_real_opt(p, sol, "rtol", 1e-6, &c->solver.rtol));
        FSI_CALL(fsi_params_real_opt(p, sol, "atol", 0.0, &c->solver.atol));
        FSI_CALL(fsi_params_int_opt(p, sol, "order", 3, &c->solver.order));
        FSI_CALL(fsi_params_require(p, sol, "rtol", c->solver.rtol > 0, "must be > 0"));
        FSI_CALL(fsi_params_require(p, sol, "atol", c->solver.atol >= 0,
                                    "must be >= 0 (0 = scaled per component)"));
        FSI_CALL(fsi_params_require(p, sol, "order", c->solver.order >= 2 && c->solver.order <= 5,
                                    "must lie in [2, 5]"));
    }

    return FSI_OK;
}

static fsi_err read_output(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *outn;
    FSI_CALL(fsi_params_map_opt(p, fsi_params_root(p), "output", &outn));
    FSI_CALL(fsi_params_real_opt(p, outn, "snapshot_interval", c->solver.end_time / 20,
                                 &c->output.snapshot_interval));
    FSI_CALL(fsi_params_real_opt(p, outn, "probe_interval", c->solver.end_time / 1000,
                                 &c->output.probe_interval));
    FSI_CALL(fsi_params_require(p, outn, "snapshot_interval", c->output.snapshot_interval >= 0,
                                "must be >= 0 (0 = no snapshots)"));
    FSI_CALL(fsi_params_require(p, outn, "probe_interval", c->output.probe_interval >= 0,
                                "must be >= 0 (0 = every step)"));
    const char *base;
    FSI_CALL(fsi_params_string_opt(p, outn, "base", "snapshot", &base));
    snprintf(c->output.base, sizeof c->output.base, "%s", base);
    c->output.snapshots = c->output.snapshot_interval > 0;
    FSI_CALL(fsi_params_int_opt(p, outn, "checkpoint_steps", 0, &c->output.checkpoint_steps));
    FSI_CALL(fsi_params_require(p, outn, "checkpoint_steps", c->output.checkpoint_steps >= 0,
                                "must be >= 0 (0 = no periodic checkpoints)"));
    FSI_CALL(fsi_params_real_opt(p, outn, "checkpoint_wall", 0, &c->output.checkpoint_wall));
    FSI_CALL(fsi_params_require(p, outn, "checkpoint_wall", c->output.checkpoint_wall >= 0,
                                "must be >= 0 seconds (0 = none by wall time)"));
    FSI_CALL(fsi_params_int_opt(p, outn, "checkpoint_keep", 2, &c->output.checkpoint_keep));
    FSI_CALL(fsi_params_require(p, outn, "checkpoint_keep", c->output.checkpoint_keep >= 1,
                                "must be >= 1"));
    if (!fsi_integrators[c->solver.integrator]->restart) {
        FSI_CALL(fsi_params_require(p, outn, "checkpoint_steps", c->output.checkpoint_steps == 0,
                                    "checkpoints need solver.integrator: leapfrog (the "
                                    "ARKODE integrators keep step history a restart cannot "
                                    "restore)"));
        FSI_CALL(fsi_params_require(p, outn, "checkpoint_wall", c->output.checkpoint_wall == 0,
                                    "checkpoints need solver.integrator: leapfrog"));
    }

    return FSI_OK;
}

/* A body's name, kind and spacing; then its kind reads the rest. */
static fsi_err read_body(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, int id)
{
    struct fsi_body *b = &c->bodies[id];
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
    const char *kinds[16];
    int nk = 0;
    while (fsi_body_kinds[nk] && nk < 16) {
        kinds[nk] = fsi_body_kinds[nk]->kind;
        nk++;
    }
    int kind = 0;
    FSI_CALL(fsi_params_enum_opt(p, node, "kind", kinds, nk, 0, &kind));
    b->ops = fsi_body_kinds[kind];
    b->contact_id = -1;
    b->coupling_id = -1;
    if (!b->ops->meshed) {
        FSI_CALL(fsi_params_real(p, node, "spacing", &b->dp));
        FSI_CALL(fsi_params_require(p, node, "spacing", b->dp > 0, "must be > 0, got %g", b->dp));
    }
    return b->ops->read(c, p, node, b);
}

/* Every body, then what joins them: fluids take their walls and the coupled solids. */
static fsi_err read_bodies(struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *root = fsi_params_root(p), *sol = fsi_pnode_child(root, "solver");
    const fsi_pnode *bodies;
    FSI_CALL(fsi_params_seq(p, root, "bodies", &bodies));
    c->n_bodies = fsi_pnode_seq_len(bodies);
    FSI_CALL(fsi_params_require(p, root, "bodies", c->n_bodies > 0, "needs at least one body"));
    c->bodies = fsi_malloc("case", (size_t)c->n_bodies, sizeof(*c->bodies));
    FSI_CHECK(c->bodies, FSI_ERR_MEM, "cannot allocate bodies");
    for (int b = 0; b < c->n_bodies; b++) {
        struct fsi_body *bd = &c->bodies[b];
        FSI_CALL(read_body(c, p, fsi_pnode_seq_at(bodies, b), b));
        FSI_CALL(fsi_integrator_admits_body(c, p, sol, bd));
    }
    FSI_CALL(fsi_deck_overlaps(c, p, bodies));
    int wall;
    FSI_CALL(fsi_deck_fluid_rules(c, p, &wall));
    for (int b = 0; b < c->n_bodies; b++) {
        if (c->bodies[b].ops->connect) {
            FSI_CALL(c->bodies[b].ops->connect(c, p, &c->bodies[b]));
        }
    }
    return fsi_deck_coupling_rules(c, p);
}

/* A run that cannot end within max_steps (a modulus or end time off by orders of magnitude) is
 * refused here rather than found out at max_steps. */
static fsi_err check_steps(struct fsi_case *c, fsi_params *p)
{
    fsi_real dt, dt_s, dt_f;
    FSI_CALL(fsi_case_stable_dt_parts(c, &dt, &dt_s, &dt_f));
    const fsi_real dt_loop = c->coupling && isfinite(dt_f) ? dt_f : dt;
    const double steps = c->solver.end_time / dt_loop;
    return fsi_params_require(p, fsi_pnode_child(fsi_params_root(p), "solver"), "end_time",
                              dt_loop > 0 && steps <= (double)c->solver.max_steps,
                              "needs about %.3g steps of the stable dt %.3g s, more "
                              "than solver.max_steps = %ld: check the units of "
                              "end_time, the moduli, densities and sound speeds",
                              steps, dt_loop, c->solver.max_steps);
}

/* On several ranks: what runs decomposed (the integrator's and the coupling's say), then each
 * body spread over the ranks. */
static fsi_err distribute(struct fsi_case *c, fsi_params *p)
{
    FSI_CALL(fsi_integrator_admits_ranks(c, p));
    for (int b = 0; b < c->n_bodies; b++) {
        struct fsi_body *bd = &c->bodies[b];
        if (bd->ops->distribute) {
            FSI_CALL(bd->ops->distribute(c, bd));
        }
    }
    return FSI_OK;
}

static fsi_err read_case(struct fsi_case *c, int nsets, char *const *sets)
{
    fsi_params *p = c->params;
    for (int k = 0; k < nsets; k++) {
        FSI_CALL(fsi_params_set(p, sets[k]));
    }
    const fsi_pnode *root = fsi_params_root(p);
    const char *title;
    FSI_CALL(fsi_params_string_opt(p, root, "title", "", &title));
    snprintf(c->title, sizeof c->title, "%s", title);
    FSI_CALL(fsi_params_int(p, root, "dimension", &c->dim));
    FSI_CALL(fsi_params_require(p, root, "dimension", c->dim == 2 || c->dim == 3,
                                "must be 2 (plane strain) or 3, got %d", c->dim));
    const double g0[3] = {0, 0, 0};
    FSI_CALL(fsi_params_vec_opt(p, root, "gravity", c->dim, g0, c->gravity));
    FSI_CALL(read_solver(c, p));
    FSI_CALL(read_output(c, p));
    FSI_CALL(read_bodies(c, p));
    FSI_CALL(fsi_deck_contact(c, p));
    FSI_CALL(fsi_deck_probes(c, p));
    FSI_CALL(fsi_params_check_unused(p));
    FSI_CALL(check_steps(c, p));
    if (c->nranks > 1) {
        FSI_CALL(distribute(c, p));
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
    snprintf(c->deck, sizeof c->deck, "%s", deck);
    fsi_err e;
    if (fsi_comm_active()) {
        FSI_CALL_GOTO(fsi_comm_rank(MPI_COMM_WORLD, &c->rank), e, fail);
        FSI_CALL_GOTO(fsi_comm_size(MPI_COMM_WORLD, &c->nranks), e, fail);
    }
    FSI_CALL_GOTO(fsi_params_load(deck, &c->params), e, fail);
    FSI_CALL_GOTO(read_case(c, nsets, sets), e, fail);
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
        if (b->ops && b->ops->destroy) {
            b->ops->destroy(b);
        }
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
    fsi_free(c->inputs);
    fsi_params_destroy(&c->params);
    fsi_free(c);
    *cp = NULL;
}

fsi_err fsi_case_add_input(struct fsi_case *c, const char *path)
{
    char(*p)[4096] = fsi_realloc("case", c->inputs, (size_t)c->n_inputs + 1, sizeof(*p));
    FSI_CHECK(p, FSI_ERR_MEM, "cannot allocate");
    c->inputs = p;
    snprintf(c->inputs[c->n_inputs++], sizeof *p, "%s", path);
    return FSI_OK;
}

fsi_err fsi_case_particles(const struct fsi_case *c, fsi_idx *n)
{
    *n = 0;
    for (int b = 0; b < c->n_bodies; b++) {
        *n += c->bodies[b].ps->n_owned;
    }
    return c->nranks > 1 ? fsi_comm_sum_idx(MPI_COMM_WORLD, n, 1) : FSI_OK;
}

fsi_err fsi_case_stable_dt_parts(const struct fsi_case *c, fsi_real *dt, fsi_real *dt_solid,
                                 fsi_real *dt_fluid)
{
    fsi_real ds = INFINITY, df = INFINITY;
    for (int b = 0; b < c->n_bodies; b++) {
        const struct fsi_body *bd = &c->bodies[b];
        if (bd->ops->stable_dt) {
            bd->ops->stable_dt(bd, c->solver.cfl, &ds, &df, NULL);
        }
    }
    if (c->nranks > 1) { /* one step for all ranks */
        fsi_real both[2] = {ds, df};
        FSI_CALL(fsi_comm_min_real(MPI_COMM_WORLD, both, 2));
        ds = both[0];
        df = both[1];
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
    *dt = fmin(ds, df);
    return FSI_OK;
}

fsi_err fsi_case_stable_dt(const struct fsi_case *c, fsi_real *dt)
{
    return fsi_case_stable_dt_parts(c, dt, NULL, NULL);
}
