/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph.c - UL solid lifecycle, neighbour search, stage dispatch, watched pairs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/comm.h"
#include "core/decomp.h"
#include "core/mem.h"
#include "core/particles.h"
#include "core/tensor.h"
#include "solid_ulsph/ulsph_impl.h"
#include "core/fields.h"

static const char *const stab_names[FSI_UL_STAB_COUNT] = {
    "none", "conservative_smoothing", "artificial_stress", "corrected_gradient", "stress_points"};

const char *fsi_ulsph_stab_name(int stab)
{
    return stab >= 0 && stab < FSI_UL_STAB_COUNT ? stab_names[stab] : "?";
}

static fsi_err check_params(const struct fsi_ulsph_params *p)
{
    FSI_CHECK(p->kernel == FSI_KERNEL_CUBIC || p->kernel == FSI_KERNEL_WENDLAND_C2, FSI_ERR_ARG,
              "unknown kernel %d", p->kernel);
    FSI_CHECK(p->dp > 0 && isfinite(p->dp), FSI_ERR_ARG, "spacing %g must be > 0", p->dp);
    FSI_CHECK(p->skin >= 0 && p->skin <= 10, FSI_ERR_ARG, "skin %g must lie in [0, 10]", p->skin);
    FSI_CHECK(p->h >= 0.5 * p->dp && isfinite(p->h), FSI_ERR_ARG,
              "smoothing length %g must be >= dp/2", p->h);
    FSI_CHECK(p->mat.c0 > 0 && p->mat.mu > 0, FSI_ERR_ARG, "material not initialised");
    FSI_CHECK(p->av_alpha >= 0 && p->av_beta >= 0, FSI_ERR_ARG, "viscosity must be >= 0");
    FSI_CHECK(p->stab >= 0 && p->stab < FSI_UL_STAB_COUNT, FSI_ERR_ARG, "unknown stabilisation");
    FSI_CHECK(p->stab != FSI_UL_CONSERVATIVE_SMOOTHING || (p->cs_alpha > 0 && p->cs_alpha <= 1),
              FSI_ERR_ARG, "conservative smoothing alpha %g must lie in (0, 1]", p->cs_alpha);
    FSI_CHECK(p->stab != FSI_UL_ARTIFICIAL_STRESS || (p->as_eta > 0 && p->as_n > 0), FSI_ERR_ARG,
              "artificial stress needs eta > 0 and n > 0");
    FSI_CHECK(!p->corrected || p->stab != FSI_UL_STRESS_POINTS, FSI_ERR_ARG,
              "the corrected gradient does not join stress points");
    return FSI_OK;
}

static fsi_err reg(struct fsi_particles *ps, const char *name, int ncomp, const char *unit,
                   int flags, int *id)
{
    int f = fsi_particles_find(ps, name);
    if (f >= 0) {
        *id = f;
        return FSI_OK;
    }
    return fsi_particles_register(ps, name, FSI_T_REAL, ncomp, unit, flags, id);
}

static struct ulsph_view view_of(fsi_ulsph *u)
{
    struct fsi_particles *ps = u->ps;
    struct ulsph_view w = {
        .n = ps->n_owned,
        .x = fsi_particles_real(ps, ps->f_x),
        .m = fsi_particles_real(ps, ps->f_m),
        .fext = fsi_particles_real(ps, u->f_fext),
        .v = fsi_particles_real(ps, ps->f_v),
        .rho = fsi_particles_real(ps, u->f_rho),
        .S = fsi_particles_real(ps, u->f_S),
        .p = fsi_particles_real(ps, u->f_p),
        .acc = fsi_particles_real(ps, u->f_acc),
        .B = u->B,
        .G = u->G,
        .R = u->R,
        .dv = u->dv,
        .L = u->L,
        .V = u->V,
        .drho = u->drho,
        .nl = &u->nl,
        .ker = fsi_kernel_make(u->prm.kernel, ps->dim, u->prm.h),
        .prm = &u->prm,
        .p0 = u->p0,
        .q = u->sp.n > 0 ? u->sp.q : NULL,
    };
    w.w_dp = fsi_kernel_w(&w.ker, u->prm.dp);
    w.rc2 = FSI_KERNEL_SUPPORT * u->prm.h * FSI_KERNEL_SUPPORT * u->prm.h;
    w.inv_h = 1 / u->prm.h;
    w.gnorm = w.ker.norm / (u->prm.h * u->prm.h);
    return w;
}

