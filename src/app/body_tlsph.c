/* SPDX-License-Identifier: MIT
 * app/body_tlsph.c - the TLSPH solid as a body (solid_tlsph/tlsph.h): its deck block, force
 * stage, leapfrog, probes, checkpoint state and `check` line. */
#include <math.h>
#include <string.h>

#include "app/deck_impl.h"
#include "app/solid.h"
#include "core/comm.h"
#include "core/log.h"
#include "core/mem.h"
#include "core/timer.h"
#include "solid_tlsph/tlsph.h"

struct tl_body {
    fsi_tlsph *tl;
    struct fsi_tlsph_params tp; /* the deck's settings */
};

static struct tl_body *tl_of(const struct fsi_body *b)
{
    return b->impl;
}

/* The options only TLSPH has: hourglass control comes with the material, stress points and the
 * gradient's order after fracture (so the resolved deck lists keys in reading order). */
static fsi_err read_options(fsi_params *p, const fsi_pnode *node, struct fsi_tlsph_params *tp)
{
    FSI_CALL(fsi_params_bool_opt(p, node, "stress_points", false, &tp->stress_points));
    FSI_CALL(fsi_params_require(p, node, "stress_points",
                                !(tp->stress_points && tp->crit_stretch > 0),
                                "stress points cannot be combined with fracture"));
    static const char *const grad_names[] = {"linear", "quadratic"};
    /* quadratic by default: plates in bending (cases/README.md "plate_periods"). First-order
     * with stress points (which need it), with fracture (the notched strip shatters with
     * quadratic weights) and under an initial stress (the quadratic weights do not keep a
     * uniform stress in equilibrium next to one-sided neighbourhoods: the perturbed bar's edge
     * columns start at 47 m/s); cases/README.md "quadratic weights" */
    const bool prestress = fsi_pnode_child(fsi_pnode_child(node, "initial"), "stress") != NULL;
    int grad = tp->stress_points || tp->crit_stretch > 0 || prestress ? 0 : 1;
    FSI_CALL(fsi_params_enum_opt(p, node, "gradient", grad_names, 2, grad, &grad));
    tp->quadratic = grad == 1;
    FSI_CALL(fsi_params_require(p, node, "gradient", !(tp->quadratic && tp->stress_points),
                                "quadratic gradients cannot be combined with stress points"));
    return FSI_OK;
}

static fsi_err tl_read(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, struct fsi_body *b)
{
    struct tl_body *t = fsi_malloc("body", 1, sizeof(*t));
    FSI_CHECK(t, FSI_ERR_MEM, "cannot allocate body '%s'", b->name);
    b->impl = t;
    struct fsi_tlsph_params *tp = &t->tp;
    struct fsi_deck_solid sd = {0};
    FSI_CALL(fsi_deck_smoothing(p, node, b));
    tp->dp = b->dp;
    tp->h = b->h;
    tp->kernel = b->kernel;
    FSI_CALL(fsi_deck_material(p, node, &tp->mat));
    b->rho0 = tp->mat.prm.rho0;
    b->mat = &tp->mat;
    /* the energy form with alpha 10 brings the plate periods within 1.6 % at 6 particles
     * through the thickness (cases/README.md "plate_periods"), but it is not the default: with
     * the shell-packed Hertz sphere a 2-rank run drifts from the 1-rank one (mpi_contact_hertz) */
    static const char *const hg_names[] = {"central", "energy"};
    int hg_form = 0;
    FSI_CALL(fsi_params_enum_opt(p, node, "hourglass_form", hg_names, 2, 0, &hg_form));
    tp->hourglass_energy = hg_form == 1;
    FSI_CALL(fsi_params_real_opt(p, node, "hourglass", 0.05, &tp->hourglass));
    FSI_CALL(fsi_params_require(p, node, "hourglass", tp->hourglass >= 0, "must be >= 0"));
    FSI_CALL(fsi_deck_solid_damping(p, node, &sd));
    tp->av_alpha = sd.av_alpha;
    tp->av_beta = sd.av_beta;
    tp->crit_stretch = sd.crit_stretch;
    FSI_CALL(read_options(p, node, tp));
    const struct fsi_deck_shells sh = {
        .allowed = true, .stress_points = tp->stress_points, .fracture = tp->crit_stretch > 0};
    FSI_CALL(fsi_deck_geometry(c, p, node, b, &sh));
    if (c->nranks > 1) {
        /* a stress point's support reaches rc from its cell centre, up to sqrt(dim) dp / 2 from
         * the owned corner that owns it: the ghost band grows by a spacing */
        FSI_CALL(fsi_deck_decompose_solid(c, b, true, tp->stress_points ? b->dp : 0));
    }
    FSI_CALL(fsi_deck_solid_conditions(c, p, node, b, &sd));
    memcpy(tp->S0, sd.S0, sizeof tp->S0);
    FSI_CALL(fsi_deck_model_created(p, node, b, fsi_tlsph_create(tp, b->ps, &t->tl)));
    if (b->halo) {
        FSI_CALL(fsi_tlsph_set_halo(t->tl, b->halo));
    }
    if (tp->stress_points && c->nranks > 1) { /* one rank may hold none; the body needs some */
        fsi_idx ns = fsi_tlsph_stress_point_count(t->tl);
        FSI_CALL(fsi_comm_sum_idx(MPI_COMM_WORLD, &ns, 1));
        FSI_CALL(fsi_params_require(p, node, "stress_points", ns > 0,
                                    "the body has no full lattice cell: no stress point can be "
                                    "placed"));
    }
    return fsi_deck_solid_initial(p, node, b);
}

