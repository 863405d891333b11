/* SPDX-License-Identifier: MIT
 * app/driver.c - time integration of a case.
 *
 * Leapfrog (kick-drift-kick, symplectic, the default):
 *   v(n+1/2) = v(n) + dt/2 a(n);  x(n+1) = x(n) + dt v(n+1/2);  a(n+1) = f(x(n+1))/m;
 *   v(n+1) = v(n+1/2) + dt/2 a(n+1).
 * Constrained components take their prescribed velocity (0 when fixed); the force the constraint
 * exerts, R = m (a_prescribed - a_free), is kept for reaction probes and the energy balance.
 * ARKODE ERKStep integrates y = (x, v), y' = (v, a) with an embedded adaptive table. */
#define _POSIX_C_SOURCE 200809L
#include "app/driver.h"

#include <arkode/arkode_erkstep.h>
#include <arkode/arkode_mristep.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/log.h"
#include "core/mem.h"
#include "core/timer.h"
#include "core/state.h"
#include "io/checkpoint.h"
#include "io/probe.h"
#include "io/snapshot.h"

_Static_assert(sizeof(sunrealtype) == sizeof(fsi_real), "sunrealtype must be double");

struct run {
    struct fsi_case *c;
    const char *outdir;
    fsi_snapshot *snap;
    fsi_probe_file **probes;
    long step;
    fsi_real t;
    long rhs_evals;
    long last_snap;   /* step of the last snapshot written (-1: none) */
    long solid_steps; /* solid (sub)steps taken */
    int substeps;     /* solid substeps in the last fluid step */
    struct mri *mri;  /* ARKODE MRIStep: the slow forcing of the fast solids (NULL otherwise) */
    const struct fsi_run_opts *o;
    fsi_real next_probe, next_snap; /* when the next probe row and snapshot are due */
    fsi_real dt0;                   /* the first step (the collapse test's reference) */
    /* snapshots written so far (a restart lists them again in the XDMF index) */
    int n_snaps, cap_snaps;
    long *snap_steps;
    double *snap_times;
    /* checkpoints */
    double ck_wall;             /* wall clock of the last checkpoint (or of the start) */
    char ck_kept[16][FSI_RUN_PATH];     /* written by this run, oldest first (ring of checkpoint_keep) */
    int n_kept;
    char ck_last[FSI_RUN_PATH];
};

/* MRIStep's forcing of the fast partition during one inner evolve: r(t) = sum_k F_k tau^k,
 * tau = (t - tshift) / tscale, over the whole state vector (see run_mri). */
struct mri {
    struct run *r;
    sunrealtype tshift, tscale;
    N_Vector *forcing;
    int nforcing; /* 0 outside an inner evolve */
};

/* Offset of body k's block in the MRIStep state: fluids (x, v, rho), solids (x, v); walls none. */
static size_t mri_block(const struct fsi_body *b)
{
    const size_t nd = (size_t)b->ps->n_owned * b->ps->dim;
    return b->kind == FSI_BODY_FLUID ? 2 * nd + (size_t)b->ps->n_owned
           : fsi_body_is_solid(b)    ? 2 * nd
                                     : 0;
}

/* Add m_i r(t) over the components [off, off + nd) of the forcing to the force array f (dim per
 * particle, masses m): r(t) = sum_k F_k tau^k, the powers of tau taken once. */
static void mri_add_forcing(const struct mri *mf, size_t off, sunrealtype t, size_t nd, int dim,
                            const fsi_real *m, fsi_real *f)
{
    const sunrealtype tau = (t - mf->tshift) / mf->tscale;
    sunrealtype p = 1;
    for (int k = 0; k < mf->nforcing; k++) {
        const sunrealtype *F = N_VGetArrayPointer(mf->forcing[k]) + off;
        for (size_t q = 0; q < nd; q++) {
            f[q] += m[q / dim] * p * F[q];
        }
        p *= tau;
    }
}

/* --- loads and constraints ------------------------------------------------------------------ */

static fsi_real ramp_at(const struct fsi_load *ld, fsi_real t)
{
    return ld->ramp ? fsi_expr_eval(ld->ramp, 0, 0, 0, t) : 1.0;
}

/* fext = gravity + the fluid's coupling force + loads at time t. */
static void apply_loads(const struct run *r, struct fsi_body *b, fsi_real t)
{
    const struct fsi_case *c = r->c;
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *f = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_FEXT));
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_REF));
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            f[(size_t)i * dim + d] = m[i] * c->gravity[d];
        }
    }
    if (c->coupling && b->coupling_id >= 0 && !r->mri) {
        fsi_coupling_add_force(c->coupling, b->coupling_id, f); /* the fluid's, held */
    }
    if (r->mri && r->mri->nforcing > 0) { /* MRIStep: the slow partition's forcing, m r_v(t) */
        size_t off = 0;
        for (int k = 0; k < c->n_bodies && &c->bodies[k] != b; k++) {
            off += mri_block(&c->bodies[k]);
        }
        const size_t nd = (size_t)n * dim;
        mri_add_forcing(r->mri, off + nd, t, nd, dim, m, f); /* the velocity block */
    }
    const fsi_real area = dim == 2 ? b->tp.dp : b->tp.dp * b->tp.dp;
    for (int k = 0; k < b->n_loads; k++) {
        const struct fsi_load *ld = &b->loads[k];
        const fsi_real s = ramp_at(ld, t);
        for (fsi_idx i = 0; i < n; i++) {
            const fsi_real *Xi = X + (size_t)i * dim;
            if (ld->region >= 0 &&
                !fsi_shape_contains(&b->regions[ld->region].shape, dim, Xi, 1e-9 * b->tp.dp)) {
                continue;
            }
            fsi_real w = ld->kind == FSI_LOAD_TRACTION ? area
                         : ld->kind == FSI_LOAD_FORCE  ? 1.0 / (fsi_real)ld->count
                                                       : m[i];
            for (int d = 0; d < dim; d++) {
                f[(size_t)i * dim + d] += w * s * ld->value[d];
            }
        }
    }
}

static fsi_real presc_vel(const struct fsi_constraint *ct, int d, const fsi_real *X, int dim,
                          fsi_real t)
{
    if (!ct->vel[d]) {
        return 0;
    }
    return fsi_expr_eval(ct->vel[d], X[0], X[1], dim == 3 ? X[2] : 0, t);
}

/* Set constrained velocity components to their value at time t. */
static void constrain_velocity(struct fsi_body *b, fsi_real t)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_REF));
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (int d = 0; d < dim; d++) {
            int32_t k = b->cons[(size_t)i * dim + d];
            if (k) {
                v[(size_t)i * dim + d] =
                    presc_vel(&b->constraints[k - 1], d, X + (size_t)i * dim, dim, t);
            }
        }
    }
}

/* Replace free accelerations of constrained components by the prescribed ones; keep R. */
static void constrain_accel(struct fsi_body *b, fsi_real t, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_ACC));
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_REF));
    const fsi_real eps = dt > 0 ? 0.5 * dt : 1e-9;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (int d = 0; d < dim; d++) {
            const size_t q = (size_t)i * dim + d;
            int32_t k = b->cons[q];
            if (!k) {
                b->reaction[q] = 0;
                continue;
            }
            const struct fsi_constraint *ct = &b->constraints[k - 1];
            fsi_real ap = 0;
            if (ct->vel[d]) {
                const fsi_real *Xi = X + (size_t)i * dim;
                ap = (presc_vel(ct, d, Xi, dim, t + eps) - presc_vel(ct, d, Xi, dim, t - eps)) /
                     (2 * eps);
            }
            b->reaction[q] = m[i] * (ap - a[q]);
            a[q] = ap;
        }
    }
}

/* Power of loads and constraint forces on velocities v [W]. */
static fsi_real ext_power(const struct fsi_body *b)
{
    const struct fsi_particles *ps = b->ps;
    const size_t nd = (size_t)ps->n_owned * ps->dim;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *f = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_FEXT));
    fsi_real p = 0;
    for (size_t q = 0; q < nd; q++) {
        p += (f[q] + b->reaction[q]) * v[q];
    }
    return p;
}

/* Forces at time t for every body: loads, F, stress, accelerations, constraints. */
enum { FORCES_ALL = 0, FORCES_FLUIDS = 1, FORCES_SOLIDS = 2 };

/* Forces at time t: for TLSPH bodies loads, F, stress, accelerations and constraints; for fluids
 * the WCSPH rates (neighbour search included). @p which: FORCES_ALL, FORCES_FLUIDS or
 * FORCES_SOLIDS; @p dt the solid step just taken (UL solids advance their state by it). */
