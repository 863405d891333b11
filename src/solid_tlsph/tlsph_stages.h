/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph_stages.h - TLSPH stage kernels, included once per dimension with FSI_DIM
 * and TL_FN(name) defined (tlsph_stages2.c, tlsph_stages3.c). Plain loops over owned particles
 * and their reference bonds; no allocation, I/O or MPI. */
#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "solid_tlsph/tlsph_impl.h"

#define D FSI_DIM
#define DD (FSI_DIM * FSI_DIM)

/* The quadratic basis of R/h: (R, R_a R_b for a <= b), NQ entries. */
#define NQ (D + D * (D + 1) / 2)
static inline void TL_FN(qbasis)(const fsi_real *R, fsi_real inv_h, fsi_real *m)
{
    fsi_real u[D];
    for (int d = 0; d < D; d++) {
        u[d] = R[d] * inv_h;
        m[d] = u[d];
    }
    int q = D;
    for (int a = 0; a < D; a++) {
        for (int c = a; c < D; c++) {
            m[q++] = u[a] * u[c];
        }
    }
}

/* Solve M X = E for the first D columns of the identity E (NQ x NQ, Gauss-Jordan with partial
 * pivoting, M overwritten); X is NQ x D row-major. Returns false when a pivot falls below
 * 1e-10 of the largest diagonal entry (a neighbourhood too thin for a quadratic fit). */
static bool TL_FN(qsolve)(fsi_real *M, fsi_real *X)
{
    fsi_real E[NQ * D] = {0};
    fsi_real dmax = 0;
    for (int r = 0; r < NQ; r++) {
        dmax = fmax(dmax, fabs(M[r * NQ + r]));
    }
    for (int d = 0; d < D; d++) {
        E[d * D + d] = 1;
    }
    for (int c = 0; c < NQ; c++) {
        int p = c;
        for (int r = c + 1; r < NQ; r++) {
            p = fabs(M[r * NQ + c]) > fabs(M[p * NQ + c]) ? r : p;
        }
        if (!(fabs(M[p * NQ + c]) > 1e-10 * dmax)) {
            return false;
        }
        if (p != c) {
            for (int k = 0; k < NQ; k++) {
                const fsi_real t = M[c * NQ + k];
                M[c * NQ + k] = M[p * NQ + k];
                M[p * NQ + k] = t;
            }
            for (int k = 0; k < D; k++) {
                const fsi_real t = E[c * D + k];
                E[c * D + k] = E[p * D + k];
                E[p * D + k] = t;
            }
        }
        const fsi_real inv = 1.0 / M[c * NQ + c];
        for (int r = 0; r < NQ; r++) {
            if (r == c) {
                continue;
            }
            const fsi_real f = M[r * NQ + c] * inv;
            if (f == 0) {
                continue;
            }
            for (int k = c; k < NQ; k++) {
                M[r * NQ + k] -= f * M[c * NQ + k];
            }
            for (int k = 0; k < D; k++) {
                E[r * D + k] -= f * E[c * D + k];
            }
        }
    }
    for (int r = 0; r < NQ; r++) {
        const fsi_real inv = 1.0 / M[r * NQ + r];
        for (int k = 0; k < D; k++) {
            X[r * D + k] = E[r * D + k] * inv;
        }
    }
    return true;
}

/* The quadratic basis of bond k of particle i. */
static inline void TL_FN(qbond)(const struct tlsph_view *w, fsi_idx i, fsi_idx k, fsi_real inv_h,
                                fsi_real *m)
{
    const fsi_idx j = w->b->j[k];
    fsi_real R[D];
    for (int d = 0; d < D; d++) {
        R[d] = w->X[(size_t)j * D + d] - w->X[(size_t)i * D + d];
    }
    TL_FN(qbasis)(R, inv_h, m);
}

/* gamma_ij of particle i over its intact bonds (tlsph_impl.h), or the first-order L_i g_ij
 * where the quadratic fit is singular (too few bonds left, a thin corner). */
