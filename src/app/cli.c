/* SPDX-License-Identifier: MIT
 * app/cli.c - error reports and the `check` command (app/cli.h). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>

#include "app/cli.h"
#include "app/driver.h"
#include "core/comm.h"
#include "core/mem.h"

#include <mpi.h>
#include <string.h>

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

/* "body 'b', particle G (criterion)" for what sets a body's step. */
static void print_limit(const struct fsi_case *c, int k, const struct fsi_dt_limit *lim)
{
    const struct fsi_body *b = &c->bodies[k];
    printf("body '%s'", b->name);
    if (lim->index >= 0 && lim->element) {
        printf(", element %d", (int)lim->index);
    } else if (lim->index >= 0) {
        printf(", particle %lld", (long long)fsi_particles_gid(b->ps, b->ps->f_gid)[lim->index]);
    }
    printf(" (%s)", lim->criterion ? lim->criterion : "?");
}

/* The stable step of each partition and the body (and particle) that sets it; the coupling's
 * substeps; the steps to the end time. On several ranks each rank names its own. */
static fsi_err print_steps(const struct fsi_case *c)
{
    fsi_real dt_p[2] = {INFINITY, INFINITY};
    int who[2] = {-1, -1};
    struct fsi_dt_limit lim[2] = {{0}, {0}};
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        if (!b->ops->stable_dt) {
            continue;
        }
        fsi_real f = INFINITY, s = INFINITY;
        struct fsi_dt_limit l = {NULL, -1, false};
        b->ops->stable_dt(b, c->solver.cfl, &f, &s, &l);
        const int q = f < INFINITY ? 0 : 1; /* the fast partition (solids) or the slow one */
        if (fmin(f, s) < dt_p[q]) {
            dt_p[q] = fmin(f, s);
            who[q] = k;
            lim[q] = l;
        }
    }
    fsi_real dt, ds, df;
    FSI_CALL(fsi_case_stable_dt_parts(c, &dt, &ds, &df));
    fsi_real dt_loop = dt;
    int k_sub = 1;
    if (c->coupling) {
        k_sub = fsi_coupling_substeps(c->coupling, df, ds, &dt_loop);
    } else if (c->solver.integrator == FSI_INT_ARKODE_MRI) {
        dt_loop = df;
    }
    printf("stable dt: %.6e s (cfl %g)", dt, c->solver.cfl);
    if (c->solver.dt > 0) {
        printf(", set by solver.dt\n");
    } else {
        const int q = ds <= df ? 0 : 1;
        printf(", set by ");
        if (who[q] >= 0) {
            print_limit(c, who[q], &lim[q]);
        }
        printf("\n");
    }
    if (c->coupling && c->solver.dt <= 0) {
        printf("coupling: fluid step %.6e s, set by ", df);
        print_limit(c, who[1], &lim[1]);
        printf("; solid step %.6e s, set by ", ds);
        print_limit(c, who[0], &lim[0]);
        printf("; %d solid substep%s per fluid step\n", k_sub, k_sub > 1 ? "s" : "");
    }
    const double steps = ceil(c->solver.end_time / dt_loop);
    printf("steps: about %.0f to the end time %.6e s (the loop's step %.6e s at the start)\n",
           steps, c->solver.end_time, dt_loop);
    return FSI_OK;
}

/* A "Key:  N kB" line of /proc/self/status [bytes] (0 where it is missing). */
static size_t proc_status(const char *key)
{
    size_t kb = 0;
    char line[256];
    FILE *f = fopen("/proc/self/status", "r");
    while (f && fgets(line, sizeof line, f)) {
        if (strncmp(line, key, strlen(key)) == 0 && sscanf(line + strlen(key), ": %zu", &kb) == 1) {
            break;
        }
    }
    if (f) {
        fclose(f);
    }
    return kb * 1024;
}

size_t fsi_cli_resident(void)
{
    return proc_status("VmRSS");
}

size_t fsi_cli_resident_peak(void)
{
    return proc_status("VmHWM"); /* this process's own, unlike getrusage's (kept across exec) */
}

/* Memory: the growth of the resident set from before the deck was read to the peak after the
 * timed steps (particles, models, neighbour lists, contact and coupling pairs: what a run's
 * size scales with), per particle; summed over the ranks, and the largest rank's; or (--np) an
 * even split over the ranks a run would have. The labelled allocations' peak beside it. */
