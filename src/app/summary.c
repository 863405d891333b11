/* SPDX-License-Identifier: MIT
 * app/summary.c - OUT/summary.json: a run summarised for a machine (docs/output.md, "Run
 * summary"; schema docs/summary.schema.json): what ran (version, inputs and their SHA-256, ranks),
 * how it ended, per body its size and field maxima, per probe column its extremes, the
 * invariants the probes track, and apart the fields that differ between identical runs. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <mpi.h>
#include <openssl/evp.h>

#include "app/run.h"
#include "core/comm.h"
#include "core/fields.h"
#include "core/mem.h"
#include "core/timer.h"

#ifndef FSI_GIT_COMMIT
#define FSI_GIT_COMMIT "unknown"
#endif
#define FSI_VERSION "0.1.0"

/* --- a small JSON writer: numbers, non-finite ones as null, escaped strings --------------- */

static void j_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; s && *s; s++) {
        const unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') {
            fprintf(f, "\\%c", ch);
        } else if (ch < 0x20) {
            fprintf(f, "\\u%04x", ch);
        } else {
            fputc(ch, f);
        }
    }
    fputc('"', f);
}

static void j_num(FILE *f, double v)
{
    if (isfinite(v)) {
        fprintf(f, "%.17g", v);
    } else {
        fputs("null", f);
    }
}

static void j_key(FILE *f, int *first, const char *key)
{
    fputs(*first ? "" : ", ", f);
    *first = 0;
    j_str(f, key);
    fputs(": ", f);
}

/* SHA-256 of file @p path as hex into @p hex (65 bytes); "" when unreadable. */
static void sha256_file(const char *path, char hex[65])
{
    hex[0] = '\0';
    FILE *f = fopen(path, "rb");
    EVP_MD_CTX *ctx = f ? EVP_MD_CTX_new() : NULL;
    if (ctx && EVP_DigestInit_ex(ctx, EVP_sha256(), NULL) == 1) {
        unsigned char buf[65536], md[EVP_MAX_MD_SIZE];
        size_t n;
        int ok = 1;
        while (ok && (n = fread(buf, 1, sizeof buf, f)) > 0) {
            ok = EVP_DigestUpdate(ctx, buf, n) == 1;
        }
        unsigned int len = 0;
        if (ok && !ferror(f) && EVP_DigestFinal_ex(ctx, md, &len) == 1) {
            for (unsigned int k = 0; k < len; k++) {
                snprintf(hex + 2 * k, 3, "%02x", md[k]);
            }
        }
    }
    EVP_MD_CTX_free(ctx);
    if (f) {
        fclose(f);
    }
}

static void j_file(FILE *f, const char *path)
{
    char hex[65];
    sha256_file(path, hex);
    fputs("{\"path\": ", f);
    j_str(f, path);
    fputs(", \"sha256\": ", f);
    if (hex[0]) {
        j_str(f, hex);
    } else {
        fputs("null", f);
    }
    fputs("}", f);
}

/* --- what the run ended with -------------------------------------------------------------- */

static const char *exit_reason(const struct fsi_run_ctx *r, bool complete, fsi_err e)
{
    if (e == FSI_ERR_INTERRUPTED) {
        return "interrupted";
    }
    if (e == FSI_ERR_NUMERIC) {
        return "numerical failure";
    }
    if (e != FSI_OK) {
        return "error";
    }
    if (!complete) {
        return "running";
    }
    return r->t >= r->c->solver.end_time * (1 - 1e-12) ? "end time" : "max steps";
}

/* Per body: its owned count (summed), its elements, the ranks owning any of its particles (a
 * decomposition that leaves a rank empty is visible to tests), and the largest speed, von Mises
 * stress, plastic strain and pressure over its particles and cells (-inf: none; NaN where
 * non-finite). */
struct body_max {
    double count, elements, owning, v[4];
};
static const char *const max_names[4] = {"speed", "von_mises", "plastic_strain", "pressure"};

static double fmax_nan(double a, double b)
{
    return isnan(a) || isnan(b) ? NAN : fmax(a, b);
}

static void field_max(const fsi_real *d, fsi_idx n, double *m)
{
    for (fsi_idx i = 0; d && i < n; i++) {
        *m = fmax_nan(*m, d[i]);
    }
}

