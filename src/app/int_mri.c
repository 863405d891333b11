/* SPDX-License-Identifier: MIT
 * app/int_mri.c - SUNDIALS ARKODE MRIStep: the coupled fluid slow, the solids fast. The state y
 * holds every body's integrated fields (app/run.h). The slow right-hand side is the fluid's
 * rates with the solids as walls where they are (x, v; no wall acceleration), and for the
 * solids' velocities the fluid's force / m; the fast one is the solids' own forces (and nothing
 * for the fluid). The inner stepper integrates the fast partition plus MRIStep's polynomial
 * forcing: the solids by leapfrog substeps of their stable step with m r_v(t) added to fext
 * (app/solid.c), the fluid's components by the exact integral of their forcing. One rank, no
 * contact, no restart; coupling by either method (pinball: the multipliers act on each step's
 * end state, and MRIStep restarts from what they changed). */
#include <arkode/arkode_mristep.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <string.h>

#include "app/integrator.h"
#include "app/run.h"
#include "core/timer.h"

/* MRIStep's forcing of the fast partition during one inner evolve: r(t) = sum_k F_k tau^k,
 * tau = (t - tshift) / tscale, over the whole state vector (see run_mri). */
struct mri {
    struct fsi_run_ctx *r;
    sunrealtype tshift, tscale;
    N_Vector *forcing;
    int nforcing; /* 0 outside an inner evolve */
};

/* Add m_i r(t) over the components [off, off + nd) of the forcing to the force array f (dim per
 * particle, masses m): r(t) = sum_k F_k tau^k, the powers of tau taken once. */