/* Room for owned + ghost particles in the scratch read at neighbours (G, R). */
static fsi_err grow_scratch(fsi_ulsph *u, fsi_idx nt)
{
    if (nt <= u->cap_scr) {
        return FSI_OK;
    }
    const size_t dd = (size_t)u->ps->dim * u->ps->dim, c = (size_t)nt + (size_t)nt / 4 + 16;
    fsi_real *g = fsi_realloc("ulsph scratch", u->G, c * dd, sizeof(fsi_real));
    FSI_CHECK(g, FSI_ERR_MEM, "cannot allocate the UL scratch");
    u->G = g;
    fsi_real *vv = fsi_realloc("ulsph scratch", u->V, c, sizeof(fsi_real));
    FSI_CHECK(vv, FSI_ERR_MEM, "cannot allocate the UL scratch");
    u->V = vv;
    if (u->R) {
        fsi_real *r = fsi_realloc("ulsph scratch", u->R, c * dd, sizeof(fsi_real));
        FSI_CHECK(r, FSI_ERR_MEM, "cannot allocate the UL scratch");
        u->R = r;
    }
    u->cap_scr = (fsi_idx)c;
    return FSI_OK;
}

/* Every row of the lists in the neighbours' gid order: the sums then run in one order whatever
 * the build (positions, cell grid, ghost numbering), so lists kept between builds, a restart
 * and the rank count leave the result unchanged (the entries beyond 2h are skipped). */
void ulsph_sort_rows(struct fsi_nlist *nl, const fsi_gid *gid, fsi_idx n)
{
    for (fsi_idx i = 0; i < n; i++) {
        fsi_idx *row = nl->nbr + nl->offset[i];
        const fsi_idx len = nl->offset[i + 1] - nl->offset[i];
        for (fsi_idx a = 1; a < len; a++) { /* insertion: rows are short, builds rare */
            const fsi_idx j = row[a];
            const fsi_gid g = gid[j];
            fsi_idx b = a;
            for (; b > 0 && gid[row[b - 1]] > g; b--) {
                row[b] = row[b - 1];
            }
            row[b] = j;
        }
    }
}

/* Verlet lists: the pairs within rl = 2h + s (s = skin h) at the build positions. While every
 * owned particle stays within s/2 of its build position (decomposed: on every rank), a pair
 * closer than 2h now was closer than 2h + s then, so the lists still hold every interacting
 * pair. Between builds the ghosts keep their slots and get their owners' x and v; at a build
 * they are chosen afresh (within rl of the other ranks' particles) with all their fields. */
static fsi_err search(fsi_ulsph *u, bool force)
{
    struct fsi_particles *ps = u->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    const fsi_real rc = FSI_KERNEL_SUPPORT * u->prm.h, s = u->prm.skin * u->prm.h;
    const fsi_real rl = rc + s;
    int build = force || !u->built;
    if (!build) {
        const fsi_real d2 = fsi_max_disp2(fsi_particles_real(ps, ps->f_x), u->xb, n, dim);
        /* rebuild when 2 max|dx| > s; the factor keeps round-off on the safe side */
        build = 4.0 * d2 > s * s * (1.0 - 1e-9) || !(d2 == d2);
    }
    if (u->decomposed) { /* the ranks rebuild together (the ghosts change with the lists) */
        FSI_CALL(fsi_comm_max_int(u->comm, &build, 1));
    }
    if (!build) {
        if (u->decomposed) {
            FSI_CALL(fsi_halo_forward(u->halo, fsi_particles_real(ps, ps->f_x), dim,
                                      sizeof(fsi_real)));
            FSI_CALL(fsi_halo_forward(u->halo, fsi_particles_real(ps, ps->f_v), dim,
                                      sizeof(fsi_real)));
        }
        return FSI_OK;
    }
    if (u->decomposed) { /* the other ranks' particles within rl of this one's */
        FSI_CALL(fsi_decomp_ghosts_boxes(u->comm, ps, rl, &u->halo));
        FSI_CALL(grow_scratch(u, ps->n_owned + ps->n_ghost));
    }
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    FSI_CALL(fsi_cellgrid_build(&u->grid, dim, x, ps->n_owned + ps->n_ghost, rl));
    FSI_CALL(fsi_nlist_build(&u->nl, &u->grid, x, n, x, rl, true));
    ulsph_sort_rows(&u->nl, fsi_particles_gid(ps, ps->f_gid), n);
    memcpy(u->xb, x, (size_t)n * dim * sizeof(fsi_real));
    int64_t nn = 0; /* neighbours within 2h, not list entries */
    for (fsi_idx i = 0; i < n; i++) {
        for (fsi_idx k = u->nl.offset[i]; k < u->nl.offset[i + 1]; k++) {
            const fsi_idx j = u->nl.nbr[k];
            fsi_real r2 = 0;
            for (int d = 0; d < dim; d++) {
                const fsi_real dx = x[(size_t)i * dim + d] - x[(size_t)j * dim + d];
                r2 += dx * dx;
            }
            nn += r2 < rc * rc;
        }
    }
    u->stats.mean_neighbours = n > 0 ? (fsi_real)nn / n : 0;
    u->built = true;
    u->stats.n_builds++;
    return FSI_OK;
}

