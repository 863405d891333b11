/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph_stages.h - UL solid stage kernels, included once per dimension with FSI_DIM
 * and UL_FN(name) defined (ulsph_stages2.c, ulsph_stages3.c). Loops over owned particles and
 * their current neighbours (full lists: each pair seen from both sides, writes to i only). */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "core/tensor.h"
#include "solid_ulsph/ulsph_impl.h"

#define D FSI_DIM
#define DD (FSI_DIM * FSI_DIM)

/* x_i - x_j, its length *r and g_ij = grad_i W; false for a list entry beyond the support (the
 * lists hold the pairs within 2h + skin at their build). dW/dr / r comes without a division for
 * Wendland C2 (dW/dq / q = -5 (1 - q/2)^3): the pair loops are bound by their divisions. */
static inline bool UL_FN(pair)(const struct ulsph_view *w, fsi_idx i, fsi_idx j, fsi_real *xij,
                               fsi_real *g, fsi_real *rout)
{
    fsi_real r2 = 0;
    for (int d = 0; d < D; d++) {
        xij[d] = w->x[(size_t)i * D + d] - w->x[(size_t)j * D + d];
        r2 += xij[d] * xij[d];
    }
    if (!(r2 < w->rc2)) {
        return false;
    }
    const fsi_real r = sqrt(r2), q = r * w->inv_h;
    fsi_real f;
    if (w->ker.kind == FSI_KERNEL_WENDLAND_C2) {
        f = w->gnorm * fsi_wendland_sfq(1.0, q);
    } else {
        f = q > 0 ? w->gnorm * fsi_cubic_dwdq(q) / q : 0;
    }
    for (int d = 0; d < D; d++) {
        g[d] = f * xij[d];
    }
    *rout = r;
    return true;
}

/* B_i = M_i^-T, M_i = sum_j V_j (x_j - x_i) (x) g_ij; identity where M_i is near singular or
 * badly conditioned (a particle with too few neighbours). */
void UL_FN(ulsph_correction)(struct ulsph_view *w)
{
    const struct fsi_nlist *nl = w->nl;
    for (fsi_idx i = 0; i < w->n; i++) {
        fsi_real M[DD] = {0};
        for (fsi_idx k = nl->offset[i]; k < nl->offset[i + 1]; k++) {
            const fsi_idx j = nl->nbr[k];
            fsi_real xij[D], g[D], r;
            if (!UL_FN(pair)(w, i, j, xij, g, &r)) {
                continue;
            }
            const fsi_real vj = w->V[j];
            for (int a = 0; a < D; a++) {
                for (int b = 0; b < D; b++) {
                    M[a * D + b] -= vj * xij[a] * g[b];
                }
            }
        }
        fsi_real *B = w->B + (size_t)i * DD, Mi[DD];
        fsi_mat_inv_cond(D, M, UL_B_COND, Mi);
        for (int a = 0; a < D; a++) {
            for (int b = 0; b < D; b++) {
                B[a * D + b] = Mi[b * D + a];
            }
        }
    }
}

/* Conservative smoothing of velocity (Jacobi sweep: increments from the old field). */
void UL_FN(ulsph_smooth)(struct ulsph_view *w)
{
    const struct fsi_nlist *nl = w->nl;
    const fsi_real alpha = w->prm->cs_alpha;
    for (fsi_idx i = 0; i < w->n; i++) {
        fsi_real s[D] = {0};
        for (fsi_idx k = nl->offset[i]; k < nl->offset[i + 1]; k++) {
            const fsi_idx j = nl->nbr[k];
            fsi_real r2 = 0;
            for (int d = 0; d < D; d++) {
                const fsi_real dx = w->x[(size_t)i * D + d] - w->x[(size_t)j * D + d];
                r2 += dx * dx;
            }
            if (!(r2 < w->rc2)) {
                continue;
            }
            const fsi_real c = 2 * w->m[j] / (w->rho[i] + w->rho[j]) * fsi_kernel_w(&w->ker, sqrt(r2));
            for (int d = 0; d < D; d++) {
                s[d] += c * (w->v[(size_t)j * D + d] - w->v[(size_t)i * D + d]);
            }
        }
        for (int d = 0; d < D; d++) {
            w->dv[(size_t)i * D + d] = alpha * s[d];
        }
    }
    for (size_t q = 0; q < (size_t)w->n * D; q++) {
        w->v[q] += w->dv[q];
    }
}

/* Velocity gradient and density rate of every particle (from the state at the step start), then
 * the Jaumann update of S, continuity, EOS, and sigma B / rho^2 (and R). */
