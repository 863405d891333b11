/* SPDX-License-Identifier: MIT
 * app/probes.c - the probe table: each probe kind's columns, values and reduction over the
 * ranks, side by side; the probe files' rows. */
#include <math.h>
#include <string.h>
#include <mpi.h>

#include "app/run.h"
#include "core/comm.h"
#include "core/fields.h"
#include "core/mem.h"

#define PROBE_COLS 16

static const char *const axes[] = {"x", "y", "z"};

/* One probe kind: its column names, its row (each rank its particles' share) and, on several
 * ranks, how the shares combine (NULL: summed). */
struct probe_kind {
    int (*columns)(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16]);
    int (*values)(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val);
    fsi_err (*reduce)(const struct fsi_run_ctx *r, const struct fsi_probe *pr, int n,
                      const fsi_real *val, fsi_real *all);
    bool reduced; /* the values are already the same on every rank */
};

static int vector_cols(int dim, const char *pre, char (*cols)[16], int n)
{
    for (int d = 0; d < dim; d++) {
        snprintf(cols[n++], 16, "%s_%s", pre, axes[d]);
    }
    return n;
}

static int named_cols(const char *const *names, int k, char (*cols)[16], int n)
{
    for (int q = 0; q < k; q++) {
        snprintf(cols[n++], 16, "%s", names[q]);
    }
    return n;
}

static fsi_err reduce_max(const fsi_real *val, fsi_real *all, int first, int count)
{
    return fsi_comm_allreduce(MPI_COMM_WORLD, &val[first], &all[first], count, MPI_DOUBLE, MPI_MAX);
}

/* --- point: the particle nearest a point (reference configuration) ---------------------------- */

static int point_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    const char *pre = pr->quantity == FSI_Q_DISPLACEMENT ? "u"
                      : pr->quantity == FSI_Q_VELOCITY   ? "v"
                                                         : "x";
    return vector_cols(c->dim, pre, cols, 0);
}

static int point_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_particles *ps = r->c->bodies[pr->body].ps;
    const int dim = ps->dim;
    if (pr->particle < 0) { /* another rank owns the particle: this one adds zeros to the sum */
        memset(val, 0, sizeof(fsi_real) * (size_t)dim);
        return dim;
    }
    const size_t i = (size_t)pr->particle;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_REF));
    if (pr->n_w > 0) { /* a meshed body: interpolated at the point */
        for (int d = 0; d < dim; d++) {
            fsi_real s = 0;
            for (int k = 0; k < pr->n_w; k++) {
                const size_t q = (size_t)pr->node[k] * dim + d;
                s += pr->w[k] * (pr->quantity == FSI_Q_DISPLACEMENT ? x[q] - X[q]
                                 : pr->quantity == FSI_Q_VELOCITY   ? v[q]
                                                                    : x[q]);
            }
            val[d] = s;
        }
        return dim;
    }
    for (int d = 0; d < dim; d++) {
        val[d] = pr->quantity == FSI_Q_DISPLACEMENT ? x[i * dim + d] - X[i * dim + d]
                 : pr->quantity == FSI_Q_VELOCITY   ? v[i * dim + d]
                                                    : x[i * dim + d];
    }
    return dim;
}

/* --- stress: the Cauchy stress of the particle nearest a point ------------------------------- */

static int stress_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    static const char *const names[] = {"s_xx", "s_yy", "s_zz",     "s_yz",
                                        "s_xz", "s_xy", "von_mises"};
    return named_cols(names, 7, cols, 0);
}

static int stress_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_particles *ps = r->c->bodies[pr->body].ps;
    if (pr->particle < 0) {
        memset(val, 0, sizeof(fsi_real) * 7);
        return 7;
    }
    const size_t i = (size_t)pr->particle;
    const fsi_real *s = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_STRESS)) + i * 9;
    const int idx[6] = {0, 4, 8, 5, 2, 1};
    for (int k = 0; k < 6; k++) {
        val[k] = s[idx[k]];
    }
    val[6] = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_VM))[i];
    return 7;
}

/* --- section, strain gauge: a meshed body's own ---------------------------------------------- */

