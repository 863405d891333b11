/* SPDX-License-Identifier: MIT
 * app/driver.h - the time loop: leapfrog (kick-drift-kick) or SUNDIALS ARKODE ERKStep, loads,
 * constraints, probes, snapshots, progress and the NaN guard. */
#ifndef FSI_DRIVER_H
#define FSI_DRIVER_H
#include "app/case.h"

struct fsi_run_stats {
    long steps;
    fsi_real t_end;
    double wall, particle_steps_per_s;
    long rhs_evals; /* force evaluations (ARKODE: stages) */
};

/** Run the case, writing into @p outdir (created by the caller; may be NULL for a dry timing run
 *  with no output). @p max_steps > 0 stops early (for estimates and benchmarks). */
fsi_err fsi_run(struct fsi_case *c, const char *outdir, long max_steps, bool quiet,
                struct fsi_run_stats *st);

#endif /* FSI_DRIVER_H */
