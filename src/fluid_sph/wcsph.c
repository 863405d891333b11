/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph.c - WCSPH model lifecycle, neighbour search, re-sorting, stage dispatch, the
 * stable step and the probe helpers. The hot loops are in wcsph_stages.h. */
#include <math.h>
#include <string.h>

#include "core/mem.h"
#include "core/particles.h"
#include "fluid_sph/wcsph_impl.h"

void fsi_wcsph_params_default(struct fsi_wcsph_params *p)
{
    memset(p, 0, sizeof(*p));
    p->kernel = FSI_KERNEL_WENDLAND_C2;
    p->gamma = 7.0;
    p->p_b = 0.0;
    p->alpha = 0.02;
    p->nu = 0.0;
    p->delta = 0.1;
    p->delta_form = FSI_WCSPH_DELTA_ANTUONO;
    p->cfl = 0.25;
    p->resort_every = 20;
}

static fsi_err check_params(const struct fsi_wcsph_params *p)
{
    FSI_CHECK(p->kernel == FSI_KERNEL_CUBIC || p->kernel == FSI_KERNEL_WENDLAND_C2, FSI_ERR_ARG,
              "unknown kernel %d", p->kernel);
    FSI_CHECK(p->dp > 0 && isfinite(p->dp), FSI_ERR_ARG, "spacing dp = %g must be > 0", p->dp);
    FSI_CHECK(p->h >= 0.5 * p->dp && isfinite(p->h), FSI_ERR_ARG,
              "smoothing length h = %g must be >= dp/2 = %g", p->h, 0.5 * p->dp);
    FSI_CHECK(p->rho0 > 0 && isfinite(p->rho0), FSI_ERR_ARG, "rho0 = %g must be > 0", p->rho0);
    FSI_CHECK(p->c0 > 0 && isfinite(p->c0), FSI_ERR_ARG, "c0 = %g must be > 0", p->c0);
    FSI_CHECK(p->gamma >= 1 && isfinite(p->gamma), FSI_ERR_ARG, "Tait exponent %g must be >= 1",
              p->gamma);
    FSI_CHECK(p->p_b >= 0 && isfinite(p->p_b), FSI_ERR_ARG, "background pressure %g must be >= 0",
              p->p_b);
    FSI_CHECK(p->alpha >= 0 && isfinite(p->alpha), FSI_ERR_ARG,
              "artificial viscosity %g must be >= 0", p->alpha);
    FSI_CHECK(p->nu >= 0 && isfinite(p->nu), FSI_ERR_ARG, "viscosity nu = %g must be >= 0", p->nu);
    FSI_CHECK(p->delta >= 0 && isfinite(p->delta), FSI_ERR_ARG, "delta = %g must be >= 0",
              p->delta);
    FSI_CHECK(p->delta_form == FSI_WCSPH_DELTA_ANTUONO || p->delta_form == FSI_WCSPH_DELTA_MOLTENI,
              FSI_ERR_ARG, "unknown delta-SPH form %d", p->delta_form);
    FSI_CHECK(isfinite(p->gravity[0]) && isfinite(p->gravity[1]) && isfinite(p->gravity[2]),
              FSI_ERR_ARG, "gravity must be finite");
    FSI_CHECK(p->cfl > 0 && p->cfl <= 1, FSI_ERR_ARG, "cfl = %g must be in (0, 1]", p->cfl);
    FSI_CHECK(p->resort_every >= 0, FSI_ERR_ARG, "resort_every = %d must be >= 0", p->resort_every);
    return FSI_OK;
}

/* The id of field @p name on @p ps, registering it (zero-filled) if absent; an existing field
 * must be real with @p ncomp components. *created tells which. */
static fsi_err field_of(struct fsi_particles *ps, const char *name, int ncomp, const char *unit,
                        int flags, int *id, bool *created)
{
    int f = fsi_particles_find(ps, name);
    *created = f < 0;
    if (f < 0) {
        FSI_CALL(fsi_particles_register(ps, name, FSI_T_REAL, ncomp, unit, flags, &f));
    } else {
        FSI_CHECK(ps->fields[f].type == FSI_T_REAL && ps->fields[f].ncomp == ncomp, FSI_ERR_ARG,
                  "field '%s' exists with %d component(s), the fluid model needs %d real", name,
                  ps->fields[f].ncomp, ncomp);
    }
    *id = f;
    return FSI_OK;
}