static int tl_memory(const struct fsi_body *b)
{
    const struct fsi_tlsph_params *tp = &tl_of(b)->tp;
    return tp->crit_stretch > 0 || tp->mat.prm.model == FSI_MAT_J2 ? FSI_MEM_HISTORY : FSI_MEM_NONE;
}

static void tl_destroy(struct fsi_body *b)
{
    struct tl_body *t = tl_of(b);
    if (t) {
        fsi_tlsph_destroy(&t->tl);
        fsi_free(t);
        b->impl = NULL;
    }
}

static void tl_stable_dt(const struct fsi_body *b, fsi_real cfl, fsi_real *dt_fast,
                         fsi_real *dt_slow, struct fsi_dt_limit *lim)
{
    (void)dt_slow;
    *dt_fast = fmin(*dt_fast, fsi_tlsph_stable_dt_limit(tl_of(b)->tl, cfl, lim));
}

/* Loads, F and stress, accelerations, constraints; new crack faces to the contact layer. */
static fsi_err tl_forces(struct fsi_body *b, const struct fsi_stage *s)
{
    fsi_tlsph *tl = tl_of(b)->tl;
    const struct fsi_case *c = s->c;
    fsi_solid_apply_loads(b, s);
    fsi_timer_start(FSI_TIMER_DEFGRAD);
    fsi_err e = fsi_tlsph_compute_stress(tl);
    fsi_timer_stop(FSI_TIMER_DEFGRAD);
    if (e != FSI_OK) {
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(tl);
        const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
        fsi_err_clear(); /* the located message below is the one to read */
        FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                  "body '%s', particle %lld, step %ld (t = %.6e s): the deformation "
                  "gradient is inverted or not finite",
                  b->name, (long long)gid[st->first_bad], s->step, s->t);
        FSI_CHECK(0, FSI_ERR_NUMERIC,
                  "body '%s', a stress point, step %ld (t = %.6e s): the deformation "
                  "gradient is inverted or not finite",
                  b->name, s->step, s->t);
    }
    if (c->contact && b->contact_id >= 0 && fsi_tlsph_get_stats(tl)->n_broken_new > 0) {
        FSI_CALL(fsi_contact_refresh(c->contact, b->contact_id)); /* new surfaces */
    }
    fsi_timer_start(FSI_TIMER_FORCES);
    FSI_CALL(fsi_tlsph_compute_accel(tl));
    fsi_timer_stop(FSI_TIMER_FORCES);
    fsi_solid_constrain_accel(b, s->t, s->dt);
    return FSI_OK;
}

static fsi_err tl_output(struct fsi_body *b)
{
    return fsi_tlsph_compute_output(tl_of(b)->tl);
}

