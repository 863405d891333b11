/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph.c - TLSPH model lifecycle, bond construction and stage dispatch. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "core/tensor.h"
#include "solid_tlsph/tlsph_impl.h"

static fsi_err check_params(const struct fsi_tlsph_params *p)
{
    FSI_CHECK(p->kernel == FSI_KERNEL_CUBIC || p->kernel == FSI_KERNEL_WENDLAND_C2, FSI_ERR_ARG,
              "unknown kernel %d", p->kernel);
    FSI_CHECK(p->dp > 0 && isfinite(p->dp), FSI_ERR_ARG, "spacing %g must be > 0", p->dp);
    FSI_CHECK(p->h >= 0.5 * p->dp && isfinite(p->h), FSI_ERR_ARG,
              "smoothing length %g must be >= dp/2 = %g", p->h, 0.5 * p->dp);
    FSI_CHECK(p->hourglass >= 0 && p->av_alpha >= 0 && p->av_beta >= 0, FSI_ERR_ARG,
              "hourglass and viscosity coefficients must be >= 0");
    FSI_CHECK(p->mat.c0 > 0, FSI_ERR_ARG, "material not initialised");
    FSI_CHECK(!(p->stress_points && p->crit_stretch > 0), FSI_ERR_ARG,
              "stress points and fracture cannot be combined (stress-point bonds do not break)");
    FSI_CHECK(!(p->stress_points && p->quadratic), FSI_ERR_ARG,
              "stress points and quadratic gradients cannot be combined");
    return FSI_OK;
}

static struct tlsph_view view_of(fsi_tlsph *t)
{
    struct fsi_particles *ps = t->ps;
    struct tlsph_view w = {
        .n = ps->n_owned,
        .X = fsi_particles_real(ps, t->f_ref),
        .x = fsi_particles_real(ps, ps->f_x),
        .v = fsi_particles_real(ps, ps->f_v),
        .m = fsi_particles_real(ps, ps->f_m),
        .vol = fsi_particles_real(ps, t->f_vol),
        .L = t->L,
        .F = fsi_particles_real(ps, t->f_F),
        .P = fsi_particles_real(ps, t->f_P),
        .B = t->B,
        .failed = t->failed,
        .acc = fsi_particles_real(ps, t->f_acc),
        .hist = t->prm.mat.prm.model == FSI_MAT_J2 ? fsi_particles_real(ps, t->f_hist) : NULL,
        .fext = fsi_particles_real(ps, t->f_fext),
        .b = &t->bonds,
        .sp = t->prm.stress_points ? &t->spoints : NULL, /* (a rank may hold none) */
        .prm = &t->prm,
        .ker = fsi_kernel_make(t->prm.kernel, ps->dim, t->prm.h),
        .c0 = t->prm.mat.c0,
    };
    return w;
}

static fsi_err build_bonds(fsi_tlsph *t)
{
    struct fsi_particles *ps = t->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned, nt = ps->n_owned + ps->n_ghost;
    const fsi_real *X = fsi_particles_real(ps, t->f_ref);
    struct fsi_kernel ker = fsi_kernel_make(t->prm.kernel, dim, t->prm.h);
    const fsi_real rc = fsi_kernel_support(&ker);
    struct fsi_cellgrid grid = {0};
    struct fsi_nlist nl = {0};
    fsi_err e;
    /* bonds of the owned particles to every partner, ghosts included */
    FSI_CALL_GOTO(fsi_cellgrid_build(&grid, dim, X, nt, rc), e, out);
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &grid, X, n, X, rc, true), e, out);
    struct tlsph_bonds *b = &t->bonds;
    const fsi_idx nb = nl.offset[n];
    b->n = n;
    b->off = fsi_malloc("tlsph bonds", (size_t)n + 1, sizeof(fsi_idx));
    b->j = fsi_malloc("tlsph bonds", (size_t)nb, sizeof(fsi_idx));
    /* quadratic weights replace g in the steps; their set-up recomputes it (tlsph_grad0) */
    b->g = t->prm.quadratic ? NULL : fsi_malloc("tlsph bonds", (size_t)nb * dim, sizeof(fsi_real));
    b->kw = fsi_malloc("tlsph bonds", (size_t)nb, sizeof(fsi_real));
    b->broken = fsi_malloc("tlsph bonds", (size_t)nb, 1);
    b->n_intact = fsi_malloc("tlsph bonds", (size_t)n, sizeof(fsi_idx));
    b->n_init = fsi_malloc("tlsph bonds", (size_t)n, sizeof(fsi_idx));
    FSI_CHECK_GOTO(b->off && (nb == 0 || (b->j && (b->g || t->prm.quadratic) && b->kw && b->broken)) &&
                       (n == 0 || (b->n_intact && b->n_init)),
                   e, FSI_ERR_MEM, out, "cannot allocate %d bonds", (int)nb);
    for (fsi_idx i = 0; i <= n; i++) {
        b->off[i] = nl.offset[i];
    }
    for (fsi_idx i = 0; i < n; i++) {
        b->n_init[i] = b->n_intact[i] = nl.offset[i + 1] - nl.offset[i];
        for (fsi_idx k = nl.offset[i]; k < nl.offset[i + 1]; k++) {
            const fsi_idx j = nl.nbr[k];
            fsi_real R[FSI_MAXDIM], r2 = 0;
            for (int d = 0; d < dim; d++) {
                R[d] = X[(size_t)j * dim + d] - X[(size_t)i * dim + d];
                r2 += R[d] * R[d];
            }
            const fsi_real r = sqrt(r2);
            const fsi_real dw = fsi_kernel_dwdr(&ker, r);
            b->j[k] = j;
            b->kw[k] = fsi_kernel_w(&ker, r) / r2;
            for (int d = 0; d < dim && b->g; d++) {
                b->g[(size_t)k * dim + d] = dw * R[d] / r;
            }
        }
    }
    if (t->prm.quadratic) {
        const size_t nq = (size_t)(dim + dim * (dim + 1) / 2) * dim;
        b->gam = fsi_malloc("tlsph bonds", (size_t)nb * dim + 1, sizeof(fsi_real));
        b->gamr = fsi_malloc("tlsph bonds", (size_t)nb * dim + 1, sizeof(fsi_real));
        b->qC = fsi_malloc("tlsph bonds", (size_t)ps->capacity * nq + 1, sizeof(fsi_real));
        b->qok = fsi_malloc("tlsph bonds", (size_t)ps->capacity + 1, 1);
        FSI_CHECK_GOTO(b->gam && b->gamr && b->qC && b->qok, e, FSI_ERR_MEM, out,
                       "cannot allocate %d bonds", (int)nb);
    }
    e = FSI_OK;
