/* SPDX-License-Identifier: MIT
 * app/body_ulsph.c - the classic updated-Lagrangian SPH solid as a body (solid_ulsph/ulsph.h):
 * its deck block with the seed study's stabilisations, force stage, probes, checkpoint state
 * and `check` line. */
#include <math.h>
#include <string.h>
#include <mpi.h>

#include "app/deck_impl.h"
#include "app/solid.h"
#include "core/mem.h"
#include "core/timer.h"
#include "solid_ulsph/ulsph.h"

struct ul_body {
    fsi_ulsph *ul;
    struct fsi_ulsph_params up;
};

static struct ul_body *ul_of(const struct fsi_body *b)
{
    return b->impl;
}

static const char *const stab_names[] = {"none", "conservative_smoothing", "artificial_stress",
                                         "corrected_gradient", "stress_points"};

/* stabilisation: {type: none | conservative_smoothing | artificial_stress | corrected_gradient |
 * stress_points, alpha, eta, n, corrected_gradient: bool} (seed sections 3.1-3.5; the bool
 * joins the corrected gradient to none, smoothing or artificial stress). */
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

static fsi_err ul_read(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, struct fsi_body *b)
{
    struct ul_body *u = fsi_malloc("body", 1, sizeof(*u));
    FSI_CHECK(u, FSI_ERR_MEM, "cannot allocate body '%s'", b->name);
    b->impl = u;
    struct fsi_ulsph_params *up = &u->up;
    struct fsi_deck_solid sd = {0};
    FSI_CALL(fsi_deck_smoothing(p, node, b));
    FSI_CALL(fsi_deck_material(p, node, &sd.mat));
    b->rho0 = sd.mat.prm.rho0;
    FSI_CALL(fsi_params_require(p, fsi_pnode_child(node, "material"), "model",
                                sd.mat.prm.model == FSI_MAT_LINEAR_ELASTIC,
                                "a ul_solid is hypoelastic (Jaumann rate, E and nu): use model "
                                "linear_elastic"));
    FSI_CALL(fsi_deck_solid_damping(p, node, &sd));
    FSI_CALL(read_stabilisation(p, node, up));
    const struct fsi_deck_shells sh = {.allowed = false};
    FSI_CALL(fsi_deck_geometry(c, p, node, b, &sh));
    if (c->nranks > 1) {
        FSI_CALL(fsi_deck_decompose_solid(c, b, false, 0));
    }
    FSI_CALL(fsi_deck_solid_conditions(c, p, node, b, &sd));
    up->kernel = b->kernel;
    up->dp = b->dp;
    up->h = b->h;
    up->mat = sd.mat;
    b->mat = &up->mat;
    up->av_alpha = sd.av_alpha;
    up->av_beta = sd.av_beta;
    up->crit_stretch = sd.crit_stretch;
    up->skin = FSI_ULSPH_SKIN;
    memcpy(up->S0, sd.S0, sizeof up->S0);
    FSI_CALL(fsi_params_require(p, fsi_pnode_child(node, "stabilisation"), "type",
                                c->nranks == 1 || up->stab != FSI_UL_STRESS_POINTS,
                                "a ul_solid's stress points run on one rank only "
                                "(this run has %d ranks)",
                                c->nranks));
    FSI_CALL(fsi_deck_model_created(p, node, b, fsi_ulsph_create(up, b->ps, &u->ul)));
    if (c->nranks > 1) { /* its own particles (split at its geometry), ghosts per search */
        FSI_CALL(fsi_ulsph_decompose(u->ul, MPI_COMM_WORLD));
    }
    return fsi_deck_solid_initial(p, node, b);
}

static int ul_memory(const struct fsi_body *b)
{
    (void)b;
    return FSI_MEM_STATE; /* density and stress advance with the step */
}

static void ul_destroy(struct fsi_body *b)
{
    struct ul_body *u = ul_of(b);
    if (u) {
        fsi_ulsph_destroy(&u->ul);
        fsi_free(u);
        b->impl = NULL;
    }
}

static void ul_stable_dt(const struct fsi_body *b, fsi_real cfl, fsi_real *dt_fast,
                         fsi_real *dt_slow, struct fsi_dt_limit *lim)
{
    (void)dt_slow;
    *dt_fast = fmin(*dt_fast, fsi_ulsph_stable_dt_limit(ul_of(b)->ul, cfl, lim));
}

/* Loads; density and stress advanced by the step just taken (none at the start);
 * accelerations; constraints. */
