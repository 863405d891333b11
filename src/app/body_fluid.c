/* SPDX-License-Identifier: MIT
 * app/body_fluid.c - the weakly-compressible SPH fluid as a body (fluid_sph/wcsph.h): its deck
 * block, its walls and coupling, rates and predictor-corrector, probes, checkpoint state and
 * `check` line. */
#include <math.h>
#include <string.h>
#include <mpi.h>

#include "app/deck_impl.h"
#include "app/integrator.h"
#include "core/mem.h"
#include "core/timer.h"
#include "fluid_sph/wcsph.h"
#include "fluid_sph/wcsph_eos.h"

struct fl_body {
    fsi_wcsph *wc;
    struct fsi_wcsph_params wp;
    int wall;         /* index of the wall body (-1: none) */
    int f_v0, f_rho0; /* step-start copies for the predictor-corrector */
};

static struct fl_body *fl_of(const struct fsi_body *b)
{
    return b->impl;
}

/* A weakly-compressible fluid. The model is created once every body is read (fl_connect: it
 * needs the wall set); here: parameters, particles, initial density and velocity. */
static fsi_err fl_read(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, struct fsi_body *b)
{
    struct fl_body *fb = fsi_malloc("body", 1, sizeof(*fb));
    FSI_CHECK(fb, FSI_ERR_MEM, "cannot allocate body '%s'", b->name);
    b->impl = fb;
    fb->wall = -1;
    FSI_CALL(fsi_deck_smoothing(p, node, b));
    const int dim = c->dim;
    struct fsi_wcsph_params *wp = &fb->wp;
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
    static const char *const wall_av[] = {"no_slip", "slip"};
    FSI_CALL(fsi_params_enum_opt(p, node, "wall_artificial_viscosity", wall_av, 2,
                                 FSI_WCSPH_WALL_AV_NO_SLIP, &wp->wall_av));
    FSI_CALL(fsi_params_real_opt(p, node, "delta_sph", 0.1, &wp->delta));
    FSI_CALL(fsi_params_require(p, node, "delta_sph", wp->delta >= 0, "must be >= 0"));
    FSI_CALL(fsi_params_real_opt(p, node, "cfl", 0.25, &wp->cfl));
    FSI_CALL(fsi_params_require(p, node, "cfl", wp->cfl > 0 && wp->cfl <= 1, "must lie in (0, 1]"));
    for (int d = 0; d < dim; d++) {
        wp->gravity[d] = c->gravity[d];
    }
    b->rho0 = wp->rho0;
    const struct fsi_deck_shells sh = {.allowed = false};
    FSI_CALL(fsi_deck_geometry(c, p, node, b, &sh));
    struct fsi_particles *ps = b->ps;
    int f_rho;
    FSI_CALL(fsi_particles_register(ps, FSI_WCSPH_F_RHO, FSI_T_REAL, 1, "kg/m^3",
                                    FSI_F_OUTPUT | FSI_F_RESTART | FSI_F_HALO, &f_rho));
    FSI_CALL(fsi_particles_register(ps, "v_start", FSI_T_REAL, dim, "m/s", 0, &fb->f_v0));
    FSI_CALL(fsi_particles_register(ps, "rho_start", FSI_T_REAL, 1, "kg/m^3", 0, &fb->f_rho0));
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
    FSI_CALL(fsi_deck_initial_velocity(p, init, ps));
    return FSI_OK;
}

/* The fluid model, once every body exists: the wall body (at most one, fsi_deck_fluid_rules) as
 * its wall set, joined by the coupled solids' particles. */
static fsi_err fl_connect(struct fsi_case *c, fsi_params *p, struct fsi_body *b)
{
    struct fl_body *fb = fl_of(b);
    const fsi_pnode *bodies = fsi_pnode_child(fsi_params_root(p), "bodies");
    struct fsi_particles *ws = NULL;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *w = &c->bodies[k];
        if (w->ops != &fsi_body_wall_ops) {
            continue;
        }
        FSI_CALL(fsi_params_require(p, fsi_pnode_seq_at(bodies, k), "spacing",
                                    fabs(w->dp - b->dp) <= 1e-9 * b->dp,
                                    "a wall's spacing must equal its fluid's (%g)", b->dp));
        w->rho0 = b->rho0;
        fsi_real *m = fsi_particles_real(w->ps, w->ps->f_m);
        const fsi_real vol = c->dim == 2 ? w->dp * w->dp : w->dp * w->dp * w->dp;
        for (fsi_idx i = 0; i < w->ps->n_owned; i++) {
            m[i] = w->rho0 * vol;
        }
        ws = w->ps;
        fb->wall = k;
    }
    FSI_CALL(fsi_deck_coupling(c, p, b->id, &ws, fb->wp.gravity, fb->wp.c0));
    if (c->coupling) { /* the tangential exchange at the mirrors */
        fb->wp.solid_av = fsi_coupling_get_params(c->coupling)->tangential == FSI_COUPLING_SLIP
                              ? FSI_WCSPH_WALL_AV_SLIP
                              : FSI_WCSPH_WALL_AV_NO_SLIP;
    }
    if (c->coupling && fsi_integrators[c->solver.integrator]->needs_coupling) {
        fb->wp.resort_every = 0; /* the MRIStep state keeps the particle order */
    }
    return fsi_wcsph_create(&fb->wp, b->ps, ws, &fb->wc);
}