out:
    fsi_nlist_finalize(&nl);
    fsi_cellgrid_finalize(&grid);
    return e;
}

/* Stress points at the centres of the lattice cells whose 2^dim corners are all particles, their
 * reference weights G_sj, the transpose lists and the particle quadrature fractions q_i (see
 * tlsph_impl.h). */
/* Stress point s's corrected, first-order complete gradient weights G over its support list
 * (slots nl->offset[s] .. [s + 1]) and its partners j. */
static fsi_err spoint_weights(struct tlsph_spoints *sp, const struct fsi_nlist *nl, fsi_idx s,
                              int dim, const fsi_real *X, const fsi_real *vol,
                              const struct fsi_kernel *kp)
{
    const struct fsi_kernel ker = *kp;
    const fsi_real *Xs = sp->X + (size_t)s * dim;
    fsi_real wsum = 0, Xt[FSI_MAXDIM] = {0, 0, 0};
    for (fsi_idx k = nl->offset[s]; k < nl->offset[s + 1]; k++) {
        const fsi_idx j = nl->nbr[k];
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            fsi_real R = X[(size_t)j * dim + d] - Xs[d];
            r2 += R * R;
        }
        const fsi_real w = vol[j] * fsi_kernel_w(&ker, sqrt(r2));
        wsum += w;
        for (int d = 0; d < dim; d++) {
            Xt[d] += w * X[(size_t)j * dim + d];
        }
    }
    for (int d = 0; d < dim; d++) {
        Xt[d] /= wsum;
    }
    fsi_real M[9] = {0}, L[9], c[FSI_MAXDIM] = {0, 0, 0};
    for (fsi_idx k = nl->offset[s]; k < nl->offset[s + 1]; k++) {
        const fsi_idx j = nl->nbr[k];
        fsi_real R[FSI_MAXDIM], r2 = 0;
        for (int d = 0; d < dim; d++) {
            R[d] = X[(size_t)j * dim + d] - Xs[d];
            r2 += R[d] * R[d];
        }
        const fsi_real r = sqrt(r2);
        const fsi_real dw = r > 0 ? fsi_kernel_dwdr(&ker, r) / r : 0;
        sp->j[k] = j;
        for (int a = 0; a < dim; a++) {
            const fsi_real g = dw * R[a];
            sp->G[(size_t)k * dim + a] = g; /* g_sj for now */
            for (int b = 0; b < dim; b++) {
                M[a * dim + b] += vol[j] * g * (X[(size_t)j * dim + b] - Xt[b]);
            }
        }
    }
    FSI_CHECK(fsi_mat_inv(dim, M, L) != 0, FSI_ERR_NUMERIC,
              "stress point %d: singular moment matrix", (int)s);
    for (fsi_idx k = nl->offset[s]; k < nl->offset[s + 1]; k++) {
        fsi_real Lg[FSI_MAXDIM];
        fsi_mat_vec(dim, L, sp->G + (size_t)k * dim, Lg);
        for (int a = 0; a < dim; a++) {
            sp->G[(size_t)k * dim + a] = vol[sp->j[k]] * Lg[a];
            c[a] += sp->G[(size_t)k * dim + a];
        }
    }
    for (fsi_idx k = nl->offset[s]; k < nl->offset[s + 1]; k++) {
        const fsi_idx j = sp->j[k];
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            fsi_real R = X[(size_t)j * dim + d] - Xs[d];
            r2 += R * R;
        }
        const fsi_real phi = vol[j] * fsi_kernel_w(&ker, sqrt(r2)) / wsum;
        for (int a = 0; a < dim; a++) {
            sp->G[(size_t)k * dim + a] -= phi * c[a];
        }
    }
    return FSI_OK;
}

/* The transpose of the support lists: for each particle the slots that reference it. */
static void spoint_transpose(struct tlsph_spoints *sp, fsi_idx n, fsi_idx nb)
{
    memset(sp->toff, 0, sizeof(fsi_idx) * ((size_t)n + 1));
    for (fsi_idx k = 0; k < nb; k++) {
        sp->toff[sp->j[k] + 1]++;
    }
    for (fsi_idx i = 0; i < n; i++) {
        sp->toff[i + 1] += sp->toff[i];
    }
    for (fsi_idx s = 0; s < sp->n; s++) {
        for (fsi_idx k = sp->off[s]; k < sp->off[s + 1]; k++) {
            const fsi_idx slot = sp->toff[sp->j[k]]++;
            sp->tk[slot] = k;
            sp->ts[slot] = s;
        }
    }
    for (fsi_idx i = n; i > 0; i--) {
        sp->toff[i] = sp->toff[i - 1];
    }
    sp->toff[0] = 0;
}

