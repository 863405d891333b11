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
 * fluid side only. Vector components are named scalars (x0, x1, x2; component 2 only in 3D) so
 * that the sums stay in registers. The equations are in docs/fluid_sph.md. */
#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "fluid_sph/wcsph_impl.h"

#define D FSI_DIM

#ifndef WCSPH_V2_DEFINED
#define WCSPH_V2_DEFINED
/* 2-wide vectors of fsi_real (GCC/Clang vector extensions; SSE2 on x86-64) for the 3D pair
 * stage. Lane-wise + and * are the IEEE scalar operations, so results equal the scalar code's. */
typedef fsi_real wc_v2 __attribute__((vector_size(2 * sizeof(fsi_real))));
static inline wc_v2 wc_load2(const fsi_real *p)
{
    wc_v2 v;
    memcpy(&v, p, sizeof v);
    return v;
}
static inline void wc_store2(fsi_real *p, wc_v2 v)
{
    memcpy(p, &v, sizeof v);
}
#endif

/* Pair stage over the half fluid-fluid Verlet list: keeps the pairs with r < 2h in the compact
 * half list (coff, cnbr) with f(r) per entry (cf), so the rate stage evaluates no kernel and
 * tests no range; and, with use_grad, the renormalised density gradient (Antuono et al. 2010,
 * eq. 6; Randles & Libersky 1996):
 *   <grad rho>_i = A_i^-1 sum_j V_j (rho_j - rho_i) grad_i W_ij,
 *   A_i = sum_j V_j grad_i W_ij (x) (x_j - x_i)   (~ I inside a full support),
 * exact for a linear density field. Fluid neighbours only. A pair adds V_j f dx (x) dx to -A_i and
 * V_i f dx (x) dx to -A_j, V_j f (rho_j - rho_i) dx to the sum of i and V_i f (rho_j - rho_i) dx
 * to that of j; j's share waits in gsum until the loop reaches j, whose sums are then complete
 * (every pair of j with a lower index is done). A particle whose A is singular or badly
 * conditioned (too few neighbours, e.g. a detached droplet) gets a zero gradient, so its
 * diffusion falls back to the plain Molteni-Colagrossi term. A coincident pair (r < rmin: no
 * direction) is left out of the compact list, so out of every sum. Returns the number of
 * coincident list entries (fluid-fluid, both sides). */
