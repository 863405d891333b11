/* SPDX-License-Identifier: MIT
 * app/main.c - the sphfsi command line: `run`, `check` and `compare`. The only place that prints
 * errors, calls MPI_Init/MPI_Finalize and chooses the exit status:
 *   0 success, 1 run-time failure (numerical blow-up, I/O), 2 bad input (deck, flags);
 *   compare: 0 within tolerance, 1 not, 2 bad input. compare needs no MPI and starts none. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <mpi.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/cli.h"
#include "app/compare.h"
#include "app/driver.h"
#include "app/outdir.h"
#include "core/comm.h"
#include "core/log.h"
#include "core/mem.h"
#include "core/timer.h"
#include "io/checkpoint.h"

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
               "                  [--overwrite] [--force-unlock] [--quiet]\n"
               "       sphfsi check DECK [--set key.path=value ...] [--np N]\n"
               "       sphfsi compare RUN REFERENCE [--rtol R] [--atol A] [--columns LIST]\n"
               "                  [--time T0:T1] [--tolerances FILE] [--junit FILE]\n"
               "                  [--peaks [--time-tol S]]\n"
               "       sphfsi --version | --help\n"
               "\n"
               "  run     validate DECK, then simulate it, writing snapshots (HDF5 + XDMF),\n"
               "          probes (CSV) and the resolved deck into DIR (default out/<deck name>)\n"
               "  check   validate DECK and print bodies, particle counts, the stable time step,\n"
               "          and what sets it, memory and run-time estimates (real steps timed;\n"
               "          --np N: the memory per rank of an N-rank run); writes nothing\n"
               "  --set   override a deck value, e.g. --set bodies.0.material.young=2e11\n"
               "  --restart FILE\n"
               "          continue the run of DECK from checkpoint FILE (e.g.\n"
               "          DIR/checkpoints/latest.h5) into the same DIR, exactly as if never\n"
               "          stopped; SIGTERM or SIGINT make a run write a checkpoint and stop\n"
               "          (exit status 128 + the signal's number)\n"
               "  --overwrite\n"
               "          DIR holds an earlier run's output: remove sphfsi's files there first\n"
               "          (without it such a DIR is refused, exit status 2; a DIR in use by\n"
               "          another run always is)\n"
               "  --force-unlock\n"
               "          take over DIR's lock file where the file system has no locks and\n"
               "          its holder's host cannot be asked\n"
               "  compare RUN's probe files (RUN/probes/*.csv) against REFERENCE's (a run\n"
               "          folder, or one CSV file: RUN's probe of its name), column by column on\n"
               "          the common times (REFERENCE interpolated linearly at RUN's); each\n"
               "          within A + R * (the column's range in REFERENCE); prints the largest\n"
               "          differences, worst first, and the verdict; exit status 0 within\n"
               "          tolerance, 1 not, 2 bad input; needs no mpirun (docs/ci.md)\n"
               "  --rtol R, --atol A  relative (to the range) and absolute tolerance\n"
               "          (defaults 1e-6, 0)\n"
               "  --columns LIST  only these probe.column names, comma-separated, globs\n"
               "          allowed (tip.u_x,coupling.*)\n"
               "  --time T0:T1  only times in [T0, T1] (either side may be left out)\n"
               "  --tolerances FILE  per column: lines `probe.column rtol atol` (globs, #\n"
               "          comments; the last matching line wins)\n"
               "  --junit FILE  also write JUnit XML (one testcase per probe.column)\n"
               "  --peaks  runs at other resolutions: each column's maximum and minimum\n"
               "          (values and times) and impulse (its integral over the times)\n"
               "  --time-tol S  the peaks' time tolerance [s] (default: rtol times the\n"
               "          compared duration plus the coarser sampling step; inf: not compared)\n");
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

/* The command line: a command, its deck and flags. */
struct cli {
    const char *cmd, *deck, *outdir, *restart;
    bool quiet, overwrite, force_unlock;
    int np; /* check --np N: the memory per rank of an N-rank run */
    int nsets;
    char **sets; /* into argv */
};