static fsi_err build_spoints(fsi_tlsph *t)
{
    struct fsi_particles *ps = t->ps;
    struct tlsph_spoints *sp = &t->spoints;
    const int dim = ps->dim, dd = dim * dim, ncorner = dim == 2 ? 4 : 8;
    /* decomposed: the cells whose lower corner is owned are this rank's points; their corners
     * and supports may be ghosts (the band is a spacing wider for stress points), and the cells
     * of ghost corners are looked at only to count the owned particles' corners (q) */
    const fsi_idx n = ps->n_owned, nt = ps->n_owned + ps->n_ghost;
    const fsi_real dp = t->prm.dp;
    const fsi_real *X = fsi_particles_real(ps, t->f_ref);
    const fsi_real *vol = fsi_particles_real(ps, t->f_vol);
    struct fsi_kernel ker = fsi_kernel_make(t->prm.kernel, dim, t->prm.h);
    const fsi_real rc = fsi_kernel_support(&ker);
    struct fsi_cellgrid grid = {0};
    struct fsi_nlist nl = {0};
    fsi_real *cand = fsi_malloc("tlsph stress points", (size_t)nt * dim + 1, sizeof(fsi_real));
    fsi_idx *corners = fsi_malloc("tlsph stress points", (size_t)nt + 1, sizeof(fsi_idx));
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(cand && corners, e, FSI_ERR_MEM, out, "cannot allocate stress points");
    for (fsi_idx i = 0; i < (fsi_idx)nt * dim; i++) {
        cand[i] = X[i] + 0.5 * dp;
    }
    /* a cell centre is 0.5 sqrt(dim) dp from its corners and >= 1.5 dp from other lattice
     * points: the neighbours within 0.9 dp are exactly the corners present */
    FSI_CALL_GOTO(fsi_cellgrid_build(&grid, dim, X, nt, rc), e, out);
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &grid, cand, nt, X, 0.9 * dp, false), e, out);
    sp->n = 0;
    for (fsi_idx i = 0; i < nt; i++) {
        if (nl.offset[i + 1] - nl.offset[i] == ncorner) {
            for (fsi_idx k = nl.offset[i]; k < nl.offset[i + 1]; k++) {
                corners[nl.nbr[k]]++;
            }
            if (i < n) { /* the points are kept in the order of their owned corners */
                for (int d = 0; d < dim; d++) {
                    cand[(size_t)sp->n * dim + d] = cand[(size_t)i * dim + d];
                }
                sp->n++;
            }
        }
    }
    /* on several ranks a rank may hold none: the body's total is checked by its caller */
    FSI_CHECK_GOTO(sp->n > 0 || ps->n_ghost > 0, e, FSI_ERR_ARG, out,
                   "the body has no full lattice cell: no stress point can be placed");
    sp->X = fsi_malloc("tlsph stress points", (size_t)sp->n * dim + 1, sizeof(fsi_real));
    sp->q = fsi_malloc("tlsph stress points", (size_t)ps->capacity, sizeof(fsi_real));
    FSI_CHECK_GOTO(sp->X && sp->q, e, FSI_ERR_MEM, out, "cannot allocate stress points");
    memcpy(sp->X, cand, sizeof(fsi_real) * (size_t)sp->n * dim);
    sp->vol = TLSPH_SP_ALPHA * (dim == 2 ? dp * dp : dp * dp * dp);
    for (fsi_idx i = 0; i < n; i++) {
        sp->q[i] = 1.0 - TLSPH_SP_ALPHA * (fsi_real)corners[i] / ncorner;
    }
    /* support lists of the points and their weights */
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &grid, sp->X, sp->n, X, rc, false), e, out);
    const fsi_idx nb = nl.offset[sp->n];
    sp->off = fsi_malloc("tlsph stress points", (size_t)sp->n + 1, sizeof(fsi_idx));
    sp->j = fsi_malloc("tlsph stress points", (size_t)nb + 1, sizeof(fsi_idx));
    sp->G = fsi_malloc("tlsph stress points", (size_t)nb * dim + 1, sizeof(fsi_real));
    sp->F = fsi_malloc("tlsph stress points", (size_t)sp->n * dd + 1, sizeof(fsi_real));
    sp->P = fsi_malloc("tlsph stress points", (size_t)sp->n * dd + 1, sizeof(fsi_real));
    sp->hist = fsi_malloc("tlsph stress points", (size_t)sp->n * FSI_MAT_NHIST + 1, sizeof(fsi_real));
    sp->toff = fsi_malloc("tlsph stress points", (size_t)nt + 1, sizeof(fsi_idx));
    sp->f = fsi_malloc("tlsph stress points", (size_t)ps->capacity * dim + 1, sizeof(fsi_real));
    sp->tk = fsi_malloc("tlsph stress points", (size_t)nb + 1, sizeof(fsi_idx));
    sp->ts = fsi_malloc("tlsph stress points", (size_t)nb + 1, sizeof(fsi_idx));
    FSI_CHECK_GOTO(sp->off && sp->j && sp->G && sp->F && sp->P && sp->hist && sp->toff && sp->tk &&
                       sp->ts && sp->f,
                   e, FSI_ERR_MEM, out, "cannot allocate %d stress-point bonds", (int)nb);
    for (fsi_idx s = 0; s <= sp->n; s++) {
        sp->off[s] = nl.offset[s];
    }
    for (fsi_idx s = 0; s < sp->n; s++) {
        FSI_CALL_GOTO(spoint_weights(sp, &nl, s, dim, X, vol, &ker), e, out);
    }
    spoint_transpose(sp, nt, nb);
out:
    fsi_free(cand);
    fsi_free(corners);
    fsi_nlist_finalize(&nl);
    fsi_cellgrid_finalize(&grid);
    return e;
}

static void free_spoints(struct tlsph_spoints *sp)
{
    fsi_free(sp->X);
    fsi_free(sp->q);
    fsi_free(sp->off);
    fsi_free(sp->j);
    fsi_free(sp->G);
    fsi_free(sp->F);
    fsi_free(sp->P);
    fsi_free(sp->hist);
    fsi_free(sp->toff);
    fsi_free(sp->tk);
    fsi_free(sp->ts);
    fsi_free(sp->f);
    memset(sp, 0, sizeof(*sp));
}

static void hg_wave_speed(fsi_tlsph *t);

/* Quadratic weights: the partners' gamma_ji (tlsph_qreverse), bonds to which[j] only if given. */
static void qreverse(fsi_tlsph *t, const uint8_t *which)
{
    if (!t->bonds.gam) {
        return;
    }
    struct tlsph_view w = view_of(t);
    if (t->ps->dim == 2) {
        tlsph_qreverse_2d(&w, which);
    } else {
        tlsph_qreverse_3d(&w, which);
    }
}