void fsi_ulsph_invalidate_lists(fsi_ulsph *u)
{
    if (u) {
        u->built = false;
    }
}

/* The watched pairs: every neighbour pair of the last search once (one rank: i < j; decomposed:
 * kept by the owner of the lower gid, its partner by gid), with its length now. */
static fsi_err take_pairs(fsi_ulsph *u)
{
    const struct fsi_particles *ps = u->ps;
    const int dim = ps->dim;
    const bool by_gid = u->decomposed;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    const fsi_real rc = FSI_KERNEL_SUPPORT * u->prm.h;
    int64_t np = 0; /* an upper bound: the list entries (within 2h + skin) */
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (fsi_idx k = u->nl.offset[i]; k < u->nl.offset[i + 1]; k++) {
            const fsi_idx j = u->nl.nbr[k];
            np += by_gid ? gid[j] > gid[i] : j > i;
        }
    }
    fsi_free(u->pair);
    fsi_free(u->len0);
    fsi_free(u->pair_gid);
    u->pair = fsi_malloc("ulsph pairs", (size_t)np * 2 + 1, sizeof(fsi_idx));
    u->len0 = fsi_malloc("ulsph pairs", (size_t)np + 1, sizeof(fsi_real));
    u->pair_gid = by_gid ? fsi_malloc("ulsph pairs", (size_t)np + 1, sizeof(fsi_gid)) : NULL;
    FSI_CHECK(u->pair && u->len0 && (!by_gid || u->pair_gid), FSI_ERR_MEM,
              "cannot allocate pairs");
    u->n_pairs = 0;
    u->partners_build = -1; /* decomposed: partners found at the next measure */
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (fsi_idx k = u->nl.offset[i]; k < u->nl.offset[i + 1]; k++) {
            const fsi_idx j = u->nl.nbr[k];
            if (by_gid ? gid[j] <= gid[i] : j <= i) {
                continue;
            }
            fsi_real r2 = 0;
            for (int d = 0; d < dim; d++) {
                const fsi_real dx = x[(size_t)j * dim + d] - x[(size_t)i * dim + d];
                r2 += dx * dx;
            }
            if (!(r2 < rc * rc)) {
                continue;
            }
            u->pair[2 * u->n_pairs] = i;
            u->pair[2 * u->n_pairs + 1] = by_gid ? -1 : j;
            if (by_gid) {
                u->pair_gid[u->n_pairs] = gid[j];
            }
            u->len0[u->n_pairs++] = sqrt(r2);
        }
    }
    return FSI_OK;
}

