/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph.c - WCSPH model lifecycle, Verlet neighbour lists, re-sorting, per-call
 * scratch, stage dispatch, the stable step and the probe helpers (the pressure probes and
 * sensors are in wcsph_probes.c). The hot loops are in wcsph_stages.h and wcsph_rates.h. */
#include <math.h>
#include <string.h>

#include "core/comm.h"
#include "core/mem.h"
#include "core/timer.h"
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
    p->wall_av = FSI_WCSPH_WALL_AV_NO_SLIP;
    p->solid_av = FSI_WCSPH_WALL_AV_NO_SLIP;
    p->cfl = 0.25;
    p->resort_every = 20;
    p->skin = 0.25;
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
    FSI_CHECK(p->wall_av == FSI_WCSPH_WALL_AV_NO_SLIP || p->wall_av == FSI_WCSPH_WALL_AV_SLIP,
              FSI_ERR_ARG, "unknown wall artificial viscosity form %d", p->wall_av);
    FSI_CHECK(p->solid_av == FSI_WCSPH_WALL_AV_NO_SLIP || p->solid_av == FSI_WCSPH_WALL_AV_SLIP,
              FSI_ERR_ARG, "unknown solid artificial viscosity form %d", p->solid_av);
    FSI_CHECK(p->delta_form == FSI_WCSPH_DELTA_ANTUONO || p->delta_form == FSI_WCSPH_DELTA_MOLTENI,
              FSI_ERR_ARG, "unknown delta-SPH form %d", p->delta_form);
    FSI_CHECK(isfinite(p->gravity[0]) && isfinite(p->gravity[1]) && isfinite(p->gravity[2]),
              FSI_ERR_ARG, "gravity must be finite");
    FSI_CHECK(p->cfl > 0 && p->cfl <= 1, FSI_ERR_ARG, "cfl = %g must be in (0, 1]", p->cfl);
    FSI_CHECK(p->resort_every >= 0, FSI_ERR_ARG, "resort_every = %d must be >= 0", p->resort_every);
    FSI_CHECK(p->skin >= 0 && p->skin <= 10, FSI_ERR_ARG,
              "Verlet skin = %g must lie in [0, 10] (units of h)", p->skin);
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
        FSI_CALL_GOTO(field_of(wall, FSI_WCSPH_F_WALL_FORCE, dim, "N", O, &w->w_force, &created), e,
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
    fsi_free(w->xb_f);
    fsi_free(w->xb_w);
    fsi_free(w->side_b);
    fsi_free(w->vol_f);
    fsi_free(w->p_over_rho2_f);
    fsi_free(w->m_star_w);
    fsi_free(w->p_over_rho2_w);
    fsi_free(w->grad_sums);
    fsi_free(w->pair_f);
    fsi_free(w->pair_off);
    fsi_free(w->pair_nbr);
    fsi_nlist_finalize(&w->hf);
    fsi_halo_destroy(&w->halo_f);
    fsi_halo_destroy(&w->halo_w);
    if (w->decomposed) {
        fsi_decomp_finalize(&w->dd);
    }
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

/* Grow *@p p to at least @p need entries (at least one, with some headroom); contents kept. */
static fsi_err grow_real(fsi_real **p, fsi_idx *cap, fsi_idx need)
{
    if (need <= *cap && *p) {
        return FSI_OK;
    }
    const fsi_idx c = need + need / 4 + 16;
    fsi_real *q = fsi_realloc("wcsph scratch", *p, (size_t)c, sizeof(fsi_real));
    FSI_CHECK(q, FSI_ERR_MEM, "cannot allocate %d scratch entries", (int)c);
    *p = q;
    *cap = c;
    return FSI_OK;
}

static fsi_err grow_idx(fsi_idx **p, fsi_idx *cap, fsi_idx need)
{
    if (need <= *cap && *p) {
        return FSI_OK;
    }
    const fsi_idx c = need + need / 4 + 16;
    fsi_idx *q = fsi_realloc("wcsph scratch", *p, (size_t)c, sizeof(fsi_idx));
    FSI_CHECK(q, FSI_ERR_MEM, "cannot allocate %d scratch entries", (int)c);
    *p = q;
    *cap = c;
    return FSI_OK;
}

/* Room for @p n points of @p dim coordinates in *@p xb (contents kept). */
static fsi_err grow_positions(fsi_real **xb, fsi_idx *cap, fsi_idx n, int dim)
{
    if (n > *cap) {
        fsi_real *q = fsi_realloc("wcsph verlet", *xb, (size_t)n * dim, sizeof(fsi_real));
        FSI_CHECK(q, FSI_ERR_MEM, "cannot allocate %d Verlet positions", (int)n);
        *xb = q;
        *cap = n;
    }
    return FSI_OK;
}

/* Copy @p n points of @p dim coordinates into the grown buffer *@p xb (@p x may be *@p xb
 * itself: then only the room is made, the values are already there). */
static fsi_err save_positions(fsi_real **xb, fsi_idx *cap, const fsi_real *x, fsi_idx n, int dim)
{
    const bool same = x == *xb;
    FSI_CALL(grow_positions(xb, cap, n, dim));
    if (n > 0 && !same) {
        memcpy(*xb, x, sizeof(fsi_real) * (size_t)n * dim);
    }
    return FSI_OK;
}

/* The half list: the entries j > i of the fluid-fluid list @p ff (self excluded, so every pair
 * of owned particles appears once, and every owned-ghost pair once as ghosts come last). */
static fsi_err build_half(struct fsi_nlist *hf, const struct fsi_nlist *ff)
{
    const fsi_idx n = ff->n;
    FSI_CALL(grow_idx(&hf->offset, &hf->cap_n, n + 1));
    FSI_CALL(grow_idx(&hf->nbr, &hf->cap_nbr, ff->offset[n]));
    hf->n = n;
    fsi_idx c = 0;
    hf->offset[0] = 0;
    for (fsi_idx i = 0; i < n; i++) {
        for (fsi_idx k = ff->offset[i]; k < ff->offset[i + 1]; k++) {
            const fsi_idx j = ff->nbr[k];
            hf->nbr[c] = j;
            c += j > i;
        }
        hf->offset[i + 1] = c;
    }
    return FSI_OK;
}

/* Drop the fluid-wall pairs of @p nl whose wall particle faces away from its fluid particle
 * (FSI_FLD_WALL_SIDE @p side: the two sides of a thin structure each see their own fluid); the
 * query points of @p nl are the walls when @p wall_query. */
static void filter_sides(struct fsi_nlist *nl, bool wall_query, const fsi_real *xf,
                         const fsi_real *xw, const fsi_real *side, int dim)
{
    fsi_idx c = 0, start = 0;
    for (fsi_idx i = 0; i < nl->n; i++) {
        const fsi_idx end = nl->offset[i + 1];
        for (fsi_idx k = start; k < end; k++) {
            const fsi_idx j = nl->nbr[k];
            const fsi_idx iw = wall_query ? i : j, jf = wall_query ? j : i;
            const fsi_real *s = side + (size_t)iw * (dim + 1);
            fsi_real dot = 0, nn = 0;
            for (int d = 0; d < dim; d++) {
                dot += s[d] * (xf[(size_t)jf * dim + d] - xw[(size_t)iw * dim + d]);
                nn += s[d] * s[d];
            }
            if (nn == 0 || dot > -s[dim]) {
                nl->nbr[c++] = j;
            }
        }
        start = end;
        nl->offset[i + 1] = c;
    }
}

/* The walls' sides for the build (FSI_FLD_WALL_SIDE; NULL without): @p side (a restart's saved
 * ones) or the field's current values, kept in w->side_b. */
static fsi_err build_sides(fsi_wcsph *w, const fsi_real *side, const fsi_real **out)
{
    struct fsi_particles *wl = w->wl;
    const int f = fsi_particles_find(wl, FSI_FLD_WALL_SIDE);
    *out = NULL;
    if (f < 0) {
        return FSI_OK;
    }
    const size_t n = (size_t)(wl->n_owned + wl->n_ghost) * (size_t)(wl->dim + 1);
    if (n > w->cap_side_b) {
        fsi_real *p = fsi_realloc("wcsph sides", w->side_b, n, sizeof(fsi_real));
        FSI_CHECK(p, FSI_ERR_MEM, "cannot allocate the walls' sides");
        w->side_b = p;
        w->cap_side_b = n;
    }
    if (side != w->side_b) {
        memcpy(w->side_b, side ? side : fsi_particles_real(wl, f), n * sizeof(fsi_real));
    }
    *out = w->side_b;
    return FSI_OK;
}

/* Build the lists (and the cell grids) from fluid positions @p x and wall positions @p xw
 * (owned + ghost), and keep those positions as the build positions; @p side: the walls' sides
 * to filter with (NULL: their current ones). */
static fsi_err build_lists(fsi_wcsph *w, const fsi_real *x, const fsi_real *xw,
                           const fsi_real *side_in)
{
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    const int dim = fl->dim;
    const fsi_idx nf = fl->n_owned, nft = fl->n_owned + fl->n_ghost;
    const fsi_idx nw = wl ? wl->n_owned : 0, nwt = wl ? wl->n_owned + wl->n_ghost : 0;
    const fsi_real rl = fsi_kernel_support(&w->ker) + w->prm.skin * w->prm.h;
    struct fsi_wcsph_stats *st = &w->stats;
    w->built = false;
    FSI_CALL(fsi_cellgrid_build(&w->grid_f, dim, x, nft, rl));
    FSI_CALL(fsi_nlist_build(&w->ff, &w->grid_f, x, nf, x, rl, true));
    FSI_CALL(build_half(&w->hf, &w->ff));
    FSI_CALL(save_positions(&w->xb_f, &w->cap_xb_f, x, nft, dim));
    if (wl) {
        FSI_CALL(fsi_cellgrid_build(&w->grid_w, dim, xw, nwt, rl));
        FSI_CALL(fsi_nlist_build(&w->fw, &w->grid_w, x, nf, xw, rl, false));
        FSI_CALL(fsi_nlist_build(&w->wf, &w->grid_f, xw, nw, x, rl, false));
        const fsi_real *side;
        FSI_CALL(build_sides(w, side_in, &side));
        if (side) {
            filter_sides(&w->fw, false, x, xw, side, dim);
            filter_sides(&w->wf, true, x, xw, side, dim);
        }
        FSI_CALL(save_positions(&w->xb_w, &w->cap_xb_w, xw, nwt, dim));
        st->n_fw = w->fw.offset[nf];
    }
    st->n_ff = w->ff.offset[nf];
    st->n_builds++;
    w->built = true;
    w->built_nf = nf;
    w->built_nft = nft;
    w->built_nw = nw;
    w->built_nwt = nwt;
    return FSI_OK;
}

/* The cost of a list entry for the recut's weights: a fluid particle's entries go through the
 * pair and the rate stages, a wall particle's through the cheap extrapolation stage only (perf on
 * the 3D dam break, 177k particles: rates 45 %, pairs 38 %, walls 4.5 % of the run). 4 : 1
 * balanced its two ranks within 5 % of their busy time (3 : 1 and 6 : 1 as well, 1 : 1 only to
 * 14 %; runs of this dam break on 2 ranks, docs/parallel.md). */
#define WCSPH_COST_FLUID 4
#define WCSPH_COST_WALL 1
/* Decomposed: drop the ghosts, recut the regions when due (first call, first rebuild, then every
 * rebalance_every list builds) with the cost of each particle from the last lists (1 + its
 * entries: a fluid particle's fluid and wall neighbours, a wall particle's fluid ones), and send
 * every owned fluid and wall particle to the rank whose region holds it. */
static fsi_err redistribute(fsi_wcsph *w)
{
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    const int dim = fl->dim;
    fl->n_ghost = 0;
    if (wl) {
        wl->n_ghost = 0;
    }
    const fsi_idx nf = fl->n_owned, nw = wl ? wl->n_owned : 0;
    /* the first cut weighs every particle alike; the second, at the first rebuild, already has
     * the neighbour counts (a fluid particle costs several wall particles) */
    const bool due = w->dd.n_builds < 2 ||
                     (w->rebalance_every > 0 &&
                      w->stats.n_builds - w->balance_build >= w->rebalance_every);
    if (due) {
        fsi_real *pts = fsi_malloc("wcsph decomp", (size_t)(nf + nw) * dim + 1, sizeof(fsi_real));
        int64_t *wt = fsi_malloc("wcsph decomp", (size_t)(nf + nw) + 1, sizeof(int64_t));
        fsi_err e = FSI_OK;
        FSI_CHECK_GOTO(pts && wt, e, FSI_ERR_MEM, done, "cannot allocate the recut");
        memcpy(pts, fsi_particles_real(fl, fl->f_x), sizeof(fsi_real) * (size_t)nf * dim);
        if (nw > 0) {
            memcpy(pts + (size_t)nf * dim, fsi_particles_real(wl, wl->f_x),
                   sizeof(fsi_real) * (size_t)nw * dim);
        }
        /* the lists were built for these particles in this order (nothing moves between builds) */
        const bool lists = w->built && w->built_nf == nf && w->built_nw == nw;
        for (fsi_idx i = 0; i < nf; i++) {
            wt[i] = WCSPH_COST_FLUID * (1 + (lists ? w->ff.offset[i + 1] - w->ff.offset[i] : 0) +
                                        (lists && wl ? w->fw.offset[i + 1] - w->fw.offset[i] : 0));
        }
        for (fsi_idx i = 0; i < nw; i++) {
            wt[nf + i] = WCSPH_COST_WALL * (1 + (lists ? w->wf.offset[i + 1] - w->wf.offset[i] : 0));
        }
        e = fsi_decomp_build(&w->dd, nf + nw, pts, wt);
        w->balance_build = w->stats.n_builds;
    done:
        fsi_free(pts);
        fsi_free(wt);
        FSI_CALL(e);
    }
    FSI_CALL(fsi_decomp_migrate(&w->dd, fl));
    if (wl) {
        FSI_CALL(fsi_decomp_migrate(&w->dd, wl));
    }
    return FSI_OK;
}

/* Verlet lists: the fluid-fluid, fluid-wall and wall-fluid lists hold the pairs within
 * rl = 2h + s (s = skin h) at the build positions. While every particle (fluid and wall, owned
 * and ghost) stays within s/2 of its build position, a pair closer than 2h now was closer than
 * 2h + s then, so the lists still contain every interacting pair; the kernels skip the entries
 * with r >= 2h. The test is per local index, so it holds whatever the caller did to the sets
 * between calls as long as their sizes are unchanged (a size change forces a rebuild). */
static fsi_err refresh_lists(fsi_wcsph *w, bool *rebuilt)
{
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    const int dim = fl->dim;
    const fsi_idx nf = fl->n_owned, nft = fl->n_owned + fl->n_ghost;
    const fsi_idx nw = wl ? wl->n_owned : 0, nwt = wl ? wl->n_owned + wl->n_ghost : 0;
    const fsi_real *x = fsi_particles_real(fl, fl->f_x);
    const fsi_real *xw = wl ? fsi_particles_real(wl, wl->f_x) : NULL;
    const fsi_real s = w->prm.skin * w->prm.h;
    *rebuilt = false;
    bool build = !w->built || nf != w->built_nf || nft != w->built_nft || nw != w->built_nw ||
                 nwt != w->built_nwt;
    if (!build) {
        /* decomposed, the ghosts still sit where they were sent: their owners test them */
        fsi_real d2 = fsi_max_disp2(x, w->xb_f, w->decomposed ? nf : nft, dim);
        if (wl) {
            const fsi_real d2w = fsi_max_disp2(xw, w->xb_w, w->decomposed ? nw : nwt, dim);
            d2 = d2w > d2 ? d2w : d2;
        }
        /* rebuild when 2 max|dx| > s; the factor keeps round-off on the safe side */
        build = 4.0 * d2 > s * s * (1.0 - 1e-9) || !(d2 == d2);
    }
    if (w->decomposed) { /* the ranks rebuild together (ghosts and plans change with the lists) */
        int b = build;
        fsi_timer_start(FSI_TIMER_HALO); /* communication, and the wait for the slowest rank */
        const fsi_err e = fsi_comm_max_int(w->dd.comm, &b, 1);
        fsi_timer_stop(FSI_TIMER_HALO);
        FSI_CALL(e);
        build = b;
    }
    if (!build) {
        return FSI_OK;
    }
    *rebuilt = true;
    if (w->decomposed) {
        fsi_timer_start(FSI_TIMER_HALO);
        const fsi_err e = redistribute(w);
        fsi_timer_stop(FSI_TIMER_HALO);
        FSI_CALL(e);
    }
    const struct fsi_wcsph_stats *st = &w->stats;
    /* re-sort only here, where the lists are rebuilt anyway: between rebuilds no particle has
     * moved more than s/2, so the order is still as good as at the last sort */
    if (w->prm.resort_every > 0 && st->n_calls - w->sort_call >= w->prm.resort_every &&
        fl->n_owned > 1) {
        FSI_CALL(resort(w));
        w->sort_call = st->n_calls;
    }
    if (w->decomposed) { /* every particle of another rank within the list radius of this one */
        const fsi_real rl = fsi_kernel_support(&w->ker) + s;
        fsi_timer_start(FSI_TIMER_HALO);
        fsi_err e = fsi_decomp_ghosts(&w->dd, fl, rl, &w->halo_f);
        if (e == FSI_OK && wl) {
            e = fsi_decomp_ghosts(&w->dd, wl, rl, &w->halo_w);
        }
        fsi_timer_stop(FSI_TIMER_HALO);
        FSI_CALL(e);
    }
    return build_lists(w, fsi_particles_real(fl, fl->f_x),
                       wl ? fsi_particles_real(wl, wl->f_x) : NULL, NULL);
}

/* Restart on the writer's rank count: the ghosts of @p ps chosen at the owned particles' build
 * positions *@p xb (as the checkpointed run chose them), and the ghosts' build positions from
 * their owners into *@p xb (grown to owned + ghost). */
static fsi_err ghosts_at(fsi_wcsph *w, struct fsi_particles *ps, fsi_real **xb, fsi_idx *cap,
                         fsi_real rl, fsi_halo **halo)
{
    const int dim = ps->dim;
    FSI_CALL(fsi_decomp_ghosts_at(&w->dd, ps, *xb, rl, halo));
    FSI_CALL(grow_positions(xb, cap, ps->n_owned + ps->n_ghost, dim));
    return fsi_halo_forward(*halo, *xb, dim, sizeof(fsi_real));
}

/* Grow the per-call scratch to the current set and list sizes (outside the kernels). */
static fsi_err grow_scratch(fsi_wcsph *w)
{
    const struct fsi_particles *fl = w->fl, *wl = w->wl;
    const fsi_idx nft = fl->n_owned + fl->n_ghost, nf = fl->n_owned;
    const fsi_idx nh = w->hf.offset[nf];
    FSI_CALL(grow_real(&w->vol_f, &w->cap_vol_f, nft));
    FSI_CALL(grow_real(&w->p_over_rho2_f, &w->cap_p_over_rho2_f, nft));
    FSI_CALL(grow_real(&w->grad_sums, &w->cap_grad_sums, nf * WCSPH_NGSUM(fl->dim)));
    FSI_CALL(grow_idx(&w->pair_off, &w->cap_pair_off, nf + 1));
    FSI_CALL(grow_idx(&w->pair_nbr, &w->cap_pair_nbr, nh));
    FSI_CALL(grow_real(&w->pair_f, &w->cap_pair_f, nh));
    if (wl) {
        const fsi_idx nwt = wl->n_owned + wl->n_ghost;
        FSI_CALL(grow_real(&w->m_star_w, &w->cap_m_star_w, nwt));
        FSI_CALL(grow_real(&w->p_over_rho2_w, &w->cap_p_over_rho2_w, nwt));
    }
    return FSI_OK;
}

static struct wcsph_view view_of(fsi_wcsph *w)
{
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    struct wcsph_view v = {
        .prm = &w->prm,
        .kf = wcsph_kfac_make(&w->ker),
        .eos = w->eos,
        .use_grad = w->prm.delta > 0 && w->prm.delta_form == FSI_WCSPH_DELTA_ANTUONO,
        .nf = fl->n_owned,
        .xf = fsi_particles_real(fl, fl->f_x),
        .vf = fsi_particles_real(fl, fl->f_v),
        .mf = fsi_particles_real(fl, fl->f_m),
        .rhof = fsi_particles_real(fl, w->f_rho),
        .pf = fsi_particles_real(fl, w->f_p),
        .vol_f = w->vol_f,
        .p_over_rho2_f = w->p_over_rho2_f,
        .gradrho = fsi_particles_real(fl, w->f_grad),
        .acc = fsi_particles_real(fl, w->f_acc),
        .drho = fsi_particles_real(fl, w->f_drho),
        .hf = &w->hf,
        .fw = &w->fw,
        .wf = &w->wf,
        .pair_off = w->pair_off,
        .pair_nbr = w->pair_nbr,
        .pair_f = w->pair_f,
        .grad_sums = w->grad_sums,
        .walls = wl != NULL,
    };
    if (wl) {
        v.nw = wl->n_owned;
        v.nwt = wl->n_owned + wl->n_ghost;
        v.xw = fsi_particles_real(wl, wl->f_x);
        v.vw = fsi_particles_real(wl, wl->f_v);
        v.aw = fsi_particles_real(wl, w->w_acc);
        v.pw = fsi_particles_real(wl, w->w_p);
        v.rhow = fsi_particles_real(wl, w->w_rho);
        v.vext = fsi_particles_real(wl, w->w_vext);
        const int f_solid = fsi_particles_find(wl, FSI_FLD_WALL_SOLID);
        v.wsolid = f_solid >= 0 ? fsi_particles_int(wl, f_solid) : NULL;
        v.fwall = fsi_particles_real(wl, w->w_force);
        v.m_star_w = w->m_star_w;
        v.p_over_rho2_w = w->p_over_rho2_w;
    }
    return v;
}

/* The stage functions by [dim - 2][kernel kind]. */
static const struct wcsph_stages stage_table[2][2] = {
    {{wcsph_pairs_2d_cubic, wcsph_walls_2d_cubic, wcsph_rates_2d_cubic},
     {wcsph_pairs_2d_wc2, wcsph_walls_2d_wc2, wcsph_rates_2d_wc2}},
    {{wcsph_pairs_3d_cubic, wcsph_walls_3d_cubic, wcsph_rates_3d_cubic},
     {wcsph_pairs_3d_wc2, wcsph_walls_3d_wc2, wcsph_rates_3d_wc2}},
};

/* Forward field @p f (ncomp reals) of @p ps to its ghosts. */
static fsi_err forward(fsi_halo *h, struct fsi_particles *ps, int f, int ncomp)
{
    return fsi_halo_forward(h, fsi_particles_real(ps, f), ncomp, sizeof(fsi_real));
}

/* Decomposed: every rank learns the count of bad particles over all ranks and the lowest gid
 * among the first ones, so that all ranks stop together with the same message. */
static fsi_err agree_bad(fsi_wcsph *w)
{
    if (!w->decomposed) {
        return FSI_OK;
    }
    struct fsi_wcsph_stats *st = &w->stats;
    int64_t n = st->n_bad, g = st->first_bad >= 0 ? st->first_bad : INT64_MAX;
    FSI_CALL(fsi_comm_sum_i64(w->dd.comm, &n, 1));
    FSI_CALL(fsi_comm_min_i64(w->dd.comm, &g, 1));
    st->n_bad = (fsi_idx)n;
    st->first_bad = g == INT64_MAX ? -1 : (fsi_gid)g;
    return FSI_OK;
}

fsi_err fsi_wcsph_decompose(fsi_wcsph *w, MPI_Comm comm, int rebalance_every,
                            fsi_idx n_wall_whole)
{
    FSI_CHECK(w && rebalance_every >= 0, FSI_ERR_ARG, "bad arguments");
    FSI_CHECK(!w->built && !w->decomposed, FSI_ERR_ARG,
              "a fluid is decomposed once, before its first rate call");
    FSI_CALL(fsi_decomp_init(&w->dd, comm, w->fl->dim));
    w->decomposed = true;
    w->rebalance_every = rebalance_every;
    FSI_CALL(fsi_decomp_take_share(&w->dd, w->fl, w->fl->n_owned));
    if (w->wl) {
        FSI_CALL(fsi_decomp_take_share(&w->dd, w->wl, n_wall_whole));
    }
    return FSI_OK;
}

fsi_err fsi_wcsph_compute_rates(fsi_wcsph *w)
{
    FSI_CHECK(w, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    const int dim = fl->dim;
    struct fsi_wcsph_stats *st = &w->stats;
    st->n_calls++;
    st->n_coincident = 0;
    st->n_bad = 0;
    st->first_bad = -1;
    bool rebuilt = false;
    FSI_CALL(refresh_lists(w, &rebuilt));
    FSI_CALL(grow_scratch(w));
    if (w->decomposed && !rebuilt) { /* the ghosts' state (a rebuild has just copied it) */
        FSI_CALL(forward(w->halo_f, fl, fl->f_x, dim));
        FSI_CALL(forward(w->halo_f, fl, fl->f_v, dim));
        FSI_CALL(forward(w->halo_f, fl, w->f_rho, 1));
        if (wl) {
            FSI_CALL(forward(w->halo_w, wl, wl->f_x, dim));
            FSI_CALL(forward(w->halo_w, wl, wl->f_v, dim));
            FSI_CALL(forward(w->halo_w, wl, w->w_acc, dim));
        }
    }
    const fsi_idx nft = fl->n_owned + fl->n_ghost;
    /* EOS on owned and ghost fluid particles (pointwise), with V = m/rho and p/rho^2 */
    const fsi_real *rho = fsi_particles_real(fl, w->f_rho);
    const fsi_real *m = fsi_particles_real(fl, fl->f_m);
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
        w->vol_f[i] = m[i] / rho[i];
        w->p_over_rho2_f[i] = p[i] / (rho[i] * rho[i]);
    }
    FSI_CALL(agree_bad(w));
    FSI_CHECK(st->n_bad == 0, FSI_ERR_NUMERIC,
              "%d fluid particle(s) with a non-positive or non-finite density, first gid %lld",
              (int)st->n_bad, (long long)st->first_bad);
    struct wcsph_view v = view_of(w);
    const struct wcsph_stages *fn = &stage_table[dim - 2][w->prm.kernel];
    st->n_coincident += fn->pairs(&v);
    if (w->decomposed && v.use_grad) { /* the ghosts' density gradients, for psi_ij */
        FSI_CALL(forward(w->halo_f, fl, w->f_grad, dim));
    }
    if (wl) {
        fn->walls(&v);
        if (w->decomposed) { /* the ghost walls' extrapolated state, from their owners */
            FSI_CALL(forward(w->halo_w, wl, w->w_p, 1));
            FSI_CALL(forward(w->halo_w, wl, w->w_rho, 1));
            FSI_CALL(forward(w->halo_w, wl, w->w_vext, dim));
        }
        /* m*_w = rho_w m_w/rho0 and p_w/rho_w^2 on owned and ghost walls (pointwise) */
        const fsi_real *mw = fsi_particles_real(wl, wl->f_m), inv_rho0 = 1.0 / w->prm.rho0;
        for (fsi_idx i = 0; i < wl->n_owned + wl->n_ghost; i++) {
            w->m_star_w[i] = v.rhow[i] * mw[i] * inv_rho0;
            w->p_over_rho2_w[i] = v.pw[i] / (v.rhow[i] * v.rhow[i]);
        }
    }
    const fsi_idx bad = fn->rates(&v, st);
    if (bad >= 0) {
        st->first_bad = gid[bad];
    }
    if (wl && w->decomposed) { /* the reactions on ghost walls, into their owners */
        FSI_CALL(fsi_halo_backward_add(w->halo_w, fsi_particles_real(wl, w->w_force), dim));
    }
    FSI_CALL(agree_bad(w));
    FSI_CHECK(st->n_bad == 0, FSI_ERR_NUMERIC,
              "%d fluid particle(s) with a non-finite rate, first gid %lld", (int)st->n_bad,
              (long long)st->first_bad);
    return FSI_OK;
}

fsi_real fsi_wcsph_stable_dt(const fsi_wcsph *w)
{
    return fsi_wcsph_stable_dt_limit(w, NULL);
}

fsi_real fsi_wcsph_stable_dt_limit(const fsi_wcsph *w, struct fsi_dt_limit *lim)
{
    const struct fsi_particles *fl = w->fl;
    const int dim = fl->dim;
    const fsi_real *v = fsi_particles_real(fl, fl->f_v);
    const fsi_real *a = fsi_particles_real(fl, w->f_acc);
    fsi_real v2max = 0, a2max = 0;
    fsi_idx iv = -1, ia = -1;
    for (fsi_idx i = 0; i < fl->n_owned; i++) {
        fsi_real v2 = 0, a2 = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
            a2 += a[(size_t)i * dim + d] * a[(size_t)i * dim + d];
        }
        if (v2 > v2max) {
            v2max = v2;
            iv = i;
        }
        if (a2 > a2max) {
            a2max = a2;
            ia = i;
        }
    }
    const fsi_real h = w->prm.h;
    fsi_real dt = w->prm.cfl * h / (w->prm.c0 + sqrt(v2max));
    struct fsi_dt_limit why = {"acoustic: cfl h / (c0 + |v|max)", v2max > 0 ? iv : -1, false};
    if (a2max > 0 && 0.25 * sqrt(h / sqrt(a2max)) < dt) {
        dt = 0.25 * sqrt(h / sqrt(a2max));
        why = (struct fsi_dt_limit){"force: 0.25 sqrt(h / |a|max)", ia, false};
    }
    if (w->prm.nu > 0 && 0.125 * h * h / w->prm.nu < dt) {
        dt = 0.125 * h * h / w->prm.nu;
        why = (struct fsi_dt_limit){"viscous: 0.125 h^2 / nu", -1, false};
    }
    if (lim) {
        *lim = why;
    }
    return dt;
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
    const struct fsi_nlist *l[4] = {&w->ff, &w->fw, &w->wf, &w->hf};
    const struct fsi_cellgrid *g[2] = {&w->grid_f, &w->grid_w};
    size_t b = sizeof(*w);
    for (int k = 0; k < 4; k++) {
        b += ((size_t)l[k]->cap_n + 1 + (size_t)l[k]->cap_nbr) * sizeof(fsi_idx);
    }
    for (int k = 0; k < 2; k++) {
        b += ((size_t)g[k]->cap_cells + (size_t)g[k]->cap_pts) * sizeof(fsi_idx);
    }
    const int dim = w->fl->dim;
    b += ((size_t)w->cap_xb_f + (size_t)w->cap_xb_w) * (size_t)dim * sizeof(fsi_real);
    b += ((size_t)w->cap_vol_f + (size_t)w->cap_p_over_rho2_f + (size_t)w->cap_m_star_w +
          (size_t)w->cap_p_over_rho2_w + (size_t)w->cap_grad_sums + (size_t)w->cap_pair_f) *
         sizeof(fsi_real);
    b += ((size_t)w->cap_pair_off + (size_t)w->cap_pair_nbr) * sizeof(fsi_idx);
    return b;
}