static void add_forcing(const struct mri *mf, size_t off, sunrealtype t, size_t nd, int dim,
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

/* fsi_run_ctx.forcing: m r_v(t) on the velocity block of body @p b (during an inner evolve). */
static void forcing_cb(void *ctx, const struct fsi_body *b, fsi_real t, fsi_real *f)
{
    const struct mri *mf = ctx;
    if (mf->nforcing == 0) {
        return;
    }
    const struct fsi_case *c = mf->r->c;
    size_t off = 0;
    for (int k = 0; k < c->n_bodies && &c->bodies[k] != b; k++) {
        off += fsi_run_state_len(&c->bodies[k]);
    }
    const struct fsi_particles *ps = b->ps;
    const size_t nd = (size_t)ps->n_owned * ps->dim;
    add_forcing(mf, off + nd, t, nd, ps->dim, fsi_particles_real(ps, ps->f_m), f);
}

static int mri_slow(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    struct fsi_run_ctx *r = user;
    struct fsi_case *c = r->c;
    fsi_run_state_copy(c, N_VGetArrayPointer(y), true);
    /* the solids as they are, at rest in acceleration */
    if (fsi_coupling_sync(c->coupling, 0, 1) != FSI_OK ||
        fsi_run_forces(r, t, 0, FSI_FORCES_SLOW) != FSI_OK) {
        return -1;
    }
    if (fsi_run_coupling_gather(c) != FSI_OK) {
        return -1;
    }
    sunrealtype *yd = N_VGetArrayPointer(ydot);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        const size_t len = fsi_run_state_len(b);
        if (!len) {
            continue;
        }
        if (b->ops->rates) { /* the slow partition */
            fsi_run_state_rates(b, yd + off);
            off += len;
            continue;
        }
        const struct fsi_particles *ps = b->ps;
        const int dim = ps->dim;
        const size_t nd = (size_t)ps->n_owned * dim;
        memset(yd + off, 0, len * sizeof(fsi_real)); /* x' and v' belong to the fast partition */
        if (b->coupling_id >= 0) { /* the fluid's force (no acoustic response: MRI is not lagged) */
            const fsi_real *m = fsi_particles_real(ps, ps->f_m);
            const fsi_real *fc = fsi_coupling_force(c->coupling, b->coupling_id);
            for (size_t q = 0; q < nd; q++) {
                yd[off + nd + q] = fc[q] / m[q / dim];
            }
        }
        off += len;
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
    struct fsi_run_ctx *r = m->r;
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
        const size_t len = fsi_run_state_len(b);
        if (b->ops->rates) {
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
    fsi_run_state_copy(c, yp, true);
    fsi_real dt, ds, df;
    if (fsi_case_stable_dt_parts(c, &dt, &ds, &df) != FSI_OK) {
        m->nforcing = 0;
        return -1;
    }
    const sunrealtype span = tout - t0;
    const long ns = span > 0 ? (long)ceil(span / ds * (1 - 1e-12)) : 0;
    if (ns > 0) {
        const fsi_real h = span / (fsi_real)ns;
        if (fsi_run_forces(r, t0, 0, FSI_FORCES_FAST) != FSI_OK) {
            m->nforcing = 0;
            return -1;
        }
        for (long s = 0; s < ns; s++) {
            if (fsi_run_solid_step(r, t0 + s * h, h) != FSI_OK) {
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
        const size_t len = fsi_run_state_len(b);
        if (b->ops->forces) {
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
    struct fsi_run_ctx *r = m->r;
    struct fsi_case *c = r->c;
    fsi_run_state_copy(c, N_VGetArrayPointer(y), true);
    if (fsi_run_forces(r, t, 0, FSI_FORCES_FAST) != FSI_OK) {
        return -1;
    }
    sunrealtype *fp = N_VGetArrayPointer(f);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        const size_t len = fsi_run_state_len(b);
        memset(fp + off, 0, len * sizeof(fsi_real));
        if (b->ops->forces) {
            fsi_run_state_rates(b, fp + off);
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

/* Fixed slow steps of the fluid's stable step (MRI-GARK ERK33a, third order, 3 slow evaluations a
 * step); the solids sub-stepped inside each slow stage by mri_evolve. */
static fsi_err run_mri(struct fsi_run_ctx *r, long max_steps)
{
    struct fsi_case *c = r->c;
    const size_t ny = fsi_run_state_total(c);
    SUNContext ctx = NULL;
    FSI_CHECK(SUNContext_Create(&(MPI_Comm){MPI_COMM_WORLD}, &ctx) == 0, FSI_ERR_SUNDIALS,
              "SUNContext_Create failed");
    fsi_err e = FSI_OK;
    void *mem = NULL;
    MRIStepInnerStepper inner = NULL;
    struct mri m = {.r = r};
    N_Vector y = N_VNew_Serial((sunindextype)ny, ctx);
    FSI_CHECK_GOTO(y, e, FSI_ERR_SUNDIALS, out, "cannot allocate the MRIStep state");
    fsi_run_state_copy(c, N_VGetArrayPointer(y), false);
    FSI_CHECK_GOTO(MRIStepInnerStepper_Create(ctx, &inner) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetContent(inner, &m) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetEvolveFn(inner, mri_evolve) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetFullRhsFn(inner, mri_fast_rhs) == ARK_SUCCESS &&
                       MRIStepInnerStepper_SetResetFn(inner, mri_reset) == ARK_SUCCESS,
                   e, FSI_ERR_SUNDIALS, out, "cannot create the MRIStep inner stepper");
    r->multirate = true;
    r->forcing = forcing_cb;
    r->forcing_ctx = &m;
    mem = MRIStepCreate(mri_slow, NULL, 0.0, y, inner, ctx);
    FSI_CHECK_GOTO(mem, e, FSI_ERR_SUNDIALS, out, "MRIStepCreate failed");
    /* the slow table: MRI-GARK ERK33a, set here (SUNDIALS 6.4's default for an explicit slow
     * partition at order 3, MIS-KW3, let the gate's clamped face go unstable at the deck's
     * resolution; docs/coupling.md) */
    MRIStepCoupling table = MRIStepCoupling_LoadTable(ARKODE_MRI_GARK_ERK33a);
    FSI_CHECK_GOTO(table, e, FSI_ERR_SUNDIALS, out, "cannot load the MRIStep table ERK33a");
    const int set = MRIStepSetCoupling(mem, table); /* MRIStep keeps its own copy */
    MRIStepCoupling_Free(table);
    FSI_CHECK_GOTO(set == ARK_SUCCESS, e, FSI_ERR_SUNDIALS, out,
                   "MRIStepSetCoupling(ARKODE_MRI_GARK_ERK33a) failed");
    FSI_CHECK_GOTO(MRIStepSetUserData(mem, r) == ARK_SUCCESS &&
                       MRIStepSetMaxNumSteps(mem, -1) == ARK_SUCCESS &&
                       MRIStepSetStopTime(mem, c->solver.end_time) == ARK_SUCCESS,
                   e, FSI_ERR_SUNDIALS, out, "MRIStep configuration failed");
    sunrealtype tret = 0;
    fsi_real dt = 0;
    while (fsi_run_continues(r, max_steps)) {
        fsi_real dt_all, ds, df;
        FSI_CALL_GOTO(fsi_case_stable_dt_parts(c, &dt_all, &ds, &df), e, out);
        dt = fmin(df, c->solver.end_time - r->t);
        FSI_CHECK_GOTO(MRIStepSetFixedStep(mem, dt) == ARK_SUCCESS, e, FSI_ERR_SUNDIALS, out,
                       "MRIStepSetFixedStep failed");
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        int flag = MRIStepEvolve(mem, c->solver.end_time, y, &tret, ARK_ONE_STEP);
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (flag < 0) {
            FSI_CALL_GOTO(fsi_run_guard_finite(r), e, out);
            FSI_CHECK_GOTO(0, e, FSI_ERR_SUNDIALS, out,
                           "MRIStepEvolve failed with flag %d at t = %.6e s", flag, tret);
        }
        r->t = tret;
        r->step++;
        fsi_run_state_copy(c, N_VGetArrayPointer(y), true); /* probes read the particles */
        if (c->coupling && fsi_coupling_get_params(c->coupling)->method == FSI_COUPLING_PINBALL) {
            /* the multipliers on the step's end state (the next step drifts dt), then MRIStep
             * restarts from the state they changed */
            fsi_timer_start(FSI_TIMER_CONTACT);
            e = fsi_coupling_constrain(c->coupling, dt, dt);
            fsi_timer_stop(FSI_TIMER_CONTACT);
            FSI_CALL_GOTO(e, e, out);
            fsi_run_state_copy(c, N_VGetArrayPointer(y), false);
            FSI_CHECK_GOTO(MRIStepReset(mem, tret, y) == ARK_SUCCESS, e, FSI_ERR_SUNDIALS, out,
                           "MRIStepReset failed at t = %.6e s", tret);
        }
        FSI_CALL_GOTO(fsi_run_guard_finite(r), e, out);
        FSI_CALL_GOTO(fsi_run_end_step(r, dt), e, out);
    }
    fsi_run_progress(r, dt, true);
out:
    r->multirate = false;
    r->forcing = NULL;
    r->forcing_ctx = NULL;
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

const struct fsi_integrator_ops fsi_integrator_mri = {
    .name = "arkode_mri",
    .coupling = true,
    .pinball = true,
    .needs_coupling = true,
    .memory = FSI_MEM_STATE,
    .run = run_mri,
};
