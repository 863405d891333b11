/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_stages.h - WCSPH stage kernels, included once per dimension and kernel kind
 * with FSI_DIM, WC_KER (enum fsi_kernel_kind) and WC_FN(name) defined (wcsph_stages2.c,
 * wcsph_stages3.c), so the kernel shape folds into the loops. Plain loops over owned particles
 * and their CSR neighbour lists; no allocation, I/O or MPI. Notation: dx = x_i - x_j, r = |dx|,
 * grad_i W_ij = W'(r) dx / r = f dx with f = W'(r)/r < 0 inside the support, V_j = m_j/rho_j.
 * The lists are Verlet lists (pairs within 2h + skin at their build): entries with r >= 2h add
 * nothing (W = f = 0 there). Fluid-fluid pairs are visited once, from the lower index (the half
 * list hf, j > i): the pair's terms go to i and, if j is owned, to j, with grad_j W_ji = -f dx;
 * ghost neighbours get nothing (their owner computes them). Fluid-wall pairs are visited from the
 * fluid side only. One loop body serves 2D and 3D: DIM = FSI_DIM is a constant, vectors are
 * arrays of DIM, and the pair terms are the helpers of wcsph_pair.h, whose component loops the
 * compiler unrolls and packs into vector instructions (omp simd, lane by lane the scalar
 * operations in their order). The equations are in docs/fluid_sph.md. */
#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "fluid_sph/wcsph_impl.h"
#include "fluid_sph/wcsph_pair.h"

#define DIM FSI_DIM

/* Pair stage over the half fluid-fluid Verlet list: keeps the pairs with r < 2h in the compact
 * half list (pair_off, pair_nbr) with f(r) per entry (pair_f), so the rate stage evaluates no
 * kernel and tests no range; and, with use_grad, the renormalised density gradient (Antuono et
 * al. 2010, eq. 6; Randles & Libersky 1996):
 *   <grad rho>_i = A_i^-1 sum_j V_j (rho_j - rho_i) grad_i W_ij,
 *   A_i = sum_j V_j grad_i W_ij (x) (x_j - x_i)   (~ I inside a full support),
 * exact for a linear density field. Fluid neighbours only. A pair adds V_j f dx (x) dx to -A_i and
 * V_i f dx (x) dx to -A_j, V_j f (rho_j - rho_i) dx to the sum of i and V_i f (rho_j - rho_i) dx
 * to that of j; j's share waits in grad_sums until the loop reaches j, whose sums are then
 * complete (every pair of j with a lower index is done). A particle whose A is singular or badly
 * conditioned (too few neighbours, e.g. a detached droplet) gets a zero gradient, so its
 * diffusion falls back to the plain Molteni-Colagrossi term (WCSPH_A_COND). A coincident pair
 * (r < rmin: no direction) is left out of the compact list, so out of every sum. Returns the
 * number of coincident list entries (fluid-fluid, both sides). */