static fsi_err compute_forces(struct run *r, fsi_real t, fsi_real dt, int which)
{
    struct fsi_case *c = r->c;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (b->kind == FSI_BODY_FLUID) {
            if (which == FORCES_SOLIDS) {
                continue;
            }
            fsi_timer_start(FSI_TIMER_FORCES);
            fsi_err e = fsi_wcsph_compute_rates(b->wc);
            fsi_timer_stop(FSI_TIMER_FORCES);
            if (e != FSI_OK) {
                const struct fsi_wcsph_stats *st = fsi_wcsph_get_stats(b->wc);
                fsi_err_clear(); /* the located message below is the one to read */
                FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                          "body '%s', particle %lld, step %ld (t = %.6e s): non-positive or "
                          "non-finite density or rate",
                          b->name, (long long)st->first_bad, r->step, t);
                return e;
            }
            continue;
        }
        if (!fsi_body_is_solid(b) || which == FORCES_FLUIDS) {
            continue;
        }
        apply_loads(r, b, t);
        if (b->kind == FSI_BODY_UL) {
            /* the state (density, stress) advances by the step just taken; none at the start */
            fsi_timer_start(FSI_TIMER_DEFGRAD);
            fsi_err e = fsi_ulsph_compute_stress(b->ul, r->solid_steps == 0 ? 0 : dt);
            fsi_timer_stop(FSI_TIMER_DEFGRAD);
            if (e != FSI_OK) {
                const struct fsi_ulsph_stats *st = fsi_ulsph_get_stats(b->ul);
                const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
                FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                          "body '%s', particle %lld, step %ld (t = %.6e s): non-positive density "
                          "or non-finite stress",
                          b->name, (long long)gid[st->first_bad], r->step, t);
                return e;
            }
            fsi_timer_start(FSI_TIMER_FORCES);
            FSI_CALL(fsi_ulsph_compute_accel(b->ul));
            fsi_timer_stop(FSI_TIMER_FORCES);
            constrain_accel(b, t, dt);
            continue;
        }
        fsi_timer_start(FSI_TIMER_DEFGRAD);
        fsi_err e = fsi_tlsph_compute_stress(b->tl);
        fsi_timer_stop(FSI_TIMER_DEFGRAD);
        if (e != FSI_OK) {
            const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b->tl);
            const fsi_gid *gid = fsi_particles_gid(b->ps, b->ps->f_gid);
            fsi_err_clear(); /* the located message below is the one to read */
            FSI_CHECK(st->first_bad < 0, FSI_ERR_NUMERIC,
                      "body '%s', particle %lld, step %ld (t = %.6e s): the deformation "
                      "gradient is inverted or not finite",
                      b->name, (long long)gid[st->first_bad], r->step, t);
            FSI_CHECK(0, FSI_ERR_NUMERIC,
                      "body '%s', a stress point, step %ld (t = %.6e s): the deformation "
                      "gradient is inverted or not finite",
                      b->name, r->step, t);
        }
        if (c->contact && b->contact_id >= 0 && fsi_tlsph_get_stats(b->tl)->n_broken_new > 0) {
            FSI_CALL(fsi_contact_refresh(c->contact, b->contact_id)); /* new surfaces */
        }
        fsi_timer_start(FSI_TIMER_FORCES);
        FSI_CALL(fsi_tlsph_compute_accel(b->tl));
        fsi_timer_stop(FSI_TIMER_FORCES);
        constrain_accel(b, t, dt);
    }
    r->rhs_evals++;
    return FSI_OK;
}

/* Fluid predictor (symplectic predictor-corrector as in DualSPHysics; kick-drift-kick with the
 * density kicked alongside the velocity is unstable for WCSPH):
 *   x' = x + dt/2 v,  v' = v + dt/2 a,  rho' = rho + dt/2 drho;   rates at t + dt/2;
 *   v = v0 + dt a',   x = x' + dt/2 v,  rho = rho0 + dt drho'.
 * The step-start copies are registered fields, so the re-sort inside the rate call keeps them. */
static void fluid_predict(struct fsi_body *b, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *x = fsi_particles_real(ps, ps->f_x), *v = fsi_particles_real(ps, ps->f_v);
    fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_RHO));
    const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_ACC));
    const fsi_real *dr = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_DRHO));
    fsi_real *v0 = fsi_particles_real(ps, b->f_v0), *r0 = fsi_particles_real(ps, b->f_rho0);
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

/* The corrector: v and rho to the step's end, then (fluid_drift) x by half a step; the pinball
 * coupling constrains v in between (coupling/coupling.h). */
static void fluid_correct(struct fsi_body *b, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_RHO));
    const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_ACC));
    const fsi_real *dr = fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_DRHO));
    const fsi_real *v0 = fsi_particles_real(ps, b->f_v0), *r0 = fsi_particles_real(ps, b->f_rho0);
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        v[q] = v0[q] + dt * a[q];
    }
    for (fsi_idx i = 0; i < n; i++) {
        rho[i] = r0[i] + dt * dr[i];
    }
}

static void fluid_drift(struct fsi_body *b, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (size_t q = 0; q < (size_t)ps->n_owned * ps->dim; q++) {
        x[q] += 0.5 * dt * v[q];
    }
}

/* --- output ----------------------------------------------------------------------------------- */

static int probe_columns(const struct fsi_case *c, const struct fsi_probe *pr, char cols[][16])
{
    const char *ax[] = {"x", "y", "z"};
    const int dim = c->dim;
    int n = 0;
    switch (pr->kind) {
    case FSI_PROBE_POINT: {
        const char *pre = pr->quantity == FSI_Q_DISPLACEMENT ? "u"
                          : pr->quantity == FSI_Q_VELOCITY   ? "v"
                                                             : "x";
        for (int d = 0; d < dim; d++) {
            snprintf(cols[n++], 16, "%s_%s", pre, ax[d]);
        }
        break;
    }
    case FSI_PROBE_STRESS: {
        const char *s6[] = {"s_xx", "s_yy", "s_zz", "s_yz", "s_xz", "s_xy"};
        for (int k = 0; k < 6; k++) {
            snprintf(cols[n++], 16, "%s", s6[k]);
        }
        snprintf(cols[n++], 16, "von_mises");
        break;
    }
    case FSI_PROBE_ENERGY: {
        const char *e[] = {"kinetic", "strain", "hourglass", "external_work", "total"};
        const char *ef[] = {"kinetic", "potential", "internal", "total"};
        const bool fluid = c->bodies[pr->body].kind == FSI_BODY_FLUID;
        for (int k = 0; k < (fluid ? 4 : 5); k++) {
            snprintf(cols[n++], 16, "%s", fluid ? ef[k] : e[k]);
        }
        break;
    }
    case FSI_PROBE_PRESSURE:
        snprintf(cols[n++], 16, "p");
        break;
    case FSI_PROBE_FRONT:
        snprintf(cols[n++], 16, "front");
        break;
    case FSI_PROBE_MASS:
        snprintf(cols[n++], 16, "mass");
        break;
    case FSI_PROBE_CONTACT:
        snprintf(cols[n++], 16, "active");
        snprintf(cols[n++], 16, "candidates");
        snprintf(cols[n++], 16, "iterations");
        snprintf(cols[n++], 16, "residual");
        for (int d = 0; d < dim; d++) {
            snprintf(cols[n++], 16, "f_%s", ax[d]);
        }
        snprintf(cols[n++], 16, "max_penetration");
        snprintf(cols[n++], 16, "work");
        break;
    case FSI_PROBE_COUPLING:
        for (int d = 0; d < dim; d++) {
            snprintf(cols[n++], 16, "f_%s", ax[d]);
        }
        snprintf(cols[n++], 16, "loaded");
        snprintf(cols[n++], 16, "min_gap");
        snprintf(cols[n++], 16, "min_gap_inner");
        snprintf(cols[n++], 16, "substeps");
        snprintf(cols[n++], 16, "balance");
        break;
    case FSI_PROBE_REACTION:
        for (int d = 0; d < dim; d++) {
            snprintf(cols[n++], 16, "r_%s", ax[d]);
        }
        break;
    case FSI_PROBE_BONDS:
        snprintf(cols[n++], 16, "broken");
        snprintf(cols[n++], 16, "max_stretch");
        break;
    case FSI_PROBE_MOMENTUM:
        for (int d = 0; d < dim; d++) {
            snprintf(cols[n++], 16, "p_%s", ax[d]);
        }
        if (dim == 2) {
            snprintf(cols[n++], 16, "L_z");
        } else {
            for (int d = 0; d < 3; d++) {
                snprintf(cols[n++], 16, "L_%s", ax[d]);
            }
        }
        break;
    default:
        break;
    }
    return n;
}

