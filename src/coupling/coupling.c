/* SPDX-License-Identifier: MIT
 * coupling/coupling.c - solid particles as moving wall particles of the fluid, the fluid's force
 * on them handed back to the solids, and the multirate step choice (coupling.h). */
#include "coupling/coupling.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "contact/contact.h"
#include "core/comm.h"
#include "core/halo.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "core/fields.h"

#define FSI_COUPLING_MAX_SOLIDS 16
struct solid {
    struct fsi_particles *ps;
    fsi_idx first, n;  /* mirrors [first, first + n) of the wall set */
    fsi_real dp;
    fsi_real *x0, *v0; /* state at fsi_coupling_begin, dim per particle */
    fsi_real *force;   /* coupling force [N], dim per particle */
    fsi_real *fprev;   /* the gather before (predict), dim per particle */
    bool predict;      /* its substeps hold 1.5 F_n - 0.5 F_n-1 (the params' predict) */
    fsi_real *zn;      /* Z A_i n_i [kg/s / 1], dim per particle (impedance along the normal) */
    fsi_real *vbar;    /* the velocity the fluid saw at the gather, dim per particle */
    const int32_t *bnd; /* the solid's "boundary" flags (NULL: every particle interior) */
    int f_side;         /* the solid's FSI_FLD_WALL_SIDE field, copied to the mirrors (-1: none) */
    int f_pin;          /* pinball: its FSI_COUPLING_F_FORCE field (the multipliers'; -1: none) */
    fsi_gid g0;         /* mirror gid = g0 + the solid particle's gid */
    char set_name[64];  /* the solid set's checkpoint name (fsi_coupling_name_solid) */
    /* decomposed (coupling_mpi.c): the ranks owning each solid gid, and the plan between the
     * solid particles' owners and the ranks holding their mirrors (which move with the fluid's
     * wall set): mirror q of this rank is wall particle mir[q], fed by solid slot src[q] (an
     * owned index, or n_owned + ghost index of the plan) */
    const int32_t *owner;
    struct fsi_halo *plan;
    fsi_idx n_mir, *mir, *src, cap_mir;
    fsi_real *buf;
    size_t cap_buf;
};

struct fsi_coupling {
    struct fsi_coupling_params prm;
    struct fsi_particles *walls;
    fsi_real rho0_f, c0_f;
    int n_solids;
    struct solid solids[FSI_COUPLING_MAX_SOLIDS];
    int f_solid, f_interior; /* wall fields: 1 + the solid a mirror stands for (0: a tank wall),
                              * and whether its solid particle is interior */
    struct fsi_coupling_stats stats;
    /* decomposed (coupling_mpi.c) */
    bool decomposed;
    MPI_Comm comm;
    const int64_t *wall_builds; /* the fluid's list builds: the mirrors moved when it changes */
    int64_t plan_builds;
    struct fsi_particles *fluid; /* fsi_coupling_add_fluid */
    fsi_real fluid_dp;
    fsi_contact *ct;             /* pinball: fluid-solid pairs (both masses in the solve) */
    bool gathered; /* a gather has run: fprev holds one (the first keeps F_n-1 = F_n) */
};

static fsi_err coupling_sync_mirrors(fsi_coupling *cp, fsi_real dt, fsi_real frac);
static fsi_err coupling_collect(fsi_coupling *cp, const fsi_real *fwall, const fsi_real *vw,
                                const fsi_real *pw);
static fsi_err coupling_reduce_stats(fsi_coupling *cp, fsi_real *d2min, fsi_real *d2int,
                                     fsi_real *dpmin);

/* The pinball layer's multiplier solve: projected Gauss-Seidel, frictionless, to a residual of
 * 1e-12 of the fluid's sound speed (its few pairs are nearly independent: two sweeps reach
 * round-off on the gate), so that the result does not depend on the sweeps' order, which the
 * ranks change. */
#define PINBALL_SWEEPS 200
#define PINBALL_TOL 1e-12

void fsi_coupling_params_default(struct fsi_coupling_params *p)
{
    memset(p, 0, sizeof(*p));
    p->method = FSI_COUPLING_WALL;
    p->substeps = 0;
    p->max_substeps = 1000;
    p->impedance = 0.0; /* off: on at 1 it springs the elastic obstacle back upstream */
    p->predict = true;  /* held 1.5 F_n - 0.5 F_n-1: the last gather alone lags by half a step */
    p->radius_factor = 0.25; /* pinballs meet at half the spacing; the mirrors hold fluid at one */
}