static void TL_FN(qweights)(struct tlsph_view *w, fsi_idx i)
{
    const struct tlsph_bonds *b = w->b;
    const fsi_real inv_h = 1.0 / w->prm->h;
    fsi_real M[NQ * NQ] = {0}, C[NQ * D];
    for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
        if (b->broken[k]) {
            continue;
        }
        fsi_real m[NQ];
        TL_FN(qbond)(w, i, k, inv_h, m);
        const fsi_idx j = b->j[k];
        const fsi_real wt =
            w->vol[j] * tlsph_w0(&w->ker, w->X + (size_t)i * D, w->X + (size_t)j * D, D);
        for (int r = 0; r < NQ; r++) {
            for (int c = 0; c < NQ; c++) {
                M[r * NQ + c] += wt * m[r] * m[c];
            }
        }
    }
    const bool ok = TL_FN(qsolve)(M, C);
    memcpy(b->qC + (size_t)i * NQ * D, C, sizeof C);
    b->qok[i] = ok;
    const fsi_real *L = w->L + (size_t)i * DD;
    for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
        fsi_real *gam = b->gam + (size_t)k * D;
        if (!ok) { /* gamma = L g, as the first-order correction */
            fsi_real g[D];
            tlsph_grad0(&w->ker, w->X + (size_t)i * D, w->X + (size_t)b->j[k] * D, D, g);
            for (int r = 0; r < D; r++) {
                fsi_real acc = 0;
                for (int c = 0; c < D; c++) {
                    acc += L[r * D + c] * g[c];
                }
                gam[r] = acc;
            }
            continue;
        }
        fsi_real m[NQ];
        TL_FN(qbond)(w, i, k, inv_h, m);
        const fsi_real w0 =
            tlsph_w0(&w->ker, w->X + (size_t)i * D, w->X + (size_t)b->j[k] * D, D);
        /* d/dX = (1/h) d/du; M^-1 is symmetric, so [I 0] M^-1 m = C^T m */
        for (int d = 0; d < D; d++) {
            fsi_real acc = 0;
            for (int q = 0; q < NQ; q++) {
                acc += C[q * D + d] * m[q];
            }
            gam[d] = w0 * acc * inv_h;
        }
    }
}

/* gamma_ji of every bond i -> j of the owned particles (only those with which[j] != 0 if which
 * is given), from the partner's fit qC_j (or L_j g_ji where it is singular): the same arithmetic
 * as qweights gives j's own bond j -> i, so owned partners get their gamma bit for bit. */
void TL_FN(tlsph_qreverse)(struct tlsph_view *w, const uint8_t *which)
{
    struct tlsph_bonds *b = w->b;
    const fsi_real inv_h = 1.0 / w->prm->h;
    for (fsi_idx i = 0; i < w->n; i++) {
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            const fsi_idx j = b->j[k];
            if (which && !which[j]) {
                continue;
            }
            fsi_real *gr = b->gamr + (size_t)k * D;
            if (!b->qok[j]) { /* L_j g_ji, g_ji = -g_ij */
                const fsi_real *L = w->L + (size_t)j * DD;
                fsi_real g[D];
                tlsph_grad0(&w->ker, w->X + (size_t)i * D, w->X + (size_t)j * D, D, g);
                for (int r = 0; r < D; r++) {
                    fsi_real acc = 0;
                    for (int c = 0; c < D; c++) {
                        acc += L[r * D + c] * -g[c];
                    }
                    gr[r] = acc;
                }
                continue;
            }
            fsi_real R[D], m[NQ];
            for (int d = 0; d < D; d++) {
                R[d] = w->X[(size_t)i * D + d] - w->X[(size_t)j * D + d];
            }
            TL_FN(qbasis)(R, inv_h, m);
            const fsi_real *C = b->qC + (size_t)j * NQ * D;
            const fsi_real w0 = tlsph_w0(&w->ker, w->X + (size_t)i * D, w->X + (size_t)j * D, D);
            for (int d = 0; d < D; d++) {
                fsi_real acc = 0;
                for (int q = 0; q < NQ; q++) {
                    acc += C[q * D + d] * m[q];
                }
                gr[d] = w0 * acc * inv_h;
            }
        }
    }
}