static int probe_values(const struct run *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_case *c = r->c;
    if (pr->kind == FSI_PROBE_COUPLING) {
        const struct fsi_coupling_stats *cs = fsi_coupling_get_stats(c->coupling);
        int n = 0;
        for (int d = 0; d < c->dim; d++) {
            val[n++] = cs->force[d];
        }
        val[n++] = (fsi_real)cs->n_loaded;
        /* every step since the previous row (write_probes restarts the window) */
        val[n++] = isfinite(cs->window_gap) ? cs->window_gap : -1;
        val[n++] = isfinite(cs->window_gap_interior) ? cs->window_gap_interior : -1;
        val[n++] = r->substeps;
        val[n++] = cs->window_balance; /* the largest since the previous row */
        return n;
    }
    if (pr->kind == FSI_PROBE_CONTACT) {
        const struct fsi_contact_stats *cs = fsi_contact_get_stats(c->contact);
        int n = 0;
        val[n++] = (fsi_real)cs->n_active;
        val[n++] = (fsi_real)cs->n_candidates;
        val[n++] = cs->iterations;
        val[n++] = cs->residual;
        for (int d = 0; d < c->dim; d++) {
            val[n++] = cs->force[d];
        }
        val[n++] = cs->max_penetration;
        val[n++] = cs->work;
        return n;
    }
    const struct fsi_body *b = &c->bodies[pr->body];
    const struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const int f_ref = fsi_particles_find(ps, FSI_TLSPH_F_REF); /* TLSPH bodies only */
    const fsi_real *X = f_ref >= 0 ? fsi_particles_real(ps, f_ref) : NULL;
    int n = 0;
    if ((pr->kind == FSI_PROBE_POINT || pr->kind == FSI_PROBE_STRESS) && pr->particle < 0) {
        /* another rank owns the particle: this one adds zeros to the sum */
        n = pr->kind == FSI_PROBE_POINT ? dim : 7;
        for (int q = 0; q < n; q++) {
            val[q] = 0;
        }
        return n;
    }
    const size_t i = (size_t)pr->particle;
    switch (pr->kind) {
    case FSI_PROBE_POINT:
        for (int d = 0; d < dim; d++) {
            fsi_real q = pr->quantity == FSI_Q_DISPLACEMENT ? x[i * dim + d] - X[i * dim + d]
                         : pr->quantity == FSI_Q_VELOCITY   ? v[i * dim + d]
                                                            : x[i * dim + d];
            val[n++] = q;
        }
        break;
    case FSI_PROBE_STRESS: {
        const fsi_real *s = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_STRESS));
        s += i * 9;
        const int idx[6] = {0, 4, 8, 5, 2, 1};
        for (int k = 0; k < 6; k++) {
            val[n++] = s[idx[k]];
        }
        val[n++] = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_VM))[i];
        break;
    }
    case FSI_PROBE_ENERGY: {
        if (b->kind == FSI_BODY_FLUID) {
            struct fsi_wcsph_energy ef;
            fsi_wcsph_compute_energy(b->wc, &ef);
            val[n++] = ef.kinetic;
            val[n++] = ef.potential;
            val[n++] = ef.internal;
            val[n++] = ef.kinetic + ef.potential + ef.internal;
            break;
        }
        struct fsi_tlsph_energy e = {0, 0, 0};
        if (b->ul) {
            struct fsi_ulsph_energy eu;
            fsi_ulsph_compute_energy(b->ul, &eu);
            e.kinetic = eu.kinetic;
            e.strain = eu.strain;
        } else {
            fsi_tlsph_compute_energy(b->tl, &e);
        }
        val[n++] = e.kinetic;
        val[n++] = e.strain;
        val[n++] = e.hourglass;
        val[n++] = b->ext_work;
        val[n++] = e.kinetic + e.strain + e.hourglass - b->ext_work;
        break;
    }
    case FSI_PROBE_PRESSURE:
        val[n++] = fsi_wcsph_probe_pressure(b->wc, pr->point);
        break;
    case FSI_PROBE_FRONT:
        val[n++] = fsi_wcsph_front(b->wc, pr->point);
        break;
    case FSI_PROBE_MASS:
        val[n++] = fsi_wcsph_total_mass(b->wc);
        break;
    case FSI_PROBE_REACTION: {
        fsi_real r3[FSI_MAXDIM] = {0, 0, 0};
        for (fsi_idx k = 0; k < ps->n_owned; k++) {
            if (!fsi_shape_contains(&b->regions[pr->region].shape, dim, X + (size_t)k * dim,
                                    1e-9 * b->tp.dp)) {
                continue;
            }
            for (int d = 0; d < dim; d++) {
                r3[d] += b->reaction[(size_t)k * dim + d];
            }
        }
        for (int d = 0; d < dim; d++) {
            val[n++] = r3[d];
        }
        break;
    }
    case FSI_PROBE_BONDS: {
        if (b->ul) {
            const struct fsi_ulsph_stats *su = fsi_ulsph_get_stats(b->ul);
            val[n++] = (fsi_real)su->n_broken_total;
            val[n++] = su->max_stretch;
            break;
        }
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b->tl);
        val[n++] = 0.5 * (fsi_real)st->n_broken_total; /* pairs (once summed over ranks) */
        val[n++] = st->max_stretch;
        break;
    }
    case FSI_PROBE_MOMENTUM: {
        fsi_real p3[3] = {0, 0, 0}, L3[3] = {0, 0, 0};
        for (fsi_idx k = 0; k < ps->n_owned; k++) {
            const fsi_real *xk = x + (size_t)k * dim, *vk = v + (size_t)k * dim;
            fsi_real xx[3] = {xk[0], xk[1], dim == 3 ? xk[2] : 0};
            fsi_real vv[3] = {vk[0], vk[1], dim == 3 ? vk[2] : 0};
            for (int d = 0; d < 3; d++) {
                p3[d] += m[k] * vv[d];
            }
            L3[0] += m[k] * (xx[1] * vv[2] - xx[2] * vv[1]);
            L3[1] += m[k] * (xx[2] * vv[0] - xx[0] * vv[2]);
            L3[2] += m[k] * (xx[0] * vv[1] - xx[1] * vv[0]);
        }
        for (int d = 0; d < dim; d++) {
            val[n++] = p3[d];
        }
        if (dim == 2) {
            val[n++] = L3[2];
        } else {
            for (int d = 0; d < 3; d++) {
                val[n++] = L3[d];
            }
        }
        break;
    }
    default:
        break;
    }
    return n;
}

/* Open the probe files and the snapshot writer: fresh, or (@p probe_bytes non-NULL) continuing
 * a checkpointed run: probe files cut back to their length then, the snapshots then listed. */
static fsi_err open_output(struct run *r, const int64_t *probe_bytes)
{
    struct fsi_case *c = r->c;
    r->probes = fsi_malloc("probes", (size_t)c->n_probes + 1, sizeof(*r->probes));
    FSI_CHECK(r->probes, FSI_ERR_MEM, "cannot allocate probes");
    for (int k = 0; k < c->n_probes; k++) {
        char cols[16][16];
        const char *cp[16];
        int n = probe_columns(c, &c->probes[k], cols);
        for (int q = 0; q < n; q++) {
            cp[q] = cols[q];
        }
        if (c->rank != 0) {
            r->probes[k] = NULL; /* rank 0 writes the probe files */
        } else if (probe_bytes) {
            FSI_CALL(fsi_probe_file_resume(r->outdir, c->probes[k].name, n, (long)probe_bytes[k],
                                           &r->probes[k]));
        } else {
            FSI_CALL(fsi_probe_file_open(r->outdir, c->probes[k].name, n, cp, &r->probes[k]));
        }
    }
    if (c->output.snapshots) {
        FSI_CALL(fsi_snapshot_create(r->outdir, c->output.base, MPI_COMM_WORLD, &r->snap));
        if (probe_bytes) {
            struct fsi_particles *sets[64];
            const char *names[64];
            FSI_CHECK(c->n_bodies <= 64, FSI_ERR_ARG, "at most 64 bodies can be written");
            for (int k = 0; k < c->n_bodies; k++) {
                sets[k] = c->bodies[k].ps;
                names[k] = c->bodies[k].name;
            }
            FSI_CALL(fsi_snapshot_relist(r->snap, r->n_snaps, r->snap_steps, r->snap_times,
                                         c->n_bodies, sets, names));
        }
    }
    return FSI_OK;
}

/* Refresh the output-only fields of a solid body (no-op for others). */
static fsi_err solid_output(struct fsi_body *b)
{
    if (b->tl) {
        return fsi_tlsph_compute_output(b->tl);
    }
    if (b->ul) {
        return fsi_ulsph_compute_output(b->ul);
    }
    return FSI_OK;
}