fsi_idx WC_FN(wcsph_pairs)(const struct wcsph_view *w)
{
    const fsi_real *restrict x = w->xf, *restrict vol = w->vol_f, *restrict rho = w->rhof;
    fsi_real *restrict grad = w->gradrho, *restrict grad_sums = w->grad_sums;
    const fsi_idx *restrict off = w->hf->offset, *restrict nbr = w->hf->nbr;
    fsi_idx *restrict pair_off = w->pair_off, *restrict pair_nbr = w->pair_nbr;
    fsi_real *restrict pair_f = w->pair_f;
    const struct wcsph_kfac kf = w->kf;
    const fsi_real rc2 = 4.0 * kf.h * kf.h, rmin2 = WCSPH_R_MIN * WCSPH_R_MIN * kf.h * kf.h;
    const bool use_grad = w->use_grad;
    const fsi_idx nf = w->nf;
    fsi_idx n_coinc = 0;
    enum { NG = WCSPH_NGSUM(DIM) };
    if (use_grad) {
        memset(grad_sums, 0, sizeof(fsi_real) * (size_t)nf * NG);
    }
    fsi_idx c = 0;
    pair_off[0] = 0;
    for (fsi_idx i = 0; i < nf; i++) {
        fsi_real xi[DIM]; /* a local copy: no store in the loops can change it */
        memcpy(xi, x + (size_t)i * DIM, sizeof xi);
        /* the pairs of i with rmin <= r < 2h, with f, branch-free: the slot of any other entry is
         * overwritten by the next one; a coincident pair is two list entries if j is owned */
        const fsi_idx c0 = c, k1 = off[i + 1];
        for (fsi_idx k = off[i]; k < k1; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[DIM];
            wcsph_sub(DIM, xi, x + (size_t)j * DIM, dx);
            const fsi_real r2 = wcsph_dot(DIM, dx, dx);
            pair_nbr[c] = j;
            pair_f[c] = wcsph_kernel_f(WC_KER, &kf, sqrt(r2));
            const fsi_idx coinc = r2 < rmin2;
            c += (r2 < rc2) & !coinc;
            n_coinc += coinc * (1 + (j < nf));
        }
        pair_off[i + 1] = c;
        if (!use_grad) {
            continue;
        }
        /* their gradient sums (a second short loop keeps the sums in registers) */
        const fsi_real rho_i = rho[i], vol_i = vol[i];
        fsi_real sums[NG] = {0};
        for (fsi_idx k = c0; k < c; k++) {
            const fsi_idx j = pair_nbr[k];
            const fsi_real *xj = x + (size_t)j * DIM;
            fsi_real dx[DIM], fdx[DIM];
            wcsph_sub(DIM, xi, xj, dx);
            wcsph_scale(DIM, pair_f[k], dx, fdx);
            const fsi_real rho_diff = rho[j] - rho_i;
            wcsph_gsum_add_pair(DIM, vol[j], fdx, xi, xj, rho_diff, sums);
            if (j < nf) {
                wcsph_gsum_add_pair(DIM, vol_i, fdx, xi, xj, rho_diff, grad_sums + (size_t)j * NG);
            }
        }
        wcsph_gsum_add(DIM, grad_sums + (size_t)i * NG, sums);
        fsi_real a_mat[DIM * DIM], a_inv[DIM * DIM];
        wcsph_gsum_matrix(DIM, sums, a_mat);
        fsi_real *g = grad + (size_t)i * DIM;
        if (fsi_mat_inv_cond(DIM, a_mat, WCSPH_A_COND, a_inv)) {
            fsi_mat_vec(DIM, a_inv, sums + NG - DIM, g);
        } else {
            memset(g, 0, sizeof(fsi_real) * DIM);
        }
    }
    return n_coinc;
}

/* Wall particles (Adami, Hu & Adams 2012, eqs. 22-27), over the fluid particles f within the
 * support of wall particle w, W_wf = W(|x_w - x_f|):
 *   p_w  = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf
 *   rho_w = EOS^-1(p_w)
 *   v~_w = 2 v_w - sum_f v_f W_wf / sum_f W_wf     (no-slip velocity for the viscous terms)
 * A wall particle with no fluid neighbour gets p_b, rho0 and its own velocity. */
void WC_FN(wcsph_walls)(const struct wcsph_view *w)
{
    const fsi_real *restrict xf = w->xf, *restrict vf = w->vf, *restrict pf = w->pf;
    const fsi_real *restrict rhof = w->rhof;
    const fsi_real *restrict xw = w->xw, *restrict vw = w->vw, *restrict aw = w->aw;
    fsi_real *restrict pw = w->pw, *restrict rhow = w->rhow, *restrict vext = w->vext;
    const fsi_idx *restrict off = w->wf->offset, *restrict nbr = w->wf->nbr;
    const fsi_real *g = w->prm->gravity;
    const struct wcsph_kfac kf = w->kf;
    for (fsi_idx i = 0; i < w->nw; i++) {
        fsi_real w_sum = 0, pw_sum = 0, rho_dx_w_sum[DIM] = {0}, vw_sum[DIM] = {0};
        const fsi_real *xi = xw + (size_t)i * DIM;
        for (fsi_idx k = off[i]; k < off[i + 1]; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[DIM];
            wcsph_sub(DIM, xi, xf + (size_t)j * DIM, dx);
            const fsi_real r2 = wcsph_dot(DIM, dx, dx);
            const fsi_real wv = wcsph_kernel_w(WC_KER, &kf, sqrt(r2)); /* 0 beyond 2h */
            w_sum += wv;
            pw_sum += pf[j] * wv;
            for (int d = 0; d < DIM; d++) {
                rho_dx_w_sum[d] += rhof[j] * dx[d] * wv;
                vw_sum[d] += vf[(size_t)j * DIM + d] * wv;
            }
        }
        const fsi_real *vi = vw + (size_t)i * DIM;
        fsi_real *ve = vext + (size_t)i * DIM;
        if (w_sum > 0) {
            fsi_real p = pw_sum;
            for (int d = 0; d < DIM; d++) {
                p += (g[d] - aw[(size_t)i * DIM + d]) * rho_dx_w_sum[d];
                ve[d] = 2.0 * vi[d] - vw_sum[d] / w_sum;
            }
            pw[i] = p / w_sum;
            rhow[i] = fsi_wcsph_eos_density(&w->eos, pw[i]);
        } else {
            pw[i] = w->eos.p_b;
            rhow[i] = w->eos.rho0; /* EOS^-1(p_b) */
            for (int d = 0; d < DIM; d++) {
                ve[d] = vi[d];
            }
        }
    }
}

