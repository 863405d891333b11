/* SPDX-License-Identifier: MIT
 * app/int_leapfrog.c - the built-in integrator (the default): each step of length dt advances
 * the slow partition (fluids) by the symplectic predictor-corrector and the fast one (solids)
 * by k kick-drift-kick leapfrog substeps of dt/k inside it (k = 1 without coupling;
 * coupling/coupling.h). Restartable, on any rank count, with contact and either coupling. */
#include <stdio.h>

#include "app/integrator.h"
#include "app/run.h"
#include "core/timer.h"

static fsi_err steps(struct fsi_run_ctx *r, long max_steps)
{
    struct fsi_case *c = r->c;
    const fsi_real T = c->solver.end_time;
    fsi_real dt = 0;
    const bool fluids = fsi_run_has_slow(c), solids = fsi_run_has_fast(c);
    while (fsi_run_continues(r, max_steps)) {
        FSI_CHECK(r->step < c->solver.max_steps, FSI_ERR_NUMERIC,
                  "max_steps = %ld reached at t = %.6e s", c->solver.max_steps, r->t);
        fsi_real dt_s, dt_f;
        FSI_CALL(fsi_case_stable_dt_parts(c, &dt, &dt_s, &dt_f));
        int k_sub = 1;
        if (c->coupling) {
            k_sub = fsi_coupling_substeps(c->coupling, dt_f, dt_s, &dt);
        }
        if (r->step == 0) {
            r->dt0 = dt;
        }
        if (!(dt > 1e-9 * r->dt0)) {
            return fsi_run_dt_collapse(r, dt, r->dt0);
        }
        if (r->t + dt > T) {
            dt = T - r->t;
        }
        r->substeps = k_sub;
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].ops->predict) {
                c->bodies[k].ops->predict(&c->bodies[k], dt);
            }
        }
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (c->coupling) {
            fsi_coupling_begin(c->coupling);
        }
        const fsi_real h = dt / k_sub;
        for (int s = 0; solids && s < k_sub; s++) {
            FSI_CALL(fsi_run_solid_step(r, r->t + s * h, h));
        }
        if (fluids) {
            if (c->coupling) {
                FSI_CALL(fsi_coupling_sync(c->coupling, dt, 0.5)); /* the solids at mid-step */
            }
            FSI_CALL(fsi_run_forces(r, r->t + 0.5 * dt, dt, FSI_FORCES_SLOW));
            fsi_timer_start(FSI_TIMER_INTEGRATE);
            for (int k = 0; k < c->n_bodies; k++) {
                if (c->bodies[k].ops->correct) {
                    c->bodies[k].ops->correct(&c->bodies[k], dt);
                }
            }
            if (c->coupling) { /* pinball: the fluid's end velocities against the solids */
                fsi_timer_stop(FSI_TIMER_INTEGRATE);
                fsi_timer_start(FSI_TIMER_CONTACT);
                FSI_CALL(fsi_coupling_constrain(c->coupling, 0.5 * dt, dt));
                fsi_timer_stop(FSI_TIMER_CONTACT);
                fsi_timer_start(FSI_TIMER_INTEGRATE);
            }
            for (int k = 0; k < c->n_bodies; k++) {
                if (c->bodies[k].ops->finish) {
                    c->bodies[k].ops->finish(&c->bodies[k], dt);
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
            FSI_CALL(fsi_run_forces(r, r->t, dt, FSI_FORCES_SLOW));
            FSI_CALL(
                fsi_run_coupling_gather(c)); /* the force the solids carry through the next step */
        }
        fsi_err e = fsi_run_guard_finite(r);
        if (e != FSI_OK) {
            fsi_err e2 = fsi_run_snapshot(r); /* the state that failed, for inspection */
            (void)e2;
            return e;
        }
        FSI_CALL(fsi_run_end_step(r, dt));
    }
    fsi_run_progress(r, dt, true);
    return FSI_OK;
}

/* A located failure (body, particle, step): the state it happened in is written, for
 * inspection, after the probes' last rows (the message stays the one to read). */
static fsi_err run_leapfrog(struct fsi_run_ctx *r, long max_steps)
{
    fsi_err e = steps(r, max_steps);
    if (e == FSI_ERR_NUMERIC && r->outdir) {
        char msg[2048];
        snprintf(msg, sizeof msg, "%s", fsi_err_message());
        if (fsi_run_snapshot(r) != FSI_OK) {
            fsi_err_clear(); /* keep the failure's own message */
            fsi_err_set(e, __FILE__, __LINE__, __func__, "%s", msg);
        }
    }
    return e;
}

const struct fsi_integrator_ops fsi_integrator_leapfrog = {
    .name = "leapfrog",
    .restart = true,
    .several_ranks = true,
    .contact = true,
    .coupling = true,
    .pinball = true,
    .memory = FSI_MEM_STATE,
    .run = run_leapfrog,
};