static int section_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    static const char *const names[] = {"N", "V", "M"};
    return named_cols(names, 3, cols, 0);
}

static int gauge_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    static const char *const names[] = {"strain"};
    return named_cols(names, 1, cols, 0);
}

static int site_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    return b->ops->probe_values(b, pr, val);
}

/* --- energy: the body kind's own balance ------------------------------------------------------ */

static int energy_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    const struct fsi_body *b = &c->bodies[pr->body];
    return b->ops->energy(b, cols, NULL);
}

static int energy_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    return b->ops->energy(b, NULL, val);
}

/* --- reaction: the force the constraints of a region exert ------------------------------------ */

static int reaction_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)pr;
    return vector_cols(c->dim, "r", cols, 0);
}

static int reaction_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    const struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_REF));
    fsi_real r3[FSI_MAXDIM] = {0, 0, 0};
    for (fsi_idx k = 0; k < ps->n_owned; k++) {
        if (!fsi_shape_contains(&b->regions[pr->region].shape, dim, X + (size_t)k * dim,
                                1e-9 * b->dp)) {
            continue;
        }
        for (int d = 0; d < dim; d++) {
            r3[d] += b->reaction[(size_t)k * dim + d];
        }
    }
    for (int d = 0; d < dim; d++) {
        val[d] = r3[d];
    }
    return dim;
}

/* --- bonds: broken bonds (summed) and the largest stretch (the maximum) ------------------------
 */

static int bonds_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    static const char *const names[] = {"broken", "max_stretch"};
    return named_cols(names, 2, cols, 0);
}

static int bonds_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    b->ops->bonds(b, val);
    return 2;
}

static fsi_err bonds_reduce(const struct fsi_run_ctx *r, const struct fsi_probe *pr, int n,
                            const fsi_real *val, fsi_real *all)
{
    (void)r;
    (void)pr;
    (void)n;
    return reduce_max(val, all, 1, 1);
}

/* --- momentum: linear and angular (about the origin) ----------------------------------------- */

static int momentum_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)pr;
    int n = vector_cols(c->dim, "p", cols, 0);
    if (c->dim == 2) {
        snprintf(cols[n++], 16, "L_z");
        return n;
    }
    return vector_cols(3, "L", cols, n);
}

static int momentum_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_particles *ps = r->c->bodies[pr->body].ps;
    const int dim = ps->dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    fsi_real p3[3] = {0, 0, 0}, L3[3] = {0, 0, 0};
    for (fsi_idx k = 0; k < ps->n_owned; k++) {
        const fsi_real *xk = x + (size_t)k * dim, *vk = v + (size_t)k * dim;
        fsi_real xx[3] = {xk[0], xk[1], dim == 3 ? xk[2] : 0};
        fsi_real vv[3] = {vk[0], vk[1], dim == 3 ? vk[2] : 0};
        for (int d = 0; d < 3; d++) {
            p3[d] += m[k] * vv[d];
        }
        L3[0] += m[k] * (xx[1] * vv[2] - xx[2] * vv[1]);
        L3[1] += m[k] * (xx[2] * vv[0] - xx[0] * vv[2]);
        L3[2] += m[k] * (xx[0] * vv[1] - xx[1] * vv[0]);
    }
    int n = 0;
    for (int d = 0; d < dim; d++) {
        val[n++] = p3[d];
    }
    if (dim == 2) {
        val[n++] = L3[2];
    } else {
        for (int d = 0; d < 3; d++) {
            val[n++] = L3[d];
        }
    }
    return n;
}

/* --- pressure: the fluid's Shepard-interpolated pressure at a point --------------------------- */

static int pressure_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    snprintf(cols[0], 16, "p");
    return 1;
}

static int pressure_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    fsi_real s[2];
    b->ops->pressure_sums(b, pr->point, s);
    val[0] = s[1] > 0 ? s[0] / s[1] : 0.0;
    return 1;
}