/* 0 when @p a holds a command to run, else the exit status (after the message). */
static int parse_args(int argc, char **argv, struct cli *a)
{
    a->cmd = argv[1];
    for (int k = 2; k < argc; k++) {
        const char *s = argv[k];
        if (!strcmp(s, "--np") && !strcmp(a->cmd, "check")) {
            char *end = NULL;
            const long np = k + 1 < argc ? strtol(argv[k + 1], &end, 10) : 0;
            if (np < 1 || np > 1 << 20 || !end || *end) {
                fprintf(stderr, "sphfsi: error: --np needs a rank count (1 to %d)\n", 1 << 20);
                return FSI_EXIT_INPUT;
            }
            a->np = (int)np;
            k++;
        } else if (!strcmp(s, "--out") || !strcmp(s, "--set") || !strcmp(s, "--restart")) {
            if (k + 1 >= argc) {
                fprintf(stderr, "sphfsi: error: %s needs a value\n", s);
                return FSI_EXIT_INPUT;
            }
            const char **to = !strcmp(s, "--out")       ? &a->outdir
                              : !strcmp(s, "--restart") ? &a->restart
                                                        : NULL;
            if (to) {
                *to = argv[++k];
            } else {
                a->sets[a->nsets++] = argv[++k];
            }
        } else if (!strncmp(s, "--set=", 6)) {
            a->sets[a->nsets++] = argv[k] + 6;
        } else if (!strncmp(s, "--out=", 6)) {
            a->outdir = s + 6;
        } else if (!strncmp(s, "--restart=", 10)) {
            a->restart = s + 10;
        } else if (!strcmp(s, "--quiet") || !strcmp(s, "-q")) {
            a->quiet = true;
        } else if (!strcmp(s, "--overwrite") && !strcmp(a->cmd, "run")) {
            a->overwrite = true;
        } else if (!strcmp(s, "--force-unlock") && !strcmp(a->cmd, "run")) {
            a->force_unlock = true;
        } else if (s[0] == '-') {
            fprintf(stderr, "sphfsi: error: unknown option '%s'\n", s);
            return FSI_EXIT_INPUT;
        } else if (!a->deck) {
            a->deck = s;
        } else {
            fprintf(stderr, "sphfsi: error: more than one deck given ('%s', '%s')\n", a->deck, s);
            return FSI_EXIT_INPUT;
        }
    }
    if (!a->deck) {
        fprintf(stderr, "sphfsi: error: %s needs a DECK\n", a->cmd);
        return FSI_EXIT_INPUT;
    }
    if (!strcmp(a->cmd, "check") && (a->outdir || a->restart)) {
        fprintf(stderr, "sphfsi: error: check writes nothing; --%s is not accepted\n",
                a->outdir ? "out" : "restart");
        return FSI_EXIT_INPUT;
    }
    return 0;
}