static fsi_err write_probes(struct run *r)
{
    /* stress probes read the output fields: refresh them for the bodies that have one */
    for (int b = 0; b < r->c->n_bodies; b++) {
        for (int k = 0; k < r->c->n_probes; k++) {
            if (r->c->probes[k].kind == FSI_PROBE_STRESS && r->c->probes[k].body == b) {
                FSI_CALL(solid_output(&r->c->bodies[b]));
                break;
            }
        }
    }
    for (int k = 0; k < r->c->n_probes; k++) {
        fsi_real val[16];
        const int n = probe_values(r, &r->c->probes[k], val);
        if (r->c->nranks > 1 && r->c->probes[k].kind != FSI_PROBE_COUPLING) {
            /* (the coupling reduces its statistics itself) each rank holds its particles' share:
             * sums, but the largest stretch, the contact
             * sweeps, residual and penetration are maxima */
            fsi_real all[16];
            MPI_Allreduce(val, all, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
            if (r->c->probes[k].kind == FSI_PROBE_BONDS) {
                MPI_Allreduce(&val[1], &all[1], 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
            }
            if (r->c->probes[k].kind == FSI_PROBE_FRONT) {
                MPI_Allreduce(val, all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
            }
            if (r->c->probes[k].kind == FSI_PROBE_PRESSURE) { /* the Shepard sums, then p */
                const struct fsi_probe *pr = &r->c->probes[k];
                fsi_real sums[2], tot[2];
                fsi_wcsph_probe_pressure_sums(r->c->bodies[pr->body].wc, pr->point, sums);
                MPI_Allreduce(sums, tot, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
                all[0] = tot[1] > 0 ? tot[0] / tot[1] : 0.0;
            }
            if (r->c->probes[k].kind == FSI_PROBE_CONTACT) { /* sweeps, residual, penetration */
                MPI_Allreduce(&val[2], &all[2], 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
                MPI_Allreduce(&val[4 + r->c->dim], &all[4 + r->c->dim], 1, MPI_DOUBLE, MPI_MAX,
                              MPI_COMM_WORLD);
            }
            memcpy(val, all, sizeof(fsi_real) * (size_t)n);
        }
        if (r->probes[k]) {
            FSI_CALL(fsi_probe_file_row(r->probes[k], r->t, val));
        }
    }
    if (r->c->coupling) {
        fsi_coupling_reset_window(r->c->coupling);
    }
    return FSI_OK;
}

static fsi_err write_snapshot(struct run *r)
{
    struct fsi_case *c = r->c;
    if (!r->snap || r->step == r->last_snap) {
        return FSI_OK;
    }
    r->last_snap = r->step;
    struct fsi_particles *sets[64];
    const char *names[64];
    FSI_CHECK(c->n_bodies <= 64, FSI_ERR_ARG, "at most 64 bodies can be written");
    for (int k = 0; k < c->n_bodies; k++) {
        FSI_CALL(solid_output(&c->bodies[k]));
        sets[k] = c->bodies[k].ps;
        names[k] = c->bodies[k].name;
    }
    FSI_CALL(fsi_snapshot_write(r->snap, r->t, r->step, c->n_bodies, sets, names));
    if (r->n_snaps == r->cap_snaps) {
        const int cap = r->cap_snaps ? 2 * r->cap_snaps : 64;
        long *ps = fsi_realloc("snapshot list", r->snap_steps, (size_t)cap, sizeof(long));
        FSI_CHECK(ps, FSI_ERR_MEM, "cannot grow the snapshot list");
        r->snap_steps = ps;
        double *pt = fsi_realloc("snapshot list", r->snap_times, (size_t)cap, sizeof(double));
        FSI_CHECK(pt, FSI_ERR_MEM, "cannot grow the snapshot list");
        r->snap_times = pt;
        r->cap_snaps = cap;
    }
    r->snap_steps[r->n_snaps] = r->step;
    r->snap_times[r->n_snaps++] = r->t;
    return FSI_OK;
}

/* Every owned position and velocity finite, else an error naming body, particle and step. */
static fsi_err guard_finite_local(struct run *r);

/* Every rank's owned particles finite; all ranks stop together, the failing one naming the
 * particle. */
static fsi_err guard_finite(struct run *r)
{
    fsi_err e = guard_finite_local(r);
    if (r->c->nranks > 1) {
        int mine = (int)e, all = 0;
        MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        FSI_CHECK(all == FSI_OK || mine != FSI_OK, (fsi_err)all,
                  "step %ld (t = %.6e s): a non-finite state on another rank", r->step, r->t);
    }
    return e;
}

static fsi_err guard_finite_local(struct run *r)
{
    struct fsi_case *c = r->c;
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_particles *ps = c->bodies[k].ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim;
        const fsi_real *x = fsi_particles_real(ps, ps->f_x);
        const fsi_real *v = fsi_particles_real(ps, ps->f_v);
        fsi_real s = 0;
        for (size_t q = 0; q < nd; q++) {
            s += x[q] * 0 + v[q] * 0;
        }
        if (isfinite(s)) {
            continue;
        }
        for (size_t q = 0; q < nd; q++) {
            if (!isfinite(x[q]) || !isfinite(v[q])) {
                const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
                FSI_CHECK(0, FSI_ERR_NUMERIC,
                          "body '%s', particle %lld, step %ld (t = %.6e s): non-finite %s",
                          c->bodies[k].name, (long long)gid[q / ps->dim], r->step, r->t,
                          isfinite(x[q]) ? "velocity" : "position");
            }
        }
    }
    return FSI_OK;
}

/* --- progress --------------------------------------------------------------------------------- */

struct progress {
    bool tty, quiet;
    double t0, last;
    fsi_idx np;
    long step0; /* the step the timing started from */
};

static void progress_line(struct progress *pg, const struct run *r, fsi_real dt, bool final)
{
    if (pg->quiet) {
        return;
    }
    const double now = fsi_wtime();
    const double wall = now - pg->t0;
    if (!final && now - pg->last < (pg->tty ? 0.25 : 10.0)) {
        return;
    }
    pg->last = now;
    const fsi_real T = r->c->solver.end_time;
    const double frac = T > 0 ? r->t / T : 1;
    const double rate = wall > 0 ? (double)(r->step - pg->step0) * pg->np / wall : 0;
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
    char line[256];
    snprintf(line, sizeof line,
             "step %8ld  t %.5e s  dt %.3e s  %5.1f%%  %.3g particle-steps/s  ETA %.0f s", r->step,
             r->t, dt, 100 * frac, rate, eta);
    if (pg->tty) {
        printf("\r%s%s", line, final ? "\n" : "");
    } else {
        printf("%s\n", line);
    }
    fflush(stdout);
}

/* The stable step fell below 1e-9 of the first one: a blow-up that stays finite. Name the solid
 * particle with the largest acceleration (the usual culprit), or the fluid's. */
static fsi_err dt_collapse(struct run *r, fsi_real dt, fsi_real dt0)
{
    const struct fsi_case *c = r->c;
    fsi_real amax = -1;
    int kb = -1;
    fsi_idx ib = -1;
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_particles *ps = c->bodies[k].ps;
        int f = fsi_particles_find(ps, FSI_TLSPH_F_ACC);
        if (f < 0) {
            f = fsi_particles_find(ps, FSI_WCSPH_F_ACC);
        }
        if (f < 0) {
            continue;
        }
        const fsi_real *a = fsi_particles_real(ps, f);
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            fsi_real a2 = 0;
            for (int d = 0; d < ps->dim; d++) {
                a2 += a[(size_t)i * ps->dim + d] * a[(size_t)i * ps->dim + d];
            }
            if (a2 > amax) {
                amax = a2;
                kb = k;
                ib = i;
            }
        }
    }
    const fsi_gid *gid = kb >= 0 ? fsi_particles_gid(c->bodies[kb].ps, c->bodies[kb].ps->f_gid) : NULL;
    FSI_CHECK(0, FSI_ERR_NUMERIC,
              "body '%s', particle %lld, step %ld (t = %.6e s): the stable time step collapsed to "
              "%.3e s (%.1e of the first step's); largest acceleration %.3e m/s^2 there",
              kb >= 0 ? c->bodies[kb].name : "?", gid ? (long long)gid[ib] : -1LL, r->step, r->t,
              dt, dt / dt0, sqrt(fmax(amax, 0)));
}

/* Probes and snapshots due at r->t (the last step dt long), and the next times they are due. */
static fsi_err step_output(struct run *r, fsi_real *next_probe, fsi_real *next_snap, fsi_real dt)
{
    const struct fsi_case *c = r->c;
    fsi_timer_start(FSI_TIMER_OUTPUT);
    if (r->outdir &&
        (r->t >= *next_probe * (1 - 1e-9) || r->t >= c->solver.end_time * (1 - 1e-12))) {
        FSI_CALL(write_probes(r));
        while (*next_probe <= r->t * (1 + 1e-12)) {
            *next_probe += c->output.probe_interval > 0 ? c->output.probe_interval : dt;
        }
    }
    if (r->outdir && r->snap && r->t >= *next_snap * (1 - 1e-9)) {
        FSI_CALL(write_snapshot(r));
        while (*next_snap <= r->t * (1 + 1e-12)) {
            *next_snap += c->output.snapshot_interval;
        }
    }
    fsi_timer_stop(FSI_TIMER_OUTPUT);
    return FSI_OK;
}

/* --- checkpoints ------------------------------------------------------------------------------ */

_Static_assert(sizeof(long) == sizeof(int64_t), "long must be 64 bits (checkpoint counters)");

#define CK_WALLS "_coupling_walls" /* the checkpoint's set name of c->coupling_walls */

/* Everything a leapfrog step reads beyond the particle fields: the run's counters and output
 * schedule, the snapshot list, the probe files' lengths (@p probe_bytes, one per probe), each
 * body's work and constraint reactions, and the models' own state. */
static fsi_err run_state(struct run *r, struct fsi_state *s, int64_t *probe_bytes)
{
    struct fsi_case *c = r->c;
    /* the run's counters and schedules are the same on every rank (rank 0 writes the probes,
     * so its probe_bytes count) */
    FSI_CALL(fsi_state_add(s, "run", "t", FSI_S_REAL, &r->t, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "step", FSI_S_I64, &r->step, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "solid_steps", FSI_S_I64, &r->solid_steps, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "rhs_evals", FSI_S_I64, &r->rhs_evals, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "last_snap", FSI_S_I64, &r->last_snap, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "substeps", FSI_S_I32, &r->substeps, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "next_probe", FSI_S_REAL, &r->next_probe, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "next_snap", FSI_S_REAL, &r->next_snap, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "dt0", FSI_S_REAL, &r->dt0, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "snap_steps", FSI_S_I64, r->snap_steps, (size_t)r->n_snaps));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "snap_times", FSI_S_REAL, r->snap_times, (size_t)r->n_snaps));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, "run", "probe_bytes", FSI_S_I64, probe_bytes, (size_t)c->n_probes));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        char pre[FSI_NAME + 16];
        FSI_CALL(fsi_state_add(s, b->name, "ext_work", FSI_S_REAL, &b->ext_work, 1));
        FSI_CALL(fsi_state_mark(s, FSI_L_SUM)); /* of the owned particles */
        if (b->reaction) {
            FSI_CALL(fsi_state_add(s, b->name, "reaction", FSI_S_REAL, b->reaction,
                                   (size_t)b->ps->n_owned * b->ps->dim));
            FSI_CALL(fsi_state_mark_particles(s, b->name, b->ps->dim));
        }
        if (b->tl) {
            snprintf(pre, sizeof pre, "%s.tlsph", b->name);
            FSI_CALL(fsi_tlsph_state(b->tl, pre, b->name, s));
        }
        if (b->ul) {
            snprintf(pre, sizeof pre, "%s.ulsph", b->name);
            FSI_CALL(fsi_ulsph_state(b->ul, pre, s));
        }
        if (b->wc) {
            snprintf(pre, sizeof pre, "%s.wcsph", b->name);
            FSI_CALL(fsi_wcsph_state(b->wc, pre, s));
        }
    }
    if (c->contact) {
        FSI_CALL(fsi_contact_state(c->contact, "contact", s));
    }
    if (c->coupling) {
        FSI_CALL(fsi_coupling_state(c->coupling, "coupling", s));
    }
    return FSI_OK;
}

static fsi_err ck_dir(const struct run *r, char *dir, size_t n)
{
    FSI_CHECK(snprintf(dir, n, "%s/checkpoints", r->outdir) < (int)n, FSI_ERR_ARG,
              "output path too long: '%s'", r->outdir);
    FSI_CHECK(mkdir(dir, 0777) == 0 || errno == EEXIST, FSI_ERR_IO, "cannot create '%s': %s", dir,
              strerror(errno));
    return FSI_OK;
}

/* Write OUT/checkpoints/<base>_<step>.h5, point latest.h5 at it, drop the oldest beyond
 * checkpoint_keep. */
