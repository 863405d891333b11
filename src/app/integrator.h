/* SPDX-License-Identifier: MIT
 * app/integrator.h - the time integrators behind one table: what each supports, which the deck
 * reader consults, and the loop that advances a run (one file each: int_leapfrog.c,
 * int_erk.c, int_mri.c). */
#ifndef FSI_INTEGRATOR_H
#define FSI_INTEGRATOR_H
#include "app/case.h"

struct fsi_run_ctx;

struct fsi_integrator_ops {
    const char *name;    /* the deck's solver.integrator */
    bool restart;        /* checkpoints and restarts */
    bool several_ranks;  /* decomposed runs */
    bool contact;        /* the contact layer */
    bool coupling;       /* the fluid-structure coupling (method wall) */
    bool pinball;        /* the coupling by method pinball */
    bool needs_coupling; /* a multirate split of the coupled fluid and solids */
    int memory;          /* the most a body may keep between force evaluations (fsi_body_memory) */
    /** Advance the run to the end time (or @p max_steps steps), writing its output. */
    fsi_err (*run)(struct fsi_run_ctx *r, long max_steps);
};

/** In the order of enum fsi_integrator. */
extern const struct fsi_integrator_ops *const fsi_integrators[];

/** Deck rules (located at the solver block): this body can be integrated by the deck's
 *  integrator; the run may go on several ranks; contact and coupling are supported. */
fsi_err fsi_integrator_admits_body(const struct fsi_case *c, fsi_params *p, const fsi_pnode *sol,
                                   const struct fsi_body *b);
fsi_err fsi_integrator_admits_ranks(const struct fsi_case *c, fsi_params *p);

#endif /* FSI_INTEGRATOR_H */