static int tl_energy(const struct fsi_body *b, char (*cols)[16], fsi_real *val)
{
    struct fsi_tlsph_energy e = {0, 0, 0};
    if (val) {
        fsi_tlsph_compute_energy(tl_of(b)->tl, &e);
    }
    return fsi_solid_energy(b, cols, val, e.kinetic, e.strain, e.hourglass);
}

static void tl_bonds(const struct fsi_body *b, fsi_real val[2])
{
    const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(tl_of(b)->tl);
    val[0] = 0.5 * (fsi_real)st->n_broken_total; /* pairs (once summed over ranks) */
    val[1] = st->max_stretch;
}

static void tl_track_stretch(struct fsi_body *b)
{
    fsi_tlsph_set_track_stretch(tl_of(b)->tl, true);
}

static fsi_err tl_restore_set(struct fsi_body *b, fsi_checkpoint *ck)
{
    return fsi_checkpoint_get_set(ck, b->name, b->ps); /* owners fixed by the deck */
}

static fsi_err tl_checkpoint(struct fsi_body *b, struct fsi_state *s)
{
    char pre[FSI_NAME + 16];
    snprintf(pre, sizeof pre, "%s.tlsph", b->name);
    return fsi_tlsph_state(tl_of(b)->tl, pre, b->name, s);
}

static void tl_describe(const struct fsi_body *b, const struct fsi_case *c, FILE *f)
{
    (void)c;
    const struct tl_body *t = tl_of(b);
    int64_t pairs;
    fsi_real per;
    fsi_tlsph_bond_counts(t->tl, &pairs, &per);
    fprintf(f,
            ", h = %g m, bonds/particle = %.1f, stress points = %d, material = %s, E = %g Pa,"
            " nu = %g, rho0 = %g kg/m^3, c0 = %.6g m/s",
            t->tp.h, per, (int)fsi_tlsph_stress_point_count(t->tl),
            fsi_material_name(t->tp.mat.prm.model), t->tp.mat.prm.young, t->tp.mat.prm.poisson,
            t->tp.mat.prm.rho0, t->tp.mat.c0);
}

static size_t tl_bytes(const struct fsi_body *b)
{
    return fsi_tlsph_bytes(tl_of(b)->tl);
}

static fsi_real tl_bonds_per_particle(const struct fsi_body *b)
{
    fsi_real per;
    fsi_tlsph_bond_counts(tl_of(b)->tl, NULL, &per);
    return per;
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

static fsi_err tl_contact_join(struct fsi_body *b, fsi_contact *ct, int id, bool self)
{
    if (self) {
        FSI_CALL(fsi_contact_set_bonds(ct, id, tl_of(b)->tl, bonded_cb, intact_cb));
        FSI_CALL(fsi_contact_set_bonded_gid(ct, id, bonded_gid_cb));
    }
    return FSI_OK;
}

static fsi_err tl_restored(struct fsi_body *b, bool redistributed)
{
    (void)redistributed;
    return fsi_tlsph_restored(tl_of(b)->tl);
}

const struct fsi_body_ops fsi_body_tlsph_ops = {
    .kind = "tlsph_solid",
    .min_layers = 10, /* plate periods within 2 % (6: within 5 %), cases/README.md plate_periods */
    .read = tl_read,
    .destroy = tl_destroy,
    .probes = FSI_PROBES_SOLID,
    .memory = tl_memory,
    .stable_dt = tl_stable_dt,
    .constrain = fsi_solid_constrain,
    .forces = tl_forces,
    .kick = fsi_solid_kick,
    .drift = fsi_solid_drift,
    .add_work = fsi_solid_add_work,
    .state = fsi_solid_state,
    .output = tl_output,
    .energy = tl_energy,
    .bonds = tl_bonds,
    .track_stretch = tl_track_stretch,
    .restore_set = tl_restore_set,
    .checkpoint = tl_checkpoint,
    .restored = tl_restored,
    .describe = tl_describe,
    .bytes = tl_bytes,
    .bonds_per_particle = tl_bonds_per_particle,
    .contact_join = tl_contact_join,
};