static fsi_err check_masses(const struct fsi_particles *ps, const char *what)
{
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    for (fsi_idx i = 0; i < ps->n_owned + ps->n_ghost; i++) {
        FSI_CHECK(m[i] > 0 && isfinite(m[i]), FSI_ERR_ARG, "%s particle %d has mass %g", what,
                  (int)i, m[i]);
    }
    return FSI_OK;
}

fsi_err fsi_wcsph_create(const struct fsi_wcsph_params *prm, struct fsi_particles *fluid,
                         struct fsi_particles *wall, fsi_wcsph **out)
{
    FSI_CHECK(prm && fluid && out, FSI_ERR_ARG, "NULL argument");
    *out = NULL;
    FSI_CALL(check_params(prm));
    const int dim = fluid->dim;
    FSI_CHECK(!wall || wall->dim == dim, FSI_ERR_ARG, "wall set is %dD, fluid set %dD",
              wall ? wall->dim : 0, dim);
    FSI_CHECK(wall != fluid, FSI_ERR_ARG, "fluid and wall must be different sets");
    FSI_CALL(check_masses(fluid, "fluid"));
    if (wall) {
        FSI_CALL(check_masses(wall, "wall"));
    }
    fsi_wcsph *w = fsi_malloc("wcsph", 1, sizeof(*w));
    FSI_CHECK(w, FSI_ERR_MEM, "cannot allocate the WCSPH model");
    w->prm = *prm;
    w->eos = fsi_wcsph_eos_make(prm->rho0, prm->c0, prm->gamma, prm->p_b);
    w->ker = fsi_kernel_make(prm->kernel, dim, prm->h);
    w->fl = fluid;
    w->wl = wall;
    const int R = FSI_F_RESTART, O = FSI_F_OUTPUT, H = FSI_F_HALO;
    fsi_err e;
    bool created;
    FSI_CALL_GOTO(field_of(fluid, FSI_WCSPH_F_RHO, 1, "kg/m^3", R | O | H, &w->f_rho, &created), e,
                  fail);
    if (created) {
        fsi_real *rho = fsi_particles_real(fluid, w->f_rho);
        for (fsi_idx i = 0; i < fluid->n_owned + fluid->n_ghost; i++) {
            rho[i] = prm->rho0;
        }
    }
    FSI_CALL_GOTO(field_of(fluid, FSI_WCSPH_F_P, 1, "Pa", O | H, &w->f_p, &created), e, fail);
    FSI_CALL_GOTO(field_of(fluid, FSI_WCSPH_F_ACC, dim, "m/s^2", R, &w->f_acc, &created), e, fail);
    FSI_CALL_GOTO(field_of(fluid, FSI_WCSPH_F_DRHO, 1, "kg/m^3/s", R, &w->f_drho, &created), e,
                  fail);
    FSI_CALL_GOTO(field_of(fluid, FSI_WCSPH_F_GRADRHO, dim, "kg/m^4", H, &w->f_grad, &created), e,
                  fail);
    if (wall) {
        FSI_CALL_GOTO(field_of(wall, FSI_WCSPH_F_WALL_P, 1, "Pa", O | H, &w->w_p, &created), e,
                      fail);
        FSI_CALL_GOTO(field_of(wall, FSI_WCSPH_F_WALL_RHO, 1, "kg/m^3", H, &w->w_rho, &created), e,
                      fail);
        FSI_CALL_GOTO(
            field_of(wall, FSI_WCSPH_F_WALL_ACC, dim, "m/s^2", R | H, &w->w_acc, &created), e,
            fail);
        FSI_CALL_GOTO(field_of(wall, FSI_WCSPH_F_WALL_VEXT, dim, "m/s", H, &w->w_vext, &created), e,
                      fail);
    }
    w->stats.first_bad = -1;
    *out = w;
    return FSI_OK;
fail:
    fsi_wcsph_destroy(&w);
    return e;
}