static fsi_err pressure_reduce(const struct fsi_run_ctx *r, const struct fsi_probe *pr, int n,
                               const fsi_real *val, fsi_real *all)
{
    (void)n;
    (void)val;
    const struct fsi_body *b = &r->c->bodies[pr->body];
    fsi_real tot[2]; /* the Shepard sums, then p */
    b->ops->pressure_sums(b, pr->point, tot);
    FSI_CALL(fsi_comm_sum_real(MPI_COMM_WORLD, tot, 2));
    all[0] = tot[1] > 0 ? tot[0] / tot[1] : 0.0;
    return FSI_OK;
}

/* --- front: the largest x . dir of the fluid (the maximum) and mass ----------------------------
 */

static int front_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    snprintf(cols[0], 16, "front");
    return 1;
}

static int front_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    val[0] = b->ops->front(b, pr->point);
    return 1;
}

static fsi_err front_reduce(const struct fsi_run_ctx *r, const struct fsi_probe *pr, int n,
                            const fsi_real *val, fsi_real *all)
{
    (void)r;
    (void)pr;
    (void)n;
    return reduce_max(val, all, 0, 1);
}

static int mass_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    snprintf(cols[0], 16, "mass");
    return 1;
}

static int mass_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const struct fsi_body *b = &r->c->bodies[pr->body];
    val[0] = b->ops->mass(b);
    return 1;
}

/* --- contact: the layer's pairs, solve, force of the planes, penetration, work -----------------
 */

static int contact_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)pr;
    static const char *const head[] = {"active", "candidates", "iterations", "residual"};
    static const char *const tail[] = {"max_penetration", "work"};
    int n = named_cols(head, 4, cols, 0);
    n = vector_cols(c->dim, "f", cols, n);
    return named_cols(tail, 2, cols, n);
}

static int contact_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    (void)pr;
    const struct fsi_contact_stats *cs = fsi_contact_get_stats(r->c->contact);
    int n = 0;
    val[n++] = (fsi_real)cs->n_active;
    val[n++] = (fsi_real)cs->n_candidates;
    val[n++] = cs->iterations;
    val[n++] = cs->residual;
    for (int d = 0; d < r->c->dim; d++) {
        val[n++] = cs->force[d];
    }
    val[n++] = cs->max_penetration;
    val[n++] = cs->work;
    return n;
}

static fsi_err contact_reduce(const struct fsi_run_ctx *r, const struct fsi_probe *pr, int n,
                              const fsi_real *val, fsi_real *all)
{
    (void)pr;
    (void)n;
    FSI_CALL(reduce_max(val, all, 2, 2));          /* sweeps, residual */
    return reduce_max(val, all, 4 + r->c->dim, 1); /* penetration */
}

/* --- coupling: the fluid's force on the solids, gaps, substeps, action = reaction --------------
 */

static int coupling_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)pr;
    static const char *const tail[] = {"loaded", "min_gap", "min_gap_inner", "substeps", "balance"};
    static const char *const pin[] = {"pinned"};
    int n = vector_cols(c->dim, "f", cols, 0);
    n = named_cols(tail, 5, cols, n);
    return fsi_coupling_get_params(c->coupling)->method == FSI_COUPLING_PINBALL
               ? named_cols(pin, 1, cols, n)
               : n;
}

static int coupling_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    (void)pr;
    const struct fsi_coupling_stats *cs = fsi_coupling_get_stats(r->c->coupling);
    int n = 0;
    for (int d = 0; d < r->c->dim; d++) {
        val[n++] = cs->force[d];
    }
    val[n++] = (fsi_real)cs->n_loaded;
    /* every step since the previous row (fsi_run_write_probes restarts the window) */
    val[n++] = isfinite(cs->window_gap) ? cs->window_gap : -1;
    val[n++] = isfinite(cs->window_gap_interior) ? cs->window_gap_interior : -1;
    val[n++] = r->substeps;
    val[n++] = cs->window_balance; /* the largest since the previous row */
    if (fsi_coupling_get_params(r->c->coupling)->method == FSI_COUPLING_PINBALL) {
        val[n++] = (fsi_real)cs->window_pinned; /* pairs held, the most since the previous row */
    }
    return n;
}

/* --- sensor, force: sampled every step (probe_samples.c); rows read the accumulators ----------
 */

static const fsi_real *acc_of(const struct fsi_run_ctx *r, const struct fsi_probe *pr)
{
    return r->pacc ? r->pacc + r->pacc_at[pr - r->c->probes] : NULL;
}