/* On several ranks: each rank keeps a share, then the particles of its region; the wall set is
 * the deck's whole lattice, then this rank's mirrors of its solids. */
static fsi_err fl_distribute(struct fsi_case *c, struct fsi_body *b)
{
    struct fl_body *fb = fl_of(b);
    const struct fsi_particles *ws = fb->wall >= 0 ? c->bodies[fb->wall].ps : c->coupling_walls;
    fsi_idx n_whole = ws ? ws->n_owned : 0, first = 0, nm = 0;
    if (c->coupling) { /* the mirrors (either method) follow the fluid's regions */
        fsi_coupling_mirrors(c->coupling, 0, &first, &nm);
        n_whole = first;
    }
    FSI_CALL(fsi_wcsph_decompose(fb->wc, MPI_COMM_WORLD, c->solver.rebalance_every, n_whole));
    if (c->coupling) {
        const int32_t *owners[256] = {0};
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].coupling_id >= 0) {
                owners[c->bodies[k].coupling_id] = c->bodies[k].gid_owner;
            }
        }
        FSI_CALL(fsi_coupling_decompose(c->coupling, MPI_COMM_WORLD,
                                        &fsi_wcsph_get_stats(fb->wc)->n_builds, owners));
    }
    return FSI_OK;
}

static int fl_memory(const struct fsi_body *b)
{
    (void)b;
    return FSI_MEM_STATE; /* the density is integrated beside x and v */
}

static void fl_destroy(struct fsi_body *b)
{
    struct fl_body *fb = fl_of(b);
    if (fb) {
        fsi_wcsph_destroy(&fb->wc);
        fsi_free(fb);
        b->impl = NULL;
    }
}

static void fl_stable_dt(const struct fsi_body *b, fsi_real cfl, fsi_real *dt_fast,
                         fsi_real *dt_slow, struct fsi_dt_limit *lim)
{
    (void)cfl; /* the fluid's own (the body's cfl key) */
    (void)dt_fast;
    *dt_slow = fmin(*dt_slow, fsi_wcsph_stable_dt_limit(fl_of(b)->wc, lim));
}

static fsi_err fl_rates(struct fsi_body *b, const struct fsi_stage *s)
{
    fsi_wcsph *wc = fl_of(b)->wc;
    fsi_timer_start(FSI_TIMER_FORCES);
    fsi_err e = fsi_wcsph_compute_rates(wc);
    fsi_timer_stop(FSI_TIMER_FORCES);
    if (e != FSI_OK) {
        const struct fsi_wcsph_stats *st = fsi_wcsph_get_stats(wc);
        fsi_err_clear(); /* the located message below is the one to read */
        FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                  "body '%s', particle %lld, step %ld (t = %.6e s): non-positive or "
                  "non-finite density or rate",
                  b->name, (long long)st->first_bad, s->step, s->t);
        return e;
    }
    return FSI_OK;
}

/* Fluid predictor (symplectic predictor-corrector as in DualSPHysics; kick-drift-kick with the
 * density kicked alongside the velocity is unstable for WCSPH):
 *   x' = x + dt/2 v,  v' = v + dt/2 a,  rho' = rho + dt/2 drho;   rates at t + dt/2;
 *   v = v0 + dt a',   x = x' + dt/2 v,  rho = rho0 + dt drho'.
 * The step-start copies are registered fields, so the re-sort inside the rate call keeps them. */
static void fl_predict(struct fsi_body *b, fsi_real dt)
{
    const struct fl_body *fb = fl_of(b);
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *x = fsi_particles_real(ps, ps->f_x), *v = fsi_particles_real(ps, ps->f_v);
    fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_RHO));
    const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_ACC));
    const fsi_real *dr = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_DRHO));
    fsi_real *v0 = fsi_particles_real(ps, fb->f_v0), *r0 = fsi_particles_real(ps, fb->f_rho0);
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        v0[q] = v[q];
        x[q] += 0.5 * dt * v[q];
        v[q] += 0.5 * dt * a[q];
    }
    for (fsi_idx i = 0; i < n; i++) {
        r0[i] = rho[i];
        rho[i] += 0.5 * dt * dr[i];
    }
}

/* The corrector: v and rho to the step's end, then (fl_finish) x by half a step; the pinball
 * coupling constrains v in between (coupling/coupling.h). */
static void fl_correct(struct fsi_body *b, fsi_real dt)
{
    const struct fl_body *fb = fl_of(b);
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_RHO));
    const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_ACC));
    const fsi_real *dr = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_DRHO));
    const fsi_real *v0 = fsi_particles_real(ps, fb->f_v0), *r0 = fsi_particles_real(ps, fb->f_rho0);
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        v[q] = v0[q] + dt * a[q];
    }
    for (fsi_idx i = 0; i < n; i++) {
        rho[i] = r0[i] + dt * dr[i];
    }
}