void fsi_wcsph_destroy(fsi_wcsph **wp)
{
    if (!wp || !*wp) {
        return;
    }
    fsi_wcsph *w = *wp;
    fsi_cellgrid_finalize(&w->grid_f);
    fsi_cellgrid_finalize(&w->grid_w);
    fsi_nlist_finalize(&w->ff);
    fsi_nlist_finalize(&w->fw);
    fsi_nlist_finalize(&w->wf);
    fsi_free(w);
    *wp = NULL;
}

/* Reorder the owned fluid particles by cell of the search grid (counting-sort order, stable
 * within a cell), for cache locality of the neighbour loops. */
static fsi_err resort(fsi_wcsph *w)
{
    struct fsi_particles *fl = w->fl;
    const fsi_real *x = fsi_particles_real(fl, fl->f_x);
    FSI_CALL(fsi_cellgrid_build(&w->grid_f, fl->dim, x, fl->n_owned, fsi_kernel_support(&w->ker)));
    FSI_CALL(fsi_particles_permute(fl, w->grid_f.idx));
    w->stats.n_sorts++;
    return FSI_OK;
}

static struct wcsph_view view_of(fsi_wcsph *w)
{
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    struct wcsph_view v = {
        .prm = &w->prm,
        .ker = w->ker,
        .eos = w->eos,
        .nf = fl->n_owned,
        .xf = fsi_particles_real(fl, fl->f_x),
        .vf = fsi_particles_real(fl, fl->f_v),
        .mf = fsi_particles_real(fl, fl->f_m),
        .rhof = fsi_particles_real(fl, w->f_rho),
        .pf = fsi_particles_real(fl, w->f_p),
        .gradrho = fsi_particles_real(fl, w->f_grad),
        .acc = fsi_particles_real(fl, w->f_acc),
        .drho = fsi_particles_real(fl, w->f_drho),
        .ff = &w->ff,
        .fw = &w->fw,
        .wf = &w->wf,
        .walls = wl != NULL,
    };
    if (wl) {
        v.nw = wl->n_owned;
        v.xw = fsi_particles_real(wl, wl->f_x);
        v.vw = fsi_particles_real(wl, wl->f_v);
        v.mw = fsi_particles_real(wl, wl->f_m);
        v.aw = fsi_particles_real(wl, w->w_acc);
        v.pw = fsi_particles_real(wl, w->w_p);
        v.rhow = fsi_particles_real(wl, w->w_rho);
        v.vext = fsi_particles_real(wl, w->w_vext);
    }
    return v;
}

