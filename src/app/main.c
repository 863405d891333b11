/* SPDX-License-Identifier: MIT
 * app/main.c - the sphfsi command line: `run` and `check`. The only place that prints errors,
 * calls MPI_Init/MPI_Finalize and chooses the exit status:
 *   0 success, 1 run-time failure (numerical blow-up, I/O), 2 bad input (deck, flags). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <mpi.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/case.h"
#include "app/driver.h"
#include "core/log.h"
#include "core/mem.h"
#include "core/timer.h"
#include "io/checkpoint.h"
#include "materials/material.h"

#define EXIT_INPUT 2

/* The signal that asked the run to stop (0: none). A handler may only set such a flag; the run
 * polls it once per step (app/driver.h). This and the handler are the program's only global
 * state, as the C signal model requires. */
static volatile sig_atomic_t g_stop = 0;

static void on_stop_signal(int sig)
{
    g_stop = sig;
}

/* SIGTERM and SIGINT: checkpoint and stop at the end of the step; a second one acts at once
 * (SA_RESETHAND restores the default action). */
static void install_stop_handlers(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGINT, &sa, NULL);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: sphfsi run DECK [--out DIR] [--set key.path=value ...] [--restart FILE]\n"
               "                  [--quiet]\n"
               "       sphfsi check DECK [--set key.path=value ...]\n"
               "       sphfsi --version | --help\n"
               "\n"
               "  run     validate DECK, then simulate it, writing snapshots (HDF5 + XDMF),\n"
               "          probes (CSV) and the resolved deck into DIR (default out/<deck name>)\n"
               "  check   validate DECK and print bodies, particle counts, the stable time step,\n"
               "          a memory and a run-time estimate; writes nothing\n"
               "  --set   override a deck value, e.g. --set bodies.0.material.young=2e11\n"
               "  --restart FILE\n"
               "          continue the run of DECK from checkpoint FILE (e.g.\n"
               "          DIR/checkpoints/latest.h5) into the same DIR, exactly as if never\n"
               "          stopped; SIGTERM or SIGINT make a run write a checkpoint and stop\n"
               "          (exit status 128 + the signal's number)\n");
}

/* mkdir -p */
static int make_dirs(const char *path)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
                return -1;
            }
            *p = '/';
        }
    }
    return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

static int report(fsi_err e)
{
    /* deck errors: the located first line is what the user needs; the traceback is for us */
    if (e == FSI_ERR_CONFIG) {
        fprintf(stderr, "sphfsi: error: %s\n", fsi_err_first());
        return EXIT_INPUT;
    }
    fprintf(stderr, "sphfsi: error: %s", fsi_err_message());
    return 1;
}

static void default_outdir(const char *deck, char *out, size_t n)
{
    const char *base = strrchr(deck, '/');
    base = base ? base + 1 : deck;
    char stem[256];
    snprintf(stem, sizeof stem, "%s", base);
    char *dot = strrchr(stem, '.');
    if (dot && dot != stem) {
        *dot = '\0';
    }
    snprintf(out, n, "out/%s", stem);
}