static int sensor_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)c;
    (void)pr;
    static const char *const names[] = {"p", "p_max", "impulse"};
    return named_cols(names, 3, cols, 0);
}

static int sensor_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const fsi_real *a = acc_of(r, pr);
    val[0] = a ? a[FSI_PACC_LAST] : 0;
    /* the largest since the previous row (the current value if no step since) */
    val[1] = a ? fmax(a[FSI_PACC_MAX], a[FSI_PACC_LAST]) : 0;
    val[2] = a ? a[FSI_PACC_INTEGRAL] : 0;
    return 3;
}

static int force_cols(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    (void)pr;
    int n = vector_cols(c->dim, "f", cols, 0);
    if (c->dim == 2) {
        snprintf(cols[n++], 16, "m_z");
    } else {
        n = vector_cols(3, "m", cols, n);
    }
    return vector_cols(c->dim, "I", cols, n);
}

static int force_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    const fsi_real *a = acc_of(r, pr);
    const int ns = fsi_probe_signal_len(r->c, pr), dim = r->c->dim;
    for (int q = 0; q < ns; q++) { /* force and moment at the row's time */
        val[q] = a ? a[FSI_PACC_LAST * ns + q] : 0;
    }
    for (int d = 0; d < dim; d++) { /* the force's impulse */
        val[ns + d] = a ? a[FSI_PACC_INTEGRAL * ns + d] : 0;
    }
    return ns + dim;
}

/* In the order of enum fsi_probe_kind. */
static const struct probe_kind probe_kinds[FSI_PROBE_KINDS] = {
    [FSI_PROBE_POINT] = {point_cols, point_values, NULL, false},
    [FSI_PROBE_ENERGY] = {energy_cols, energy_values, NULL, false},
    [FSI_PROBE_REACTION] = {reaction_cols, reaction_values, NULL, false},
    [FSI_PROBE_BONDS] = {bonds_cols, bonds_values, bonds_reduce, false},
    [FSI_PROBE_MOMENTUM] = {momentum_cols, momentum_values, NULL, false},
    [FSI_PROBE_STRESS] = {stress_cols, stress_values, NULL, false},
    [FSI_PROBE_PRESSURE] = {pressure_cols, pressure_values, pressure_reduce, false},
    [FSI_PROBE_FRONT] = {front_cols, front_values, front_reduce, false},
    [FSI_PROBE_MASS] = {mass_cols, mass_values, NULL, false},
    [FSI_PROBE_CONTACT] = {contact_cols, contact_values, contact_reduce, false},
    [FSI_PROBE_COUPLING] = {coupling_cols, coupling_values, NULL, true}, /* reduced by the layer */
    [FSI_PROBE_SECTION] = {section_cols, site_values, NULL, false},
    [FSI_PROBE_GAUGE] = {gauge_cols, site_values, NULL, false},
    [FSI_PROBE_SENSOR] = {sensor_cols, sensor_values, NULL, true}, /* reduced when sampled */
    [FSI_PROBE_FORCE] = {force_cols, force_values, NULL, true},
};

int fsi_probe_columns(const struct fsi_case *c, const struct fsi_probe *pr, char (*cols)[16])
{
    return probe_kinds[pr->kind].columns(c, pr, cols);
}

int fsi_probe_values(const struct fsi_run_ctx *r, const struct fsi_probe *pr, fsi_real *val)
{
    return probe_kinds[pr->kind].values(r, pr, val);
}

fsi_err fsi_run_probe_stats(struct fsi_run_ctx *r)
{
    const struct fsi_case *c = r->c;
    char cols[PROBE_COLS][16];
    r->n_pstat = 0;
    for (int k = 0; k < c->n_probes; k++) {
        r->n_pstat += fsi_probe_columns(c, &c->probes[k], cols);
    }
    r->pstat = fsi_malloc("probe stats", (size_t)r->n_pstat * FSI_PSTAT + 1, sizeof(fsi_real));
    FSI_CHECK(r->pstat, FSI_ERR_MEM, "cannot allocate the probes' statistics");
    return FSI_OK;
}