fsi_err fsi_wcsph_compute_rates(fsi_wcsph *w)
{
    FSI_CHECK(w, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    const int dim = fl->dim;
    const fsi_real rc = fsi_kernel_support(&w->ker);
    struct fsi_wcsph_stats *st = &w->stats;
    st->n_calls++;
    st->n_coincident = 0;
    st->n_bad = 0;
    st->first_bad = -1;
    if (w->prm.resort_every > 0 && st->n_calls % w->prm.resort_every == 0 && fl->n_owned > 1) {
        FSI_CALL(resort(w));
    }
    /* neighbour lists: owned queries against owned + ghost points */
    const fsi_idx nf = fl->n_owned, nft = fl->n_owned + fl->n_ghost;
    const fsi_real *x = fsi_particles_real(fl, fl->f_x);
    FSI_CALL(fsi_cellgrid_build(&w->grid_f, dim, x, nft, rc));
    FSI_CALL(fsi_nlist_build(&w->ff, &w->grid_f, x, nf, x, rc, true));
    if (wl) {
        const fsi_real *xw = fsi_particles_real(wl, wl->f_x);
        FSI_CALL(fsi_cellgrid_build(&w->grid_w, dim, xw, wl->n_owned + wl->n_ghost, rc));
        FSI_CALL(fsi_nlist_build(&w->fw, &w->grid_w, x, nf, xw, rc, false));
        FSI_CALL(fsi_nlist_build(&w->wf, &w->grid_f, xw, wl->n_owned, x, rc, false));
        st->n_fw = w->fw.offset[nf];
    }
    st->n_ff = w->ff.offset[nf];
    /* EOS on owned and ghost fluid particles (pointwise) */
    const fsi_real *rho = fsi_particles_real(fl, w->f_rho);
    const fsi_gid *gid = fsi_particles_gid(fl, fl->f_gid);
    fsi_real *p = fsi_particles_real(fl, w->f_p);
    for (fsi_idx i = 0; i < nft; i++) {
        if (!(rho[i] > 0 && isfinite(rho[i]))) {
            if (st->n_bad++ == 0) {
                st->first_bad = gid[i];
            }
            continue;
        }
        p[i] = fsi_wcsph_eos_pressure(&w->eos, rho[i]);
    }
    FSI_CHECK(st->n_bad == 0, FSI_ERR_NUMERIC,
              "%d fluid particle(s) with a non-positive or non-finite density, first gid %lld",
              (int)st->n_bad, (long long)st->first_bad);
    struct wcsph_view v = view_of(w);
    const bool use_grad = w->prm.delta > 0 && w->prm.delta_form == FSI_WCSPH_DELTA_ANTUONO;
    fsi_idx bad;
    if (dim == 2) {
        if (use_grad) {
            wcsph_density_gradient_2d(&v);
        }
        if (wl) {
            wcsph_wall_extrapolate_2d(&v);
        }
        bad = wcsph_rates_2d(&v, st);
    } else {
        if (use_grad) {
            wcsph_density_gradient_3d(&v);
        }
        if (wl) {
            wcsph_wall_extrapolate_3d(&v);
        }
        bad = wcsph_rates_3d(&v, st);
    }
    if (bad >= 0) {
        st->first_bad = gid[bad];
    }
    FSI_CHECK(st->n_bad == 0, FSI_ERR_NUMERIC,
              "%d fluid particle(s) with a non-finite rate, first gid %lld", (int)st->n_bad,
              (long long)st->first_bad);
    return FSI_OK;
}

fsi_real fsi_wcsph_stable_dt(const fsi_wcsph *w)
{
    const struct fsi_particles *fl = w->fl;
    const int dim = fl->dim;
    const fsi_real *v = fsi_particles_real(fl, fl->f_v);
    const fsi_real *a = fsi_particles_real(fl, w->f_acc);
    fsi_real v2max = 0, a2max = 0;
    for (fsi_idx i = 0; i < fl->n_owned; i++) {
        fsi_real v2 = 0, a2 = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
            a2 += a[(size_t)i * dim + d] * a[(size_t)i * dim + d];
        }
        v2max = fmax(v2max, v2);
        a2max = fmax(a2max, a2);
    }
    const fsi_real h = w->prm.h;
    fsi_real dt = w->prm.cfl * h / (w->prm.c0 + sqrt(v2max));
    if (a2max > 0) {
        dt = fmin(dt, 0.25 * sqrt(h / sqrt(a2max)));
    }
    if (w->prm.nu > 0) {
        dt = fmin(dt, 0.125 * h * h / w->prm.nu);
    }
    return dt;
}

fsi_real fsi_wcsph_probe_pressure(const fsi_wcsph *w, const fsi_real *x)
{
    const struct fsi_particles *fl = w->fl;
    const int dim = fl->dim;
    const fsi_real *xf = fsi_particles_real(fl, fl->f_x);
    const fsi_real *m = fsi_particles_real(fl, fl->f_m);
    const fsi_real *rho = fsi_particles_real(fl, w->f_rho);
    const fsi_real rc = fsi_kernel_support(&w->ker), rc2 = rc * rc;
    fsi_real sw = 0, sp = 0;
    for (fsi_idx j = 0; j < fl->n_owned; j++) {
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            const fsi_real dx = x[d] - xf[(size_t)j * dim + d];
            r2 += dx * dx;
        }
        if (r2 >= rc2) {
            continue;
        }
        const fsi_real wv = m[j] / rho[j] * fsi_kernel_w(&w->ker, sqrt(r2));
        sw += wv;
        sp += wv * fsi_wcsph_eos_pressure(&w->eos, rho[j]);
    }
    return sw > 0 ? sp / sw : 0.0;
}