static void body_maxima(struct fsi_body *b, struct body_max *bm)
{
    const struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    bm->count = ps->n_owned;
    bm->owning = ps->n_owned > 0;
    bm->elements = 0;
    for (int k = 0; k < 4; k++) {
        bm->v[k] = -INFINITY;
    }
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        double s = 0;
        for (int d = 0; d < dim; d++) {
            s += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
        }
        bm->v[0] = fmax_nan(bm->v[0], sqrt(s));
    }
    static const char *const fields[3] = {FSI_FLD_VM, "plastic_strain", FSI_FLD_PRESSURE};
    for (int k = 0; k < 3; k++) {
        const int f = fsi_particles_find(ps, fields[k]);
        if (f >= 0 && ps->fields[f].type == FSI_T_REAL && ps->fields[f].ncomp == 1) {
            field_max(fsi_particles_real(ps, f), ps->n_owned, &bm->v[k + 1]);
        }
    }
    const struct fsi_snapshot_mesh *m = b->ops->mesh ? b->ops->mesh(b) : NULL;
    fsi_idx nc = 0;
    for (int k = 0; m && k < m->n_blocks; k++) {
        nc += m->blocks[k].n;
    }
    bm->elements = (double)nc;
    for (int q = 0; m && q < m->n_fields; q++) {
        for (int k = 0; k < 2; k++) {
            if (strcmp(m->fields[q].name, fields[k]) == 0 && m->fields[q].ncomp == 1) {
                field_max(m->fields[q].data, nc, &bm->v[k + 1]);
            }
        }
    }
}

/* The bodies' maxima on every rank (collective unless after a failure, !@p ok: the ranks may
 * not all have failed, so each keeps its own). Output fields are refreshed first only when
 * @p refresh (the end of the run): a summary at a checkpoint must not touch what later
 * checkpoints hold, and after a failure the failure's message must stay the first. */
static fsi_err all_maxima(struct fsi_run_ctx *r, struct body_max *bm, bool ok, bool refresh)
{
    struct fsi_case *c = r->c;
    for (int k = 0; k < c->n_bodies; k++) {
        struct fsi_body *b = &c->bodies[k];
        if (refresh && b->ops->output) {
            FSI_CALL(b->ops->output(b));
        }
        body_maxima(b, &bm[k]);
    }
    if (c->nranks > 1 && ok) {
        for (int k = 0; k < c->n_bodies; k++) {
            double mx[6] = {bm[k].v[0], bm[k].v[1], bm[k].v[2], bm[k].v[3], 0, 0}, sum[3] = {
                bm[k].count, bm[k].elements, bm[k].owning};
            int bad[4];
            for (int q = 0; q < 4; q++) {
                bad[q] = isnan(mx[q]);
                mx[q] = isnan(mx[q]) ? -INFINITY : mx[q];
            }
            FSI_CALL(fsi_comm_max_real(MPI_COMM_WORLD, mx, 4));
            FSI_CALL(fsi_comm_max_int(MPI_COMM_WORLD, bad, 4));
            FSI_CALL(fsi_comm_sum_real(MPI_COMM_WORLD, sum, 3));
            for (int q = 0; q < 4; q++) {
                bm[k].v[q] = bad[q] ? NAN : mx[q];
            }
            bm[k].count = sum[0];
            bm[k].elements = sum[1];
            bm[k].owning = sum[2];
        }
    }
    return FSI_OK;
}

/* --- the file ------------------------------------------------------------------------------ */

static void write_bodies(FILE *f, const struct fsi_case *c, const struct body_max *bm)
{
    fputs("  \"bodies\": [", f);
    for (int k = 0; k < c->n_bodies; k++) {
        int first = 1;
        fputs(k ? ",\n    {" : "\n    {", f);
        j_key(f, &first, "name");
        j_str(f, c->bodies[k].name);
        j_key(f, &first, "kind");
        j_str(f, c->bodies[k].ops->kind);
        j_key(f, &first, "particles");
        fprintf(f, "%.0f", bm[k].count);
        j_key(f, &first, "ranks_owning");
        fprintf(f, "%.0f", bm[k].owning);
        if (c->bodies[k].ops->mesh) {
            j_key(f, &first, "elements");
            fprintf(f, "%.0f", bm[k].elements);
        }
        j_key(f, &first, "max");
        fputs("{", f);
        int f2 = 1;
        for (int q = 0; q < 4; q++) {
            if (bm[k].v[q] == -INFINITY) {
                continue; /* the body has no such field */
            }
            j_key(f, &f2, max_names[q]);
            j_num(f, bm[k].v[q]);
        }
        fputs("}}", f);
    }
    fputs("\n  ],\n", f);
}