static fsi_err write_checkpoint(struct run *r)
{
    struct fsi_case *c = r->c;
    char dir[4096], path[FSI_RUN_PATH];
    FSI_CALL(ck_dir(r, dir, sizeof dir));
    FSI_CHECK(snprintf(path, sizeof path, "%s/%.*s_%08ld.h5", dir, FSI_NAME, c->output.base,
                       r->step) < (int)sizeof path,
              FSI_ERR_ARG, "checkpoint path too long in '%s'", dir);
    fsi_timer_start(FSI_TIMER_OUTPUT);
    int64_t *pb = fsi_malloc("checkpoint", (size_t)c->n_probes + 1, sizeof(int64_t));
    FSI_CHECK(pb, FSI_ERR_MEM, "cannot allocate");
    for (int k = 0; k < c->n_probes; k++) {
        pb[k] = fsi_probe_file_bytes(r->probes[k]);
    }
    struct fsi_state head = {0}, s = {0};
    fsi_checkpoint *ck = NULL;
    fsi_err e = FSI_OK;
    FSI_CALL_GOTO(fsi_state_add(&head, "run", "n_snaps", FSI_S_I32, &r->n_snaps, 1), e, out);
    FSI_CALL_GOTO(fsi_state_mark(&head, FSI_L_SAME), e, out);
    FSI_CALL_GOTO(run_state(r, &s, pb), e, out);
    FSI_CALL_GOTO(fsi_checkpoint_create(path, MPI_COMM_WORLD, r->t, r->step, &ck), e, out);
    FSI_CALL_GOTO(fsi_checkpoint_put_state(ck, &head), e, out);
    for (int k = 0; k < c->n_bodies; k++) {
        FSI_CALL_GOTO(fsi_checkpoint_put_set(ck, c->bodies[k].name, c->bodies[k].ps), e, out);
    }
    if (c->coupling_walls) {
        FSI_CALL_GOTO(fsi_checkpoint_put_set(ck, CK_WALLS, c->coupling_walls), e, out);
    }
    FSI_CALL_GOTO(fsi_checkpoint_put_state(ck, &s), e, out);
    FSI_CALL_GOTO(fsi_checkpoint_commit(&ck), e, out);
    /* latest.h5 -> this file, replaced atomically (rank 0; the others learn how it went) */
    char link[4096 + 32], tmp[4096 + 32];
    snprintf(link, sizeof link, "%s/latest.h5", dir);
    snprintf(tmp, sizeof tmp, "%s/latest.h5.tmp", dir);
    const char *leaf = strrchr(path, '/') + 1;
    int ok = 1;
    if (c->rank == 0) {
        unlink(tmp);
        ok = symlink(leaf, tmp) == 0 && rename(tmp, link) == 0;
        if (!ok) {
            fsi_err_set(FSI_ERR_IO, __FILE__, __LINE__, __func__, "cannot point '%s' at '%s': %s",
                        link, leaf, strerror(errno));
        }
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    FSI_CHECK_GOTO(ok, e, FSI_ERR_IO, out, "rank 0 could not update '%s'", link);
    const int keep = c->output.checkpoint_keep < 16 ? c->output.checkpoint_keep : 16;
    if (r->n_kept == 0 || strcmp(r->ck_kept[r->n_kept - 1], path) != 0) {
        if (r->n_kept == keep) {
            if (c->rank == 0) {
                unlink(r->ck_kept[0]);
            }
            memmove(r->ck_kept[0], r->ck_kept[1], (size_t)(keep - 1) * sizeof r->ck_kept[0]);
            r->n_kept--;
        }
        snprintf(r->ck_kept[r->n_kept++], sizeof r->ck_kept[0], "%s", path);
    }
    snprintf(r->ck_last, sizeof r->ck_last, "%s", path);
    r->ck_wall = fsi_wtime();
out:
    fsi_checkpoint_close(&ck);
    fsi_state_free(&head);
    fsi_state_free(&s);
    fsi_free(pb);
    fsi_timer_stop(FSI_TIMER_OUTPUT);
    return e;
}

/* Read the checkpoint @p path into the case built from the same deck (after its initial force
 * evaluation, so every model has its lists and sizes). @p probe_bytes receives the probe files'
 * lengths to resume them (fsi_malloc'ed). */
static fsi_err read_checkpoint(struct run *r, const char *path, int64_t **probe_bytes)
{
    struct fsi_case *c = r->c;
    fsi_checkpoint *ck = NULL;
    struct fsi_state head = {0}, s = {0};
    int n_snaps = 0;
    fsi_err e = FSI_OK;
    int64_t *pb = fsi_malloc("checkpoint", (size_t)c->n_probes + 1, sizeof(int64_t));
    FSI_CHECK(pb, FSI_ERR_MEM, "cannot allocate");
    FSI_CALL_GOTO(fsi_checkpoint_open(path, MPI_COMM_WORLD, &ck, NULL, NULL), e, out);
    FSI_CALL_GOTO(fsi_state_add(&head, "run", "n_snaps", FSI_S_I32, &n_snaps, 1), e, out);
    FSI_CALL_GOTO(fsi_state_mark(&head, FSI_L_SAME), e, out);
    FSI_CALL_GOTO(fsi_checkpoint_get_state(ck, &head), e, out);
    FSI_CHECK_GOTO(n_snaps >= 0, e, FSI_ERR_IO, out, "%s: %d snapshots listed", path, n_snaps);
    if (n_snaps > 0) {
        r->snap_steps = fsi_malloc("snapshot list", (size_t)n_snaps, sizeof(long));
        r->snap_times = fsi_malloc("snapshot list", (size_t)n_snaps, sizeof(double));
        FSI_CHECK_GOTO(r->snap_steps && r->snap_times, e, FSI_ERR_MEM, out, "cannot allocate");
        r->cap_snaps = n_snaps;
    }
    r->n_snaps = n_snaps;
    for (int k = 0; k < c->n_bodies; k++) {
        /* a fluid's and its walls' particles change ranks: their rows come as written (or an
         * even share on another rank count); a solid's owners are fixed by the deck */
        const struct fsi_body *b = &c->bodies[k];
        if (b->kind == FSI_BODY_FLUID || b->kind == FSI_BODY_WALL) {
            FSI_CALL_GOTO(fsi_checkpoint_get_set_moving(ck, b->name, b->ps), e, out);
        } else {
            FSI_CALL_GOTO(fsi_checkpoint_get_set(ck, b->name, b->ps), e, out);
        }
    }
    if (c->coupling_walls) {
        FSI_CALL_GOTO(fsi_checkpoint_get_set(ck, CK_WALLS, c->coupling_walls), e, out);
    }
    FSI_CALL_GOTO(run_state(r, &s, pb), e, out);
    FSI_CALL_GOTO(fsi_checkpoint_get_state(ck, &s), e, out);
    if (c->coupling) {
        fsi_coupling_restored(c->coupling);
    }
    if (c->contact && fsi_checkpoint_redistributed(ck)) { /* pinballs of the restored bonds */
        FSI_CALL_GOTO(fsi_contact_restored(c->contact), e, out);
    }
    for (int k = 0; k < c->n_bodies; k++) {
        fsi_ulsph_invalidate_lists(c->bodies[k].ul); /* NULL-safe; its rows are in gid order */
        if (c->bodies[k].wc) {
            FSI_CALL_GOTO(fsi_wcsph_restore_lists(c->bodies[k].wc, fsi_checkpoint_redistributed(ck)),
                          e, out);
        }
    }
    *probe_bytes = pb;
    pb = NULL;
out:
    fsi_checkpoint_close(&ck);
    fsi_state_free(&head);
    fsi_state_free(&s);
    fsi_free(pb);
    return e;
}

/* End of a step: a checkpoint when one is due (every checkpoint_steps steps, every
 * checkpoint_wall seconds, or a signal arrived; ranks agree), then stop after a signal.
 * @p can_write: false for the ARKODE integrators, which stop without one. */
static fsi_err step_checkpoint(struct run *r, bool can_write)
{
    const struct fsi_case *c = r->c;
    const struct fsi_run_opts *o = r->o;
    int v[2] = {o && o->stop ? (int)*o->stop : 0, 0}, all[2];
    if (c->output.checkpoint_steps > 0 && r->step % c->output.checkpoint_steps == 0) {
        v[1] = 1;
    }
    if (c->output.checkpoint_wall > 0 && fsi_wtime() - r->ck_wall >= c->output.checkpoint_wall) {
        v[1] = 1;
    }
    all[0] = v[0];
    all[1] = v[1];
    if (c->nranks > 1) { /* the ranks decide together (one signalled rank stops them all) */
        FSI_CHECK(MPI_Allreduce(v, all, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD) == MPI_SUCCESS,
                  FSI_ERR_MPI, "MPI_Allreduce failed");
    }
    if ((all[0] || all[1]) && can_write && r->outdir) {
        FSI_CALL(write_checkpoint(r));
    }
    FSI_CHECK(!all[0], FSI_ERR_INTERRUPTED, "stopped by signal %d at step %ld (t = %.6e s)%s%s",
              all[0], r->step, r->t,
              can_write && r->outdir ? "; checkpoint " : "",
              can_write && r->outdir ? r->ck_last
                                     : " without a checkpoint (ARKODE integrators write none)");
    return FSI_OK;
}

/* --- leapfrog --------------------------------------------------------------------------------- */

/* Decomposed bodies: bring the ghosts' positions and velocities (after each drift), or every
 * halo field (@p all: at the start and after a restart). */
static fsi_err halo_update(struct fsi_case *c, bool all)
{
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (!b->halo) {
            continue;
        }
        if (all) {
            FSI_CALL(fsi_halo_forward_fields(b->halo, b->ps));
        } else {
            FSI_CALL(fsi_halo_forward(b->halo, fsi_particles_real(b->ps, b->ps->f_x), b->ps->dim,
                                      sizeof(fsi_real)));
            FSI_CALL(fsi_halo_forward(b->halo, fsi_particles_real(b->ps, b->ps->f_v), b->ps->dim,
                                      sizeof(fsi_real)));
        }
    }
    return FSI_OK;
}

/* Half kick of every solid, v += h/2 a, then the constrained velocities at time @p t_after;
 * @p work: first add the half step's external work with the velocities before the kick. */
static void solids_kick(struct fsi_case *c, fsi_real h, fsi_real t_after, bool work)
{
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (!fsi_body_is_solid(b)) {
            continue;
        }
        struct fsi_particles *ps = b->ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim;
        fsi_real *v = fsi_particles_real(ps, ps->f_v);
        const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_ACC));
        if (work) {
            b->ext_work += 0.5 * h * ext_power(b); /* v is still v(n+1/2) here */
        }
        for (size_t q = 0; q < nd; q++) {
            v[q] += 0.5 * h * a[q];
        }
        constrain_velocity(b, t_after);
    }
}