/* The corrections (and quadratic fits) of the owned particles that have lost bonds, over their
 * intact bonds; on one rank also their partners' gamma_ji (on ranks qreverse_halo does that). */
static fsi_err refit_damaged(fsi_tlsph *t)
{
    const fsi_idx n = t->ps->n_owned;
    uint8_t *which = fsi_malloc("tlsph scratch", (size_t)n + 1, 1);
    FSI_CHECK(which, FSI_ERR_MEM, "cannot allocate");
    for (fsi_idx i = 0; i < n; i++) {
        which[i] = t->bonds.n_intact[i] < t->bonds.n_init[i];
    }
    struct tlsph_view w = view_of(t);
    if (t->ps->dim == 2) {
        tlsph_correction_2d(&w, which);
    } else {
        tlsph_correction_3d(&w, which);
    }
    if (!t->halo) {
        qreverse(t, which); /* which covers the owned particles only: every partner here */
    }
    fsi_free(which);
    return FSI_OK;
}

/* On ranks: the ghosts' fits (qC, qok, L) from their owners, then every bond's gamma_ji.
 * Collective. */
static fsi_err qreverse_halo(fsi_tlsph *t)
{
    const int dim = t->ps->dim;
    const int nq = (dim + dim * (dim + 1) / 2) * dim;
    FSI_CALL(fsi_halo_forward(t->halo, t->bonds.qC, nq, sizeof(fsi_real)));
    FSI_CALL(fsi_halo_forward(t->halo, t->bonds.qok, 1, 1));
    FSI_CALL(fsi_halo_forward(t->halo, t->L, dim * dim, sizeof(fsi_real)));
    qreverse(t, NULL);
    return FSI_OK;
}

fsi_err fsi_tlsph_create(const struct fsi_tlsph_params *prm, struct fsi_particles *ps,
                         fsi_tlsph **out)
{
    FSI_CHECK(prm && ps && out, FSI_ERR_ARG, "NULL argument");
    FSI_CALL(check_params(prm));
    FSI_CHECK(ps->n_owned > 0, FSI_ERR_ARG, "a TLSPH body needs particles");
    fsi_tlsph *t = fsi_malloc("tlsph", 1, sizeof(*t));
    FSI_CHECK(t, FSI_ERR_MEM, "cannot allocate the TLSPH model");
    t->prm = *prm;
    t->ps = ps;
    const int dim = ps->dim, dd = dim * dim;
    const int R = FSI_F_RESTART, O = FSI_F_OUTPUT, H = FSI_F_HALO;
    fsi_err e;
    struct {
        const char *name;
        int ncomp, flags;
        const char *unit;
        int *id;
    } fields[] = {
        {FSI_TLSPH_F_REF, dim, R | H, "m", &t->f_ref},
        {FSI_TLSPH_F_ACC, dim, R, "m/s^2", &t->f_acc},
        {FSI_TLSPH_F_FEXT, dim, 0, "N", &t->f_fext},
        {FSI_TLSPH_F_VOL, 1, R | H, "m^3", &t->f_vol},
        {FSI_TLSPH_F_DEFGRAD, dd, H, "1", &t->f_F},
        {FSI_TLSPH_F_PK1, dd, 0, "Pa", &t->f_P},
        {FSI_TLSPH_F_HIST, FSI_MAT_NHIST, R, "1", &t->f_hist},
        {FSI_TLSPH_F_DISP, dim, O, "m", &t->f_disp},
        {FSI_TLSPH_F_STRESS, 9, O, "Pa", &t->f_stress},
        {FSI_TLSPH_F_VM, 1, O, "Pa", &t->f_vm},
        {FSI_TLSPH_F_RHO, 1, O, "kg/m^3", &t->f_rho},
        {FSI_TLSPH_F_DAMAGE, 1, O | R, "1", &t->f_dmg},
    };
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++) {
        int id = fsi_particles_find(ps, fields[k].name);
        if (id < 0) {
            FSI_CALL_GOTO(fsi_particles_register(ps, fields[k].name, FSI_T_REAL, fields[k].ncomp,
                                                 fields[k].unit, fields[k].flags, &id),
                          e, fail);
        }
        *fields[k].id = id;
    }
    /* reference configuration = current positions; V0 = m / rho0 (ghosts too: they are the
     * owners' copies) */
    const fsi_idx n = ps->n_owned + ps->n_ghost;
    memcpy(fsi_particles_real(ps, t->f_ref), fsi_particles_real(ps, ps->f_x),
           sizeof(fsi_real) * (size_t)n * dim);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    fsi_real *vol = fsi_particles_real(ps, t->f_vol);
    for (fsi_idx i = 0; i < n; i++) {
        FSI_CHECK_GOTO(m[i] > 0, e, FSI_ERR_ARG, fail, "particle %d has mass %g", (int)i, m[i]);
        vol[i] = m[i] / prm->mat.prm.rho0;
    }
    fsi_real *F = fsi_particles_real(ps, t->f_F);
    for (fsi_idx i = 0; i < n; i++) {
        fsi_mat_identity(dim, F + (size_t)i * dd);
    }
    t->L = fsi_malloc("tlsph scratch", (size_t)ps->capacity * dd, sizeof(fsi_real));
    t->B = fsi_malloc("tlsph scratch", (size_t)ps->capacity * dd, sizeof(fsi_real));
    t->failed = fsi_malloc("tlsph scratch", (size_t)ps->capacity, 1);
    FSI_CHECK_GOTO(t->L && t->B && t->failed, e, FSI_ERR_MEM, fail,
                   "cannot allocate TLSPH scratch");
    FSI_CALL_GOTO(build_bonds(t), e, fail);
    if (prm->stress_points) {
        FSI_CALL_GOTO(build_spoints(t), e, fail);
    }
    struct tlsph_view w = view_of(t);
    if (dim == 2) {
        tlsph_correction_2d(&w, NULL);
    } else {
        tlsph_correction_3d(&w, NULL);
    }
    qreverse(t, NULL); /* on ranks fsi_tlsph_set_halo redoes it with the ghosts' fits */
    hg_wave_speed(t);
    t->stats.first_bad = -1;
    *out = t;
    return FSI_OK;