/* Per probe and column: min, max, first, final, their times, rows; then the invariants. */
static void write_probes(FILE *f, const struct fsi_run_ctx *r)
{
    const struct fsi_case *c = r->c;
    static const char *const stat_names[] = {"min", "max", "first", "final", "t_min", "t_max"};
    fputs("  \"probes\": {", f);
    int col = 0;
    for (int k = 0; k < c->n_probes; k++) {
        char cols[16][16];
        const int n = fsi_probe_columns(c, &c->probes[k], cols);
        fputs(k ? ",\n    " : "\n    ", f);
        j_str(f, c->probes[k].name);
        fputs(": {", f);
        for (int q = 0; q < n; q++, col++) {
            const fsi_real *ps = r->pstat + (size_t)col * FSI_PSTAT;
            fputs(q ? ", " : "", f);
            j_str(f, cols[q]);
            fputs(": {", f);
            int first = 1;
            for (int s = 0; s < 6; s++) {
                j_key(f, &first, stat_names[s]);
                j_num(f, ps[FSI_PS_ROWS] > 0 || s == FSI_PS_FINAL ? ps[s] : NAN);
            }
            j_key(f, &first, "rows");
            fprintf(f, "%.0f", ps[FSI_PS_ROWS] + ps[FSI_PS_NONFINITE]);
            j_key(f, &first, "nonfinite");
            fprintf(f, "%.0f", ps[FSI_PS_NONFINITE]);
            fputs("}", f);
        }
        fputs("}", f);
    }
    fputs("\n  },\n", f);
}

/* The column @p name of probe @p k: its statistics (NULL if none). */
static const fsi_real *stat_of(const struct fsi_run_ctx *r, int k, const char *name)
{
    const struct fsi_case *c = r->c;
    int col = 0;
    for (int p = 0; p < c->n_probes; p++) {
        char cols[16][16];
        const int n = fsi_probe_columns(c, &c->probes[p], cols);
        for (int q = 0; q < n; q++, col++) {
            if (p == k && strcmp(cols[q], name) == 0) {
                return r->pstat + (size_t)col * FSI_PSTAT;
            }
        }
    }
    return NULL;
}

/* mass drift (max - min) / |first| per mass probe, the coupling balance's largest value, and per
 * energy probe the range of its balance column over the largest magnitude of its others. */
static void write_invariants(FILE *f, const struct fsi_run_ctx *r)
{
    const struct fsi_case *c = r->c;
    fputs("  \"invariants\": {", f);
    int first = 1;
    for (int k = 0; k < c->n_probes; k++) {
        const struct fsi_probe *pr = &c->probes[k];
        char key[FSI_NAME + 32];
        if (pr->kind == FSI_PROBE_MASS) {
            const fsi_real *s = stat_of(r, k, "mass");
            snprintf(key, sizeof key, "mass_drift.%s", pr->name);
            j_key(f, &first, key);
            j_num(f, s && s[FSI_PS_ROWS] > 0 && s[FSI_PS_NONFINITE] == 0
                         ? (s[FSI_PS_MAX] - s[FSI_PS_MIN]) / fabs(s[FSI_PS_FIRST])
                         : NAN);
        } else if (pr->kind == FSI_PROBE_COUPLING) {
            const fsi_real *s = stat_of(r, k, "balance");
            snprintf(key, sizeof key, "coupling_balance.%s", pr->name);
            j_key(f, &first, key);
            j_num(f, s && s[FSI_PS_NONFINITE] == 0 ? s[FSI_PS_MAX] : NAN);
        } else if (pr->kind == FSI_PROBE_ENERGY) {
            char cols[16][16];
            const int n = fsi_probe_columns(c, pr, cols);
            double scale = 0, drift = NAN;
            bool finite = true;
            for (int q = 0; q < n; q++) {
                const fsi_real *s = stat_of(r, k, cols[q]);
                finite = finite && s[FSI_PS_NONFINITE] == 0;
                if (strcmp(cols[q], "total") == 0) {
                    drift = s[FSI_PS_MAX] - s[FSI_PS_MIN];
                } else {
                    scale = fmax(scale, fmax(fabs(s[FSI_PS_MAX]), fabs(s[FSI_PS_MIN])));
                }
            }
            snprintf(key, sizeof key, "energy_drift.%s", pr->name);
            j_key(f, &first, key);
            j_num(f, finite && scale > 0 ? drift / scale : NAN);
        }
    }
    fputs("},\n", f);
}

