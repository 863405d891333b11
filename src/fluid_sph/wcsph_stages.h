/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_stages.h - WCSPH stage kernels, included once per dimension with FSI_DIM and
 * WC_FN(name) defined (wcsph_stages2.c, wcsph_stages3.c). Plain loops over owned particles and
 * their CSR neighbour lists; no allocation, I/O or MPI. Notation: dx = x_i - x_j, r = |dx|,
 * grad_i W_ij = W'(r) dx / r = f dx with f = W'(r)/r < 0 inside the support, V_j = m_j/rho_j.
 * The equations are in docs/fluid_sph.md. */
#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "fluid_sph/wcsph_impl.h"

#define D FSI_DIM

/* Renormalised density gradient (Antuono et al. 2010, eq. 6; Randles & Libersky 1996):
 *   <grad rho>_i = A_i^-1 sum_j V_j (rho_j - rho_i) grad_i W_ij,
 *   A_i = sum_j V_j grad_i W_ij (x) (x_j - x_i)   (~ I inside a full support),
 * exact for a linear density field. Fluid neighbours only. A particle whose A is singular or
 * badly conditioned (too few neighbours, e.g. a detached droplet) gets a zero gradient, so its
 * diffusion falls back to the plain Molteni-Colagrossi term. */
void WC_FN(wcsph_density_gradient)(const struct wcsph_view *w)
{
    const fsi_real *restrict x = w->xf, *restrict m = w->mf, *restrict rho = w->rhof;
    fsi_real *restrict grad = w->gradrho;
    const fsi_idx *restrict off = w->ff->offset, *restrict nbr = w->ff->nbr;
    const fsi_real rmin = WCSPH_R_MIN * w->ker.h;
    for (fsi_idx i = 0; i < w->nf; i++) {
        fsi_real A[D * D] = {0}, s[D] = {0};
        const fsi_real *xi = x + (size_t)i * D;
        const fsi_real rho_i = rho[i];
        for (fsi_idx k = off[i]; k < off[i + 1]; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[D], r2 = 0;
            for (int d = 0; d < D; d++) {
                dx[d] = xi[d] - x[(size_t)j * D + d];
                r2 += dx[d] * dx[d];
            }
            const fsi_real r = sqrt(r2);
            if (r < rmin) {
                continue;
            }
            const fsi_real vf = m[j] / rho[j] * fsi_kernel_dwdr(&w->ker, r) / r; /* V_j f */
            for (int a = 0; a < D; a++) {
                s[a] += vf * (rho[j] - rho_i) * dx[a];
                for (int b = 0; b < D; b++) {
                    A[a * D + b] -= vf * dx[a] * dx[b]; /* (x_j - x_i)_b = -dx_b */
                }
            }
        }
        fsi_real *g = grad + (size_t)i * D;
        fsi_real Ainv[D * D];
        const fsi_real tr = fsi_mat_trace(D, A);
        const fsi_real det = fsi_mat_det(D, A);
        if (tr > 0 && det > 0.05 * pow(tr / D, D) && fsi_mat_inv(D, A, Ainv) != 0) {
            fsi_mat_vec(D, Ainv, s, g);
        } else {
            memset(g, 0, sizeof(fsi_real) * D);
        }
    }
}

/* Wall particles (Adami, Hu & Adams 2012, eqs. 22-27), over the fluid particles f within the
 * support of wall particle w, W_wf = W(|x_w - x_f|):
 *   p_w  = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf
 *   rho_w = EOS^-1(p_w)
 *   v~_w = 2 v_w - sum_f v_f W_wf / sum_f W_wf     (no-slip velocity for the viscous terms)
 * A wall particle with no fluid neighbour gets p_b, rho0 and its own velocity. */