fsi_err fsi_ulsph_create(const struct fsi_ulsph_params *prm, struct fsi_particles *ps,
                         fsi_ulsph **out)
{
    FSI_CHECK(prm && ps && out, FSI_ERR_ARG, "NULL argument");
    FSI_CALL(check_params(prm));
    const int dim = ps->dim, dd = dim * dim;
    const fsi_idx n = ps->n_owned;
    fsi_ulsph *u = fsi_malloc("ulsph", 1, sizeof(*u));
    FSI_CHECK(u, FSI_ERR_MEM, "cannot allocate the UL solid");
    u->prm = *prm;
    u->ps = ps;
    fsi_err e = FSI_OK;
    const int io = FSI_F_OUTPUT | FSI_F_RESTART;
    FSI_CALL_GOTO(reg(ps, FSI_FLD_REF, dim, "m", FSI_F_HALO | FSI_F_RESTART, &u->f_ref), e,
                  fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_ACC, dim, "m/s^2", FSI_F_RESTART, &u->f_acc), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_FEXT, dim, "N", 0, &u->f_fext), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_DENSITY, 1, "kg/m^3", io | FSI_F_HALO, &u->f_rho), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_ULSPH_F_DEV, 9, "Pa", FSI_F_RESTART | FSI_F_HALO, &u->f_S), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_ULSPH_F_PRESSURE, 1, "Pa", FSI_F_OUTPUT, &u->f_p), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_DISP, dim, "m", FSI_F_OUTPUT, &u->f_disp), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_STRESS, 9, "Pa", FSI_F_OUTPUT, &u->f_stress), e, fail);
    FSI_CALL_GOTO(reg(ps, FSI_FLD_VM, 1, "Pa", FSI_F_OUTPUT, &u->f_vm), e, fail);
    u->B = fsi_malloc("ulsph scratch", (size_t)n * dd + 1, sizeof(fsi_real));
    u->G = fsi_malloc("ulsph scratch", (size_t)n * dd + 1, sizeof(fsi_real));
    u->V = fsi_malloc("ulsph scratch", (size_t)n + 1, sizeof(fsi_real));
    u->dv = fsi_malloc("ulsph scratch", (size_t)n * dim + 1, sizeof(fsi_real));
    u->xb = fsi_malloc("ulsph lists", (size_t)n * dim + 1, sizeof(fsi_real));
    u->L = fsi_malloc("ulsph scratch", (size_t)n * dd + 1, sizeof(fsi_real));
    u->drho = fsi_malloc("ulsph scratch", (size_t)n + 1, sizeof(fsi_real));
    if (prm->stab == FSI_UL_ARTIFICIAL_STRESS) {
        u->R = fsi_malloc("ulsph scratch", (size_t)n * dd + 1, sizeof(fsi_real));
        FSI_CHECK_GOTO(u->R, e, FSI_ERR_MEM, fail, "cannot allocate the artificial stress");
    }
    FSI_CHECK_GOTO(u->B && u->G && u->V && u->dv && u->xb && u->L && u->drho, e, FSI_ERR_MEM, fail, "cannot allocate scratch");
    u->cap_scr = n;
    for (fsi_idx i = 0; i < n; i++) {
        fsi_mat_identity(dim, u->B + (size_t)i * dd);
    }
    /* reference positions, density, initial stress */
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    fsi_real *X = fsi_particles_real(ps, u->f_ref);
    memcpy(X, x, (size_t)n * dim * sizeof(fsi_real));
    fsi_real *rho = fsi_particles_real(ps, u->f_rho), *S = fsi_particles_real(ps, u->f_S);
    u->p0 = -(prm->S0[0] + prm->S0[4] + prm->S0[8]) / 3;
    for (fsi_idx i = 0; i < n; i++) {
        rho[i] = prm->mat.prm.rho0;
        for (int q = 0; q < 9; q++) {
            S[(size_t)i * 9 + q] = prm->S0[q] + (q % 4 == 0 ? u->p0 : 0);
        }
    }
    /* watched pairs: the initial neighbours, i < j */
    FSI_CALL_GOTO(search(u, true), e, fail);
    if (prm->stab == FSI_UL_STRESS_POINTS) {
        FSI_CALL_GOTO(ulsph_sp_create(u), e, fail);
    }
    FSI_CALL_GOTO(take_pairs(u), e, fail);
    u->stats.first_bad = -1;
    *out = u;
    return FSI_OK;
fail:
    fsi_ulsph_destroy(&u);
    return e;
}