/* A restart continues a run in its folder: refused before anything is written there. */
static int check_restart(const char *restart, const char *outdir)
{
    struct stat sb;
    if (stat(outdir, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
        fprintf(stderr,
                "sphfsi: error: --restart %s: output folder '%s' does not exist; a restart "
                "continues the run in the folder that holds its probes and snapshots (--out)\n",
                restart, outdir);
        return FSI_EXIT_INPUT;
    }
    fsi_checkpoint *ck = NULL;
    fsi_err e = fsi_checkpoint_open(restart, MPI_COMM_WORLD, &ck, NULL, NULL);
    fsi_checkpoint_close(&ck);
    if (e != FSI_OK) {
        fprintf(stderr, "sphfsi: error: --restart %s: %s\n", restart, fsi_err_first());
        return FSI_EXIT_INPUT;
    }
    return 0;
}

/* The end of a run: steps, the time split, on several ranks the halo and load balance, bonds,
 * memory, where the ParaView index is. */
static void summary(const struct fsi_case *c, const struct fsi_run_stats *st, fsi_idx np_all,
                    bool quiet, const char *outdir)
{
    /* each rank's busy time: its timed work less its time in halo exchanges (which includes
     * waiting for slower ranks); min, max and mean over the ranks (collective) */
    double busy[3] = {0, 0, 0};
    if (c->nranks > 1) {
        double mine = -fsi_timer_get(FSI_TIMER_HALO);
        for (int k = 0; k < FSI_TIMER_HALO; k++) {
            mine += fsi_timer_get(k);
        }
        busy[0] = busy[1] = busy[2] = mine;
        if (fsi_comm_min_real(MPI_COMM_WORLD, &busy[0], 1) != FSI_OK ||
            fsi_comm_max_real(MPI_COMM_WORLD, &busy[1], 1) != FSI_OK ||
            fsi_comm_sum_real(MPI_COMM_WORLD, &busy[2], 1) != FSI_OK) {
            fsi_err_clear(); /* the summary goes without the load balance */
            busy[0] = busy[1] = busy[2] = 0;
        }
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
    if (quiet) {
        return;
    }
    {
        printf("sphfsi: done: %ld steps (%ld force evaluations) to t = %.6e s in %.2f s wall "
               "(%.3g particle-steps/s)\n",
               st->steps, st->rhs_evals, st->t_end, st->wall, st->particle_steps_per_s);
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
            if (c->bodies[k].ops->bonds_per_particle) {
                const fsi_real m = c->bodies[k].ops->bonds_per_particle(&c->bodies[k]);
                per += m * c->bodies[k].ps->n_owned;
                ntl += c->bodies[k].ps->n_owned;
            }
        }
        const double np = (double)np_all / c->nranks;
        if (ntl > 0) {
            printf("sphfsi: bonds per particle %.1f (solids with reference bonds)\n", per / ntl);
        }
        printf("sphfsi: memory peak %.2f MiB = %.0f bytes/particle%s; resident set peak %.2f MiB\n",
               fsi_mem_peak() / 1048576.0, (double)fsi_mem_peak() / np,
               c->nranks > 1 ? " (rank 0, its share of the particles)" : "",
               fsi_cli_resident_peak() / 1048576.0);
        if (getenv("FSI_MEM_REPORT")) { /* the labelled allocations, current and peak */
            fsi_mem_report(stdout);
        }
        printf("sphfsi: ParaView index: %s/%s.xdmf\n", outdir, c->output.base);
    }
}

static int cmd_run(struct fsi_case *c, struct cli *a, int rank)
{
    char outbuf[4096];
    const char *outdir = a->outdir;
    if (!outdir) {
        default_outdir(a->deck, outbuf, sizeof outbuf);
        outdir = outbuf;
    }
    if (a->restart) {
        const int status = check_restart(a->restart, outdir);
        if (status) {
            return status;
        }
    }
    const struct fsi_outdir_opts oo = {
        .restart = a->restart != NULL, .overwrite = a->overwrite, .force_unlock = a->force_unlock};
    const int claimed = fsi_outdir_claim(outdir, &oo, rank); /* before anything is written */
    if (claimed) {
        return claimed;
    }
    char resolved[4200];
    snprintf(resolved, sizeof resolved, "%s/deck.resolved.yml", outdir);
    fsi_err e = rank == 0 ? fsi_params_write(c->params, resolved) : FSI_OK;
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    fsi_idx np_all;
    e = fsi_case_particles(c, &np_all); /* collective when decomposed */
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    const bool quiet = a->quiet || rank != 0;
    if (!quiet) {
        printf("sphfsi: %s: %d bodies, %d particles, dimension %d, %d rank%s, output in %s\n",
               a->deck, c->n_bodies, (int)np_all, c->dim, c->nranks, c->nranks > 1 ? "s" : "",
               outdir);
    }
    struct fsi_run_stats st = {0};
    install_stop_handlers();
    const struct fsi_run_opts ro = {
        .outdir = outdir, .quiet = quiet, .restart = a->restart, .stop = &g_stop};
    e = fsi_run(c, &ro, &st);
    if (e == FSI_ERR_INTERRUPTED) {
        if (rank == 0) {
            fprintf(stderr, "sphfsi: %s\n", fsi_err_first());
        }
        if (st.checkpoint[0] && rank == 0) {
            fprintf(stderr, "sphfsi: continue with: sphfsi run %s --out %s --restart %s\n", a->deck,
                    outdir, st.checkpoint);
        }
        return 128 + (int)g_stop;
    }
    if (e != FSI_OK) {
        return fsi_cli_report(e);
    }
    summary(c, &st, np_all, quiet, outdir);
    fsi_outdir_release();
    return 0;
}

/* Read the deck and run the command: 0, or the exit status. */
static int command(struct cli *a, int rank)
{
    const size_t rss0 = fsi_cli_resident(); /* check measures the growth from here */
    struct fsi_case *c = NULL;
    fsi_err e = fsi_case_create(a->deck, a->nsets, a->sets, &c);
    if (e != FSI_OK) {
        const int status =
            (e == FSI_ERR_CONFIG || e == FSI_ERR_IO) ? FSI_EXIT_INPUT : fsi_cli_report(e);
        if (status == FSI_EXIT_INPUT) {
            fprintf(stderr, "sphfsi: error: %s\n", fsi_err_first());
        }
        return status;
    }
    fsi_timer_stop(FSI_TIMER_SETUP);
    const int status =
        !strcmp(a->cmd, "check") ? fsi_cli_check(c, a->np, rss0) : cmd_run(c, a, rank);
    fsi_case_destroy(&c);
    return status;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "compare")) { /* reads CSV files: no MPI */
        return fsi_compare_command(argc - 1, argv + 1, stdout, stderr);
    }
    int rank = 0, status = 0;
    if (fsi_comm_init(&argc, &argv) != FSI_OK || fsi_comm_rank(MPI_COMM_WORLD, &rank) != FSI_OK) {
        fprintf(stderr, "sphfsi: error: %s", fsi_err_message());
        return 1;
    }
    fsi_log_set_rank(rank);
    if (rank != 0 && !freopen("/dev/null", "w", stdout)) { /* rank 0 reports; errors stay */
        fprintf(stderr, "sphfsi: rank %d: cannot silence its standard output\n", rank);
    }
    fsi_timer_start(FSI_TIMER_SETUP);
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        status = argc < 2 ? FSI_EXIT_INPUT : 0;
    } else if (!strcmp(argv[1], "--version")) {
        printf("sphfsi 0.1.0\n");
    } else if (strcmp(argv[1], "run") != 0 && strcmp(argv[1], "check") != 0) {
        fprintf(stderr, "sphfsi: error: unknown command '%s'\n", argv[1]);
        usage(stderr);
        status = FSI_EXIT_INPUT;
    } else {
        struct cli a = {.sets = calloc((size_t)argc, sizeof(char *))};
        status = a.sets ? parse_args(argc, argv, &a) : 1;
        if (status == 0) {
            status = command(&a, rank);
        }
        free(a.sets);
    }
    fsi_comm_finalize();
    return status;
}
