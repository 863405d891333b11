/* SPDX-License-Identifier: MIT
 * app/driver.h - running a case: the integrator the deck chose (app/integrator.h) from the
 * initial state or a checkpoint, with its probes, snapshots, checkpoints and progress line. */
#ifndef FSI_DRIVER_H
#define FSI_DRIVER_H
#include "app/case.h"

#include <signal.h>

#define FSI_RUN_PATH 4200 /* longest checkpoint path */

struct fsi_run_opts {
    const char *outdir; /* created by the caller; NULL: a dry timing run with no output */
    long max_steps;     /* > 0: stop after this many steps (estimates, benchmarks) */
    double max_wall;    /* > 0: stop once this many wall seconds and min_steps have passed */
    long min_steps;
    bool quiet;          /* no progress lines */
    const char *restart; /* continue from this checkpoint (NULL: start at t = 0) */
    /* set asynchronously (by a SIGTERM or SIGINT handler) to the signal's number: the run
     * writes a checkpoint at the end of the step and stops with FSI_ERR_INTERRUPTED. NULL: not
     * watched. */
    volatile sig_atomic_t *stop;
};

struct fsi_run_stats {
    long steps;
    fsi_real t_end;
    double wall, particle_steps_per_s;
    long rhs_evals;                /* force evaluations (ARKODE: stages) */
    long t0_step;                  /* the step the run started from (0, or the checkpoint's) */
    char checkpoint[FSI_RUN_PATH]; /* the last checkpoint written ("" if none) */
};

/** Run the case as @p o says. Checkpoints (leapfrog only) go to OUT/checkpoints/<base>_<step,
 *  8 digits>.h5, with OUT/checkpoints/latest.h5 a link to the newest; a restart continues the
 *  run exactly: the same steps, probe rows and snapshots, bit for bit, as the run that wrote
 *  the checkpoint would have produced (same rank count). Returns FSI_ERR_INTERRUPTED after a
 *  signal, with the checkpoint written (st->checkpoint). */
fsi_err fsi_run(struct fsi_case *c, const struct fsi_run_opts *o, struct fsi_run_stats *st);

#endif /* FSI_DRIVER_H */