fail:
    fsi_tlsph_destroy(&t);
    return e;
}

void fsi_tlsph_destroy(fsi_tlsph **tp)
{
    if (!tp || !*tp) {
        return;
    }
    fsi_tlsph *t = *tp;
    struct tlsph_bonds *b = &t->bonds;
    fsi_free(b->off);
    fsi_free(b->j);
    fsi_free(b->g);
    fsi_free(b->kw);
    fsi_free(b->broken);
    fsi_free(b->n_intact);
    fsi_free(b->n_init);
    fsi_free(b->gam);
    fsi_free(b->gamr);
    fsi_free(b->qC);
    fsi_free(b->qok);
    free_spoints(&t->spoints);
    fsi_free(t->L);
    fsi_free(t->B);
    fsi_free(t->failed);
    fsi_free(t->ck_pairs);
    fsi_free(t);
    *tp = NULL;
}

fsi_err fsi_tlsph_compute_stress(fsi_tlsph *t)
{
    FSI_CHECK(t, FSI_ERR_ARG, "NULL model");
    struct tlsph_view w = view_of(t);
    const int dim = t->ps->dim;
    if (dim == 2) {
        tlsph_defgrad_2d(&w, &t->stats);
    } else {
        tlsph_defgrad_3d(&w, &t->stats);
    }
    if (t->stats.n_broken_new > 0) {
        /* re-normalise the particles that lost bonds, then redo their F */
        t->stats.n_broken_total += t->stats.n_broken_new;
        fsi_idx keep = t->stats.n_broken_new;
        fsi_real smax = t->stats.max_stretch;
        FSI_CALL(refit_damaged(t));
        if (dim == 2) {
            tlsph_defgrad_2d(&w, &t->stats);
        } else {
            tlsph_defgrad_3d(&w, &t->stats);
        }
        t->refit = true; /* on ranks the force pass sends the new fits to the ghosts first */
        t->stats.n_broken_total += t->stats.n_broken_new;
        t->stats.n_broken_new += keep;
        t->stats.max_stretch = fmax(smax, t->stats.max_stretch);
    }
    if (dim == 2) {
        tlsph_stress_2d(&w, &t->stats);
    } else {
        tlsph_stress_3d(&w, &t->stats);
    }
    if (w.sp) {
        if (dim == 2) {
            tlsph_sp_stress_2d(&w, &t->stats);
        } else {
            tlsph_sp_stress_3d(&w, &t->stats);
        }
    }
    FSI_CHECK(t->stats.n_bad_det == 0, FSI_ERR_NUMERIC,
              "%d particle(s) with det F <= 0 or non-finite F, first at local index %d",
              (int)t->stats.n_bad_det, (int)t->stats.first_bad);
    return FSI_OK;
}

fsi_err fsi_tlsph_compute_accel(fsi_tlsph *t)
{
    FSI_CHECK(t, FSI_ERR_ARG, "NULL model");
    struct tlsph_view w = view_of(t);
    const int dd = t->ps->dim * t->ps->dim;
    const bool hg_stress = t->prm.hourglass > 0 && t->prm.hourglass_energy;
    if (t->halo) { /* the force on i reads P L, F and the failed flag of its ghost partners */
        if (!hg_stress) {
            FSI_CALL(fsi_halo_forward(t->halo, t->B, dd, sizeof(fsi_real)));
        }
        FSI_CALL(
            fsi_halo_forward(t->halo, fsi_particles_real(t->ps, t->f_F), dd, sizeof(fsi_real)));
        FSI_CALL(fsi_halo_forward(t->halo, t->failed, 1, 1));
    }
    if (t->halo && t->bonds.gam && t->prm.crit_stretch > 0) {
        /* bonds broke somewhere: the re-fitted particles' gamma_ji on every rank */
        int mine = t->refit, any = 0;
        FSI_CHECK(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, fsi_halo_comm(t->halo)) ==
                      MPI_SUCCESS,
                  FSI_ERR_MPI, "MPI_Allreduce failed");
        if (any) {
            FSI_CALL(qreverse_halo(t));
        }
    }
    t->refit = false;
    if (hg_stress) { /* B gains the hourglass stress, from the ghosts' F, before it is sent */
        if (t->ps->dim == 2) {
            tlsph_hg_stress_2d(&w);
        } else {
            tlsph_hg_stress_3d(&w);
        }
        if (t->halo) {
            FSI_CALL(fsi_halo_forward(t->halo, t->B, dd, sizeof(fsi_real)));
        }
    }
    t->hg_energy = t->ps->dim == 2 ? tlsph_forces_2d(&w) : tlsph_forces_3d(&w);
    if (w.sp) { /* f_j = -sum_s w_s P_s G_sj: the points' shares, ghosts' to their owners */
        const int dim = t->ps->dim;
        const fsi_idx nt = t->ps->n_owned + t->ps->n_ghost;
        if (dim == 2) {
            tlsph_sp_forces_2d(&w, nt);
        } else {
            tlsph_sp_forces_3d(&w, nt);
        }
        if (t->halo) {
            FSI_CALL(fsi_halo_backward_add(t->halo, t->spoints.f, dim));
        }
        for (fsi_idx j = 0; j < w.n; j++) {
            const fsi_real s = t->spoints.vol / w.m[j];
            for (int d = 0; d < dim; d++) {
                w.acc[(size_t)j * dim + d] -= s * t->spoints.f[(size_t)j * dim + d];
            }
        }
    }
    return FSI_OK;
}