/* One leapfrog step of length h of every solid from time t: kick, contact, drift, forces at
 * t + h, kick (the fluid's coupling force is held). */
static fsi_err solid_step(struct run *r, fsi_real t, fsi_real h)
{
    struct fsi_case *c = r->c;
    fsi_timer_start(FSI_TIMER_INTEGRATE);
    solids_kick(c, h, t + 0.5 * h, false);
    /* contact acts on the half-step velocities so that the drift ends with no gap closed
     * beyond contact (contact/contact.h) */
    if (c->contact) {
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        fsi_timer_start(FSI_TIMER_CONTACT);
        FSI_CALL(fsi_contact_enforce(c->contact, h));
        fsi_timer_stop(FSI_TIMER_CONTACT);
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        fsi_contact_advance(c->contact, h);
    }
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (!fsi_body_is_solid(b)) {
            continue;
        }
        struct fsi_particles *ps = b->ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim;
        fsi_real *x = fsi_particles_real(ps, ps->f_x);
        const fsi_real *v = fsi_particles_real(ps, ps->f_v);
        for (size_t q = 0; q < nd; q++) {
            x[q] += h * v[q];
        }
        b->ext_work += 0.5 * h * ext_power(b);
    }
    fsi_timer_stop(FSI_TIMER_INTEGRATE);
    FSI_CALL(halo_update(c, false));
    r->solid_steps++;
    FSI_CALL(compute_forces(r, t + h, h, FORCES_SOLIDS));
    fsi_timer_start(FSI_TIMER_INTEGRATE);
    solids_kick(c, h, t + h, true);
    fsi_timer_stop(FSI_TIMER_INTEGRATE);
    return FSI_OK;
}

/* The coupling force of the fluid's last rate evaluation, handed to the solids (pinball: the
 * statistics of the last constraint, whose impulses the solids already carry). */
static fsi_err coupling_gather(struct fsi_case *c)
{
    if (!c->coupling) {
        return FSI_OK;
    }
    const struct fsi_body *fb = &c->bodies[c->fluid_body];
    return fsi_coupling_gather(c->coupling, fsi_particles_real(fb->ps, fb->ps->f_x),
                               fsi_wcsph_get_nlist(fb->wc, FSI_WCSPH_LIST_FW));
}

/* A step of length dt: the fluids by the symplectic predictor-corrector, the solids by k leapfrog
 * substeps of dt/k inside it (k = 1 without coupling; coupling/coupling.h). */
static fsi_err run_leapfrog(struct run *r, long max_steps, struct progress *pg)
{
    struct fsi_case *c = r->c;
    const fsi_real T = c->solver.end_time;
    fsi_real dt = 0;
    bool fluids = false, solids = false;
    for (int k = 0; k < c->n_bodies; k++) {
        fluids = fluids || c->bodies[k].kind == FSI_BODY_FLUID;
        solids = solids || fsi_body_is_solid(&c->bodies[k]);
    }
    while (r->t < T * (1 - 1e-12) && (max_steps <= 0 || r->step < max_steps)) {
        FSI_CHECK(r->step < c->solver.max_steps, FSI_ERR_NUMERIC,
                  "max_steps = %ld reached at t = %.6e s", c->solver.max_steps, r->t);
        fsi_real dt_s, dt_f;
        dt = fsi_case_stable_dt_parts(c, &dt_s, &dt_f);
        int k_sub = 1;
        if (c->coupling) {
            k_sub = fsi_coupling_substeps(c->coupling, dt_f, dt_s, &dt);
        }
        if (r->step == 0) {
            r->dt0 = dt;
        }
        if (!(dt > 1e-9 * r->dt0)) {
            return dt_collapse(r, dt, r->dt0);
        }
        if (r->t + dt > T) {
            dt = T - r->t;
        }
        r->substeps = k_sub;
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].kind == FSI_BODY_FLUID) {
                fluid_predict(&c->bodies[k], dt);
            }
        }
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (c->coupling) {
            fsi_coupling_begin(c->coupling);
        }
        const fsi_real h = dt / k_sub;
        for (int s = 0; solids && s < k_sub; s++) {
            FSI_CALL(solid_step(r, r->t + s * h, h));
        }
        if (fluids) {
            if (c->coupling) {
                FSI_CALL(fsi_coupling_sync(c->coupling, dt, 0.5)); /* the solids at mid-step */
            }
            FSI_CALL(compute_forces(r, r->t + 0.5 * dt, dt, FORCES_FLUIDS));
            fsi_timer_start(FSI_TIMER_INTEGRATE);
            for (int k = 0; k < c->n_bodies; k++) {
                if (c->bodies[k].kind == FSI_BODY_FLUID) {
                    fluid_correct(&c->bodies[k], dt);
                }
            }
            if (c->coupling) { /* pinball: the fluid's end velocities against the solids */
                fsi_timer_stop(FSI_TIMER_INTEGRATE);
                fsi_timer_start(FSI_TIMER_CONTACT);
                FSI_CALL(fsi_coupling_constrain(c->coupling, dt));
                fsi_timer_stop(FSI_TIMER_CONTACT);
                fsi_timer_start(FSI_TIMER_INTEGRATE);
            }
            for (int k = 0; k < c->n_bodies; k++) {
                if (c->bodies[k].kind == FSI_BODY_FLUID) {
                    fluid_drift(&c->bodies[k], dt);
                }
            }
            fsi_timer_stop(FSI_TIMER_INTEGRATE);
        }
        r->t += dt;
        r->step++;
        if (fluids) {
            if (c->coupling) {
                FSI_CALL(fsi_coupling_sync(c->coupling, dt, 1.0)); /* the solids now */
            }
            FSI_CALL(compute_forces(r, r->t, dt, FORCES_FLUIDS));
            FSI_CALL(coupling_gather(c)); /* the force the solids carry through the next step */
        }
        fsi_err e = guard_finite(r);
        if (e != FSI_OK) {
            fsi_err e2 = write_snapshot(r); /* the state that failed, for inspection */
            (void)e2;
            return e;
        }
        FSI_CALL(step_output(r, &r->next_probe, &r->next_snap, dt));
        progress_line(pg, r, dt, false);
        FSI_CALL(step_checkpoint(r, true));
    }
    progress_line(pg, r, dt, true);
    return FSI_OK;
}

/* --- ARKODE ERKStep --------------------------------------------------------------------------- */

static void unpack(struct fsi_case *c, const sunrealtype *y)
{
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_particles *ps = c->bodies[k].ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim;
        memcpy(fsi_particles_real(ps, ps->f_x), y + off, nd * sizeof(fsi_real));
        memcpy(fsi_particles_real(ps, ps->f_v), y + off + nd, nd * sizeof(fsi_real));
        off += 2 * nd;
    }
}

static int erk_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    struct run *r = user;
    struct fsi_case *c = r->c;
    unpack(c, N_VGetArrayPointer(y));
    for (int k = 0; k < c->n_bodies; k++) {
        constrain_velocity(&c->bodies[k], t);
    }
    if (compute_forces(r, t, 0, FORCES_ALL) != FSI_OK) {
        return -1; /* unrecoverable: the message stays recorded */
    }
    sunrealtype *yd = N_VGetArrayPointer(ydot);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_particles *ps = c->bodies[k].ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim;
        memcpy(yd + off, fsi_particles_real(ps, ps->f_v), nd * sizeof(fsi_real));
        memcpy(yd + off + nd, fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_ACC)),
               nd * sizeof(fsi_real));
        off += 2 * nd;
    }
    return 0;
}