/* L_i = (sum_j V0_j g_ij (x) R_ij)^-1 over intact bonds, for particles with which[i] != 0 (all
 * if which is NULL). A particle whose moment matrix is singular or badly conditioned (too few
 * intact bonds, e.g. a fragment) falls back to the isotropic -I / m with m = -tr(M)/dim, or -I if
 * no bond is left. */
void TL_FN(tlsph_correction)(struct tlsph_view *w, const uint8_t *which)
{
    const struct tlsph_bonds *b = w->b;
    for (fsi_idx i = 0; i < w->n; i++) {
        if (which && !which[i]) {
            continue;
        }
        fsi_real M[DD] = {0};
        const fsi_real *Xi = w->X + (size_t)i * D;
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            if (b->broken[k]) {
                continue;
            }
            const fsi_idx j = b->j[k];
            fsi_real g[D];
            if (b->g) {
                memcpy(g, b->g + (size_t)k * D, sizeof g);
            } else {
                tlsph_grad0(&w->ker, Xi, w->X + (size_t)j * D, D, g);
            }
            const fsi_real vj = w->vol[j];
            for (int r = 0; r < D; r++) {
                for (int c = 0; c < D; c++) {
                    M[r * D + c] += vj * g[r] * (w->X[(size_t)j * D + c] - Xi[c]);
                }
            }
        }
        /* a well-posed M is close to -I: demand |det| well above round-off of its scale */
        fsi_mat_inv_cond(D, M, TLSPH_L_COND, w->L + (size_t)i * DD);
    }
    if (b->gam) {
        for (fsi_idx i = 0; i < w->n; i++) {
            if (!which || which[i]) {
                TL_FN(qweights)(w, i);
            }
        }
    }
}

/* F_i = sum_j V0_j (x_j - x_i) (x) gamma_ij (quadratic weights), or (sum_j V0_j (x_j - x_i) (x)
 * g_ij) L_i, over intact bonds; with fracture or stretch tracking (@p measure) each bond's
 * stretch |r| / |R| - 1 first, breaking it past the critical stretch (the test is symmetric in
 * i, j, so both halves of a pair break in the same call without communication). Inlined with
 * its mode as constants (tlsph_defgrad). */
static inline void TL_FN(defgrad_loop)(struct tlsph_view *w, struct fsi_tlsph_stats *st,
                                       const bool quad, const bool measure)
{
    struct tlsph_bonds *b = w->b;
    const fsi_real crit = w->prm->crit_stretch;
    const fsi_real *restrict x = w->x, *restrict vol = w->vol;
    const fsi_real *restrict wt = quad ? b->gam : b->g;
    const fsi_idx *restrict bj = b->j;
    fsi_real max_stretch = -1;
    fsi_idx broken_new = 0;
    for (fsi_idx i = 0; i < w->n; i++) {
        fsi_real A[DD] = {0};
        const fsi_real *xi = x + (size_t)i * D;
        const fsi_real *Xi = w->X + (size_t)i * D;
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            if (b->broken[k]) {
                continue;
            }
            const fsi_idx j = bj[k];
            fsi_real dx[D];
            for (int d = 0; d < D; d++) {
                dx[d] = x[(size_t)j * D + d] - xi[d];
            }
            if (measure) {
                fsi_real r2 = 0, R2 = 0;
                for (int d = 0; d < D; d++) {
                    fsi_real dX = w->X[(size_t)j * D + d] - Xi[d];
                    r2 += dx[d] * dx[d];
                    R2 += dX * dX;
                }
                fsi_real s = sqrt(r2 / R2) - 1.0;
                if (crit > 0 && s > crit) {
                    b->broken[k] = 1;
                    b->n_intact[i]--;
                    broken_new++;
                    continue;
                }
                max_stretch = s > max_stretch ? s : max_stretch;
            }
            const fsi_real *g = wt + (size_t)k * D;
            const fsi_real vj = vol[j];
            for (int r = 0; r < D; r++) {
                for (int c = 0; c < D; c++) {
                    A[r * D + c] += vj * dx[r] * g[c];
                }
            }
        }
        if (quad) {
            memcpy(w->F + (size_t)i * DD, A, sizeof A); /* the weights carry the correction */
        } else {
            fsi_mat_mult(D, A, w->L + (size_t)i * DD, w->F + (size_t)i * DD);
        }
    }
    st->n_broken_new = broken_new; /* bond ends: a broken pair is seen from both particles */
    st->max_stretch = max_stretch;
}