fsi_err fsi_coupling_create(const struct fsi_coupling_params *prm, struct fsi_particles *walls,
                            fsi_real rho0_fluid, fsi_real c0_fluid, fsi_coupling **out)
{
    FSI_CHECK(prm && walls && out, FSI_ERR_ARG, "NULL argument");
    *out = NULL;
    FSI_CHECK(prm->method == FSI_COUPLING_WALL || prm->method == FSI_COUPLING_PINBALL, FSI_ERR_ARG,
              "unknown coupling method %d", prm->method);
    FSI_CHECK(prm->substeps >= 0 && prm->max_substeps >= 1, FSI_ERR_ARG,
              "substeps must be >= 0 and max_substeps >= 1 (got %d, %d)", prm->substeps,
              prm->max_substeps);
    FSI_CHECK(rho0_fluid > 0 && isfinite(rho0_fluid) && c0_fluid > 0 && isfinite(c0_fluid),
              FSI_ERR_ARG, "fluid density %g, sound speed %g", rho0_fluid, c0_fluid);
    FSI_CHECK(prm->impedance >= 0 && isfinite(prm->impedance), FSI_ERR_ARG,
              "impedance factor %g (must be >= 0)", prm->impedance);
    FSI_CHECK(prm->method != FSI_COUPLING_PINBALL || prm->radius_factor > 0, FSI_ERR_ARG,
              "pinball radius factor %g (must be > 0)", prm->radius_factor);
    if (fsi_particles_find(walls, FSI_FLD_ACC) < 0) { /* the fluid model keeps it */
        int id;
        FSI_CALL(fsi_particles_register(walls, FSI_FLD_ACC, FSI_T_REAL, walls->dim,
                                        "m/s^2", FSI_F_RESTART | FSI_F_HALO, &id));
    }
    int f_solid = fsi_particles_find(walls, FSI_COUPLING_F_SOLID);
    int f_int = fsi_particles_find(walls, FSI_COUPLING_F_INTERIOR);
    if (f_solid < 0) {
        FSI_CALL(fsi_particles_register(walls, FSI_COUPLING_F_SOLID, FSI_T_INT, 1, "1",
                                        FSI_F_RESTART | FSI_F_HALO, &f_solid));
    }
    if (f_int < 0) {
        FSI_CALL(fsi_particles_register(walls, FSI_COUPLING_F_INTERIOR, FSI_T_INT, 1, "1",
                                        FSI_F_RESTART | FSI_F_HALO, &f_int));
    }
    fsi_coupling *cp = fsi_malloc("coupling", 1, sizeof(*cp));
    FSI_CHECK(cp, FSI_ERR_MEM, "cannot allocate the coupling");
    memset(cp, 0, sizeof(*cp));
    cp->f_solid = f_solid;
    cp->f_interior = f_int;
    cp->prm = *prm;
    cp->walls = walls;
    cp->rho0_f = rho0_fluid;
    cp->c0_f = c0_fluid;
    cp->stats.min_gap = cp->stats.min_gap_interior = INFINITY;
    fsi_coupling_reset_window(cp);
    if (prm->method == FSI_COUPLING_PINBALL) {
        const struct fsi_contact_params cpp = {.method = FSI_CONTACT_LAGRANGE,
                                               .solver = FSI_CONTACT_PGS,
                                               .max_iter = PINBALL_SWEEPS,
                                               .tol = PINBALL_TOL * c0_fluid,
                                               .force_field = FSI_COUPLING_F_FORCE};
        fsi_err e = fsi_contact_create(&cpp, walls->dim, &cp->ct);
        if (e != FSI_OK) {
            fsi_free(cp);
            return e;
        }
    }
    *out = cp;
    return FSI_OK;
}

fsi_err fsi_coupling_add_fluid(fsi_coupling *cp, struct fsi_particles *fluid, fsi_real dp)
{
    FSI_CHECK(cp && fluid && dp > 0 && fluid->dim == cp->walls->dim, FSI_ERR_ARG,
              "bad arguments");
    FSI_CHECK(!cp->fluid && cp->n_solids == 0, FSI_ERR_ARG,
              "one fluid per coupling, added before the solids");
    cp->fluid = fluid;
    cp->fluid_dp = dp;
    if (cp->ct) {
        FSI_CALL(fsi_contact_add_fluid(cp->ct, fluid, cp->prm.radius_factor * dp));
    }
    return FSI_OK;
}

void fsi_coupling_destroy(fsi_coupling **cp)
{
    if (!cp || !*cp) {
        return;
    }
    for (int k = 0; k < (*cp)->n_solids; k++) {
        struct solid *s = &(*cp)->solids[k];
        fsi_free(s->x0);
        fsi_free(s->v0);
        fsi_free(s->force);
        fsi_free(s->fprev);
        fsi_free(s->zn);
        fsi_free(s->vbar);
    }
    for (int k = 0; k < (*cp)->n_solids; k++) {
        struct solid *so = &(*cp)->solids[k];
        fsi_halo_destroy(&so->plan);
        fsi_free(so->mir);
        fsi_free(so->src);
        fsi_free(so->buf);
    }
    fsi_contact_destroy(&(*cp)->ct);
    fsi_free(*cp);
    *cp = NULL;
}