void WC_FN(wcsph_wall_extrapolate)(const struct wcsph_view *w)
{
    const fsi_real *restrict xf = w->xf, *restrict vf = w->vf, *restrict pf = w->pf;
    const fsi_real *restrict rhof = w->rhof;
    const fsi_real *restrict xw = w->xw, *restrict vw = w->vw, *restrict aw = w->aw;
    fsi_real *restrict pw = w->pw, *restrict rhow = w->rhow, *restrict vext = w->vext;
    const fsi_idx *restrict off = w->wf->offset, *restrict nbr = w->wf->nbr;
    const fsi_real *g = w->prm->gravity;
    for (fsi_idx i = 0; i < w->nw; i++) {
        fsi_real sw = 0, sp = 0, srr[D] = {0}, sv[D] = {0};
        const fsi_real *xi = xw + (size_t)i * D;
        for (fsi_idx k = off[i]; k < off[i + 1]; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[D], r2 = 0;
            for (int d = 0; d < D; d++) {
                dx[d] = xi[d] - xf[(size_t)j * D + d];
                r2 += dx[d] * dx[d];
            }
            const fsi_real wv = fsi_kernel_w(&w->ker, sqrt(r2));
            sw += wv;
            sp += pf[j] * wv;
            for (int d = 0; d < D; d++) {
                srr[d] += rhof[j] * dx[d] * wv;
                sv[d] += vf[(size_t)j * D + d] * wv;
            }
        }
        const fsi_real *vi = vw + (size_t)i * D;
        fsi_real *ve = vext + (size_t)i * D;
        if (sw > 0) {
            fsi_real p = sp;
            for (int d = 0; d < D; d++) {
                p += (g[d] - aw[(size_t)i * D + d]) * srr[d];
                ve[d] = 2.0 * vi[d] - sv[d] / sw;
            }
            pw[i] = p / sw;
        } else {
            pw[i] = w->eos.p_b;
            for (int d = 0; d < D; d++) {
                ve[d] = vi[d];
            }
        }
        rhow[i] = fsi_wcsph_eos_density(&w->eos, pw[i]);
    }
}

/* Rates on owned fluid particle i, over fluid neighbours j and wall neighbours w:
 *   drho_i = sum_j m_j (v_i - v_j) . grad_i W_ij                               (seed eq. 8)
 *          + delta h c0 sum_j V_j psi_ij . grad_i W_ij                      (delta-SPH, fluid only)
 *          + sum_w m*_w (v_i - v_w) . grad_i W_iw
 *   psi_ij = 2 (rho_j - rho_i) (x_j - x_i)/r^2 - (<grad rho>_i + <grad rho>_j)   (Antuono 2010)
 *   a_i = -sum_b m_b (p_i/rho_i^2 + p_b/rho_b^2 + Pi_ib) grad_i W_ib                  (eq. 10)
 *         + sum_b m_b nu (rho_i + rho_b)/(rho_i rho_b) (dx . grad_i W_ib)/(r^2 + eta^2) v_ib
 *         + g                                                                   (Morris 1997)
 *   Pi_ib = -alpha c0 mu_ib / ((rho_i + rho_b)/2) if v_ib . dx < 0, else 0,
 *   mu_ib = h v_ib . dx / (r^2 + eta^2), eta^2 = 0.01 h^2                       (Monaghan 1992)
 * where b runs over fluid and wall neighbours. For a wall neighbour m*_w = rho_w m_w/rho0
 * (= rho_w V_w), p_w and rho_w are the extrapolated values, v_w the prescribed wall velocity
 * (continuity) and v_ib = v_i - v~_w with the no-slip velocity (viscous terms). Every fluid-fluid
 * term is antisymmetric in (i, j) when multiplied by m_i, so internal forces conserve momentum.
 * Returns the local index of the first particle with a non-finite rate (-1 if none). */