void TL_FN(tlsph_defgrad)(struct tlsph_view *w, struct fsi_tlsph_stats *st)
{
    const bool quad = w->b->gam != NULL;
    const bool measure = w->prm->crit_stretch > 0 || w->prm->track_stretch;
    if (quad && !measure) {
        TL_FN(defgrad_loop)(w, st, true, false);
    } else if (!quad && !measure) {
        TL_FN(defgrad_loop)(w, st, false, false);
    } else {
        TL_FN(defgrad_loop)(w, st, quad, measure);
    }
}

/* P (in-plane, dim x dim) from the material on the 3x3 completion of F (plane strain: F33 = 1)
 * plus the initial stress S0 carried as P0 = F S0. Returns the material's status (0 = valid). */
static inline int TL_FN(point_pk1)(const struct fsi_material *mat, const fsi_real *S0,
                                   bool prestress, const fsi_real *F, fsi_real *hist, fsi_real *P)
{
    fsi_real F3[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1}, P3[9];
    for (int r = 0; r < D; r++) {
        for (int c = 0; c < D; c++) {
            F3[r * 3 + c] = F[r * D + c];
        }
    }
    int status = fsi_material_pk1(mat, F3, hist, P3);
    if (prestress) {
        fsi_real FS[9];
        fsi_mat_mul(3, F3, S0, FS);
        for (int k = 0; k < 9; k++) {
            P3[k] += FS[k];
        }
    }
    for (int r = 0; r < D; r++) {
        for (int c = 0; c < D; c++) {
            P[r * D + c] = P3[r * 3 + c];
        }
    }
    return status;
}

/* P_i from the material (see point_pk1), then B_i = q_i P_i L_i for the force pass (q_i = 1
 * without stress points). Failed particles carry no stress. */
void TL_FN(tlsph_stress)(struct tlsph_view *w, struct fsi_tlsph_stats *st)
{
    const struct fsi_material *mat = &w->prm->mat;
    const fsi_real *S0 = w->prm->S0;
    bool prestress = false;
    for (int k = 0; k < 9; k++) {
        prestress = prestress || S0[k] != 0;
    }
    fsi_idx bad = 0, first_bad = -1;
    for (fsi_idx i = 0; i < w->n; i++) {
        const fsi_real *F = w->F + (size_t)i * DD;
        fsi_real F3[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1};
        for (int r = 0; r < D; r++) {
            for (int c = 0; c < D; c++) {
                F3[r * 3 + c] = F[r * D + c];
            }
        }
        fsi_real *hist = w->hist ? w->hist + (size_t)i * FSI_MAT_NHIST : NULL;
        fsi_real *P = w->P + (size_t)i * DD;
        w->failed[i] = tlsph_failed(w->b, i, D, F3);
        if (w->failed[i]) {
            /* too few bonds left, or inverted crack-face bonds: failed, stress-free */
            memset(P, 0, sizeof(fsi_real) * DD);
            memset(w->B + (size_t)i * DD, 0, sizeof(fsi_real) * DD);
            continue;
        }
        if (TL_FN(point_pk1)(mat, S0, prestress, F, hist, P) != 0) {
            if (bad++ == 0) {
                first_bad = i;
            }
        }
        fsi_real *B = w->B + (size_t)i * DD;
        if (w->b->gam) {
            memcpy(B, P, sizeof(fsi_real) * DD); /* the force pass applies gamma */
            continue;
        }
        fsi_mat_mul(D, P, w->L + (size_t)i * DD, B);
        if (w->sp) {
            for (int k = 0; k < DD; k++) {
                B[k] *= w->sp->q[i];
            }
        }
    }
    st->n_bad_det = bad;
    st->first_bad = first_bad;
}