fsi_err fsi_wcsph_state(fsi_wcsph *w, const char *prefix, struct fsi_state *s)
{
    FSI_CHECK(w && prefix && s, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(w->built, FSI_ERR_ARG, "the fluid's state is listed after its first rate call");
    const int dim = w->fl->dim;
    const fsi_idx nf = w->fl->n_owned, nw = w->wl ? w->wl->n_owned : 0;
    /* the counters are the same on every rank */
    FSI_CALL(fsi_state_add(s, prefix, "n_calls", FSI_S_I64, &w->stats.n_calls, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, prefix, "sort_call", FSI_S_I64, &w->sort_call, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, prefix, "n_sorts", FSI_S_I64, &w->stats.n_sorts, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    FSI_CALL(fsi_state_add(s, prefix, "n_builds", FSI_S_I64, &w->stats.n_builds, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SAME));
    /* the owned particles' build positions (a restart's set may have been resized: room for
     * them first); on another rank count the lists are simply rebuilt (DERIVED: not read) */
    FSI_CALL(grow_positions(&w->xb_f, &w->cap_xb_f, nf, dim));
    FSI_CALL(grow_positions(&w->xb_w, &w->cap_xb_w, nw, dim));
    FSI_CALL(fsi_state_add(s, prefix, "verlet_fluid", FSI_S_REAL, w->xb_f, (size_t)nf * dim));
    FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    FSI_CALL(fsi_state_add(s, prefix, "verlet_wall", FSI_S_REAL, w->xb_w, (size_t)nw * dim));
    FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    if (w->wl && fsi_particles_find(w->wl, FSI_FLD_WALL_SIDE) >= 0) { /* the filter's sides */
        const fsi_real *side;
        FSI_CALL(build_sides(w, w->side_b, &side));
        FSI_CALL(fsi_state_add(s, prefix, "verlet_side", FSI_S_REAL, w->side_b,
                               (size_t)nw * (dim + 1)));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    }
    if (w->decomposed) { /* the regions: the same tree on every rank of the writer's count */
        fsi_decomp *d = &w->dd;
        FSI_CALL(fsi_state_add(s, prefix, "decomp_nodes", FSI_S_I32, d->node_int,
                               (size_t)d->n_nodes * 4));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
        FSI_CALL(fsi_state_add(s, prefix, "decomp_cuts", FSI_S_REAL, d->node_cut,
                               (size_t)d->n_nodes));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
        FSI_CALL(fsi_state_add(s, prefix, "decomp_builds", FSI_S_I64, &d->n_builds, 1));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
        FSI_CALL(fsi_state_add(s, prefix, "balance_build", FSI_S_I64, &w->balance_build, 1));
        FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    }
    return FSI_OK;
}

fsi_err fsi_wcsph_restore_lists(fsi_wcsph *w, bool redistributed)
{
    FSI_CHECK(w && w->built, FSI_ERR_ARG, "no lists to restore");
    struct fsi_particles *fl = w->fl, *wl = w->wl;
    if (redistributed) {
        /* another rank count: the particles are anywhere; the next rate call cuts the regions
         * afresh, migrates them, and builds new lists (the same pairs, summed in another order) */
        w->built = false;
        if (w->decomposed) {
            w->dd.n_builds = 0;
        }
        return FSI_OK;
    }
    const int64_t builds = w->stats.n_builds;
    if (w->decomposed) {
        /* the ghosts the checkpointed run had: selected at the build positions, in the owners'
         * order, which has not changed since that build; their build positions from the owners */
        FSI_CALL(fsi_decomp_unpack_nodes(&w->dd));
        const fsi_real rl = fsi_kernel_support(&w->ker) + w->prm.skin * w->prm.h;
        FSI_CALL(ghosts_at(w, fl, &w->xb_f, &w->cap_xb_f, rl, &w->halo_f));
        if (wl) {
            FSI_CALL(ghosts_at(w, wl, &w->xb_w, &w->cap_xb_w, rl, &w->halo_w));
        }
    }
    FSI_CALL(build_lists(w, w->xb_f, w->xb_w, w->side_b));
    w->stats.n_builds = builds; /* the same build, redone */
    return FSI_OK;
}