fsi_err fsi_coupling_add_solid(fsi_coupling *cp, struct fsi_particles *solid, fsi_real rho0_solid,
                               fsi_real dp, const uint8_t *rigid, int *id)
{
    FSI_CHECK(cp && solid && id, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(cp->n_solids < FSI_COUPLING_MAX_SOLIDS, FSI_ERR_ARG, "more than %d coupled solids",
              FSI_COUPLING_MAX_SOLIDS);
    FSI_CHECK(solid->dim == cp->walls->dim, FSI_ERR_ARG, "solid is %dD, the wall set %dD",
              solid->dim, cp->walls->dim);
    FSI_CHECK(rho0_solid > 0 && dp > 0, FSI_ERR_ARG, "solid density %g, spacing %g", rho0_solid,
              dp);
    FSI_CHECK(fsi_particles_find(solid, FSI_FLD_ACC) >= 0, FSI_ERR_ARG,
              "the solid set has no '%s' field", FSI_FLD_ACC);
    FSI_CHECK(!cp->ct || cp->fluid, FSI_ERR_ARG, "a pinball coupling needs its fluid first");
    const int dim = solid->dim;
    const fsi_idx n = solid->n_owned;
    struct solid *s = &cp->solids[cp->n_solids++]; /* counted at once: destroy frees it */
    memset(s, 0, sizeof(*s));
    s->ps = solid;
    s->n = n;
    s->dp = dp;
    s->x0 = fsi_malloc("coupling x0", (size_t)n * dim, sizeof(fsi_real));
    s->v0 = fsi_malloc("coupling v0", (size_t)n * dim, sizeof(fsi_real));
    s->force = fsi_malloc("coupling force", (size_t)n * dim, sizeof(fsi_real));
    s->fprev = fsi_malloc("coupling force", (size_t)n * dim, sizeof(fsi_real));
    s->zn = fsi_malloc("coupling force", (size_t)n * dim, sizeof(fsi_real));
    s->vbar = fsi_malloc("coupling force", (size_t)n * dim, sizeof(fsi_real));
    FSI_CHECK(n == 0 || (s->x0 && s->v0 && s->force && s->fprev && s->zn && s->vbar), FSI_ERR_MEM,
              "cannot allocate the coupling state of %lld particles", (long long)n);
    /* fsi_malloc zero-fills: no force and no acoustic response before the first gather */
    const int fbnd = fsi_particles_find(solid, "boundary");
    s->bnd = fbnd >= 0 && solid->fields[fbnd].type == FSI_T_INT ? fsi_particles_int(solid, fbnd)
                                                                 : NULL;
    s->f_side = fsi_particles_find(solid, FSI_FLD_WALL_SIDE);
    s->predict = cp->prm.predict;
    *id = cp->n_solids - 1;
    s->f_pin = -1;
    if (cp->ct) { /* pinball: the solid's boundary particles join the layer, besides the mirrors */
        FSI_CALL(fsi_contact_add_body(cp->ct, solid, dp, cp->prm.radius_factor * dp, rigid));
        s->f_pin = fsi_particles_find(solid, FSI_COUPLING_F_FORCE);
    }
    struct fsi_particles *w = cp->walls;
    if (s->f_side >= 0 && fsi_particles_find(w, FSI_FLD_WALL_SIDE) < 0) {
        FSI_CHECK(!cp->decomposed, FSI_ERR_ARG, "a solid with wall sides on several ranks");
        int fw;
        FSI_CALL(fsi_particles_register(w, FSI_FLD_WALL_SIDE, FSI_T_REAL, dim + 1, "",
                                        FSI_F_RESTART | FSI_F_HALO, &fw));
    }
    FSI_CALL(fsi_particles_add(w, n, &s->first));
    const fsi_real *ms = fsi_particles_real(solid, solid->f_m);
    const fsi_gid *gs = fsi_particles_gid(solid, solid->f_gid);
    fsi_real *mw = fsi_particles_real(w, w->f_m);
    fsi_gid *gw = fsi_particles_gid(w, w->f_gid);
    /* mirror gids continue after the largest wall gid so that they stay unique in the set */
    fsi_gid g0 = 0;
    for (fsi_idx i = 0; i < s->first; i++) {
        g0 = gw[i] + 1 > g0 ? gw[i] + 1 : g0;
    }
    for (fsi_idx i = 0; i < n; i++) {
        mw[s->first + i] = cp->rho0_f * ms[i] / rho0_solid;
        gw[s->first + i] = g0 + gs[i];
    }
    s->g0 = g0;
    /* which solid each mirror stands for, and whether its particle is interior (fields of the
     * wall set, so that they move with the mirrors when the fluid is decomposed) */
    int32_t *fs = fsi_particles_int(w, cp->f_solid), *fi = fsi_particles_int(w, cp->f_interior);
    for (fsi_idx i = 0; i < n; i++) {
        fs[s->first + i] = *id + 1;
        fi[s->first + i] = !(s->bnd && s->bnd[i]);
    }
    fsi_coupling_begin(cp);
    return fsi_coupling_sync(cp, 0, 1);
}

void fsi_coupling_begin(fsi_coupling *cp)
{
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *s = &cp->solids[k];
        const size_t nd = (size_t)s->n * s->ps->dim;
        if (nd == 0) {
            continue;
        }
        memcpy(s->x0, fsi_particles_real(s->ps, s->ps->f_x), nd * sizeof(fsi_real));
        memcpy(s->v0, fsi_particles_real(s->ps, s->ps->f_v), nd * sizeof(fsi_real));
    }
}

fsi_err fsi_coupling_constrain(fsi_coupling *cp, fsi_real drift, fsi_real dt)
{
    if (!cp->ct) {
        return FSI_OK;
    }
    return fsi_contact_enforce_step(cp->ct, drift, dt);
}

const struct fsi_contact_stats *fsi_coupling_contact_stats(const fsi_coupling *cp)
{
    return cp->ct ? fsi_contact_get_stats(cp->ct) : NULL;
}