/* The hourglass bond error e_ij = 1/2 (F_a + F_b) R_ij - r_ij, predicted from the healthy ends
 * only (a = i, b = j when both are; symmetric in i, j: e_ji = -e_ij). Returns the weight of F_i
 * in the prediction (1/2, 1 if j failed, 0 if i failed). */
static inline fsi_real TL_FN(hg_error)(const struct tlsph_view *w, fsi_idx i, fsi_idx j,
                                       const fsi_real *dX, const fsi_real *dx, fsi_real *e)
{
    const bool oki = !w->failed[i], okj = !w->failed[j];
    const fsi_real *Fa = w->F + (size_t)(oki ? i : j) * DD, *Fb = w->F + (size_t)(okj ? j : i) * DD;
    for (int d = 0; d < D; d++) {
        fsi_real pred = 0;
        for (int c = 0; c < D; c++) {
            pred += 0.5 * (Fa[d * D + c] + Fb[d * D + c]) * dX[c];
        }
        e[d] = pred - dx[d];
    }
    return !oki ? 0.0 : okj ? 0.5 : 1.0;
}

/* The part of the hourglass energy E_hg = sum_i V0_i sum_j 1/4 k_ij |e_ij|^2 that goes through
 * F: dE_hg/dx = ... + sum_i V0_i S_i : dF_i/dx with S_i = sum_j k_ij w_i e_ij (x) R_ij, which
 * the force pass applies as a stress: B_i += S_i (S_i L_i with first-order weights). Needs F and
 * the failed flags of the ghosts; the force pass adds the direct part -k_ij e_ij. */
void TL_FN(tlsph_hg_stress)(struct tlsph_view *w)
{
    const struct tlsph_bonds *b = w->b;
    const fsi_real hg = w->prm->hourglass * w->prm->mat.prm.young;
    for (fsi_idx i = 0; i < w->n; i++) {
        if (w->failed[i]) {
            continue;
        }
        const fsi_real *xi = w->x + (size_t)i * D, *Xi = w->X + (size_t)i * D;
        fsi_real S[DD] = {0};
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            if (b->broken[k]) {
                continue;
            }
            const fsi_idx j = b->j[k];
            fsi_real dx[D], dX[D], e[D];
            for (int d = 0; d < D; d++) {
                dx[d] = w->x[(size_t)j * D + d] - xi[d];
                dX[d] = w->X[(size_t)j * D + d] - Xi[d];
            }
            const fsi_real kw = hg * w->vol[j] * b->kw[k] * TL_FN(hg_error)(w, i, j, dX, dx, e);
            for (int r = 0; r < D; r++) {
                for (int c = 0; c < D; c++) {
                    S[r * D + c] += kw * e[r] * dX[c];
                }
            }
        }
        fsi_real *B = w->B + (size_t)i * DD;
        if (b->gam) {
            for (int k = 0; k < DD; k++) {
                B[k] += S[k];
            }
        } else {
            fsi_real SL[DD];
            fsi_mat_mul(D, S, w->L + (size_t)i * DD, SL);
            for (int k = 0; k < DD; k++) {
                B[k] += SL[k];
            }
        }
    }
}