static fsi_err run_arkode(struct run *r, long max_steps, struct progress *pg)
{
    struct fsi_case *c = r->c;
    size_t ny = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        ny += 2 * (size_t)c->bodies[k].ps->n_owned * c->dim;
    }
    SUNContext ctx = NULL;
    FSI_CHECK(SUNContext_Create(&(MPI_Comm){MPI_COMM_WORLD}, &ctx) == 0, FSI_ERR_SUNDIALS,
              "SUNContext_Create failed");
    fsi_err e = FSI_OK;
    void *mem = NULL;
    N_Vector atol = NULL;
    N_Vector y = N_VNew_Serial((sunindextype)ny, ctx);
    FSI_CHECK_GOTO(y, e, FSI_ERR_SUNDIALS, out, "cannot allocate the ARKODE state");
    {
        sunrealtype *yp = N_VGetArrayPointer(y);
        size_t off = 0;
        for (int k = 0; k < c->n_bodies; k++) {
            struct fsi_particles *ps = c->bodies[k].ps;
            const size_t nd = (size_t)ps->n_owned * ps->dim;
            memcpy(yp + off, fsi_particles_real(ps, ps->f_x), nd * sizeof(fsi_real));
            memcpy(yp + off + nd, fsi_particles_real(ps, ps->f_v), nd * sizeof(fsi_real));
            off += 2 * nd;
        }
    }
    mem = ERKStepCreate(erk_rhs, 0.0, y, ctx);
    FSI_CHECK_GOTO(mem, e, FSI_ERR_SUNDIALS, out, "ERKStepCreate failed");
    static const ARKODE_ERKTableID tables[] = {ARKODE_HEUN_EULER_2_1_2,
                                               ARKODE_BOGACKI_SHAMPINE_4_2_3,
                                               ARKODE_ZONNEVELD_5_3_4, ARKODE_CASH_KARP_6_4_5};
    FSI_CHECK_GOTO(ERKStepSetTableNum(mem, tables[c->solver.order - 2]) == ARK_SUCCESS &&

                       ERKStepSetUserData(mem, r) == ARK_SUCCESS &&
                       ERKStepSetMaxNumSteps(mem, -1) == ARK_SUCCESS &&
                       ERKStepSetStopTime(mem, c->solver.end_time) == ARK_SUCCESS,
                   e, FSI_ERR_SUNDIALS, out, "ERKStep configuration failed");
    /* absolute tolerances: the deck's scalar, or per component rtol dp for positions and
     * rtol 0.01 c0 for velocities (the velocity of a 1% strain wave), so that components that
     * are near zero do not force tiny steps */
    if (c->solver.atol > 0) {
        FSI_CHECK_GOTO(ERKStepSStolerances(mem, c->solver.rtol, c->solver.atol) == ARK_SUCCESS, e,
                       FSI_ERR_SUNDIALS, out, "ERKStepSStolerances failed");
    } else {
        atol = N_VClone(y);
        FSI_CHECK_GOTO(atol, e, FSI_ERR_SUNDIALS, out, "cannot allocate tolerances");
        sunrealtype *ap = N_VGetArrayPointer(atol);
        size_t off = 0;
        for (int k = 0; k < c->n_bodies; k++) {
            const struct fsi_body *b = &c->bodies[k];
            const size_t nd = (size_t)b->ps->n_owned * b->ps->dim;
            for (size_t q = 0; q < nd; q++) {
                ap[off + q] = c->solver.rtol * b->dp;
                ap[off + nd + q] = c->solver.rtol * 0.01 * b->tp.mat.c0;
            }
            off += 2 * nd;
        }
        FSI_CHECK_GOTO(ERKStepSVtolerances(mem, c->solver.rtol, atol) == ARK_SUCCESS, e,
                       FSI_ERR_SUNDIALS, out, "ERKStepSVtolerances failed");
    }
    /* explicit RK on an elastic body is stability-limited: cap the step at a few times the
     * leapfrog CFL step so the controller does not waste rejected steps finding it */
    FSI_CHECK_GOTO(ERKStepSetMaxStep(mem, 4 * fsi_case_stable_dt(c)) == ARK_SUCCESS, e,
                   FSI_ERR_SUNDIALS, out, "ERKStepSetMaxStep failed");
    fsi_real next_probe = c->output.probe_interval, next_snap = c->output.snapshot_interval;
    sunrealtype tret = 0;
    while (r->t < c->solver.end_time * (1 - 1e-12) && (max_steps <= 0 || r->step < max_steps)) {
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        int flag = ERKStepEvolve(mem, c->solver.end_time, y, &tret, ARK_ONE_STEP);
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (flag < 0) {
            FSI_CALL_GOTO(guard_finite(r), e, out);
            FSI_CHECK_GOTO(0, e, FSI_ERR_SUNDIALS, out,
                           "ERKStepEvolve failed with flag %d at t = %.6e s", flag, tret);
        }
        sunrealtype hlast = 0;
        ERKStepGetLastStep(mem, &hlast);
        /* work of external forces over the accepted step, with the end-of-step state */
        r->t = tret;
        r->step++;
        unpack(c, N_VGetArrayPointer(y));
        FSI_CALL_GOTO(compute_forces(r, r->t, 0, FORCES_ALL), e, out);
        for (int k = 0; k < c->n_bodies; k++) {
            c->bodies[k].ext_work += hlast * ext_power(&c->bodies[k]);
        }
        FSI_CALL_GOTO(guard_finite(r), e, out);
        FSI_CALL_GOTO(step_output(r, &next_probe, &next_snap, hlast), e, out);
        progress_line(pg, r, hlast, false);
        FSI_CALL_GOTO(step_checkpoint(r, false), e, out);
    }
    progress_line(pg, r, 0, true);
out:
    if (mem) {
        ERKStepFree(&mem);
    }
    if (y) {
        N_VDestroy(y);
    }
    if (atol) {
        N_VDestroy(atol);
    }
    SUNContext_Free(&ctx);
    return e;
}

/* --- ARKODE MRIStep: the fluid slow, the solids fast ------------------------------------------ */

/* The MRIStep state y: per fluid x, v, rho; per solid x, v (mri_block). The slow right-hand side
 * is the fluid's rates with the solids as walls where they are (x, v; no wall acceleration), and
 * for the solids' velocities the fluid's force / m; the fast one is the solids' own forces (and
 * nothing for the fluid). The inner stepper integrates the fast partition plus MRIStep's
 * polynomial forcing: the solids by leapfrog substeps of their stable step with m r_v(t) added to
 * fext (apply_loads), the fluid's components by the exact integral of their forcing. */
static void mri_state(struct fsi_case *c, sunrealtype *y, bool to_particles)
{
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (!mri_block(b)) {
            continue;
        }
        struct fsi_particles *ps = b->ps;
        const size_t nd = (size_t)ps->n_owned * ps->dim, n = (size_t)ps->n_owned;
        fsi_real *f[3] = {fsi_particles_real(ps, ps->f_x), fsi_particles_real(ps, ps->f_v),
                          b->kind == FSI_BODY_FLUID
                              ? fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_RHO))
                              : NULL};
        const size_t len[3] = {nd, nd, b->kind == FSI_BODY_FLUID ? n : 0};
        for (int q = 0; q < 3; q++) {
            if (len[q] == 0) {
                continue;
            }
            if (to_particles) {
                memcpy(f[q], y + off, len[q] * sizeof(fsi_real));
            } else {
                memcpy(y + off, f[q], len[q] * sizeof(fsi_real));
            }
            off += len[q];
        }
    }
}

static int mri_slow(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    struct run *r = user;
    struct fsi_case *c = r->c;
    mri_state(c, N_VGetArrayPointer(y), true);
    /* the solids as they are, at rest in acceleration */
    if (fsi_coupling_sync(c->coupling, 0, 1) != FSI_OK ||
        compute_forces(r, t, 0, FORCES_FLUIDS) != FSI_OK) {
        return -1;
    }
    if (coupling_gather(c) != FSI_OK) {
        return -1;
    }
    sunrealtype *yd = N_VGetArrayPointer(ydot);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (!mri_block(b)) {
            continue;
        }
        struct fsi_particles *ps = b->ps;
        const int dim = ps->dim;
        const size_t nd = (size_t)ps->n_owned * dim, n = (size_t)ps->n_owned;
        if (b->kind == FSI_BODY_FLUID) {
            memcpy(yd + off, fsi_particles_real(ps, ps->f_v), nd * sizeof(fsi_real));
            memcpy(yd + off + nd, fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_ACC)),
                   nd * sizeof(fsi_real));
            memcpy(yd + off + 2 * nd,
                   fsi_particles_real(ps, fsi_particles_find(ps, FSI_WCSPH_F_DRHO)),
                   n * sizeof(fsi_real));
            off += 2 * nd + n;
            continue;
        }
        memset(yd + off, 0, nd * sizeof(fsi_real)); /* x' belongs to the fast partition */
        memset(yd + off + nd, 0, nd * sizeof(fsi_real));
        if (b->coupling_id >= 0) { /* the fluid's force (no acoustic response: MRI is not lagged) */
            const fsi_real *m = fsi_particles_real(ps, ps->f_m);
            const fsi_real *fc = fsi_coupling_force(c->coupling, b->coupling_id);
            for (size_t q = 0; q < nd; q++) {
                yd[off + nd + q] = fc[q] / m[q / dim];
            }
        }
        off += 2 * nd;
    }
    return 0;
}

static int mri_evolve(MRIStepInnerStepper stepper, sunrealtype t0, sunrealtype tout, N_Vector y)
{
    void *content = NULL;
    if (MRIStepInnerStepper_GetContent(stepper, &content) != ARK_SUCCESS) {
        return -1;
    }
    struct mri *m = content;
    struct run *r = m->r;
    struct fsi_case *c = r->c;
    if (MRIStepInnerStepper_GetForcingData(stepper, &m->tshift, &m->tscale, &m->forcing,
                                           &m->nforcing) != ARK_SUCCESS) {
        return -1;
    }
    sunrealtype *yp = N_VGetArrayPointer(y);
    /* the fluid's components: y += integral of the forcing over [t0, tout] */
    size_t off = 0;
    const sunrealtype u0 = (t0 - m->tshift) / m->tscale, u1 = (tout - m->tshift) / m->tscale;
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        const size_t len = mri_block(b);
        if (b->kind == FSI_BODY_FLUID) {
            sunrealtype p0 = u0, p1 = u1;
            for (int j = 0; j < m->nforcing; j++) {
                const sunrealtype w = m->tscale * (p1 - p0) / (j + 1);
                const sunrealtype *F = N_VGetArrayPointer(m->forcing[j]);
                for (size_t q = 0; q < len; q++) {
                    yp[off + q] += w * F[off + q];
                }
                p0 *= u0;
                p1 *= u1;
            }
        }
        off += len;
    }
    /* the solids: leapfrog substeps with the forcing in fext */
    mri_state(c, yp, true);
    fsi_real ds, df;
    fsi_case_stable_dt_parts(c, &ds, &df);
    const sunrealtype span = tout - t0;
    const long ns = span > 0 ? (long)ceil(span / ds * (1 - 1e-12)) : 0;
    if (ns > 0) {
        const fsi_real h = span / (fsi_real)ns;
        if (compute_forces(r, t0, 0, FORCES_SOLIDS) != FSI_OK) {
            m->nforcing = 0;
            return -1;
        }
        for (long s = 0; s < ns; s++) {
            if (solid_step(r, t0 + s * h, h) != FSI_OK) {
                m->nforcing = 0;
                return -1;
            }
        }
        r->substeps = (int)ns;
    }
    m->nforcing = 0;
    /* the solids' new state into y (the fluid's blocks are already there) */
    off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        const size_t len = mri_block(b);
        if (fsi_body_is_solid(b)) {
            struct fsi_particles *ps = b->ps;
            const size_t nd = (size_t)ps->n_owned * ps->dim;
            memcpy(yp + off, fsi_particles_real(ps, ps->f_x), nd * sizeof(fsi_real));
            memcpy(yp + off + nd, fsi_particles_real(ps, ps->f_v), nd * sizeof(fsi_real));
        }
        off += len;
    }
    return 0;
}