void fsi_ulsph_destroy(fsi_ulsph **up)
{
    if (!up || !*up) {
        return;
    }
    fsi_ulsph *u = *up;
    fsi_cellgrid_finalize(&u->grid);
    fsi_nlist_finalize(&u->nl);
    ulsph_sp_destroy(&u->sp);
    fsi_free(u->B);
    fsi_free(u->G);
    fsi_free(u->V);
    fsi_free(u->R);
    fsi_free(u->dv);
    fsi_free(u->xb);
    fsi_free(u->L);
    fsi_free(u->drho);
    fsi_free(u->pair);
    fsi_free(u->pair_gid);
    fsi_free(u->len0);
    fsi_halo_destroy(&u->halo);
    fsi_free(u);
    *up = NULL;
}

struct gid_slot {
    fsi_gid gid;
    fsi_idx idx;
};

static int cmp_slot(const void *a, const void *b)
{
    const fsi_gid p = ((const struct gid_slot *)a)->gid, q = ((const struct gid_slot *)b)->gid;
    return (p > q) - (p < q);
}

/* Decomposed: each watched pair's partner as a local index (owned or ghost; -1 where it is not
 * among them), found by gid once per list build (the ghosts keep their slots in between). */
static fsi_err resolve_partners(fsi_ulsph *u)
{
    const struct fsi_particles *ps = u->ps;
    const fsi_idx nt = ps->n_owned + ps->n_ghost;
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    struct gid_slot *map = fsi_malloc("ulsph pairs", (size_t)nt + 1, sizeof(*map));
    FSI_CHECK(map, FSI_ERR_MEM, "cannot allocate the pair map");
    for (fsi_idx i = 0; i < nt; i++) {
        map[i] = (struct gid_slot){gid[i], i};
    }
    qsort(map, (size_t)nt, sizeof(*map), cmp_slot);
    for (int64_t k = 0; k < u->n_pairs; k++) {
        const struct gid_slot key = {u->pair_gid[k], 0};
        const struct gid_slot *hit = bsearch(&key, map, (size_t)nt, sizeof(*map), cmp_slot);
        u->pair[2 * k + 1] = hit ? hit->idx : -1;
    }
    fsi_free(map);
    u->partners_build = u->stats.n_builds;
    return FSI_OK;
}

/* The watched pairs' largest stretch and the count beyond crit_stretch. Decomposed, a partner
 * that is not among this rank's owned and ghost particles is beyond the list radius of this
 * rank's particles, so the pair counts as broken (with crit_stretch) and is left out of the
 * largest stretch. */
static fsi_err measure_pairs(fsi_ulsph *u)
{
    const struct fsi_particles *ps = u->ps;
    const int dim = ps->dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    if (u->decomposed && u->partners_build != u->stats.n_builds) {
        FSI_CALL(resolve_partners(u));
    }
    fsi_real smax = 0;
    int64_t nb = 0;
    for (int64_t k = 0; k < u->n_pairs; k++) {
        const fsi_idx i = u->pair[2 * k], j = u->pair[2 * k + 1];
        if (j < 0) {
            nb += u->prm.crit_stretch > 0;
            continue;
        }
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            const fsi_real dx = x[(size_t)j * dim + d] - x[(size_t)i * dim + d];
            r2 += dx * dx;
        }
        const fsi_real s = sqrt(r2) / u->len0[k] - 1;
        smax = fmax(smax, s);
        nb += u->prm.crit_stretch > 0 && s > u->prm.crit_stretch;
    }
    u->stats.max_stretch = smax;
    u->stats.n_broken_total = nb;
    return FSI_OK;
}

fsi_err fsi_ulsph_decompose(fsi_ulsph *u, MPI_Comm comm)
{
    FSI_CHECK(u && !u->decomposed, FSI_ERR_ARG, "a UL solid is decomposed once");
    FSI_CHECK(u->sp.n == 0, FSI_ERR_ARG,
              "a UL solid's stress points run on one rank only: they are not supported on several "
              "ranks");
    u->decomposed = true;
    u->comm = comm;
    /* the watched pairs again, across ranks: every initial neighbour pair once over all ranks,
     * kept by the owner of the lower gid, its partner by gid */
    FSI_CALL(search(u, true));
    return take_pairs(u);
}