/* Accelerations on owned particles. Per intact bond, the force on i:
 *   stress      V0_i V0_j (B_i + B_j) g_ij                                  (seed eq. 19)
 *               V0_i V0_j (B_i gamma_ij - B_j gamma_ji)   with quadratic weights
 *   hourglass   -alpha E V0_i V0_j W0_ij / |R|^2 eps_ij e_ij,
 *               eps_ij = (1/2 (F_i + F_j) R_ij - r_ij) . e_ij               (Ganzenmueller 2015)
 *               (energy form: -alpha E V0_i V0_j W0_ij / |R|^2 e_ij, the rest in B)
 *   viscosity   m_i m_j Pi_ij |g_ij| e_ji   when approaching                (Monaghan 1992)
 * Each is antisymmetric in i, j (g_ji = -g_ij, e_ji = -e_ij), so every pair is computed once,
 * from its lower index (a ghost partner's index is above every owned one), and its partner, when
 * owned, takes the opposite force: half the bond work of a loop over both ends. A ghost's share is
 * its owner's to compute. The central hourglass term, eps_ij e_ij = (e . r) r / |r|^2, takes one
 * division per pair and no square root (only the viscosity, when a pair approaches, needs |r|).
 * The worker is inlined with its mode as constants. Returns the hourglass energy estimate, sum
 * over pairs of 1/2 k eps^2. */