/* The solid's wall sides (its faces' current normals) onto its mirrors (one rank). */
static void copy_sides(fsi_coupling *cp, const struct solid *s)
{
    if (s->f_side < 0) {
        return;
    }
    const size_t nc = (size_t)s->ps->dim + 1;
    struct fsi_particles *w = cp->walls;
    memcpy(fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_WALL_SIDE)) + (size_t)s->first * nc,
           fsi_particles_real(s->ps, s->f_side), (size_t)s->n * nc * sizeof(fsi_real));
}

fsi_err fsi_coupling_sync(fsi_coupling *cp, fsi_real dt, fsi_real frac)
{
    if (cp->decomposed) {
        return coupling_sync_mirrors(cp, dt, frac);
    }
    struct fsi_particles *w = cp->walls;
    const int dim = w->dim;
    fsi_real *xw = fsi_particles_real(w, w->f_x), *vw = fsi_particles_real(w, w->f_v);
    fsi_real *aw = fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_ACC));
    for (int k = 0; k < cp->n_solids; k++) {
        const struct solid *s = &cp->solids[k];
        const size_t nd = (size_t)s->n * dim, o = (size_t)s->first * dim;
        const fsi_real *x = fsi_particles_real(s->ps, s->ps->f_x);
        const fsi_real *v = fsi_particles_real(s->ps, s->ps->f_v);
        if (nd == 0) {
            continue;
        }
        if (!(dt > 0)) { /* no step yet: the current state, at rest */
            memcpy(xw + o, x, nd * sizeof(fsi_real));
            memcpy(vw + o, v, nd * sizeof(fsi_real));
            memset(aw + o, 0, nd * sizeof(fsi_real));
            copy_sides(cp, s);
            continue;
        }
        const fsi_real inv = 1.0 / dt, ainv = cp->prm.wall_acceleration ? inv : 0.0;
        for (size_t q = 0; q < nd; q++) {
            xw[o + q] = s->x0[q] + frac * (x[q] - s->x0[q]);
            vw[o + q] = (x[q] - s->x0[q]) * inv;
            aw[o + q] = (v[q] - s->v0[q]) * ainv;
        }
        copy_sides(cp, s);
    }
    return FSI_OK;
}

/* A fluid particle at @p a and a solid particle (or its mirror) at @p b: the smallest squared
 * distances so far, to any and to interior solid particles. */
static void gap_pair(const fsi_real *a, const fsi_real *b, int dim, bool interior,
                     fsi_real *d2min, fsi_real *d2int)
{
    fsi_real r2 = 0;
    for (int d = 0; d < dim; d++) {
        const fsi_real dx = a[d] - b[d];
        r2 += dx * dx;
    }
    *d2min = fmin(*d2min, r2);
    if (interior) {
        *d2int = fmin(*d2int, r2);
    }
}

static void set_gaps(struct fsi_coupling_stats *st, fsi_real d2min, fsi_real d2int,
                     fsi_real dpmin)
{
    st->min_gap = sqrt(d2min) / dpmin;
    st->min_gap_interior = sqrt(d2int) / dpmin;
    st->window_gap = fmin(st->window_gap, st->min_gap);
    st->window_gap_interior = fmin(st->window_gap_interior, st->min_gap_interior);
}

/* One force @p f into the balance's sums: its components into sum[0..dim) (if @p resid), its
 * magnitude into sum[3] (if @p mag). */
static void add_force(const fsi_real *f, int dim, bool resid, bool mag, fsi_real sum[4])
{
    fsi_real f2 = 0;
    for (int d = 0; d < dim; d++) {
        sum[d] += resid ? f[d] : 0;
        f2 += f[d] * f[d];
    }
    sum[3] += mag ? sqrt(f2) : 0;
}

/* The force balance of the last gather (fsi_coupling_stats.balance): the force the solids are
 * handed plus the force of the solids on the fluid, against the sum of the magnitudes in them;
 * summed over the ranks when decomposed. */