/* The unit normals of the fixed walls (@p nrm) and of the coupled solids' mirrors (@p nrm_s) as
 * fluid particle i at @p xi sees them, -sum_w grad_i W_iw over its wall neighbours wnbr[k0 ..
 * k1) of each kind, normalised (pointing into the fluid; zero without any), in one pass: the
 * directions of the slip forms' artificial viscosity (FSI_WCSPH_WALL_AV_SLIP). Each kind sees
 * only its own, so a gap under a gate still sees its floor. A NULL normal is not wanted. */
static void WC_FN(wall_normal)(const struct wcsph_view *w, const fsi_real *xi, fsi_idx k0,
                               fsi_idx k1, fsi_real *restrict nrm, fsi_real *restrict nrm_s)
{
    const fsi_idx *restrict wnbr = w->fw->nbr;
    const fsi_real rmin2 = WCSPH_R_MIN * WCSPH_R_MIN * w->kf.h * w->kf.h;
    for (fsi_idx k = k0; k < k1; k++) {
        const fsi_idx j = wnbr[k];
        fsi_real *n = w->wsolid && w->wsolid[j] != 0 ? nrm_s : nrm;
        if (!n) {
            continue;
        }
        fsi_real dx[DIM];
        wcsph_sub(DIM, xi, w->xw + (size_t)j * DIM, dx);
        const fsi_real r2 = wcsph_dot(DIM, dx, dx);
        if (r2 >= rmin2) { /* f < 0 inside the support: -f dx points away from the wall */
            wcsph_axpy(DIM, -wcsph_kernel_f(WC_KER, &w->kf, sqrt(r2)), dx, n);
        }
    }
    fsi_real *both[2] = {nrm, nrm_s};
    for (int q = 0; q < 2; q++) {
        if (!both[q]) {
            continue;
        }
        const fsi_real nn = sqrt(wcsph_dot(DIM, both[q], both[q]));
        for (int d = 0; d < DIM; d++) {
            both[q][d] = nn > 0 ? both[q][d] / nn : 0;
        }
    }
}

/* The rate stage (wcsph_rates.h), compiled for the Antuono gradient and the Morris viscosity on
 * or off; chosen once per call. */
#define WC_GRAD 0
#define WC_VISC 0
#define WC_RATES WC_FN(rates_g0v0)
#include "fluid_sph/wcsph_rates.h"
#undef WC_RATES
#undef WC_VISC
#define WC_VISC 1
#define WC_RATES WC_FN(rates_g0v1)
#include "fluid_sph/wcsph_rates.h"
#undef WC_RATES
#undef WC_VISC
#undef WC_GRAD
#define WC_GRAD 1
#define WC_VISC 0
#define WC_RATES WC_FN(rates_g1v0)
#include "fluid_sph/wcsph_rates.h"
#undef WC_RATES
#undef WC_VISC
#define WC_VISC 1
#define WC_RATES WC_FN(rates_g1v1)
#include "fluid_sph/wcsph_rates.h"
#undef WC_RATES
#undef WC_VISC
#undef WC_GRAD

fsi_idx WC_FN(wcsph_rates)(const struct wcsph_view *w, struct fsi_wcsph_stats *st)
{
    if (w->use_grad) {
        return w->prm->nu > 0 ? WC_FN(rates_g1v1)(w, st) : WC_FN(rates_g1v0)(w, st);
    }
    return w->prm->nu > 0 ? WC_FN(rates_g0v1)(w, st) : WC_FN(rates_g0v0)(w, st);
}

#undef DIM