void UL_FN(ulsph_stress)(struct ulsph_view *w, fsi_real dt, struct fsi_ulsph_stats *st)
{
    const struct fsi_nlist *nl = w->nl;
    const struct fsi_ulsph_params *prm = w->prm;
    const fsi_real G = prm->mat.mu, K = prm->mat.bulk, rho0 = prm->mat.prm.rho0;
    const bool corrected = fsi_ulsph_corrected(prm);
    for (fsi_idx i = 0; i < w->n; i++) {
        const fsi_real *B = w->B + (size_t)i * DD;
        fsi_real L[DD] = {0}, drho = 0; /* in registers: w->L may alias the inputs */
        const fsi_real *vi = w->v + (size_t)i * D;
        for (fsi_idx k = nl->offset[i]; k < nl->offset[i + 1]; k++) {
            const fsi_idx j = nl->nbr[k];
            fsi_real xij[D], g[D], gt[D], r;
            if (!UL_FN(pair)(w, i, j, xij, g, &r)) {
                continue;
            }
            const fsi_real *vj = w->v + (size_t)j * D;
            fsi_real vji[D];
            for (int d = 0; d < D; d++) {
                vji[d] = vj[d] - vi[d];
                drho -= w->m[j] * vji[d] * g[d];
            }
            if (corrected) {
                fsi_mat_vec(D, B, g, gt);
            } else {
                memcpy(gt, g, sizeof gt);
            }
            const fsi_real vol = w->V[j];
            for (int a = 0; a < D; a++) {
                for (int b = 0; b < D; b++) {
                    L[a * D + b] += vol * vji[a] * gt[b];
                }
            }
        }
        memcpy(w->L + (size_t)i * DD, L, sizeof L);
        w->drho[i] = corrected ? -w->rho[i] * fsi_mat_trace(D, L) : drho;
    }
    for (fsi_idx i = 0; i < w->n; i++) {
        const fsi_real *B = w->B + (size_t)i * DD, *L = w->L + (size_t)i * DD;
        fsi_real *S = w->S + (size_t)i * 9;
        ulsph_jaumann(D, L, G, dt, S);
        if (dt > 0) {
            w->rho[i] += dt * w->drho[i];
        }
        const fsi_real rho = w->rho[i];
        if (!(rho > 0) || !isfinite(S[0] + S[4] + S[8] + S[1])) {
            if (st->first_bad < 0) {
                st->first_bad = i;
            }
            st->n_bad++;
        }
        const fsi_real p = w->p0 + K * (rho / rho0 - 1);
        w->p[i] = p;
        fsi_real sig[DD];
        for (int a = 0; a < D; a++) {
            for (int b = 0; b < D; b++) {
                sig[a * D + b] = S[a * 3 + b] - (a == b ? p : 0);
            }
        }
        const fsi_real ir2 = (w->q ? w->q[i] : 1) / (rho * rho);
        fsi_real *Gi = w->G + (size_t)i * DD;
        if (corrected) {
            fsi_mat_mul(D, sig, B, Gi);
            for (int q = 0; q < DD; q++) {
                Gi[q] *= ir2;
            }
        } else {
            for (int q = 0; q < DD; q++) {
                Gi[q] = sig[q] * ir2;
            }
        }
        if (w->R) {
            ulsph_art_stress(D, sig, prm->as_eta * ir2, w->R + (size_t)i * DD);
        }
    }
}

/* a_i = sum_j m_j [(G_i + G_j) g_ij + f^n (R_i + R_j) g_ij - Pi_ij g_ij] + fext_i / m_i.
 * Returns the largest |a|. */
fsi_real UL_FN(ulsph_forces)(struct ulsph_view *w)
{
    const struct fsi_nlist *nl = w->nl;
    const struct fsi_ulsph_params *prm = w->prm;
    const fsi_real alpha = prm->av_alpha, beta = prm->av_beta, c0 = prm->mat.c0;
    const fsi_real h = w->ker.h, eps = 0.01 * h * h, as_n = prm->as_n;
    fsi_real amax2 = 0;
    for (fsi_idx i = 0; i < w->n; i++) {
        const fsi_real *Gi = w->G + (size_t)i * DD;
        const fsi_real *Ri = w->R ? w->R + (size_t)i * DD : NULL;
        const fsi_real *vi = w->v + (size_t)i * D;
        fsi_real a[D] = {0};
        for (fsi_idx k = nl->offset[i]; k < nl->offset[i + 1]; k++) {
            const fsi_idx j = nl->nbr[k];
            fsi_real xij[D], g[D], r;
            if (!UL_FN(pair)(w, i, j, xij, g, &r)) {
                continue;
            }
            const fsi_real *Gj = w->G + (size_t)j * DD;
            fsi_real T[DD];
            for (int q = 0; q < DD; q++) {
                T[q] = Gi[q] + Gj[q];
            }
            if (Ri) {
                const fsi_real f = pow(fsi_kernel_w(&w->ker, r) / w->w_dp, as_n);
                const fsi_real *Rj = w->R + (size_t)j * DD;
                for (int q = 0; q < DD; q++) {
                    T[q] += f * (Ri[q] + Rj[q]);
                }
            }
            if (alpha > 0 || beta > 0) {
                fsi_real vx = 0;
                const fsi_real *vj = w->v + (size_t)j * D;
                for (int d = 0; d < D; d++) {
                    vx += (vi[d] - vj[d]) * xij[d];
                }
                if (vx < 0) {
                    const fsi_real mu = h * vx / (r * r + eps);
                    const fsi_real rhob = 0.5 * (w->rho[i] + w->rho[j]);
                    const fsi_real pi = (-alpha * c0 * mu + beta * mu * mu) / rhob;
                    for (int d = 0; d < D; d++) {
                        T[d * D + d] -= pi;
                    }
                }
            }
            fsi_real tg[D];
            fsi_mat_vec(D, T, g, tg);
            for (int d = 0; d < D; d++) {
                a[d] += w->m[j] * tg[d];
            }
        }
        fsi_real a2 = 0;
        for (int d = 0; d < D; d++) {
            const fsi_real ad = a[d] + w->fext[(size_t)i * D + d] / w->m[i];
            w->acc[(size_t)i * D + d] = ad;
            a2 += ad * ad;
        }
        amax2 = fmax(amax2, a2);
    }
    return sqrt(amax2);
}

#undef D
#undef DD