fsi_idx WC_FN(wcsph_pairs)(const struct wcsph_view *w)
{
    const fsi_real *restrict x = w->xf, *restrict vol = w->volf, *restrict rho = w->rhof;
    fsi_real *restrict grad = w->gradrho, *restrict gs = w->gsum;
    const fsi_idx *restrict off = w->hf->offset, *restrict nbr = w->hf->nbr;
    fsi_idx *restrict coff = w->coff, *restrict cnbr = w->cnbr;
    fsi_real *restrict cf = w->cf;
    const struct wcsph_kfac kf = w->kf;
    const fsi_real rc2 = 4.0 * kf.h * kf.h, rmin2 = WCSPH_R_MIN * WCSPH_R_MIN * kf.h * kf.h;
    const bool use_grad = w->use_grad;
    const fsi_idx nf = w->nf;
    fsi_idx n_coinc = 0;
    enum { NG = WCSPH_NGSUM(D) }; /* S00 S01 S11 s0 s1 (2D); S00 S11 S01 S12 S02 S22 s0 s1 s2 (3D) */
    if (use_grad) {
        memset(gs, 0, sizeof(fsi_real) * (size_t)nf * NG);
    }
    fsi_idx c = 0;
    coff[0] = 0;
    for (fsi_idx i = 0; i < nf; i++) {
        /* S = sum V_j f dx (x) dx and s = sum V_j f (rho_j - rho_i) dx over i's pairs */
        fsi_real S00 = 0, S01 = 0, S11 = 0, S02 = 0, S12 = 0, S22 = 0, s0 = 0, s1 = 0, s2 = 0;
        const fsi_real *xi = x + (size_t)i * D;
        const fsi_real xi0 = xi[0], xi1 = xi[1], xi2 = xi[D - 1];
        const fsi_real rho_i = rho[i], vol_i = vol[i];
        /* the pairs of i with rmin <= r < 2h, with f, branch-free: the slot of any other entry is
         * overwritten by the next one; a coincident pair is two list entries if j is owned */
        const fsi_idx c0 = c, k1 = off[i + 1];
        for (fsi_idx k = off[i]; k < k1; k++) {
            const fsi_idx j = nbr[k];
            const fsi_real *xj = x + (size_t)j * D;
            const fsi_real dx0 = xi0 - xj[0], dx1 = xi1 - xj[1], dx2 = xi2 - xj[D - 1];
            fsi_real r2 = dx0 * dx0 + dx1 * dx1;
            if (D == 3) {
                r2 += dx2 * dx2;
            }
            cnbr[c] = j;
            cf[c] = wcsph_kernel_f(WC_KER, &kf, sqrt(r2));
            const fsi_idx coinc = r2 < rmin2;
            c += (r2 < rc2) & !coinc;
            n_coinc += coinc * (1 + (j < nf));
        }
        coff[i + 1] = c;
        if (!use_grad) {
            continue;
        }
        /* their gradient sums (a second short loop keeps the sums in registers) */
#if FSI_DIM == 3
        /* 3D: the 9 sums as 4 pairs and one scalar in 2-wide vectors, in the gsum order
         * S00 S11 | S01 S12 | S02 S22 | s0 s1 | s2. Each lane performs exactly the scalar
         * operations of the 2D loop below (same products, same order of the sums), so the
         * result is bit-identical; the vector form halves the instructions and keeps the sums
         * in registers (9 scalar sums and the pair's terms exceed the 16 SSE registers). */
        wc_v2 SA = {0, 0}, SB = {0, 0}, SC = {0, 0}, SD = {0, 0};
        for (fsi_idx k = c0; k < c; k++) {
            const fsi_idx j = cnbr[k];
            const fsi_real *xj = x + (size_t)j * D;
            const fsi_real dx0 = xi0 - xj[0], dx1 = xi1 - xj[1], dx2 = xi2 - xj[2];
            const fsi_real f = cf[k];
            const wc_v2 F = (wc_v2){f, f} * (wc_v2){dx0, dx1}; /* f0 f1 */
            const fsi_real f2 = f * dx2;
            const wc_v2 A = F * (wc_v2){dx0, dx1};          /* T00 T11 */
            const wc_v2 B = F * (wc_v2){dx1, dx2};          /* T01 T12 */
            const wc_v2 C = (wc_v2){F[0], f2} * (wc_v2){dx2, dx2}; /* T02 T22 */
            const fsi_real drho = rho[j] - rho_i;
            const wc_v2 E = (wc_v2){drho, drho} * F; /* t0 t1 */
            const fsi_real t2 = drho * f2;
            const fsi_real vol_j = vol[j];
            const wc_v2 vj = {vol_j, vol_j};
            SA += vj * A;
            SB += vj * B;
            SC += vj * C;
            SD += vj * E;
            s2 += vol_j * t2;
            if (j < nf) {
                fsi_real *g = gs + (size_t)j * NG;
                const wc_v2 vi = {vol_i, vol_i};
                wc_store2(g, wc_load2(g) + vi * A);
                wc_store2(g + 2, wc_load2(g + 2) + vi * B);
                wc_store2(g + 4, wc_load2(g + 4) + vi * C);
                wc_store2(g + 6, wc_load2(g + 6) + vi * E);
                g[8] += vol_i * t2;
            }
        }
        const fsi_real *gi = gs + (size_t)i * NG;
        SA += wc_load2(gi);
        SB += wc_load2(gi + 2);
        SC += wc_load2(gi + 4);
        SD += wc_load2(gi + 6);
        s2 += gi[8];
        S00 = SA[0];
        S11 = SA[1];
        S01 = SB[0];
        S12 = SB[1];
        S02 = SC[0];
        S22 = SC[1];
        s0 = SD[0];
        s1 = SD[1];
#else
        for (fsi_idx k = c0; k < c; k++) {
            const fsi_idx j = cnbr[k];
            const fsi_real *xj = x + (size_t)j * D;
            const fsi_real dx0 = xi0 - xj[0], dx1 = xi1 - xj[1];
            const fsi_real f = cf[k];
            /* the pair's tensor and vector without the volume: T = f dx (x) dx, t = f drho dx */
            const fsi_real f0 = f * dx0, f1 = f * dx1;
            const fsi_real T00 = f0 * dx0, T01 = f0 * dx1, T11 = f1 * dx1;
            const fsi_real drho = rho[j] - rho_i;
            const fsi_real t0 = drho * f0, t1 = drho * f1;
            const fsi_real vol_j = vol[j];
            S00 += vol_j * T00;
            S01 += vol_j * T01;
            S11 += vol_j * T11;
            s0 += vol_j * t0;
            s1 += vol_j * t1;
            if (j < nf) {
                fsi_real *g = gs + (size_t)j * NG;
                g[0] += vol_i * T00;
                g[1] += vol_i * T01;
                g[2] += vol_i * T11;
                g[3] += vol_i * t0;
                g[4] += vol_i * t1;
            }
        }
        const fsi_real *gi = gs + (size_t)i * NG;
        S00 += gi[0];
        S01 += gi[1];
        S11 += gi[2];
        s0 += gi[3];
        s1 += gi[4];
#endif
        /* A = -S: (x_j - x_i)_b = -dx_b */
        const fsi_real S[9] = {S00, S01, S02, S01, S11, S12, S02, S12, S22};
        const fsi_real sv[3] = {s0, s1, s2};
        fsi_real A[D * D];
        for (int a = 0; a < D; a++) {
            for (int b = 0; b < D; b++) {
                A[a * D + b] = -S[a * 3 + b];
            }
        }
        fsi_real *g = grad + (size_t)i * D;
        fsi_real Ainv[D * D];
        if (fsi_mat_inv_cond(D, A, WCSPH_A_COND, Ainv)) {
            fsi_mat_vec(D, Ainv, sv, g);
        } else {
            memset(g, 0, sizeof(fsi_real) * D);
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
        fsi_real sw = 0, sp = 0, srr[D] = {0}, sv[D] = {0};
        const fsi_real *xi = xw + (size_t)i * D;
        for (fsi_idx k = off[i]; k < off[i + 1]; k++) {
            const fsi_idx j = nbr[k];
            fsi_real dx[D], r2 = 0;
            for (int d = 0; d < D; d++) {
                dx[d] = xi[d] - xf[(size_t)j * D + d];
                r2 += dx[d] * dx[d];
            }
            const fsi_real wv = wcsph_kernel_w(WC_KER, &kf, sqrt(r2)); /* 0 beyond 2h */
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
            rhow[i] = fsi_wcsph_eos_density(&w->eos, pw[i]);
        } else {
            pw[i] = w->eos.p_b;
            rhow[i] = w->eos.rho0; /* EOS^-1(p_b) */
            for (int d = 0; d < D; d++) {
                ve[d] = vi[d];
            }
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

#undef D