/* A probe row's values into its columns' statistics. */
static void stats_row(fsi_real *ps, fsi_real t, const fsi_real *val, int n)
{
    for (int q = 0; q < n; q++, ps += FSI_PSTAT) {
        const fsi_real v = val[q];
        if (!isfinite(v)) {
            ps[FSI_PS_NONFINITE] += 1;
            ps[FSI_PS_FINAL] = v;
            continue;
        }
        if (ps[FSI_PS_ROWS] == 0) { /* the first finite row */
            ps[FSI_PS_MIN] = ps[FSI_PS_MAX] = ps[FSI_PS_FIRST] = v;
            ps[FSI_PS_TMIN] = ps[FSI_PS_TMAX] = t;
        }
        if (v < ps[FSI_PS_MIN]) {
            ps[FSI_PS_MIN] = v;
            ps[FSI_PS_TMIN] = t;
        }
        if (v > ps[FSI_PS_MAX]) {
            ps[FSI_PS_MAX] = v;
            ps[FSI_PS_TMAX] = t;
        }
        ps[FSI_PS_FINAL] = v;
        ps[FSI_PS_ROWS] += 1;
    }
}

fsi_err fsi_run_open_probes(struct fsi_run_ctx *r, const int64_t *probe_bytes)
{
    struct fsi_case *c = r->c;
    r->probes = fsi_malloc("probes", (size_t)c->n_probes + 1, sizeof(*r->probes));
    FSI_CHECK(r->probes, FSI_ERR_MEM, "cannot allocate probes");
    for (int k = 0; k < c->n_probes; k++) {
        char cols[PROBE_COLS][16];
        const char *cp[PROBE_COLS];
        const int n = fsi_probe_columns(c, &c->probes[k], cols);
        for (int q = 0; q < n; q++) {
            cp[q] = cols[q];
        }
        if (c->rank != 0) {
            r->probes[k] = NULL; /* rank 0 writes the probe files */
        } else if (probe_bytes) {
            FSI_CALL(fsi_probe_file_resume(r->outdir, c->probes[k].name, n, (long)probe_bytes[k],
                                           &r->probes[k]));
        } else {
            FSI_CALL(fsi_probe_file_open(r->outdir, c->probes[k].name, n, cp, &r->probes[k]));
        }
    }
    return FSI_OK;
}

fsi_err fsi_run_write_probes(struct fsi_run_ctx *r)
{
    struct fsi_case *c = r->c;
    int col = 0; /* the first statistics column of the probe */
    /* stress and section probes read the output fields: refresh them for their bodies */
    for (int b = 0; b < c->n_bodies; b++) {
        for (int k = 0; k < c->n_probes; k++) {
            if ((c->probes[k].kind == FSI_PROBE_STRESS || c->probes[k].kind == FSI_PROBE_SECTION) &&
                c->probes[k].body == b) {
                FSI_CALL(c->bodies[b].ops->output(&c->bodies[b]));
                break;
            }
        }
    }
    for (int k = 0; k < c->n_probes; k++) {
        const struct fsi_probe *pr = &c->probes[k];
        const struct probe_kind *pk = &probe_kinds[pr->kind];
        fsi_real val[PROBE_COLS];
        const int n = pk->values(r, pr, val);
        if (c->nranks > 1 && !pk->reduced) { /* each rank holds its particles' share */
            fsi_real all[PROBE_COLS];
            FSI_CALL(fsi_comm_allreduce(MPI_COMM_WORLD, val, all, n, MPI_DOUBLE, MPI_SUM));
            if (pk->reduce) {
                FSI_CALL(pk->reduce(r, pr, n, val, all));
            }
            memcpy(val, all, sizeof(fsi_real) * (size_t)n);
        }
        if (r->probes[k]) {
            FSI_CALL(fsi_probe_file_row(r->probes[k], r->t, val));
        }
        if (r->pstat) {
            stats_row(r->pstat + (size_t)col * FSI_PSTAT, r->t, val, n);
            col += n;
        }
    }
    if (c->coupling) {
        fsi_coupling_reset_window(c->coupling);
    }
    fsi_run_probe_rows_done(r);
    return FSI_OK;
}