static void write_run(FILE *f, const struct fsi_run_ctx *r, bool complete, fsi_err e,
                      const char *why)
{
    const struct fsi_case *c = r->c;
    fprintf(f, "{\n  \"schema\": \"sphfsi-summary-1\",\n  \"complete\": %s,\n",
            complete ? "true" : "false");
    fputs("  \"exit\": {\"reason\": ", f);
    j_str(f, exit_reason(r, complete, e));
    fputs(", \"message\": ", f);
    if (e != FSI_OK) {
        j_str(f, why);
    } else {
        fputs("null", f);
    }
    fputs("},\n  \"sphfsi\": {\"version\": \"" FSI_VERSION "\", \"commit\": ", f);
    j_str(f, FSI_GIT_COMMIT);
    fputs("},\n  \"inputs\": {\"deck\": ", f);
    j_file(f, c->deck);
    char resolved[FSI_RUN_PATH + 32];
    snprintf(resolved, sizeof resolved, "%s/deck.resolved.yml", r->outdir);
    fputs(", \"resolved_deck\": ", f);
    j_file(f, resolved);
    fputs(", \"files\": [", f);
    for (int k = 0; k < c->n_inputs; k++) {
        fputs(k ? ", " : "", f);
        j_file(f, c->inputs[k]);
    }
    fprintf(f, "]},\n  \"ranks\": %d,\n  \"steps\": %ld,\n  \"t\": ", c->nranks, r->step);
    j_num(f, r->t);
    fputs(",\n  \"end_time\": ", f);
    j_num(f, c->solver.end_time);
    fputs(",\n", f);
}

fsi_err fsi_run_write_summary(struct fsi_run_ctx *r, bool complete, fsi_err e)
{
    struct fsi_case *c = r->c;
    if (!r->outdir) {
        return FSI_OK;
    }
    char why[2048] = "";
    if (e != FSI_OK) { /* the run's own message, kept across what the summary does */
        snprintf(why, sizeof why, "%s", fsi_err_first());
    }
    struct body_max *bm = fsi_malloc("summary", (size_t)c->n_bodies + 1, sizeof(*bm));
    FSI_CHECK(bm, FSI_ERR_MEM, "cannot allocate the summary");
    fsi_err err = all_maxima(r, bm, e == FSI_OK, complete && e == FSI_OK);
    if (err == FSI_OK && c->rank == 0) {
        char path[FSI_RUN_PATH + 32], tmp[FSI_RUN_PATH + 40];
        snprintf(path, sizeof path, "%s/summary.json", r->outdir);
        snprintf(tmp, sizeof tmp, "%s.tmp", path);
        FILE *f = fopen(tmp, "w");
        if (f) {
            write_run(f, r, complete, e, why);
            write_bodies(f, c, bm);
            write_probes(f, r);
            write_invariants(f, r);
            char host[256] = "?", date[64] = "?";
            gethostname(host, sizeof host - 1);
            const time_t now = time(NULL);
            struct tm tm;
            if (gmtime_r(&now, &tm)) {
                strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
            }
            fputs("  \"volatile\": {\"wall_s\": ", f);
            j_num(f, fsi_wtime() - r->wall0);
            fputs(", \"date\": ", f);
            j_str(f, date);
            fputs(", \"host\": ", f);
            j_str(f, host);
            fputs("}\n}\n", f);
        }
        bool ok = f && !ferror(f);
        ok = (f && fclose(f) == 0) && ok && rename(tmp, path) == 0;
        if (!ok) {
            remove(tmp);
        }
        fsi_free(bm);
        FSI_CHECK(ok, FSI_ERR_IO, "cannot write '%s'", path);
        return FSI_OK;
    }
    fsi_free(bm);
    return err;
}