static fsi_err ul_forces(struct fsi_body *b, const struct fsi_stage *s)
{
    fsi_ulsph *ul = ul_of(b)->ul;
    fsi_solid_apply_loads(b, s);
    fsi_timer_start(FSI_TIMER_DEFGRAD);
    fsi_err e = fsi_ulsph_compute_stress(ul, s->first ? 0 : s->dt);
    fsi_timer_stop(FSI_TIMER_DEFGRAD);
    if (e != FSI_OK) {
        const struct fsi_ulsph_stats *st = fsi_ulsph_get_stats(ul);
        const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
        FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                  "body '%s', particle %lld, step %ld (t = %.6e s): non-positive density "
                  "or non-finite stress",
                  b->name, (long long)gid[st->first_bad], s->step, s->t);
        return e;
    }
    fsi_timer_start(FSI_TIMER_FORCES);
    FSI_CALL(fsi_ulsph_compute_accel(ul));
    fsi_timer_stop(FSI_TIMER_FORCES);
    fsi_solid_constrain_accel(b, s->t, s->dt);
    return FSI_OK;
}

static fsi_err ul_output(struct fsi_body *b)
{
    return fsi_ulsph_compute_output(ul_of(b)->ul);
}

/* The TLSPH columns (no hourglass energy: 0) so that the two solids' probes read alike. */
static int ul_energy(const struct fsi_body *b, char (*cols)[16], fsi_real *val)
{
    struct fsi_ulsph_energy eu = {0, 0};
    if (val) {
        fsi_ulsph_compute_energy(ul_of(b)->ul, &eu);
    }
    return fsi_solid_energy(b, cols, val, eu.kinetic, eu.strain, 0);
}

static void ul_bonds(const struct fsi_body *b, fsi_real val[2])
{
    const struct fsi_ulsph_stats *su = fsi_ulsph_get_stats(ul_of(b)->ul);
    val[0] = (fsi_real)su->n_broken_total;
    val[1] = su->max_stretch;
}

static void ul_track_stretch(struct fsi_body *b)
{
    fsi_ulsph_set_track_stretch(ul_of(b)->ul, true);
}

static fsi_err ul_restore_set(struct fsi_body *b, fsi_checkpoint *ck)
{
    return fsi_checkpoint_get_set(ck, b->name, b->ps); /* owners fixed by the deck */
}

static fsi_err ul_checkpoint(struct fsi_body *b, struct fsi_state *s)
{
    char pre[FSI_NAME + 16];
    snprintf(pre, sizeof pre, "%s.ulsph", b->name);
    return fsi_ulsph_state(ul_of(b)->ul, pre, s);
}

static fsi_err ul_restored(struct fsi_body *b, bool redistributed)
{
    (void)redistributed;
    fsi_ulsph_invalidate_lists(ul_of(b)->ul); /* its rows are in gid order */
    return FSI_OK;
}

static void ul_describe(const struct fsi_body *b, const struct fsi_case *c, FILE *f)
{
    (void)c;
    const struct fsi_ulsph_params *up = &ul_of(b)->up;
    fprintf(f,
            ", h = %g m, stabilisation = %s%s, material E = %g Pa, nu = %g, rho0 = %g kg/m^3,"
            " c0 = %.6g m/s",
            up->h, fsi_ulsph_stab_name(up->stab),
            up->corrected && up->stab != FSI_UL_CORRECTED_GRADIENT ? " + corrected gradient" : "",
            up->mat.prm.young, up->mat.prm.poisson, up->mat.prm.rho0, up->mat.c0);
}

static size_t ul_bytes(const struct fsi_body *b)
{
    return fsi_ulsph_bytes(ul_of(b)->ul);
}

const struct fsi_body_ops fsi_body_ulsph_ops = {
    .kind = "ul_solid",
    .read = ul_read,
    .destroy = ul_destroy,
    .probes = FSI_PROBES_SOLID,
    .memory = ul_memory,
    .stable_dt = ul_stable_dt,
    .constrain = fsi_solid_constrain,
    .forces = ul_forces,
    .kick = fsi_solid_kick,
    .drift = fsi_solid_drift,
    .add_work = fsi_solid_add_work,
    .state = fsi_solid_state,
    .output = ul_output,
    .energy = ul_energy,
    .bonds = ul_bonds,
    .track_stretch = ul_track_stretch,
    .restore_set = ul_restore_set,
    .checkpoint = ul_checkpoint,
    .restored = ul_restored,
    .describe = ul_describe,
    .bytes = ul_bytes,
};