fsi_real fsi_wcsph_total_mass(const fsi_wcsph *w)
{
    const fsi_real *m = fsi_particles_real(w->fl, w->fl->f_m);
    fsi_real s = 0;
    for (fsi_idx i = 0; i < w->fl->n_owned; i++) {
        s += m[i];
    }
    return s;
}

void fsi_wcsph_compute_energy(const fsi_wcsph *w, struct fsi_wcsph_energy *e)
{
    const struct fsi_particles *fl = w->fl;
    const int dim = fl->dim;
    const fsi_real *x = fsi_particles_real(fl, fl->f_x);
    const fsi_real *v = fsi_particles_real(fl, fl->f_v);
    const fsi_real *m = fsi_particles_real(fl, fl->f_m);
    const fsi_real *rho = fsi_particles_real(fl, w->f_rho);
    const fsi_real *g = w->prm.gravity;
    fsi_real ek = 0, ep = 0, ei = 0;
    for (fsi_idx i = 0; i < fl->n_owned; i++) {
        fsi_real v2 = 0, gx = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
            gx += g[d] * x[(size_t)i * dim + d];
        }
        ek += 0.5 * m[i] * v2;
        ep -= m[i] * gx;
        ei += m[i] * fsi_wcsph_eos_energy(&w->eos, rho[i]);
    }
    e->kinetic = ek;
    e->potential = ep;
    e->internal = ei;
}

fsi_real fsi_wcsph_front(const fsi_wcsph *w, const fsi_real *dir)
{
    const struct fsi_particles *fl = w->fl;
    const int dim = fl->dim;
    fsi_real u[FSI_MAXDIM] = {1, 0, 0};
    if (dir) {
        fsi_real n2 = 0;
        for (int d = 0; d < dim; d++) {
            n2 += dir[d] * dir[d];
        }
        if (!(n2 > 0)) {
            return -HUGE_VAL;
        }
        for (int d = 0; d < dim; d++) {
            u[d] = dir[d] / sqrt(n2);
        }
    }
    const fsi_real *x = fsi_particles_real(fl, fl->f_x);
    fsi_real front = -HUGE_VAL;
    for (fsi_idx i = 0; i < fl->n_owned; i++) {
        fsi_real s = 0;
        for (int d = 0; d < dim; d++) {
            s += u[d] * x[(size_t)i * dim + d];
        }
        front = fmax(front, s);
    }
    return front;
}

const struct fsi_wcsph_stats *fsi_wcsph_get_stats(const fsi_wcsph *w)
{
    return &w->stats;
}

const struct fsi_wcsph_params *fsi_wcsph_get_params(const fsi_wcsph *w)
{
    return &w->prm;
}

const struct fsi_nlist *fsi_wcsph_get_nlist(const fsi_wcsph *w, int which)
{
    switch (which) {
    case FSI_WCSPH_LIST_FF:
        return &w->ff;
    case FSI_WCSPH_LIST_FW:
        return w->wl ? &w->fw : NULL;
    case FSI_WCSPH_LIST_WF:
        return w->wl ? &w->wf : NULL;
    default:
        return NULL;
    }
}

size_t fsi_wcsph_bytes(const fsi_wcsph *w)
{
    const struct fsi_nlist *l[3] = {&w->ff, &w->fw, &w->wf};
    const struct fsi_cellgrid *g[2] = {&w->grid_f, &w->grid_w};
    size_t b = sizeof(*w);
    for (int k = 0; k < 3; k++) {
        b += ((size_t)l[k]->cap_n + 1 + (size_t)l[k]->cap_nbr) * sizeof(fsi_idx);
    }
    for (int k = 0; k < 2; k++) {
        b += ((size_t)g[k]->cap_cells + (size_t)g[k]->cap_pts) * sizeof(fsi_idx);
    }
    return b;
}