static inline fsi_real TL_FN(forces_loop)(struct tlsph_view *w, const bool quad, const bool hg_central,
                                          const bool hg_energy, const bool use_av)
{
    const struct tlsph_bonds *b = w->b;
    const fsi_idx n = w->n;
    const fsi_real hg = w->prm->hourglass * w->prm->mat.prm.young;
    const fsi_real av_a = w->prm->av_alpha, av_b = w->prm->av_beta;
    const fsi_real h = w->prm->h, c0 = w->c0, rho0 = w->prm->mat.prm.rho0;
    const fsi_real *restrict x = w->x, *restrict X = w->X, *restrict v = w->v;
    const fsi_real *restrict B = w->B, *restrict F = w->F, *restrict vol = w->vol;
    const fsi_idx *restrict bj = b->j;
    const uint8_t *restrict broken = b->broken, *restrict failed = w->failed;
    fsi_real *restrict acc = w->acc; /* the forces first, then divided by the masses */
    fsi_real e_hg = 0;
    memset(acc, 0, sizeof(fsi_real) * (size_t)n * D);
    for (fsi_idx i = 0; i < n; i++) {
        const fsi_real *xi = x + (size_t)i * D, *Xi = X + (size_t)i * D;
        const fsi_real *vi = v + (size_t)i * D;
        const fsi_real *Bi = B + (size_t)i * DD, *Fi = F + (size_t)i * DD;
        const fsi_real vi0 = vol[i];
        const bool oki = !failed[i];
        fsi_real f[D] = {0}, ehg_i = 0; /* on i, per V0_i; the pairs' k eps^2, an end each */
        for (fsi_idx k = b->off[i]; k < b->off[i + 1]; k++) {
            const fsi_idx j = bj[k];
            if (j < i || broken[k]) {
                continue; /* the pair is j's to compute (or gone) */
            }
            const fsi_real *Bj = B + (size_t)j * DD;
            const fsi_real vj = vol[j];
            fsi_real fp[D]; /* the pair's force on i, per V0_i */
            if (quad) { /* P_i gamma_ij - P_j gamma_ji */
                const fsi_real *gi = b->gam + (size_t)k * D, *gj = b->gamr + (size_t)k * D;
                for (int r = 0; r < D; r++) {
                    fsi_real s = 0;
                    for (int c = 0; c < D; c++) {
                        s += Bi[r * D + c] * gi[c] - Bj[r * D + c] * gj[c];
                    }
                    fp[r] = vj * s;
                }
            } else {
                const fsi_real *g = b->g + (size_t)k * D;
                for (int r = 0; r < D; r++) {
                    fsi_real s = 0;
                    for (int c = 0; c < D; c++) {
                        s += (Bi[r * D + c] + Bj[r * D + c]) * g[c];
                    }
                    fp[r] = vj * s;
                }
            }
            if (hg_central || hg_energy || use_av) {
                fsi_real dx[D], dX[D], r2 = 0;
                for (int d = 0; d < D; d++) {
                    dx[d] = x[(size_t)j * D + d] - xi[d];
                    dX[d] = X[(size_t)j * D + d] - Xi[d];
                    r2 += dx[d] * dx[d];
                }
                const bool okj = !failed[j];
                fsi_real fr = 0; /* central force on i per V0_i, along r_ij: fr r_ij */
                if (!(r2 > 0)) {
                    /* coincident particles: no direction for the central terms */
                } else if (hg_energy && (oki || okj)) {
                    /* the direct part of -dE_hg/dx_i (tlsph_hg_stress has the rest) */
                    fsi_real e[D], e2 = 0;
                    TL_FN(hg_error)(w, i, j, dX, dx, e);
                    const fsi_real kb = hg * vj * b->kw[k];
                    for (int d = 0; d < D; d++) {
                        fp[d] -= kb * e[d];
                        e2 += e[d] * e[d];
                    }
                    ehg_i += (j < n ? 2 : 1) * kb * e2;
                } else if (hg_central && (oki || okj)) {
                    /* predict the bond from the healthy ends only (symmetric in i, j) */
                    const fsi_real *Fa = oki ? Fi : F + (size_t)j * DD;
                    const fsi_real *Fb = okj ? F + (size_t)j * DD : Fi;
                    fsi_real er = 0; /* (pred - r_ij) . r_ij = eps_ij |r_ij| */
                    for (int d = 0; d < D; d++) {
                        fsi_real pred = 0;
                        for (int c = 0; c < D; c++) {
                            pred += 0.5 * (Fa[d * D + c] + Fb[d * D + c]) * dX[c];
                        }
                        er += (pred - dx[d]) * dx[d];
                    }
                    const fsi_real inv_r2 = 1.0 / r2;
                    const fsi_real kb = hg * vj * b->kw[k];
                    fr -= kb * er * inv_r2;
                    ehg_i += (j < n ? 2 : 1) * kb * er * er * inv_r2;
                }
                if (use_av && r2 > 0) {
                    fsi_real vr = 0;
                    for (int d = 0; d < D; d++) {
                        vr += (v[(size_t)j * D + d] - vi[d]) * dx[d];
                    }
                    if (vr < 0) {
                        fsi_real g[D];
                        if (quad) {
                            tlsph_grad0(&w->ker, Xi, X + (size_t)j * D, D, g);
                        } else {
                            memcpy(g, b->g + (size_t)k * D, sizeof g);
                        }
                        const fsi_real mu = h * vr / (r2 + 0.01 * h * h);
                        const fsi_real pi_ij = (-av_a * c0 * mu + av_b * mu * mu) / rho0;
                        fsi_real gn = 0;
                        for (int d = 0; d < D; d++) {
                            gn += g[d] * g[d];
                        }
                        /* m_i m_j / V0_i = rho0 m_j; repulsive, so along -e_ij */
                        fr -= rho0 * w->m[j] * pi_ij * sqrt(gn) / sqrt(r2);
                    }
                }
                for (int d = 0; d < D; d++) {
                    fp[d] += fr * dx[d];
                }
            }
            for (int d = 0; d < D; d++) {
                f[d] += fp[d];
            }
            if (j < n) { /* the owned partner takes the opposite force */
                for (int d = 0; d < D; d++) {
                    acc[(size_t)j * D + d] -= vi0 * fp[d];
                }
            }
        }
        for (int d = 0; d < D; d++) {
            acc[(size_t)i * D + d] += vi0 * f[d];
        }
        /* 1/4 k eps^2 per end: an owned pair counts both of its ends here, a pair with a ghost
         * only i's (the ghost's owner counts the other) */
        e_hg += 0.25 * vi0 * ehg_i;
    }
    for (fsi_idx i = 0; i < n; i++) {
        const fsi_real inv_m = 1.0 / w->m[i];
        for (int d = 0; d < D; d++) {
            acc[(size_t)i * D + d] = (acc[(size_t)i * D + d] + w->fext[(size_t)i * D + d]) * inv_m;
        }
    }
    return e_hg;
}