static void fl_finish(struct fsi_body *b, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (size_t q = 0; q < (size_t)ps->n_owned * ps->dim; q++) {
        x[q] += 0.5 * dt * v[q];
    }
}

static void fl_state(const struct fsi_body *b, struct fsi_body_state *st)
{
    const struct fsi_particles *ps = b->ps;
    st->n = 3;
    st->field[0] = ps->f_x;
    st->rate[0] = ps->f_v;
    st->field[1] = ps->f_v;
    st->rate[1] = fsi_particles_find(ps, FSI_WCSPH_F_ACC);
    st->field[2] = fsi_particles_find(ps, FSI_WCSPH_F_RHO);
    st->rate[2] = fsi_particles_find(ps, FSI_WCSPH_F_DRHO);
    st->ncomp[0] = st->ncomp[1] = ps->dim;
    st->ncomp[2] = 1;
}

static int fl_energy(const struct fsi_body *b, char (*cols)[16], fsi_real *val)
{
    static const char *const names[] = {"kinetic", "potential", "internal", "total"};
    for (int k = 0; cols && k < 4; k++) {
        snprintf(cols[k], 16, "%s", names[k]);
    }
    if (val) {
        struct fsi_wcsph_energy ef;
        fsi_wcsph_compute_energy(fl_of(b)->wc, &ef);
        val[0] = ef.kinetic;
        val[1] = ef.potential;
        val[2] = ef.internal;
        val[3] = ef.kinetic + ef.potential + ef.internal;
    }
    return 4;
}

static void fl_pressure_sums(const struct fsi_body *b, const fsi_real *pt, fsi_real sums[2])
{
    fsi_wcsph_probe_pressure_sums(fl_of(b)->wc, pt, sums);
}

static void fl_sensor_sums(const struct fsi_body *b, const struct fsi_probe *pr, fsi_real sums[2])
{
    struct fsi_wcsph_sensor s = {.size = pr->size};
    memcpy(s.x, pr->point, sizeof s.x);
    memcpy(s.n, pr->normal, sizeof s.n);
    fsi_wcsph_sensor_sums(fl_of(b)->wc, &s, sums);
}

static fsi_real fl_front(const struct fsi_body *b, const fsi_real *dir)
{
    return fsi_wcsph_front(fl_of(b)->wc, dir);
}

static fsi_real fl_mass(const struct fsi_body *b)
{
    return fsi_wcsph_total_mass(fl_of(b)->wc);
}

static fsi_err fl_restore_set(struct fsi_body *b, fsi_checkpoint *ck)
{
    /* a fluid's particles change ranks: their rows come as written (or an even share on
     * another rank count) */
    return fsi_checkpoint_get_set_moving(ck, b->name, b->ps);
}

static fsi_err fl_checkpoint(struct fsi_body *b, struct fsi_state *s)
{
    char pre[FSI_NAME + 16];
    snprintf(pre, sizeof pre, "%s.wcsph", b->name);
    return fsi_wcsph_state(fl_of(b)->wc, pre, s);
}

static fsi_err fl_restored(struct fsi_body *b, bool redistributed)
{
    return fsi_wcsph_restore_lists(fl_of(b)->wc, redistributed);
}

static void fl_describe(const struct fsi_body *b, const struct fsi_case *c, FILE *f)
{
    const struct fl_body *fb = fl_of(b);
    fprintf(f, ", h = %g m, rho0 = %g kg/m^3, c0 = %g m/s, mass = %g kg%s", fb->wp.h, fb->wp.rho0,
            fb->wp.c0, fsi_wcsph_total_mass(fb->wc), c->dim == 2 ? "/m" : "");
}

static size_t fl_bytes(const struct fsi_body *b)
{
    return fsi_wcsph_bytes(fl_of(b)->wc);
}

static const struct fsi_nlist *fl_wall_pairs(const struct fsi_body *b)
{
    return fsi_wcsph_get_nlist(fl_of(b)->wc, FSI_WCSPH_LIST_FW);
}

const struct fsi_body_ops fsi_body_fluid_ops = {
    .kind = "fluid",
    .read = fl_read,
    .connect = fl_connect,
    .distribute = fl_distribute,
    .destroy = fl_destroy,
    .probes = FSI_PROBES_FLUID,
    .memory = fl_memory,
    .stable_dt = fl_stable_dt,
    .rates = fl_rates,
    .predict = fl_predict,
    .correct = fl_correct,
    .finish = fl_finish,
    .state = fl_state,
    .energy = fl_energy,
    .pressure_sums = fl_pressure_sums,
    .sensor_sums = fl_sensor_sums,
    .front = fl_front,
    .mass = fl_mass,
    .restore_set = fl_restore_set,
    .checkpoint = fl_checkpoint,
    .restored = fl_restored,
    .describe = fl_describe,
    .bytes = fl_bytes,
    .wall_pairs = fl_wall_pairs,
};
