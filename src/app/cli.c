/* SPDX-License-Identifier: MIT
 * app/cli.c - error reports and the `check` command (app/cli.h). */
#include <math.h>
#include <stdio.h>

#include "app/cli.h"
#include "app/driver.h"

int fsi_cli_report(fsi_err e)
{
    /* deck errors: the located first line is what the user needs; the traceback is for us */
    if (e == FSI_ERR_CONFIG) {
        fprintf(stderr, "sphfsi: error: %s\n", fsi_err_first());
        return FSI_EXIT_INPUT;
    }
    fprintf(stderr, "sphfsi: error: %s", fsi_err_message());
    return 1;
}

int fsi_cli_check(struct fsi_case *c)
{
    printf("deck: %s\n", c->deck);
    if (c->title[0]) {
        printf("title: %s\n", c->title);
    }
    printf("dimension: %d%s\n", c->dim, c->dim == 2 ? " (plane strain)" : "");
    size_t bytes = 0;
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        printf("body %d: name = %s, kind = %s, particles = %d, spacing = %g m", k, b->name,
               b->ops->kind, (int)b->ps->n_owned, b->dp);
        if (b->ops->describe) {
            b->ops->describe(b, c, stdout);
        }
        if (b->ops->bytes) {
            bytes += b->ops->bytes(b);
        }
        printf("\n");
        bytes += fsi_particles_bytes(b->ps);
    }
    if (c->contact) {
        printf("contact: pinballs");
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].contact_id >= 0) {
                printf(" %s %d", c->bodies[k].name,
                       (int)fsi_contact_body_pinballs(c->contact, c->bodies[k].contact_id));
            }
        }
        printf("\n");
    }
    const fsi_real dt = fsi_case_stable_dt(c);
    const double steps = ceil(c->solver.end_time / dt);
    printf("particles: %d\n", (int)fsi_case_particles(c));
    printf("stable dt: %.6e s (cfl %g), end time %.6e s, about %.0f steps\n", dt, c->solver.cfl,
           c->solver.end_time, steps);
    printf("memory: %.2f MiB (%.0f bytes/particle)\n", bytes / 1048576.0,
           (double)bytes / fmax(1, fsi_case_particles(c)));
    /* time a few real steps (no output) for the run-time estimate */
    struct fsi_run_stats st = {0};
    const struct fsi_run_opts ro = {.max_steps = 20, .quiet = true};
    fsi_err e = fsi_run(c, &ro, &st);
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    if (st.steps > 0) {
        double per_step = st.wall / st.steps;
        printf("run time estimate: %.1f s (%.3g s/step measured over %ld steps, %.3g "
               "particle-steps/s; output not included)\n",
               per_step * steps, per_step, st.steps, st.particle_steps_per_s);
    }
    return 0;
}