fsi_err fsi_tlsph_compute_output(fsi_tlsph *t)
{
    FSI_CHECK(t, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *ps = t->ps;
    const int dim = ps->dim, dd = dim * dim;
    const fsi_idx n = ps->n_owned;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *X = fsi_particles_real(ps, t->f_ref);
    const fsi_real *F = fsi_particles_real(ps, t->f_F);
    const fsi_real *hist = fsi_particles_real(ps, t->f_hist);
    fsi_real *u = fsi_particles_real(ps, t->f_disp);
    fsi_real *sig = fsi_particles_real(ps, t->f_stress);
    fsi_real *vm = fsi_particles_real(ps, t->f_vm);
    fsi_real *rho = fsi_particles_real(ps, t->f_rho);
    fsi_real *dmg = fsi_particles_real(ps, t->f_dmg);
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            u[(size_t)i * dim + d] = x[(size_t)i * dim + d] - X[(size_t)i * dim + d];
        }
        fsi_real F3[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1}, P3[9], h7[FSI_MAT_NHIST];
        for (int r = 0; r < dim; r++) {
            for (int c = 0; c < dim; c++) {
                F3[r * 3 + c] = F[(size_t)i * dd + r * dim + c];
            }
        }
        /* re-evaluate on a copy of the history so output never advances plasticity */
        memcpy(h7, hist + (size_t)i * FSI_MAT_NHIST, sizeof h7);
        if (tlsph_failed(&t->bonds, i, dim, F3)) {
            memset(P3, 0, sizeof P3); /* stress-free, as in the stress stage */
        } else {
            fsi_material_pk1(&t->prm.mat, F3, h7, P3);
        }
        fsi_real FS[9];
        fsi_mat_mul(3, F3, t->prm.S0, FS);
        for (int k = 0; k < 9; k++) {
            P3[k] += FS[k];
        }
        fsi_material_cauchy(F3, P3, sig + (size_t)i * 9);
        vm[i] = fsi_von_mises3(sig + (size_t)i * 9);
        fsi_real J = fsi_mat_det(3, F3);
        rho[i] = J > 0 ? t->prm.mat.prm.rho0 / J : 0;
        fsi_idx n0 = t->bonds.n_init[i];
        dmg[i] = n0 > 0 ? 1.0 - (fsi_real)t->bonds.n_intact[i] / n0 : 0;
    }
    return FSI_OK;
}

/* The energy form's bond springs: a checkerboard mode (F ~ 0, e_ij ~ 2u) of particle i has
 * omega^2 = 2 alpha E sum_j V0_j W0_ij / (rho0 |R_ij|^2); the largest over the particles, as the
 * wave speed h omega / 3 (the elastic modes' omega_max is about 4.4 c0 / h on a lattice) added in
 * quadrature to c0 by the time step (measured limits: tests/README.md). */
static void hg_wave_speed(fsi_tlsph *t)
{
    const struct tlsph_bonds *b = &t->bonds;
    const fsi_real *vol = fsi_particles_real(t->ps, t->f_vol);
    fsi_real smax = 0;
    for (fsi_idx i = 0; i < t->ps->n_owned; i++) {
        fsi_real s = 0;
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            s += vol[b->j[k]] * b->kw[k];
        }
        smax = fmax(smax, s);
    }
    const fsi_real w2 = 2 * t->prm.hourglass * t->prm.mat.prm.young * smax / t->prm.mat.prm.rho0;
    /* rounded to single precision: the sums' order follows the decomposition, and the step
     * must not (rank invariance of the step count) */
    t->c_hg = t->prm.hourglass_energy ? (double)(float)(t->prm.h * sqrt(w2) / 3) : 0;
}

fsi_real fsi_tlsph_stable_dt(const fsi_tlsph *t, fsi_real cfl)
{
    return fsi_tlsph_stable_dt_limit(t, cfl, NULL);
}

fsi_real fsi_tlsph_stable_dt_limit(const fsi_tlsph *t, fsi_real cfl, struct fsi_dt_limit *lim)
{
    const struct fsi_particles *ps = t->ps;
    const int dim = ps->dim;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *a = fsi_particles_real(ps, t->f_acc);
    fsi_real vmax = 0, amax = 0;
    fsi_idx iv = -1, ia = -1;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        fsi_real v2 = 0, a2 = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
            a2 += a[(size_t)i * dim + d] * a[(size_t)i * dim + d];
        }
        if (v2 > vmax) {
            vmax = v2;
            iv = i;
        }
        if (a2 > amax) {
            amax = a2;
            ia = i;
        }
    }
    vmax = sqrt(vmax);
    amax = sqrt(amax);
    const fsi_real h = t->prm.h;
    /* hourglass bonds stiffen the body: the central form raises the wave speed by
     * sqrt(1 + alpha), the energy form by its springs' own speed (hg_wave_speed) */
    const fsi_real c0 = t->prm.mat.c0;
    const fsi_real c = t->prm.hourglass_energy ? sqrt(c0 * c0 + t->c_hg * t->c_hg)
                                               : c0 * sqrt(1.0 + t->prm.hourglass);
    fsi_real dt = cfl * h / (c + vmax);
    if (lim) {
        lim->criterion = t->prm.hourglass_energy
                             ? "acoustic: cfl h / (sqrt(c0^2 + c_hourglass^2) + |v|max)"
                             : "acoustic: cfl h / (c0 sqrt(1 + hourglass) + |v|max)";
        lim->index = vmax > 0 ? iv : -1;
        lim->element = false;
    }
    if (amax > 0 && 0.25 * sqrt(h / amax) < dt) {
        dt = 0.25 * sqrt(h / amax);
        if (lim) {
            lim->criterion = "force: 0.25 sqrt(h / |a|max)";
            lim->index = ia;
        }
    }
    return dt;
}

const struct fsi_tlsph_stats *fsi_tlsph_get_stats(const fsi_tlsph *t)
{
    return &t->stats;
}

/* Stored energy density at one quadrature point: the material's plus S0 : E for the initial
 * stress (its derivative is F S0). */