static int cmd_check(struct fsi_case *c)
{
    printf("deck: %s\n", c->deck);
    if (c->title[0]) {
        printf("title: %s\n", c->title);
    }
    printf("dimension: %d%s\n", c->dim, c->dim == 2 ? " (plane strain)" : "");
    size_t bytes = 0;
    static const char *const kinds[] = {"tlsph_solid", "fluid", "wall", "ul_solid"};
    for (int k = 0; k < c->n_bodies; k++) {
        const struct fsi_body *b = &c->bodies[k];
        printf("body %d: name = %s, kind = %s, particles = %d, spacing = %g m", k, b->name,
               kinds[b->kind], (int)b->ps->n_owned, b->dp);
        if (b->tl) {
            int64_t pairs;
            fsi_real per;
            fsi_tlsph_bond_counts(b->tl, &pairs, &per);
            printf(
                ", h = %g m, bonds/particle = %.1f, stress points = %d, material = %s, E = %g Pa,"
                " nu = %g, rho0 = %g kg/m^3, c0 = %.6g m/s",
                b->tp.h, per, (int)fsi_tlsph_stress_point_count(b->tl),
                fsi_material_name(b->tp.mat.prm.model), b->tp.mat.prm.young, b->tp.mat.prm.poisson,
                b->tp.mat.prm.rho0, b->tp.mat.c0);
            bytes += fsi_tlsph_bytes(b->tl);
        }
        if (b->ul) {
            printf(", h = %g m, stabilisation = %s%s, material E = %g Pa, nu = %g, rho0 = %g kg/m^3,"
                   " c0 = %.6g m/s",
                   b->up.h, fsi_ulsph_stab_name(b->up.stab),
                   b->up.corrected && b->up.stab != FSI_UL_CORRECTED_GRADIENT
                       ? " + corrected gradient"
                       : "",
                   b->up.mat.prm.young,
                   b->up.mat.prm.poisson, b->up.mat.prm.rho0, b->up.mat.c0);
            bytes += fsi_ulsph_bytes(b->ul);
        }
        if (b->wc) {
            printf(", h = %g m, rho0 = %g kg/m^3, c0 = %g m/s, mass = %g kg%s", b->wp.h, b->wp.rho0,
                   b->wp.c0, fsi_wcsph_total_mass(b->wc), c->dim == 2 ? "/m" : "");
            bytes += fsi_wcsph_bytes(b->wc);
        }
        printf("\n");
        bytes += fsi_particles_bytes(b->ps);
    }
    if (c->contact) {
        printf("contact: pinballs");
        for (int k = 0, q = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].kind == FSI_BODY_TLSPH &&
                fsi_particles_find(c->bodies[k].ps, FSI_CONTACT_F_FORCE) >= 0) {
                printf(" %s %d", c->bodies[k].name, (int)fsi_contact_body_pinballs(c->contact, q++));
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
        return report(e);
    }
    if (st.steps > 0) {
        double per_step = st.wall / st.steps;
        printf("run time estimate: %.1f s (%.3g s/step measured over %ld steps, %.3g "
               "particle-steps/s; output not included)\n",
               per_step * steps, per_step, st.steps, st.particle_steps_per_s);
    }
    return 0;
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    fsi_log_set_rank(rank);
    if (rank != 0 && !freopen("/dev/null", "w", stdout)) { /* rank 0 reports; errors stay */
        fprintf(stderr, "sphfsi: rank %d: cannot silence its standard output\n", rank);
    }
    int status = 0;
    fsi_timer_start(FSI_TIMER_SETUP);
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        status = argc < 2 ? EXIT_INPUT : 0;
        goto done;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("sphfsi 0.1.0\n");
        goto done;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "run") != 0 && strcmp(cmd, "check") != 0) {
        fprintf(stderr, "sphfsi: error: unknown command '%s'\n", cmd);
        usage(stderr);
        status = EXIT_INPUT;
        goto done;
    }
    const char *deck = NULL, *outdir = NULL, *restart = NULL;
    bool quiet = false;
    char **sets = calloc((size_t)argc, sizeof(char *));
    int nsets = 0;
    for (int k = 2; k < argc; k++) {
        const char *a = argv[k];
        if (!strcmp(a, "--out") || !strcmp(a, "--set") || !strcmp(a, "--restart")) {
            if (k + 1 >= argc) {
                fprintf(stderr, "sphfsi: error: %s needs a value\n", a);
                status = EXIT_INPUT;
                goto free_sets;
            }
            if (!strcmp(a, "--out")) {
                outdir = argv[++k];
            } else if (!strcmp(a, "--restart")) {
                restart = argv[++k];
            } else {
                sets[nsets++] = argv[++k];
            }
        } else if (!strncmp(a, "--set=", 6)) {
            sets[nsets++] = argv[k] + 6;
        } else if (!strncmp(a, "--out=", 6)) {
            outdir = a + 6;
        } else if (!strncmp(a, "--restart=", 10)) {
            restart = a + 10;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = true;
        } else if (a[0] == '-') {
            fprintf(stderr, "sphfsi: error: unknown option '%s'\n", a);
            status = EXIT_INPUT;
            goto free_sets;
        } else if (!deck) {
            deck = a;
        } else {
            fprintf(stderr, "sphfsi: error: more than one deck given ('%s', '%s')\n", deck, a);
            status = EXIT_INPUT;
            goto free_sets;
        }
    }
    if (!deck) {
        fprintf(stderr, "sphfsi: error: %s needs a DECK\n", cmd);
        status = EXIT_INPUT;
        goto free_sets;
    }
    if (!strcmp(cmd, "check") && (outdir || restart)) {
        fprintf(stderr, "sphfsi: error: check writes nothing; --%s is not accepted\n",
                outdir ? "out" : "restart");
        status = EXIT_INPUT;
        goto free_sets;
    }
    struct fsi_case *c = NULL;
    fsi_err e = fsi_case_create(deck, nsets, sets, &c);
    if (e != FSI_OK) {
        status = (e == FSI_ERR_CONFIG || e == FSI_ERR_IO) ? EXIT_INPUT : report(e);
        if (status == EXIT_INPUT) {
            fprintf(stderr, "sphfsi: error: %s\n", fsi_err_first());
        }
        goto free_sets;
    }
    fsi_timer_stop(FSI_TIMER_SETUP);
    if (!strcmp(cmd, "check")) {
        status = cmd_check(c);
        goto free_case;
    }
    char outbuf[4096];
    if (!outdir) {
        default_outdir(deck, outbuf, sizeof outbuf);
        outdir = outbuf;
    }
    if (restart) {
        /* a restart continues a run in its folder; refuse before writing anything there */
        struct stat sb;
        if (stat(outdir, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
            fprintf(stderr,
                    "sphfsi: error: --restart %s: output folder '%s' does not exist; a restart "
                    "continues the run in the folder that holds its probes and snapshots (--out)\n",
                    restart, outdir);
            status = EXIT_INPUT;
            goto free_case;
        }
        fsi_checkpoint *ck = NULL;
        e = fsi_checkpoint_open(restart, MPI_COMM_WORLD, &ck, NULL, NULL);
        fsi_checkpoint_close(&ck);
        if (e != FSI_OK) {
            fprintf(stderr, "sphfsi: error: --restart %s: %s\n", restart, fsi_err_first());
            status = EXIT_INPUT;
            goto free_case;
        }
    }
    if (make_dirs(outdir) != 0) {
        fprintf(stderr, "sphfsi: error: cannot create output folder '%s': %s\n", outdir,
                strerror(errno));
        status = 1;
        goto free_case;
    }
    char resolved[4200];
    snprintf(resolved, sizeof resolved, "%s/deck.resolved.yml", outdir);
    e = rank == 0 ? fsi_params_write(c->params, resolved) : FSI_OK;
    if (e != FSI_OK) {
        status = report(e);
        goto free_case;
    }
    const fsi_idx np_all = fsi_case_particles(c); /* collective when decomposed */
    quiet = quiet || rank != 0;
    if (!quiet) {
        printf("sphfsi: %s: %d bodies, %d particles, dimension %d, %d rank%s, output in %s\n",
               deck, c->n_bodies, (int)np_all, c->dim, c->nranks, c->nranks > 1 ? "s" : "",
               outdir);
    }
    struct fsi_run_stats st = {0};
    install_stop_handlers();
    const struct fsi_run_opts ro = {
        .outdir = outdir, .quiet = quiet, .restart = restart, .stop = &g_stop};
    e = fsi_run(c, &ro, &st);
    if (e == FSI_ERR_INTERRUPTED) {
        if (rank == 0) {
            fprintf(stderr, "sphfsi: %s\n", fsi_err_first());
        }
        if (st.checkpoint[0] && rank == 0) {
            fprintf(stderr, "sphfsi: continue with: sphfsi run %s --out %s --restart %s\n", deck,
                    outdir, st.checkpoint);
        }
        status = 128 + (int)g_stop;
        goto free_case;
    }
    if (e != FSI_OK) {
        status = report(e);
        goto free_case;
    }
    /* each rank's busy time: its timed work less its time in halo exchanges (which includes
     * waiting for slower ranks); min, max and mean over the ranks (collective) */
    double busy[3] = {0, 0, 0};
    if (c->nranks > 1) {
        double mine = -fsi_timer_get(FSI_TIMER_HALO);
        for (int k = 0; k < FSI_TIMER_HALO; k++) {
            mine += fsi_timer_get(k);
        }
        MPI_Allreduce(&mine, &busy[0], 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
        MPI_Allreduce(&mine, &busy[1], 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
        MPI_Allreduce(&mine, &busy[2], 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        if (getenv("FSI_RANK_TIMERS")) {
            fprintf(stderr, "rank %d:", c->rank);
            for (int k = 0; k <= FSI_TIMER_HALO; k++) {
                fprintf(stderr, " %s %.2f", fsi_timer_name(k), fsi_timer_get(k));
            }
            for (int k = 0; k < c->n_bodies; k++) {
                fprintf(stderr, " | %s %d+%d", c->bodies[k].name, (int)c->bodies[k].ps->n_owned,
                        (int)c->bodies[k].ps->n_ghost);
            }
            fprintf(stderr, "\n");
        }
        busy[2] /= c->nranks;
    }
    if (!quiet) {
        printf("sphfsi: done: %ld steps (%ld force evaluations) to t = %.6e s in %.2f s wall "
               "(%.3g particle-steps/s)\n",
               st.steps, st.rhs_evals, st.t_end, st.wall, st.particle_steps_per_s);
        printf("sphfsi: time split:");
        for (int k = 0; k < FSI_TIMER_HALO; k++) {
            printf(" %s %.2f s%s", fsi_timer_name(k), fsi_timer_get(k),
                   k + 1 < FSI_TIMER_HALO ? "," : "\n");
        }
        if (c->nranks > 1) {
            fsi_idx own = 0, ghost = 0;
            for (int k = 0; k < c->n_bodies; k++) {
                own += c->bodies[k].ps->n_owned;
                ghost += c->bodies[k].ps->n_ghost;
            }
            printf("sphfsi: rank 0: %d owned particles, %d ghosts (halo fraction %.3f), "
                   "halo exchange %.2f s of the above\n",
                   (int)own, (int)ghost, own > 0 ? (double)ghost / own : 0,
                   fsi_timer_get(FSI_TIMER_HALO));
            if (busy[1] > 0) {
                printf("sphfsi: load balance: busy time (timed work less halo waits) %.2f s to "
                       "%.2f s over the ranks (%.0f %% imbalance)\n",
                       busy[0], busy[1], 100.0 * (busy[1] / busy[2] - 1.0));
            }
        }
        double per = 0, ntl = 0;
        for (int k = 0; k < c->n_bodies; k++) {
            if (c->bodies[k].tl) {
                fsi_real m;
                fsi_tlsph_bond_counts(c->bodies[k].tl, NULL, &m);
                per += m * c->bodies[k].ps->n_owned;
                ntl += c->bodies[k].ps->n_owned;
            }
        }
        const double np = (double)np_all / c->nranks;
        if (ntl > 0) {
            printf("sphfsi: TLSPH bonds per particle %.1f\n", per / ntl);
        }
        printf("sphfsi: memory peak %.2f MiB = %.0f bytes/particle%s\n",
               fsi_mem_peak() / 1048576.0, (double)fsi_mem_peak() / np,
               c->nranks > 1 ? " (rank 0, its share of the particles)" : "");
        printf("sphfsi: ParaView index: %s/%s.xdmf\n", outdir, c->output.base);
    }
free_case:
    fsi_case_destroy(&c);
free_sets:
    free(sets);
done:
    MPI_Finalize();
    return status;
}