static fsi_err check_balance(fsi_coupling *cp)
{
    struct fsi_coupling_stats *st = &cp->stats;
    const struct fsi_particles *fl = cp->fluid;
    if (!fl) {
        return FSI_OK;
    }
    const int dim = fl->dim;
    fsi_real sum[4] = {0, 0, 0, 0}; /* the residual's components, then S */
    const fsi_real *mf = fsi_particles_real(fl, fl->f_m);
    const int fa = fsi_particles_find(fl, FSI_FLD_ACC);
    const int fc = cp->ct ? fsi_particles_find(fl, FSI_COUPLING_F_FORCE) : -1;
    FSI_CHECK(fa >= 0 && (!cp->ct || fc >= 0), FSI_ERR_INTERNAL,
              "the fluid has no \"%s\" or \"%s\" field", FSI_FLD_ACC, FSI_COUPLING_F_FORCE);
    const fsi_real *af = fsi_particles_real(fl, fa);
    const fsi_real *cf = fc >= 0 ? fsi_particles_real(fl, fc) : NULL;
    for (fsi_idx i = 0; i < fl->n_owned; i++) { /* every wall's force on it, and the multipliers' */
        fsi_real f[3];
        for (int d = 0; d < dim; d++) {
            f[d] = mf[i] * (af[(size_t)i * dim + d] - cp->prm.gravity[d]);
        }
        add_force(f, dim, true, true, sum);
        if (cf) {
            add_force(cf + (size_t)i * dim, dim, true, true, sum);
        }
    }
    /* the tank's share out of it, every wall's magnitude into S */
    const struct fsi_particles *w = cp->walls;
    const fsi_real *fw = fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_FLUID_FORCE));
    const int32_t *fs = fsi_particles_int(w, cp->f_solid);
    for (fsi_idx j = 0; j < w->n_owned; j++) {
        add_force(fw + (size_t)j * dim, dim, fs[j] == 0, true, sum);
    }
    for (int k = 0; k < cp->n_solids; k++) { /* what the solids carry */
        const struct solid *s = &cp->solids[k];
        const fsi_real *f = s->f_pin >= 0 ? fsi_particles_real(s->ps, s->f_pin) : NULL;
        for (fsi_idx i = 0; i < s->n; i++) { /* (the mirrors' magnitudes are in S already) */
            add_force(s->force + (size_t)i * dim, dim, true, false, sum);
            if (f) {
                add_force(f + (size_t)i * dim, dim, true, true, sum);
            }
        }
    }
    if (cp->decomposed) {
        FSI_CALL(fsi_comm_sum_real(cp->comm, sum, 4));
    }
    const fsi_real r = sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    st->balance = sum[3] > 0 ? r / sum[3] : 0;
    st->window_balance = fmax(st->window_balance, st->balance);
    return FSI_OK;
}

/* Pinball: the multipliers' forces of the last constraint (already in the velocities) into the
 * total force on the solids. */
static void add_pinball_forces(fsi_coupling *cp)
{
    struct fsi_coupling_stats *st = &cp->stats;
    st->n_pinned = cp->ct ? fsi_contact_get_stats(cp->ct)->n_active : 0;
    for (int k = 0; cp->ct && k < cp->n_solids; k++) {
        const struct solid *s = &cp->solids[k];
        const int dim = s->ps->dim;
        const fsi_real *f = fsi_particles_real(s->ps, s->f_pin);
        for (size_t q = 0; q < (size_t)s->n * dim; q++) {
            st->force[q % dim] += f[q];
        }
    }
}

fsi_err fsi_coupling_gather(fsi_coupling *cp, const fsi_real *xf, const struct fsi_nlist *fw)
{
    struct fsi_particles *w = cp->walls;
    const int dim = w->dim;
    const fsi_real *fwall = fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_FLUID_FORCE));
    const fsi_real *xw = fsi_particles_real(w, w->f_x), *vw = fsi_particles_real(w, w->f_v);
    const fsi_real *pw = fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_PRESSURE));
    const fsi_real zfac = cp->prm.impedance * cp->rho0_f * cp->c0_f;
    struct fsi_coupling_stats *st = &cp->stats;
    memset(st->force, 0, sizeof st->force);
    st->n_loaded = 0;
    st->min_gap = st->min_gap_interior = INFINITY;
    fsi_real dpmin = INFINITY;
    for (int k = 0; k < cp->n_solids; k++) { /* the force held so far, for the prediction */
        struct solid *s = &cp->solids[k];
        if (s->predict && s->n > 0) {
            memcpy(s->fprev, s->force, (size_t)s->n * dim * sizeof(fsi_real));
        }
    }
    if (cp->decomposed) { /* the mirrors' force, velocity and pressure, to the solids' owners */
        FSI_CALL(coupling_collect(cp, fwall, vw, pw));
    }
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *s = &cp->solids[k];
        const size_t nd = (size_t)s->n * dim, o = (size_t)s->first * dim;
        dpmin = fmin(dpmin, s->dp);
        if (nd == 0) {
            continue;
        }
        const fsi_real *ps = pw + s->first; /* each solid particle's mirror pressure */
        if (cp->decomposed) {
            ps = s->buf; /* coupling_collect left them there */
        } else {
            memcpy(s->force, fwall + o, nd * sizeof(fsi_real));
            memcpy(s->vbar, vw + o, nd * sizeof(fsi_real));
        }
        if (s->predict && !cp->gathered) { /* no earlier force to extrapolate from */
            memcpy(s->fprev, s->force, nd * sizeof(fsi_real));
        }
        const fsi_real amax = 2.0 * (dim == 2 ? s->dp : s->dp * s->dp), z = zfac;
        for (fsi_idx i = 0; i < s->n; i++) {
            const fsi_real *fi = s->force + (size_t)i * dim;
            fsi_real f2 = 0;
            for (int d = 0; d < dim; d++) {
                st->force[d] += fi[d];
                f2 += fi[d] * fi[d];
            }
            st->n_loaded += f2 > 0;
            /* Z A_i n_i = Z (|F|/p) F/|F| = (Z/p) F, with A_i capped */
            const fsi_real p = ps[i], fn = sqrt(f2);
            fsi_real c = 0;
            if (p > 0 && fn > 0) {
                c = z * fmin(fn / p, amax) / fn;
            }
            for (int d = 0; d < dim; d++) {
                s->zn[(size_t)i * dim + d] = c * fi[d];
            }
        }
    }
    add_pinball_forces(cp);
    fsi_real d2min = INFINITY, d2int = INFINITY;
    const int32_t *fs = fsi_particles_int(w, cp->f_solid), *fi = fsi_particles_int(w, cp->f_interior);
    for (fsi_idx i = 0; fw && xf && i < fw->n; i++) {
        const fsi_real *xi = xf + (size_t)i * dim;
        for (fsi_idx k = fw->offset[i]; k < fw->offset[i + 1]; k++) {
            const fsi_idx j = fw->nbr[k]; /* owned or ghost wall */
            if (fs[j] > 0) {
                gap_pair(xi, xw + (size_t)j * dim, dim, fi[j] != 0, &d2min, &d2int);
            }
        }
    }
    if (cp->decomposed) {
        FSI_CALL(coupling_reduce_stats(cp, &d2min, &d2int, &dpmin));
    }
    if (fw && xf) {
        set_gaps(st, d2min, d2int, dpmin);
    }
    st->window_pinned = st->n_pinned > st->window_pinned ? st->n_pinned : st->window_pinned;
    cp->gathered = true;
    return check_balance(cp);
}