static fsi_real point_energy(const fsi_tlsph *t, const fsi_real F3[9], const fsi_real *hist)
{
    fsi_real w = fsi_material_energy(&t->prm.mat, F3, hist);
    fsi_real C[9];
    fsi_mat_tmul(3, F3, F3, C);
    for (int k = 0; k < 9; k++) {
        w += t->prm.S0[k] * 0.5 * (C[k] - (k % 4 == 0));
    }
    return w;
}

void fsi_tlsph_set_track_stretch(fsi_tlsph *t, bool on)
{
    t->prm.track_stretch = on;
}

bool fsi_tlsph_bonded(const fsi_tlsph *t, fsi_idx i, fsi_idx j)
{
    const struct tlsph_bonds *b = &t->bonds;
    for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
        if (b->j[k] == j) {
            return !b->broken[k];
        }
    }
    return false;
}

bool fsi_tlsph_bonded_gid(const fsi_tlsph *t, fsi_idx i, fsi_gid gid)
{
    const struct tlsph_bonds *b = &t->bonds;
    const fsi_gid *g = fsi_particles_gid(t->ps, t->ps->f_gid);
    for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
        if (g[b->j[k]] == gid) {
            return !b->broken[k];
        }
    }
    return false;
}

fsi_idx fsi_tlsph_intact_within(const fsi_tlsph *t, fsi_idx i, fsi_real r)
{
    const struct tlsph_bonds *b = &t->bonds;
    const int dim = t->ps->dim;
    const fsi_real *X = fsi_particles_real(t->ps, t->f_ref);
    fsi_idx n = 0;
    for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
        if (b->broken[k]) {
            continue;
        }
        fsi_real r2 = 0;
        for (int d = 0; d < dim; d++) {
            const fsi_real dx = X[(size_t)b->j[k] * dim + d] - X[(size_t)i * dim + d];
            r2 += dx * dx;
        }
        n += r2 < r * r;
    }
    return n;
}

fsi_idx fsi_tlsph_stress_point_count(const fsi_tlsph *t)
{
    return t->spoints.n;
}

void fsi_tlsph_compute_energy(const fsi_tlsph *t, struct fsi_tlsph_energy *e)
{
    const struct fsi_particles *ps = t->ps;
    const int dim = ps->dim, dd = dim * dim;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *vol = fsi_particles_real(ps, t->f_vol);
    const fsi_real *F = fsi_particles_real(ps, t->f_F);
    const fsi_real *hist = fsi_particles_real(ps, t->f_hist);
    fsi_real ek = 0, es = 0;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        fsi_real v2 = 0;
        for (int d = 0; d < dim; d++) {
            v2 += v[(size_t)i * dim + d] * v[(size_t)i * dim + d];
        }
        ek += 0.5 * m[i] * v2;
        fsi_real F3[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1};
        for (int r = 0; r < dim; r++) {
            for (int c = 0; c < dim; c++) {
                F3[r * 3 + c] = F[(size_t)i * dd + r * dim + c];
            }
        }
        if (tlsph_failed(&t->bonds, i, dim, F3)) {
            continue; /* failed material stores no energy */
        }
        const fsi_real q = t->prm.stress_points ? t->spoints.q[i] : 1.0;
        es += q * vol[i] * point_energy(t, F3, hist + (size_t)i * FSI_MAT_NHIST);
    }
    const struct tlsph_spoints *sp = &t->spoints;
    for (fsi_idx q = 0; q < sp->n; q++) {
        fsi_real F3[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1};
        for (int r = 0; r < dim; r++) {
            for (int c = 0; c < dim; c++) {
                F3[r * 3 + c] = sp->F[(size_t)q * dd + r * dim + c];
            }
        }
        es += sp->vol * point_energy(t, F3, sp->hist + (size_t)q * FSI_MAT_NHIST);
    }
    e->kinetic = ek;
    e->strain = es;
    e->hourglass = t->hg_energy;
}

void fsi_tlsph_bond_counts(const fsi_tlsph *t, int64_t *n_pairs, fsi_real *mean_per_particle)
{
    const fsi_idx n = t->bonds.n;
    int64_t nb = n > 0 ? t->bonds.off[n] : 0;
    if (n_pairs) {
        *n_pairs = nb / 2;
    }
    if (mean_per_particle) {
        *mean_per_particle = n > 0 ? (fsi_real)nb / n : 0;
    }
}

size_t fsi_tlsph_bytes(const fsi_tlsph *t)
{
    const int dim = t->ps->dim;
    const size_t n = (size_t)t->bonds.n, nb = n > 0 ? (size_t)t->bonds.off[n] : 0;
    size_t b = (n + 1) * sizeof(fsi_idx) + 2 * n * sizeof(fsi_idx);
    /* per bond: partner, hourglass factor, broken flag, and g where it is stored (first order) */
    b += nb * (sizeof(fsi_idx) + (t->bonds.g ? (size_t)dim : 0) * sizeof(fsi_real) +
               sizeof(fsi_real) + 1);
    b += 2 * (size_t)t->ps->capacity * (size_t)(dim * dim) * sizeof(fsi_real);
    if (t->bonds.gam) { /* quadratic weights: gamma both ways and the fits */
        b += 2 * nb * (size_t)dim * sizeof(fsi_real);
        b += (size_t)t->ps->capacity * ((size_t)(dim + dim * (dim + 1) / 2) * dim * sizeof(fsi_real) + 1);
    }
    const struct tlsph_spoints *sp = &t->spoints;
    if (sp->n > 0) {
        const size_t ns = (size_t)sp->n, nsb = (size_t)sp->off[sp->n];
        b += ns * (size_t)(dim + 2 * dim * dim + FSI_MAT_NHIST) * sizeof(fsi_real);
        b += nsb * ((size_t)dim * sizeof(fsi_real) + 3 * sizeof(fsi_idx));
        b += (ns + (size_t)t->ps->n_owned + (size_t)t->ps->n_ghost + 2) * sizeof(fsi_idx) +
             (size_t)t->ps->capacity * (1 + (size_t)dim) * sizeof(fsi_real);
    }
    return b;
}