static fsi_err print_memory(const struct fsi_case *c, size_t rss0, int np)
{
    const double peak = (double)fsi_cli_resident_peak(), grown = fmax(0, peak - (double)rss0);
    double v[3] = {grown, peak, (double)fsi_mem_peak()}, all[3] = {grown, peak, v[2]}, top = grown;
    if (c->nranks > 1) {
        memcpy(all, v, sizeof all);
        FSI_CALL(fsi_comm_sum_real(MPI_COMM_WORLD, all, 3));
        FSI_CALL(fsi_comm_max_real(MPI_COMM_WORLD, &top, 1));
    }
    fsi_idx n;
    FSI_CALL(fsi_case_particles(c, &n));
    printf("memory: %.2f MiB resident after the timed steps, %.2f MiB of it grown since the "
           "start: %.0f bytes/particle at most (the program's own pages are in it and weigh "
           "most in small runs; labelled allocations %.2f MiB at their peak)\n",
           all[1] / 1048576.0, all[0] / 1048576.0, all[0] / fmax(1, (double)n), all[2] / 1048576.0);
    if (c->nranks > 1) {
        printf("memory per rank: %.2f MiB grown on the largest of %d ranks\n", top / 1048576.0,
               c->nranks);
    } else if (np > 1) {
        printf("memory per rank at -np %d: at most %.2f MiB (the growth split evenly, ghosts "
               "not counted) above the program's %.2f MiB\n",
               np, all[0] / np / 1048576.0, (all[1] - all[0]) / 1048576.0);
    }
    return FSI_OK;
}

/* A warning for each body with fewer than its kind's validated particles (ops->min_layers)
 * through the smallest extent of its particles' bounding box (exact for boxes and plates; for curved or L-shaped
 * bodies an upper bound of the thinnest part). Collective. */
static fsi_err warn_thin(const struct fsi_case *c)
{
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        if (b->ops->min_layers <= 0) {
            continue;
        }
        const fsi_real *x = fsi_particles_real(b->ps, b->ps->f_x);
        fsi_real ext[2 * FSI_MAXDIM]; /* max x_d, then max -x_d */
        for (int d = 0; d < 2 * FSI_MAXDIM; d++) {
            ext[d] = -INFINITY;
        }
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            for (int d = 0; d < c->dim; d++) {
                ext[d] = fmax(ext[d], x[(size_t)i * c->dim + d]);
                ext[FSI_MAXDIM + d] = fmax(ext[FSI_MAXDIM + d], -x[(size_t)i * c->dim + d]);
            }
        }
        if (c->nranks > 1) {
            FSI_CALL(fsi_comm_max_real(MPI_COMM_WORLD, ext, 2 * FSI_MAXDIM));
        }
        int n_min = -1;
        for (int d = 0; d < c->dim; d++) {
            const int n = (int)lround((ext[d] + ext[FSI_MAXDIM + d]) / b->dp) + 1;
            n_min = n_min < 0 || n < n_min ? n : n_min;
        }
        if (n_min > 0 && n_min < b->ops->min_layers) {
            printf("warning: body '%s' has %d particles through its smallest extent; %s "
                   "bending is validated at %d (plate periods within 2 %%) and 6 (within 5 %%): "
                   "cases/README.md plate_periods\n",
                   b->name, n_min, b->ops->kind, b->ops->min_layers);
        }
    }
    return FSI_OK;
}

int fsi_cli_check(struct fsi_case *c, int np, size_t rss0)
{
    printf("deck: %s\n", c->deck);
    if (c->title[0]) {
        printf("title: %s\n", c->title);
    }
    printf("dimension: %d%s\n", c->dim, c->dim == 2 ? " (plane strain)" : "");
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        printf("body %d: name = %s, kind = %s, particles = %d, spacing = %g m", k, b->name,
               b->ops->kind, (int)b->ps->n_owned, b->dp);
        if (b->ops->describe) {
            b->ops->describe(b, c, stdout);
        }
        printf("\n");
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
    fsi_idx np_all;
    fsi_err e = fsi_case_particles(c, &np_all);
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    printf("particles: %d\n", (int)np_all);
    e = warn_thin(c);
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    e = print_steps(c);
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    /* time real steps (no output) for the run-time estimate: at least 20, for 2 s of wall
     * clock (neighbour-list rebuilds and the first steps' cost averaged in) */
    struct fsi_run_stats st = {0};
    const struct fsi_run_opts ro = {
        .max_steps = 5000, .max_wall = 2.0, .min_steps = 20, .quiet = true};
    e = fsi_run(c, &ro, &st);
    if (e == FSI_OK) {
        e = print_memory(c, rss0, np);
    }
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    if (st.steps > 0 && st.t_end > 0) {
        /* the wall clock per simulated second, times the end time: the loop's own step (a
         * coupled fluid step with its solid substeps, an adaptive step) is what was timed */
        const double estimate = st.wall / st.t_end * c->solver.end_time;
        printf("run time estimate: %.1f s on %d rank%s (%ld steps timed, %.3g s/step, %.3g "
               "particle-steps/s; output not included)\n",
               estimate, c->nranks, c->nranks > 1 ? "s" : "", st.steps, st.wall / st.steps,
               st.particle_steps_per_s);
    }
    return 0;
}