fsi_idx WC_FN(wcsph_rates)(const struct wcsph_view *w, struct fsi_wcsph_stats *st)
{
    const struct fsi_wcsph_params *prm = w->prm;
    const fsi_real *restrict x = w->xf, *restrict v = w->vf, *restrict m = w->mf;
    const fsi_real *restrict rho = w->rhof, *restrict p = w->pf, *restrict grad = w->gradrho;
    fsi_real *restrict acc = w->acc, *restrict drho = w->drho;
    const fsi_idx *restrict off = w->ff->offset, *restrict nbr = w->ff->nbr;
    const fsi_real h = w->ker.h, rmin = WCSPH_R_MIN * h, eta2 = WCSPH_ETA2 * h * h;
    const fsi_real alpha_c0 = prm->alpha * prm->c0, nu = prm->nu;
    const fsi_real kdelta = prm->delta * h * prm->c0;
    const bool use_grad = prm->delta > 0 && prm->delta_form == FSI_WCSPH_DELTA_ANTUONO;
    const fsi_real inv_rho0 = 1.0 / prm->rho0;
    fsi_idx n_coinc = 0, n_bad = 0, first_bad = -1;
    for (fsi_idx i = 0; i < w->nf; i++) {
        const fsi_real *xi = x + (size_t)i * D, *vi = v + (size_t)i * D;
        const fsi_real rho_i = rho[i], pr_i = p[i] / (rho_i * rho_i);
        fsi_real gi[D] = {0};
        if (use_grad) {
            for (int d = 0; d < D; d++) {
                gi[d] = grad[(size_t)i * D + d];
            }
        }
        fsi_real drho_i = 0, diff_i = 0, a[D] = {0};
        for (fsi_idx k = off[i]; k < off[i + 1]; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[D], dv[D], r2 = 0, vr = 0;
            for (int d = 0; d < D; d++) {
                dx[d] = xi[d] - x[(size_t)j * D + d];
                dv[d] = vi[d] - v[(size_t)j * D + d];
                r2 += dx[d] * dx[d];
                vr += dv[d] * dx[d];
            }
            const fsi_real r = sqrt(r2);
            if (r < rmin) {
                n_coinc++;
                continue;
            }
            const fsi_real f = fsi_kernel_dwdr(&w->ker, r) / r;
            const fsi_real m_j = m[j], rho_j = rho[j];
            drho_i += m_j * f * vr; /* m_j v_ij . grad W */
            if (kdelta > 0) {
                /* psi . grad W = 2 (rho_j - rho_i) (x_j - x_i) . f dx / r^2 - (G_i + G_j) . f dx */
                fsi_real gdx = 0;
                if (use_grad) {
                    for (int d = 0; d < D; d++) {
                        gdx += (gi[d] + grad[(size_t)j * D + d]) * dx[d];
                    }
                }
                diff_i += m_j / rho_j * f * (-2.0 * (rho_j - rho_i) - gdx);
            }
            fsi_real coef = -m_j * (pr_i + p[j] / (rho_j * rho_j));
            if (vr < 0) {
                const fsi_real mu = h * vr / (r2 + eta2);
                coef += m_j * alpha_c0 * mu / (0.5 * (rho_i + rho_j)); /* -m_j Pi_ij */
            }
            coef *= f;
            fsi_real lam = 0;
            if (nu > 0) {
                lam = m_j * nu * (rho_i + rho_j) / (rho_i * rho_j) * r2 * f / (r2 + eta2);
            }
            for (int d = 0; d < D; d++) {
                a[d] += coef * dx[d] + lam * dv[d];
            }
        }
        if (w->walls) {
            for (fsi_idx k = w->fw->offset[i]; k < w->fw->offset[i + 1]; k++) {
                const fsi_idx j = w->fw->nbr[k];
                fsi_real dx[D], r2 = 0, vr_w = 0, vr = 0, dv[D];
                for (int d = 0; d < D; d++) {
                    dx[d] = xi[d] - w->xw[(size_t)j * D + d];
                    dv[d] = vi[d] - w->vext[(size_t)j * D + d];
                    r2 += dx[d] * dx[d];
                    vr_w += (vi[d] - w->vw[(size_t)j * D + d]) * dx[d];
                    vr += dv[d] * dx[d];
                }
                const fsi_real r = sqrt(r2);
                if (r < rmin) {
                    n_coinc++;
                    continue;
                }
                const fsi_real f = fsi_kernel_dwdr(&w->ker, r) / r;
                const fsi_real rho_j = w->rhow[j], m_j = rho_j * w->mw[j] * inv_rho0;
                drho_i += m_j * f * vr_w;
                fsi_real coef = -m_j * (pr_i + w->pw[j] / (rho_j * rho_j));
                if (vr < 0) {
                    const fsi_real mu = h * vr / (r2 + eta2);
                    coef += m_j * alpha_c0 * mu / (0.5 * (rho_i + rho_j));
                }
                coef *= f;
                fsi_real lam = 0;
                if (nu > 0) {
                    lam = m_j * nu * (rho_i + rho_j) / (rho_i * rho_j) * r2 * f / (r2 + eta2);
                }
                for (int d = 0; d < D; d++) {
                    a[d] += coef * dx[d] + lam * dv[d];
                }
            }
        }
        drho_i += kdelta * diff_i;
        bool ok = isfinite(drho_i);
        for (int d = 0; d < D; d++) {
            a[d] += prm->gravity[d];
            acc[(size_t)i * D + d] = a[d];
            ok = ok && isfinite(a[d]);
        }
        drho[i] = drho_i;
        if (!ok && n_bad++ == 0) {
            first_bad = i;
        }
    }
    st->n_coincident += n_coinc;
    st->n_bad += n_bad;
    return first_bad;
}

#undef D