const fsi_real *fsi_coupling_force(const fsi_coupling *cp, int id)
{
    return cp->solids[id].force;
}

void fsi_coupling_reset_window(fsi_coupling *cp)
{
    cp->stats.window_gap = cp->stats.window_gap_interior = INFINITY;
    cp->stats.window_balance = 0;
    cp->stats.window_pinned = 0;
}

void fsi_coupling_add_force(const fsi_coupling *cp, int id, fsi_real *fext)
{
    const struct solid *s = &cp->solids[id];
    const int dim = s->ps->dim;
    const fsi_real *v = fsi_particles_real(s->ps, s->ps->f_v);
    const fsi_real cn = s->predict ? 1.5 : 1.0, cp_ = s->predict ? -0.5 : 0.0;
    for (fsi_idx i = 0; i < s->n; i++) {
        const size_t o = (size_t)i * dim;
        const fsi_real *zn = s->zn + o;
        /* zn = Z A n: Z A ((v - vbar) . n) n = ((v - vbar) . zn / |zn|) zn */
        fsi_real zz = 0, zdv = 0;
        for (int d = 0; d < dim; d++) {
            zz += zn[d] * zn[d];
            zdv += zn[d] * (v[o + d] - s->vbar[o + d]);
        }
        const fsi_real c = zz > 0 ? zdv / sqrt(zz) : 0; /* (v - vbar) . n */
        for (int d = 0; d < dim; d++) {
            fext[o + d] += cn * s->force[o + d] + cp_ * s->fprev[o + d] - c * zn[d];
        }
    }
}

int fsi_coupling_substeps(const fsi_coupling *cp, fsi_real dt_fluid, fsi_real dt_solid,
                          fsi_real *dt)
{
    const int want = cp->prm.substeps;
    if (want == 1 || !(dt_solid < dt_fluid)) {
        *dt = fmin(dt_fluid, dt_solid);
        return 1;
    }
    if (want >= 2) {
        *dt = fmin(dt_fluid, want * dt_solid);
        return want;
    }
    fsi_real k = ceil(dt_fluid / dt_solid * (1 - 1e-12));
    if (k > cp->prm.max_substeps) {
        k = cp->prm.max_substeps;
    }
    *dt = fmin(dt_fluid, k * dt_solid);
    return (int)k;
}

const struct fsi_coupling_stats *fsi_coupling_get_stats(const fsi_coupling *cp)
{
    return &cp->stats;
}

const struct fsi_coupling_params *fsi_coupling_get_params(const fsi_coupling *cp)
{
    return &cp->prm;
}

void fsi_coupling_mirrors(const fsi_coupling *cp, int id, fsi_idx *first, fsi_idx *n)
{
    *first = cp->solids[id].first;
    *n = cp->solids[id].n;
}