static int cmp_pair(const void *a, const void *b)
{
    const int64_t *x = a, *y = b;
    return x[0] != y[0] ? (x[0] < y[0] ? -1 : 1) : (x[1] < y[1] ? -1 : x[1] > y[1]);
}

/* Restore (state item "broken_pairs", every writer rank's pairs): the bonds of the owned
 * particles listed there are broken, every other bond intact, and the intact counts follow. */
static fsi_err restore_broken(void *ctx, const void *values, size_t count)
{
    fsi_tlsph *t = ctx;
    FSI_CHECK(count % 2 == 0, FSI_ERR_IO, "broken bonds: %zu values are not pairs", count);
    const size_t np = count / 2;
    int64_t *pairs = fsi_malloc("tlsph restart", 2 * np + 2, sizeof(int64_t));
    FSI_CHECK(pairs, FSI_ERR_MEM, "cannot allocate %zu bond pairs", np);
    memcpy(pairs, values, 2 * np * sizeof(int64_t));
    qsort(pairs, np, 2 * sizeof(int64_t), cmp_pair);
    struct tlsph_bonds *b = &t->bonds;
    const fsi_gid *gid = fsi_particles_gid(t->ps, t->ps->f_gid);
    for (fsi_idx i = 0; i < t->ps->n_owned; i++) {
        b->n_intact[i] = 0;
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            const int64_t key[2] = {gid[i], gid[b->j[k]]};
            b->broken[k] = bsearch(key, pairs, np, 2 * sizeof(int64_t), cmp_pair) != NULL;
            b->n_intact[i] += !b->broken[k];
        }
    }
    fsi_free(pairs);
    return FSI_OK;
}

fsi_err fsi_tlsph_state(fsi_tlsph *t, const char *prefix, const char *set, struct fsi_state *s)
{
    FSI_CHECK(t && prefix && set && s, FSI_ERR_ARG, "NULL argument");
    const fsi_idx n = t->ps->n_owned;
    const int dim = t->ps->dim;
    const size_t nb = n > 0 ? (size_t)t->bonds.off[n] : 0, dd = (size_t)dim * dim;
    const struct tlsph_spoints *sp = &t->spoints;
    /* the broken bonds as gid pairs, listed afresh for each checkpoint */
    const fsi_gid *gid = fsi_particles_gid(t->ps, t->ps->f_gid);
    size_t np = 0;
    for (size_t k = 0; k < nb; k++) {
        np += t->bonds.broken[k];
    }
    if (np > t->cap_pairs) {
        fsi_free(t->ck_pairs);
        t->ck_pairs = fsi_malloc("tlsph checkpoint", 2 * np, sizeof(int64_t));
        FSI_CHECK(t->ck_pairs, FSI_ERR_MEM, "cannot allocate %zu bond pairs", np);
        t->cap_pairs = np;
    }
    np = 0;
    for (fsi_idx i = 0; i < n; i++) {
        for (fsi_idx k = t->bonds.off[i]; k < t->bonds.off[i + 1]; k++) {
            if (t->bonds.broken[k]) {
                t->ck_pairs[2 * np] = gid[i];
                t->ck_pairs[2 * np++ + 1] = gid[t->bonds.j[k]];
            }
        }
    }
    FSI_CALL(fsi_state_add(s, prefix, "broken", FSI_S_U8, t->bonds.broken, nb));
    FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    FSI_CALL(fsi_state_add(s, prefix, "n_intact", FSI_S_I32, t->bonds.n_intact, (size_t)n));
    FSI_CALL(fsi_state_mark(s, FSI_L_DERIVED));
    FSI_CALL(fsi_state_add(s, prefix, "broken_pairs", FSI_S_I64, t->ck_pairs, 2 * np));
    FSI_CALL(fsi_state_mark_gather(s, restore_broken, t));
    FSI_CALL(fsi_state_add(s, prefix, "failed", FSI_S_U8, t->failed, (size_t)n));
    FSI_CALL(fsi_state_mark_particles(s, set, 1));
    FSI_CALL(fsi_state_add(s, prefix, "correction", FSI_S_REAL, t->L, (size_t)n * dd));
    FSI_CALL(fsi_state_mark_particles(s, set, (int)dd));
    FSI_CALL(fsi_state_add(s, prefix, "sp_F", FSI_S_REAL, sp->F, (size_t)sp->n * dd));
    FSI_CALL(fsi_state_add(s, prefix, "sp_P", FSI_S_REAL, sp->P, (size_t)sp->n * dd));
    FSI_CALL(
        fsi_state_add(s, prefix, "sp_hist", FSI_S_REAL, sp->hist, (size_t)sp->n * FSI_MAT_NHIST));
    FSI_CALL(fsi_state_add(s, prefix, "n_broken_total", FSI_S_I64, &t->stats.n_broken_total, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SUM));
    FSI_CALL(fsi_state_add(s, prefix, "max_stretch", FSI_S_REAL, &t->stats.max_stretch, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_MAX));
    FSI_CALL(fsi_state_add(s, prefix, "hg_energy", FSI_S_REAL, &t->hg_energy, 1));
    FSI_CALL(fsi_state_mark(s, FSI_L_SUM));
    return FSI_OK;
}

fsi_err fsi_tlsph_set_halo(fsi_tlsph *t, fsi_halo *h)
{
    t->halo = h;
    return t->bonds.gam ? qreverse_halo(t) : FSI_OK;
}

fsi_err fsi_tlsph_restored(fsi_tlsph *t)
{
    FSI_CHECK(t, FSI_ERR_ARG, "NULL model");
    if (!t->bonds.gam) {
        return FSI_OK; /* L, the only fit of first-order weights, is in the checkpoint */
    }
    /* the quadratic fits of the particles that had lost bonds, as the run left them */
    FSI_CALL(refit_damaged(t));
    return t->halo ? qreverse_halo(t) : FSI_OK;
}