fsi_err fsi_ulsph_compute_stress(fsi_ulsph *u, fsi_real dt)
{
    FSI_CHECK(u && dt >= 0, FSI_ERR_ARG, "bad arguments");
    const int dim = u->ps->dim;
    FSI_CALL(search(u, false));
    struct ulsph_view w = view_of(u);
    if (u->prm.stab == FSI_UL_CONSERVATIVE_SMOOTHING && dt > 0) {
        dim == 2 ? ulsph_smooth_2d(&w) : ulsph_smooth_3d(&w);
        if (u->decomposed) { /* the ghosts' smoothed velocities, for L */
            FSI_CALL(fsi_halo_forward(u->halo, w.v, dim, sizeof(fsi_real)));
        }
    }
    const fsi_idx nt = u->ps->n_owned + u->ps->n_ghost;
    for (fsi_idx i = 0; i < nt; i++) { /* the neighbours' volumes, once per particle */
        w.V[i] = w.m[i] / w.rho[i];
    }
    if (fsi_ulsph_corrected(&u->prm)) {
        dim == 2 ? ulsph_correction_2d(&w) : ulsph_correction_3d(&w);
    }
    u->stats.n_bad = 0;
    u->stats.first_bad = -1;
    dim == 2 ? ulsph_stress_2d(&w, dt, &u->stats) : ulsph_stress_3d(&w, dt, &u->stats);
    if (u->sp.n > 0) {
        FSI_CALL(ulsph_sp_update(u, dt));
    }
    if (u->decomposed) { /* what the force pass reads at neighbours: rho, G = sigma B / rho^2, R */
        const int dd = dim * dim;
        FSI_CALL(fsi_halo_forward(u->halo, w.rho, 1, sizeof(fsi_real)));
        FSI_CALL(fsi_halo_forward(u->halo, u->G, dd, sizeof(fsi_real)));
        if (u->R) {
            FSI_CALL(fsi_halo_forward(u->halo, u->R, dd, sizeof(fsi_real)));
        }
        int64_t nbad = u->stats.n_bad; /* all ranks stop together */
        FSI_CALL(fsi_comm_sum_i64(u->comm, &nbad, 1));
        if (nbad > 0 && u->stats.n_bad == 0) {
            u->stats.n_bad = (fsi_idx)nbad; /* first_bad stays -1: another rank's */
        }
    }
    if (u->prm.track_stretch || u->prm.crit_stretch > 0) {
        FSI_CALL(measure_pairs(u));
    }
    FSI_CHECK(u->stats.n_bad == 0, FSI_ERR_NUMERIC,
              "%lld particles with non-positive density or non-finite stress (first: %lld)",
              (long long)u->stats.n_bad, (long long)u->stats.first_bad);
    return FSI_OK;
}

fsi_err fsi_ulsph_compute_accel(fsi_ulsph *u)
{
    FSI_CHECK(u, FSI_ERR_ARG, "NULL model");
    struct ulsph_view w = view_of(u);
    u->amax = u->ps->dim == 2 ? ulsph_forces_2d(&w) : ulsph_forces_3d(&w);
    if (u->sp.n > 0) {
        ulsph_sp_forces(u);
    }
    return FSI_OK;
}

fsi_err fsi_ulsph_compute_output(fsi_ulsph *u)
{
    FSI_CHECK(u, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *ps = u->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x), *X = fsi_particles_real(ps, u->f_ref);
    const fsi_real *S = fsi_particles_real(ps, u->f_S), *p = fsi_particles_real(ps, u->f_p);
    fsi_real *disp = fsi_particles_real(ps, u->f_disp);
    fsi_real *sig = fsi_particles_real(ps, u->f_stress), *vm = fsi_particles_real(ps, u->f_vm);
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        disp[q] = x[q] - X[q];
    }
    for (fsi_idx i = 0; i < n; i++) {
        for (int q = 0; q < 9; q++) {
            sig[(size_t)i * 9 + q] = S[(size_t)i * 9 + q] - (q % 4 == 0 ? p[i] : 0);
        }
        vm[i] = fsi_von_mises3(sig + (size_t)i * 9);
    }
    return FSI_OK;
}

fsi_real fsi_ulsph_stable_dt(const fsi_ulsph *u, fsi_real cfl)
{
    return fsi_ulsph_stable_dt_limit(u, cfl, NULL);
}