fsi_err fsi_coupling_state(fsi_coupling *cp, const char *prefix, struct fsi_state *s)
{
    FSI_CHECK(cp && prefix && s, FSI_ERR_ARG, "NULL argument");
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *so = &cp->solids[k];
        const size_t nd = (size_t)so->n * so->ps->dim;
        fsi_real *arr[6] = {so->x0, so->v0, so->force, so->zn, so->vbar, so->fprev};
        static const char *const names[6] = {"x0", "v0", "force", "zn", "vbar", "fprev"};
        for (int q = 0; q < 6 - !so->predict; q++) {
            char name[32];
            snprintf(name, sizeof name, "solid%d_%s", k, names[q]);
            FSI_CALL(fsi_state_add(s, prefix, name, FSI_S_REAL, arr[q], nd));
            if (so->set_name[0]) { /* per owned solid particle: follows it to its new owner */
                FSI_CALL(fsi_state_mark_particles(s, so->set_name, so->ps->dim));
            }
        }
    }
    if (cp->ct) {
        char pre[64];
        snprintf(pre, sizeof pre, "%s_contact", prefix);
        FSI_CALL(fsi_contact_state(cp->ct, pre, s));
    }
    /* the gaps are reduced over the ranks: the same on every rank */
    FSI_CALL(fsi_state_add(s, prefix, "window_gap", FSI_S_REAL, &cp->stats.window_gap, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, prefix, "window_gap_interior", FSI_S_REAL,
                           &cp->stats.window_gap_interior, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    /* (the balance too: reduced when decomposed) */
    FSI_CALL(fsi_state_add(s, prefix, "window_balance", FSI_S_REAL, &cp->stats.window_balance, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    return FSI_OK;
}

fsi_err fsi_coupling_name_solid(fsi_coupling *cp, int id, const char *name)
{
    FSI_CHECK(cp && id >= 0 && id < cp->n_solids && name && strlen(name) < 64, FSI_ERR_ARG,
              "bad arguments");
    snprintf(cp->solids[id].set_name, sizeof cp->solids[id].set_name, "%s", name);
    return FSI_OK;
}

void fsi_coupling_restored(fsi_coupling *cp)
{
    cp->plan_builds = -1; /* the mirrors are wherever the checkpoint put them */
}

/* --- decomposed runs ------------------------------------------------------------------------- */

fsi_err fsi_coupling_decompose(fsi_coupling *cp, MPI_Comm comm, const int64_t *wall_builds,
                               const int32_t *const *owners)
{
    FSI_CHECK(cp && wall_builds && owners, FSI_ERR_ARG, "NULL argument");
    if (cp->ct) { /* pairs across ranks through ghost pinballs (contact/contact_mpi.c) */
        FSI_CALL(fsi_contact_set_comm(cp->ct, comm));
    }
    cp->decomposed = true;
    cp->comm = comm;
    cp->wall_builds = wall_builds;
    cp->plan_builds = -1;
    for (int k = 0; k < cp->n_solids; k++) {
        FSI_CHECK(owners[k], FSI_ERR_ARG, "solid %d has no owner map", k);
        cp->solids[k].owner = owners[k];
    }
    return FSI_OK;
}

static int cmp_gid_key(const void *a, const void *b)
{
    const fsi_gid p = *(const fsi_gid *)a, q = *(const fsi_gid *)b;
    return (p > q) - (p < q);
}

/* The mirrors of every solid on this rank and the plan that feeds them, rebuilt whenever the
 * fluid rebuilt its lists (its walls, the mirrors among them, may have changed ranks). A mirror
 * whose solid particle this rank owns reads it directly; the others are ghost slots of the plan
 * (solid owners -> this rank). Collective. */
static fsi_err refresh_plans(fsi_coupling *cp)
{
    if (cp->plan_builds == *cp->wall_builds) {
        return FSI_OK;
    }
    struct fsi_particles *w = cp->walls;
    const fsi_gid *gw = fsi_particles_gid(w, w->f_gid);
    const int32_t *fs = fsi_particles_int(w, cp->f_solid);
    int rank;
    FSI_CALL(fsi_comm_rank(cp->comm, &rank));
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *s = &cp->solids[k];
        fsi_halo_destroy(&s->plan);
        fsi_idx n = 0;
        for (fsi_idx j = 0; j < w->n_owned; j++) {
            n += fs[j] == k + 1;
        }
        if (n > s->cap_mir) {
            fsi_free(s->mir);
            fsi_free(s->src);
            s->mir = fsi_malloc("coupling mirrors", (size_t)n, sizeof(fsi_idx));
            s->src = fsi_malloc("coupling mirrors", (size_t)n, sizeof(fsi_idx));
            FSI_CHECK(s->mir && s->src, FSI_ERR_MEM, "cannot allocate %d mirrors", (int)n);
            s->cap_mir = n;
        }
        fsi_gid *want = fsi_malloc("coupling plan", (size_t)n + 1, sizeof(fsi_gid));
        int *from = fsi_malloc("coupling plan", (size_t)n + 1, sizeof(int));
        fsi_err e = want && from ? FSI_OK : FSI_ERR_MEM;
        const fsi_gid *gs = fsi_particles_gid(s->ps, s->ps->f_gid); /* owned, in gid order */
        fsi_idx q = 0, ng = 0;
        for (fsi_idx j = 0; e == FSI_OK && j < w->n_owned; j++) {
            if (fs[j] != k + 1) {
                continue;
            }
            const fsi_gid g = gw[j] - s->g0;
            s->mir[q] = j;
            const fsi_gid *hit = s->ps->n_owned > 0 ? bsearch(&g, gs, (size_t)s->ps->n_owned,
                                                              sizeof(fsi_gid), cmp_gid_key)
                                                    : NULL;
            if (hit) {
                s->src[q] = (fsi_idx)(hit - gs);
            } else {
                s->src[q] = s->ps->n_owned + ng;
                want[ng] = g;
                from[ng++] = s->owner[g];
            }
            q++;
        }
        s->n_mir = q;
        if (e == FSI_OK) {
            e = fsi_halo_create(cp->comm, s->ps->n_owned, gs, ng, want, from, &s->plan);
        }
        fsi_free(want);
        fsi_free(from);
        FSI_CHECK(e == FSI_OK, e, "cannot build the mirror plan of solid %d", k);
        const size_t need = (size_t)(s->ps->n_owned + ng) * (4 * w->dim + 1) + 1;
        if (need > s->cap_buf) {
            fsi_free(s->buf);
            s->buf = fsi_malloc("coupling plan", need, sizeof(fsi_real));
            FSI_CHECK(s->buf, FSI_ERR_MEM, "cannot allocate the mirror buffer");
            s->cap_buf = need;
        }
    }
    cp->plan_builds = *cp->wall_builds;
    return FSI_OK;
}

/* fsi_coupling_sync on several ranks: the solids' x, x0, v, v0 from their owners to the mirrors'
 * ranks, then the same mirror state as on one rank. */
static fsi_err coupling_sync_mirrors(fsi_coupling *cp, fsi_real dt, fsi_real frac)
{
    FSI_CALL(refresh_plans(cp));
    struct fsi_particles *w = cp->walls;
    const int dim = w->dim, nc = 4 * dim;
    fsi_real *xw = fsi_particles_real(w, w->f_x), *vw = fsi_particles_real(w, w->f_v);
    fsi_real *aw = fsi_particles_real(w, fsi_particles_find(w, FSI_FLD_ACC));
    const fsi_real inv = dt > 0 ? 1.0 / dt : 0.0;
    const fsi_real ainv = cp->prm.wall_acceleration ? inv : 0.0;
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *s = &cp->solids[k];
        const fsi_real *x = fsi_particles_real(s->ps, s->ps->f_x);
        const fsi_real *v = fsi_particles_real(s->ps, s->ps->f_v);
        for (fsi_idx i = 0; i < s->ps->n_owned; i++) {
            fsi_real *b = s->buf + (size_t)i * nc;
            for (int d = 0; d < dim; d++) {
                const size_t o = (size_t)i * dim + d;
                b[d] = x[o];
                b[dim + d] = s->x0[o];
                b[2 * dim + d] = v[o];
                b[3 * dim + d] = s->v0[o];
            }
        }
        FSI_CALL(fsi_halo_forward(s->plan, s->buf, nc, sizeof(fsi_real)));
        for (fsi_idx q = 0; q < s->n_mir; q++) {
            const fsi_real *b = s->buf + (size_t)s->src[q] * nc;
            const size_t o = (size_t)s->mir[q] * dim;
            for (int d = 0; d < dim; d++) {
                if (!(dt > 0)) { /* no step yet: the current state, at rest */
                    xw[o + d] = b[d];
                    vw[o + d] = b[2 * dim + d];
                    aw[o + d] = 0;
                    continue;
                }
                xw[o + d] = b[dim + d] + frac * (b[d] - b[dim + d]);
                vw[o + d] = (b[d] - b[dim + d]) * inv;
                aw[o + d] = (b[2 * dim + d] - b[3 * dim + d]) * ainv;
            }
        }
    }
    return FSI_OK;
}

/* The mirrors' fluid force, velocity and pressure summed back to the solid particles' owners:
 * s->force, s->vbar, and the pressures in s->buf[0 .. n_owned). Collective. */
static fsi_err coupling_collect(fsi_coupling *cp, const fsi_real *fwall, const fsi_real *vw,
                                const fsi_real *pw)
{
    FSI_CALL(refresh_plans(cp));
    const int dim = cp->walls->dim, nc = 2 * dim + 1;
    for (int k = 0; k < cp->n_solids; k++) {
        struct solid *s = &cp->solids[k];
        const fsi_idx no = s->ps->n_owned;
        memset(s->buf, 0, sizeof(fsi_real) * (size_t)no * nc);
        for (fsi_idx q = 0; q < s->n_mir; q++) {
            fsi_real *b = s->buf + (size_t)s->src[q] * nc;
            const size_t o = (size_t)s->mir[q] * dim;
            for (int d = 0; d < dim; d++) {
                b[d] = fwall[o + d];
                b[dim + d] = vw[o + d];
            }
            b[2 * dim] = pw[s->mir[q]];
        }
        FSI_CALL(fsi_halo_backward_add(s->plan, s->buf, nc));
        /* one mirror per solid particle: the sums are its values */
        for (fsi_idx i = 0; i < no; i++) {
            const fsi_real *b = s->buf + (size_t)i * nc;
            for (int d = 0; d < dim; d++) {
                s->force[(size_t)i * dim + d] = b[d];
                s->vbar[(size_t)i * dim + d] = b[dim + d];
            }
        }
        for (fsi_idx i = 0; i < no; i++) { /* the pressures, packed at the buffer's start */
            s->buf[i] = s->buf[(size_t)i * nc + 2 * dim];
        }
    }
    return FSI_OK;
}

/* The statistics over the ranks: forces and loaded counts summed, gaps the smallest. */
static fsi_err coupling_reduce_stats(fsi_coupling *cp, fsi_real *d2min, fsi_real *d2int,
                                     fsi_real *dpmin)
{
    struct fsi_coupling_stats *st = &cp->stats;
    fsi_real sum[5] = {st->force[0], st->force[1], st->force[2], (fsi_real)st->n_loaded,
                       (fsi_real)st->n_pinned};
    fsi_real mn[3] = {*d2min, *d2int, *dpmin};
    FSI_CALL(fsi_comm_sum_real(cp->comm, sum, 5));
    st->n_pinned = (fsi_idx)sum[4];
    FSI_CALL(fsi_comm_min_real(cp->comm, mn, 3));
    memcpy(st->force, sum, sizeof st->force);
    st->n_loaded = (fsi_idx)sum[3];
    *d2min = mn[0];
    *d2int = mn[1];
    *dpmin = mn[2];
    return FSI_OK;
}