/* The fast partition's right-hand side (solids x' = v, v' = own forces / m; fluid 0). */
static int mri_fast_rhs(MRIStepInnerStepper stepper, sunrealtype t, N_Vector y, N_Vector f,
                        int mode)
{
    (void)mode;
    void *content = NULL;
    if (MRIStepInnerStepper_GetContent(stepper, &content) != ARK_SUCCESS) {
        return -1;
    }
    struct mri *m = content;
    struct run *r = m->r;
    struct fsi_case *c = r->c;
    mri_state(c, N_VGetArrayPointer(y), true);
    if (compute_forces(r, t, 0, FORCES_SOLIDS) != FSI_OK) {
        return -1;
    }
    sunrealtype *fp = N_VGetArrayPointer(f);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        const size_t len = mri_block(b);
        memset(fp + off, 0, len * sizeof(fsi_real));
        if (fsi_body_is_solid(b)) {
            struct fsi_particles *ps = b->ps;
            const size_t nd = (size_t)ps->n_owned * ps->dim;
            memcpy(fp + off, fsi_particles_real(ps, ps->f_v), nd * sizeof(fsi_real));
            memcpy(fp + off + nd, fsi_particles_real(ps, fsi_particles_find(ps, FSI_TLSPH_F_ACC)),
                   nd * sizeof(fsi_real));
        }
        off += len;
    }
    return 0;
}

static int mri_reset(MRIStepInnerStepper stepper, sunrealtype tR, N_Vector yR)
{
    (void)stepper;
    (void)tR;
    (void)yR;
    return 0; /* the inner stepper keeps no state of its own */
}

/* Fixed slow steps of the fluid's stable step (MRI-GARK ERK33a, third order); the solids
 * sub-stepped inside each slow stage by mri_evolve. */
static fsi_err run_mri(struct run *r, long max_steps, struct progress *pg)
{
    struct fsi_case *c = r->c;
    size_t ny = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        ny += mri_block(&c->bodies[k]);
    }
    SUNContext ctx = NULL;
    FSI_CHECK(SUNContext_Create(&(MPI_Comm){MPI_COMM_WORLD}, &ctx) == 0, FSI_ERR_SUNDIALS,
              "SUNContext_Create failed");
    fsi_err e = FSI_OK;
    void *mem = NULL;
    MRIStepInnerStepper inner = NULL;
    struct mri m = {.r = r};
    N_Vector y = N_VNew_Serial((sunindextype)ny, ctx);
    FSI_CHECK_GOTO(y, e, FSI_ERR_SUNDIALS, out, "cannot allocate the MRIStep state");
    mri_state(c, N_VGetArrayPointer(y), false);
    FSI_CHECK_GOTO(MRIStepInnerStepper_Create(ctx, &inner) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetContent(inner, &m) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetEvolveFn(inner, mri_evolve) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetFullRhsFn(inner, mri_fast_rhs) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetResetFn(inner, mri_reset) == ARK_SUCCESS,
                   e, FSI_ERR_SUNDIALS, out, "cannot create the MRIStep inner stepper");
    r->mri = &m;
    mem = MRIStepCreate(mri_slow, NULL, 0.0, y, inner, ctx);
    FSI_CHECK_GOTO(mem, e, FSI_ERR_SUNDIALS, out, "MRIStepCreate failed");
    FSI_CHECK_GOTO(MRIStepSetUserData(mem, r) == ARK_SUCCESS &&
                       MRIStepSetMaxNumSteps(mem, -1) == ARK_SUCCESS &&
                       MRIStepSetStopTime(mem, c->solver.end_time) == ARK_SUCCESS,
                   e, FSI_ERR_SUNDIALS, out, "MRIStep configuration failed");
    fsi_real next_probe = c->output.probe_interval, next_snap = c->output.snapshot_interval;
    sunrealtype tret = 0;
    fsi_real dt = 0;
    while (r->t < c->solver.end_time * (1 - 1e-12) && (max_steps <= 0 || r->step < max_steps)) {
        fsi_real ds, df;
        fsi_case_stable_dt_parts(c, &ds, &df);
        dt = fmin(df, c->solver.end_time - r->t);
        FSI_CHECK_GOTO(MRIStepSetFixedStep(mem, dt) == ARK_SUCCESS, e, FSI_ERR_SUNDIALS, out,
                       "MRIStepSetFixedStep failed");
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        int flag = MRIStepEvolve(mem, c->solver.end_time, y, &tret, ARK_ONE_STEP);
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (flag < 0) {
            FSI_CALL_GOTO(guard_finite(r), e, out);
            FSI_CHECK_GOTO(0, e, FSI_ERR_SUNDIALS, out,
                           "MRIStepEvolve failed with flag %d at t = %.6e s", flag, tret);
        }
        r->t = tret;
        r->step++;
        mri_state(c, N_VGetArrayPointer(y), true); /* probes read the particles */
        FSI_CALL_GOTO(guard_finite(r), e, out);
        FSI_CALL_GOTO(step_output(r, &next_probe, &next_snap, dt), e, out);
        FSI_CALL_GOTO(step_checkpoint(r, false), e, out);
        progress_line(pg, r, dt, false);
    }
    progress_line(pg, r, dt, true);
out:
    r->mri = NULL;
    if (mem) {
        MRIStepFree(&mem);
    }
    if (inner) {
        MRIStepInnerStepper_Free(&inner);
    }
    if (y) {
        N_VDestroy(y);
    }
    SUNContext_Free(&ctx);
    return e;
}

fsi_err fsi_run(struct fsi_case *c, const struct fsi_run_opts *o, struct fsi_run_stats *st)
{
    FSI_CHECK(c && o, FSI_ERR_ARG, "NULL case or options");
    const char *outdir = o->outdir;
    const long max_steps = o->max_steps;
    struct run r = {.c = c,
                    .outdir = outdir,
                    .last_snap = -1,
                    .o = o,
                    .next_probe = c->output.probe_interval,
                    .next_snap = c->output.snapshot_interval,
                    .ck_wall = fsi_wtime()};
    struct progress pg = {.tty = isatty(STDOUT_FILENO),
                          .quiet = o->quiet || c->rank != 0,
                          .np = fsi_case_particles(c)};
    fsi_err e = FSI_OK;
    int64_t *probe_bytes = NULL;
    if (o->restart) {
        FSI_CHECK(c->solver.integrator == FSI_INT_LEAPFROG, FSI_ERR_CONFIG,
                  "--restart %s: restarts need solver.integrator: leapfrog", o->restart);
    }
    for (int k = 0; k < c->n_bodies; k++) {
        if (fsi_body_is_solid(&c->bodies[k])) {
            constrain_velocity(&c->bodies[k], 0);
        }
    }
    FSI_CALL(halo_update(c, true));
    if (c->coupling) { /* the solids start under the fluid's initial load */
        FSI_CALL_GOTO(compute_forces(&r, 0, fsi_case_stable_dt(c), FORCES_FLUIDS), e, out);
        FSI_CALL_GOTO(coupling_gather(c), e, out);
    }
    FSI_CALL_GOTO(compute_forces(&r, 0, fsi_case_stable_dt(c), FORCES_ALL), e, out);
    if (o->restart) {
        /* everything the initial evaluation computed is replaced by the checkpoint's state */
        e = read_checkpoint(&r, o->restart, &probe_bytes);
        if (e != FSI_OK) {
            char msg[2048];
            snprintf(msg, sizeof msg, "%s", fsi_err_first());
            fsi_err_clear();
            FSI_CHECK(0, FSI_ERR_CONFIG, "--restart %s: %s", o->restart, msg);
        }
        FSI_CALL_GOTO(halo_update(c, true), e, out); /* checkpoints hold owned particles */
        if (!o->quiet && c->rank == 0) {
            printf("sphfsi: restarted from %s at step %ld, t = %.6e s\n", o->restart, r.step,
                   r.t);
        }
    }
    if (outdir) {
        FSI_CALL_GOTO(open_output(&r, probe_bytes), e, out);
        if (!o->restart) {
            FSI_CALL_GOTO(write_probes(&r), e, out);
            FSI_CALL_GOTO(write_snapshot(&r), e, out);
        }
    }
    const long step0 = r.step;
    pg.step0 = step0;
    pg.t0 = pg.last = fsi_wtime();
    if (c->solver.integrator == FSI_INT_ARKODE_ERK) {
        FSI_CALL_GOTO(run_arkode(&r, max_steps, &pg), e, out);
    } else if (c->solver.integrator == FSI_INT_ARKODE_MRI) {
        FSI_CALL_GOTO(run_mri(&r, max_steps, &pg), e, out);
    } else {
        e = run_leapfrog(&r, max_steps, &pg);
        if (e == FSI_ERR_NUMERIC && outdir) {
            /* a located failure (body, particle, step): the state it happened in, for
             * inspection, after the probes' last rows (the message stays the one to read) */
            char msg[2048];
            snprintf(msg, sizeof msg, "%s", fsi_err_message());
            if (write_snapshot(&r) != FSI_OK) {
                fsi_err_clear(); /* keep the failure's own message */
                fsi_err_set(e, __FILE__, __LINE__, __func__, "%s", msg);
            }
        }
        if (e != FSI_OK) {
            goto out;
        }
    }
    double wall = fsi_wtime() - pg.t0;
    if (outdir && r.snap) {
        FSI_CALL_GOTO(write_snapshot(&r), e, out); /* the final state, always */
    }
    if (st) {
        st->steps = r.step;
        st->t_end = r.t;
        st->wall = wall;
        st->rhs_evals = r.rhs_evals;
        st->t0_step = step0;
        st->particle_steps_per_s = wall > 0 ? (double)(r.step - step0) * pg.np / wall : 0;
    }
out:
    if (st) {
        snprintf(st->checkpoint, sizeof st->checkpoint, "%s", r.ck_last);
        if (e != FSI_OK) {
            st->steps = r.step;
            st->t_end = r.t;
        }
    }
    for (int k = 0; r.probes && k < c->n_probes; k++) {
        fsi_probe_file_close(&r.probes[k]);
    }
    fsi_free(r.probes);
    fsi_free(probe_bytes);
    fsi_free(r.snap_steps);
    fsi_free(r.snap_times);
    fsi_snapshot_destroy(&r.snap);
    return e;
}