fsi_real fsi_ulsph_stable_dt_limit(const fsi_ulsph *u, fsi_real cfl, struct fsi_dt_limit *lim)
{
    const struct fsi_particles *ps = u->ps;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    fsi_real v2 = 0;
    fsi_idx iv = -1;
    for (size_t q = 0; q < (size_t)ps->n_owned; q++) {
        fsi_real s = 0;
        for (int d = 0; d < ps->dim; d++) {
            s += v[q * ps->dim + d] * v[q * ps->dim + d];
        }
        if (s > v2) {
            v2 = s;
            iv = (fsi_idx)q;
        }
    }
    fsi_real dt = cfl * u->prm.h / (u->prm.mat.c0 + sqrt(v2));
    if (lim) {
        lim->criterion = "acoustic: cfl h / (c0 + |v|max)";
        lim->index = v2 > 0 ? iv : -1;
        lim->element = false;
    }
    if (u->amax > 0 && 0.25 * sqrt(u->prm.h / u->amax) < dt) {
        dt = 0.25 * sqrt(u->prm.h / u->amax);
        if (lim) {
            lim->criterion = "force: 0.25 sqrt(h / |a|max)";
            lim->index = -1;
        }
    }
    return dt;
}

const struct fsi_ulsph_stats *fsi_ulsph_get_stats(const fsi_ulsph *u)
{
    return &u->stats;
}

void fsi_ulsph_compute_energy(const fsi_ulsph *u, struct fsi_ulsph_energy *e)
{
    const struct fsi_particles *ps = u->ps;
    const int dim = ps->dim;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v), *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *rho = fsi_particles_real(ps, u->f_rho), *S = fsi_particles_real(ps, u->f_S);
    const fsi_real *p = fsi_particles_real(ps, u->f_p);
    const fsi_real G = u->prm.mat.mu, K = u->prm.mat.bulk;
    e->kinetic = e->strain = 0;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        fsi_real v2 = 0, ss = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
        }
        for (int q = 0; q < 9; q++) {
            ss += S[(size_t)i * 9 + q] * S[(size_t)i * 9 + q];
        }
        const fsi_real dpr = p[i] - u->p0;
        e->kinetic += 0.5 * m[i] * v2;
        e->strain += (u->sp.n > 0 ? u->sp.q[i] : 1) * m[i] / rho[i] *
                     (ss / (4 * G) + dpr * dpr / (2 * K));
    }
    if (u->sp.n > 0) {
        e->strain += ulsph_sp_energy(u);
    }
}

fsi_idx fsi_ulsph_stress_point_count(const fsi_ulsph *u)
{
    return u->sp.n;
}

void fsi_ulsph_set_track_stretch(fsi_ulsph *u, bool on)
{
    u->prm.track_stretch = on;
}

size_t fsi_ulsph_bytes(const fsi_ulsph *u)
{
    const size_t n = u->ps->n_owned, dim = u->ps->dim, dd = dim * dim;
    return sizeof(fsi_real) * n * (3 * dd + 2 * dim + 2 + (u->R ? dd : 0)) +
           (size_t)u->n_pairs * (2 * sizeof(fsi_idx) + sizeof(fsi_real)) +
           sizeof(fsi_idx) * ((size_t)u->nl.cap_n + 1 + u->nl.cap_nbr) +
           sizeof(fsi_idx) * ((size_t)u->grid.cap_cells + 1 + u->grid.cap_pts);
}

fsi_err fsi_ulsph_state(fsi_ulsph *u, const char *prefix, struct fsi_state *s)
{
    FSI_CHECK(u && prefix && s, FSI_ERR_ARG, "NULL argument");
    const size_t n = (size_t)u->sp.n, dim = (size_t)u->ps->dim;
    FSI_CALL(fsi_state_add(s, prefix, "sp_x", FSI_S_REAL, u->sp.x, n * dim));
    FSI_CALL(fsi_state_add(s, prefix, "sp_rho", FSI_S_REAL, u->sp.rho, n));
    FSI_CALL(fsi_state_add(s, prefix, "sp_S", FSI_S_REAL, u->sp.S, n * 9));
    FSI_CALL(fsi_state_add(s, prefix, "sp_sig", FSI_S_REAL, u->sp.sig, n * dim * dim));
    return FSI_OK;
}