fsi_real TL_FN(tlsph_forces)(struct tlsph_view *w)
{
    const bool quad = w->b->gam != NULL;
    const bool hg = w->prm->hourglass > 0 && w->prm->mat.prm.young > 0;
    const bool energy = hg && w->prm->hourglass_energy, central = hg && !energy;
    const bool av = w->prm->av_alpha > 0 || w->prm->av_beta > 0;
    /* the combinations the decks use run specialised; the rest through the general loop */
    if (quad && central && !av) {
        return TL_FN(forces_loop)(w, true, true, false, false);
    }
    if (!quad && central && !av) {
        return TL_FN(forces_loop)(w, false, true, false, false);
    }
    return TL_FN(forces_loop)(w, quad, central, energy, av);
}

/* Stress points: F_s = sum_j (x_j - x_j0) (x) G_sj (x_j0 the first neighbour, for round-off;
 * sum_j G_sj = 0), then P_s from the material. */
void TL_FN(tlsph_sp_stress)(struct tlsph_view *w, struct fsi_tlsph_stats *st)
{
    struct tlsph_spoints *sp = w->sp;
    const fsi_real *S0 = w->prm->S0;
    bool prestress = false;
    for (int k = 0; k < 9; k++) {
        prestress = prestress || S0[k] != 0;
    }
    fsi_idx bad = 0;
    for (fsi_idx s = 0; s < sp->n; s++) {
        fsi_real F[DD] = {0};
        const fsi_real *x0 = w->x + (size_t)sp->j[sp->off[s]] * D;
        for (fsi_idx k = sp->off[s]; k < sp->off[s + 1]; k++) {
            const fsi_real *xj = w->x + (size_t)sp->j[k] * D;
            const fsi_real *G = sp->G + (size_t)k * D;
            for (int r = 0; r < D; r++) {
                const fsi_real dx = xj[r] - x0[r];
                for (int c = 0; c < D; c++) {
                    F[r * D + c] += dx * G[c];
                }
            }
        }
        memcpy(sp->F + (size_t)s * DD, F, sizeof F);
        fsi_real *hist = w->hist ? sp->hist + (size_t)s * FSI_MAT_NHIST : NULL;
        if (TL_FN(point_pk1)(&w->prm->mat, S0, prestress, F, hist, sp->P + (size_t)s * DD) != 0) {
            bad++;
        }
    }
    if (bad > 0 && st->n_bad_det == 0) {
        st->first_bad = -1; /* a stress point, not a particle */
    }
    st->n_bad_det += bad;
}

/* Stress-point forces: sum_s P_s G_sj for each of the first @p nt particles (owned and ghosts),
 * gathered through the transpose lists into sp->f; the caller adds the ghosts' shares to their
 * owners and applies a_j -= w_s f_j / m_j. */
void TL_FN(tlsph_sp_forces)(struct tlsph_view *w, fsi_idx nt)
{
    const struct tlsph_spoints *sp = w->sp;
    for (fsi_idx j = 0; j < nt; j++) {
        fsi_real f[D] = {0};
        for (fsi_idx t = sp->toff[j]; t < sp->toff[j + 1]; t++) {
            const fsi_real *P = sp->P + (size_t)sp->ts[t] * DD;
            const fsi_real *G = sp->G + (size_t)sp->tk[t] * D;
            for (int r = 0; r < D; r++) {
                fsi_real acc = 0;
                for (int c = 0; c < D; c++) {
                    acc += P[r * D + c] * G[c];
                }
                f[r] += acc;
            }
        }
        memcpy(sp->f + (size_t)j * D, f, sizeof f);
    }
}

#undef NQ
#undef D
#undef DD
