/* SPDX-License-Identifier: MIT
 * app/int_erk.c - SUNDIALS ARKODE ERKStep: y = (x, v), y' = (v, a) of every body with an
 * embedded adaptive table (error-controlled explicit RK). Forces are evaluated at trial stages
 * the controller may reject, so it takes only bodies whose forces depend on x, v and t alone;
 * one rank, no contact, no coupling, no restart. */
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <string.h>

#include "app/integrator.h"
#include "app/run.h"
#include "core/timer.h"

_Static_assert(sizeof(sunrealtype) == sizeof(fsi_real), "sunrealtype must be double");

static int erk_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    struct fsi_run_ctx *r = user;
    struct fsi_case *c = r->c;
    fsi_run_state_copy(c, N_VGetArrayPointer(y), true);
    for (int k = 0; k < c->n_bodies; k++) {
        if (c->bodies[k].ops->constrain) {
            c->bodies[k].ops->constrain(&c->bodies[k], t);
        }
    }
    if (fsi_run_forces(r, t, 0, FSI_FORCES_ALL) != FSI_OK) {
        return -1; /* unrecoverable: the message stays recorded */
    }
    sunrealtype *yd = N_VGetArrayPointer(ydot);
    size_t off = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        fsi_run_state_rates(&c->bodies[k], yd + off);
        off += fsi_run_state_len(&c->bodies[k]);
    }
    return 0;
}

static fsi_err run_erk(struct fsi_run_ctx *r, long max_steps)
{
    struct fsi_case *c = r->c;
    const size_t ny = fsi_run_state_total(c);
    SUNContext ctx = NULL;
    FSI_CHECK(SUNContext_Create(&(MPI_Comm){MPI_COMM_WORLD}, &ctx) == 0, FSI_ERR_SUNDIALS,
              "SUNContext_Create failed");
    fsi_err e = FSI_OK;
    void *mem = NULL;
    N_Vector atol = NULL;
    N_Vector y = N_VNew_Serial((sunindextype)ny, ctx);
    FSI_CHECK_GOTO(y, e, FSI_ERR_SUNDIALS, out, "cannot allocate the ARKODE state");
    fsi_run_state_copy(c, N_VGetArrayPointer(y), false);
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
                ap[off + nd + q] = c->solver.rtol * 0.01 * b->mat->c0;
            }
            off += 2 * nd;
        }
        FSI_CHECK_GOTO(ERKStepSVtolerances(mem, c->solver.rtol, atol) == ARK_SUCCESS, e,
                       FSI_ERR_SUNDIALS, out, "ERKStepSVtolerances failed");
    }
    /* explicit RK on an elastic body is stability-limited: cap the step at a few times the
     * leapfrog CFL step so the controller does not waste rejected steps finding it */
    fsi_real dt_cfl;
    FSI_CALL_GOTO(fsi_case_stable_dt(c, &dt_cfl), e, out);
    FSI_CHECK_GOTO(ERKStepSetMaxStep(mem, 4 * dt_cfl) == ARK_SUCCESS, e, FSI_ERR_SUNDIALS, out,
                   "ERKStepSetMaxStep failed");
    sunrealtype tret = 0;
    while (fsi_run_continues(r, max_steps)) {
        fsi_timer_start(FSI_TIMER_INTEGRATE);
        int flag = ERKStepEvolve(mem, c->solver.end_time, y, &tret, ARK_ONE_STEP);
        fsi_timer_stop(FSI_TIMER_INTEGRATE);
        if (flag < 0) {
            FSI_CALL_GOTO(fsi_run_guard_finite(r), e, out);
            FSI_CHECK_GOTO(0, e, FSI_ERR_SUNDIALS, out,
                           "ERKStepEvolve failed with flag %d at t = %.6e s", flag, tret);
        }
        sunrealtype hlast = 0;
        ERKStepGetLastStep(mem, &hlast);
        /* work of external forces over the accepted step, with the end-of-step state */
        r->t = tret;
        r->step++;
        fsi_run_state_copy(c, N_VGetArrayPointer(y), true);
        FSI_CALL_GOTO(fsi_run_forces(r, r->t, 0, FSI_FORCES_ALL), e, out);
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].ops->add_work) {
                c->bodies[k].ops->add_work(&c->bodies[k], hlast);
            }
        }
        FSI_CALL_GOTO(fsi_run_guard_finite(r), e, out);
        FSI_CALL_GOTO(fsi_run_end_step(r, hlast), e, out);
    }
    fsi_run_progress(r, 0, true);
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

const struct fsi_integrator_ops fsi_integrator_erk = {
    .name = "arkode_erk",
    .memory = FSI_MEM_NONE,
    .run = run_erk,
};
