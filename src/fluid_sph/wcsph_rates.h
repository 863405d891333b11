/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_rates.h - the rate stage kernel, included by wcsph_stages.h once per setting of
 * WC_GRAD (Antuono gradient correction on) and WC_VISC (Morris viscosity on), so that neither is
 * tested inside the pair loop, with WC_RATES naming the function (FSI_DIM, D, WC_KER and WC_FN
 * as in wcsph_stages.h). No allocation, I/O or MPI. */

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
 * (continuity) and v_ib = v_i - v~_w with the no-slip velocity (viscous terms). Each fluid-wall
 * pair also adds -m_i m*_w F to the wall's "fluid_force" (action = reaction).
 * A fluid pair (i < j, from the compact half list with f cached) gives, with the symmetric
 *   P = f (-(p_i/rho_i^2 + p_j/rho_j^2) - Pi_ij),
 *   L = nu (rho_i + rho_j)/(rho_i rho_j) r^2 f/(r^2 + eta^2),   F = P dx + L v_ij,
 * a_i += m_j F and a_j -= m_i F (so m_i a_i + m_j a_j gains nothing: internal forces conserve
 * momentum), the continuity term m_j f v_ij . dx to i and m_i f v_ij . dx to j, and with the
 * diffusion D = f (-2 (rho_j - rho_i) - (G_i + G_j) . dx), V_j D to i and -V_i D to j (psi is
 * symmetric, grad W antisymmetric). Returns the local index of the first particle with a
 * non-finite rate (-1 if none). */
static fsi_idx WC_RATES(const struct wcsph_view *w, struct fsi_wcsph_stats *st)
{
    const bool use_grad = WC_GRAD, visc = WC_VISC;
    const struct fsi_wcsph_params *prm = w->prm;
    const fsi_real *restrict x = w->xf, *restrict v = w->vf, *restrict m = w->mf;
    const fsi_real *restrict rho = w->rhof, *restrict vol = w->volf, *restrict pr = w->prf;
    const fsi_real *restrict grad = w->gradrho;
    fsi_real *restrict acc = w->acc, *restrict drho = w->drho;
    const fsi_idx *restrict off = w->coff, *restrict nbr = w->cnbr;
    const fsi_real *restrict cf = w->cf;
    const struct wcsph_kfac kf = w->kf;
    const fsi_real h = kf.h, eta2 = WCSPH_ETA2 * h * h;
    const fsi_real rmin2 = WCSPH_R_MIN * WCSPH_R_MIN * h * h; /* fluid-wall pairs */
    const fsi_real ac2h = 2.0 * prm->alpha * prm->c0 * h, nu = prm->nu;
    const fsi_real kdelta = prm->delta * h * prm->c0;
    const fsi_idx nf = w->nf;
    /* the j shares of the pairs accumulate in acc and drho until the loop reaches j */
    if (nf > 0) {
        memset(acc, 0, sizeof(fsi_real) * (size_t)nf * D);
        memset(drho, 0, sizeof(fsi_real) * (size_t)nf);
    }
    fsi_real *restrict fwall = w->fwall;
    if (w->walls && w->nwt > 0) { /* ghost walls too: their shares go back to the owners */
        memset(fwall, 0, sizeof(fsi_real) * (size_t)w->nwt * D);
    }
    fsi_idx n_coinc = 0, n_bad = 0, first_bad = -1;
    for (fsi_idx i = 0; i < nf; i++) {
        const fsi_real *xi = x + (size_t)i * D, *vi = v + (size_t)i * D;
        const fsi_real xi0 = xi[0], xi1 = xi[1], xi2 = xi[D - 1];
        const fsi_real vi0 = vi[0], vi1 = vi[1], vi2 = vi[D - 1];
        const fsi_real rho_i = rho[i], pr_i = pr[i], m_i = m[i], vol_i = vol[i];
        fsi_real gi0 = 0, gi1 = 0, gi2 = 0;
        if (use_grad) {
            gi0 = grad[(size_t)i * D];
            gi1 = grad[(size_t)i * D + 1];
            gi2 = grad[(size_t)i * D + D - 1];
        }
        fsi_real drho_i = 0, a0 = 0, a1 = 0, a2 = 0;
        const fsi_idx k1 = off[i + 1];
#if FSI_DIM == 3
        /* 3D: components 0 and 1 in 2-wide vectors (wcsph_stages.h), component 2 scalar. Every
         * lane performs the scalar loop's operations in its order (r2 = (dx0 dx0 + dx1 dx1) +
         * dx2 dx2, and so on), so the result is bit-identical to it. */
        wc_v2 a01 = {0, 0};
        const wc_v2 xi01 = {xi0, xi1}, vi01 = {vi0, vi1}, gi01 = {gi0, gi1};
        for (fsi_idx k = off[i]; k < k1; k++) {
            const fsi_idx j = nbr[k];
            const fsi_real *xj = x + (size_t)j * D, *vj = v + (size_t)j * D;
            const wc_v2 dx = xi01 - wc_load2(xj), dv = vi01 - wc_load2(vj);
            const fsi_real dx2 = xi2 - xj[2], dv2 = vi2 - vj[2];
            const wc_v2 q = dx * dx, u = dv * dx;
            const wc_v2 rv = ((wc_v2){q[0], u[0]} + (wc_v2){q[1], u[1]}) + (wc_v2){dx2, dv2} * dx2;
            const fsi_real r2 = rv[0], vr = rv[1];
            const fsi_real f = cf[k];
            const fsi_real m_j = m[j], rho_j = rho[j];
            const fsi_real fvr = f * vr; /* v_ij . grad_i W_ij */
            drho_i += m_j * fvr;
            fsi_real dj = m_i * fvr;
            if (use_grad || kdelta > 0) {
                fsi_real gdx = 0;
                if (use_grad) {
                    const fsi_real *gj = grad + (size_t)j * D;
                    const wc_v2 G = (gi01 + wc_load2(gj)) * dx;
                    gdx = (G[0] + G[1]) + (gi2 + gj[2]) * dx2;
                }
                const fsi_real dif = kdelta * f * (-2.0 * (rho_j - rho_i) - gdx);
                drho_i += vol[j] * dif;
                dj -= vol_i * dif;
            }
            const fsi_real vneg = wcsph_neg(vr);
            const fsi_real P = f * (ac2h * vneg / ((r2 + eta2) * (rho_i + rho_j)) - (pr_i + pr[j]));
            wc_v2 F01 = P * dx;
            fsi_real F2 = P * dx2;
            if (visc) {
                const fsi_real L = nu * (rho_i + rho_j) / (rho_i * rho_j) * r2 * f / (r2 + eta2);
                F01 += L * dv;
                F2 += L * dv2;
            }
            a01 += m_j * F01;
            a2 += m_j * F2;
            if (j < nf) {
                fsi_real *aj = acc + (size_t)j * D;
                wc_store2(aj, wc_load2(aj) - m_i * F01);
                aj[2] -= m_i * F2;
                drho[j] += dj;
            }
        }
        a0 = a01[0];
        a1 = a01[1];
#else
        for (fsi_idx k = off[i]; k < k1; k++) {
            const fsi_idx j = nbr[k];
            const fsi_real *xj = x + (size_t)j * D, *vj = v + (size_t)j * D;
            const fsi_real dx0 = xi0 - xj[0], dx1 = xi1 - xj[1], dx2 = xi2 - xj[D - 1];
            const fsi_real dv0 = vi0 - vj[0], dv1 = vi1 - vj[1], dv2 = vi2 - vj[D - 1];
            fsi_real r2 = dx0 * dx0 + dx1 * dx1, vr = dv0 * dx0 + dv1 * dx1;
            if (D == 3) {
                r2 += dx2 * dx2;
                vr += dv2 * dx2;
            }
            const fsi_real f = cf[k];
            const fsi_real m_j = m[j], rho_j = rho[j];
            const fsi_real fvr = f * vr; /* v_ij . grad_i W_ij */
            drho_i += m_j * fvr;
            fsi_real dj = m_i * fvr;
            if (use_grad || kdelta > 0) {
                /* psi . grad W = 2 (rho_j - rho_i) (x_j - x_i) . f dx / r^2 - (G_i + G_j) . f dx */
                fsi_real gdx = 0;
                if (use_grad) {
                    const fsi_real *gj = grad + (size_t)j * D;
                    gdx = (gi0 + gj[0]) * dx0 + (gi1 + gj[1]) * dx1;
                    if (D == 3) {
                        gdx += (gi2 + gj[D - 1]) * dx2;
                    }
                }
                const fsi_real dif = kdelta * f * (-2.0 * (rho_j - rho_i) - gdx);
                drho_i += vol[j] * dif;
                dj -= vol_i * dif;
            }
            /* P = -f (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij), Pi_ij from the approaching part of vr */
            const fsi_real vneg = wcsph_neg(vr);
            const fsi_real P = f * (ac2h * vneg / ((r2 + eta2) * (rho_i + rho_j)) - (pr_i + pr[j]));
            fsi_real F0 = P * dx0, F1 = P * dx1, F2 = P * dx2;
            if (visc) {
                const fsi_real L = nu * (rho_i + rho_j) / (rho_i * rho_j) * r2 * f / (r2 + eta2);
                F0 += L * dv0;
                F1 += L * dv1;
                F2 += L * dv2;
            }
            a0 += m_j * F0;
            a1 += m_j * F1;
            if (D == 3) {
                a2 += m_j * F2;
            }
            if (j < nf) {
                fsi_real *aj = acc + (size_t)j * D;
                aj[0] -= m_i * F0;
                aj[1] -= m_i * F1;
                if (D == 3) {
                    aj[D - 1] -= m_i * F2;
                }
                drho[j] += dj;
            }
        }
#endif
        if (w->walls) {
            const fsi_idx *restrict woff = w->fw->offset, *restrict wnbr = w->fw->nbr;
            const fsi_real *restrict xw = w->xw, *restrict vw = w->vw, *restrict ve = w->vext;
            const fsi_real *restrict rhow = w->rhow, *restrict mws = w->mws, *restrict prw = w->prw;
            const fsi_idx kw1 = woff[i + 1];
            for (fsi_idx k = woff[i]; k < kw1; k++) {
                const fsi_idx j = wnbr[k];
                const fsi_real *xj = xw + (size_t)j * D, *vj = vw + (size_t)j * D;
                const fsi_real *ej = ve + (size_t)j * D;
                const fsi_real dx0 = xi0 - xj[0], dx1 = xi1 - xj[1], dx2 = xi2 - xj[D - 1];
                const fsi_real dv0 = vi0 - ej[0], dv1 = vi1 - ej[1], dv2 = vi2 - ej[D - 1];
                fsi_real r2 = dx0 * dx0 + dx1 * dx1, vr = dv0 * dx0 + dv1 * dx1;
                fsi_real vr_w = (vi0 - vj[0]) * dx0 + (vi1 - vj[1]) * dx1;
                if (D == 3) {
                    r2 += dx2 * dx2;
                    vr += dv2 * dx2;
                    vr_w += (vi2 - vj[D - 1]) * dx2;
                }
                if (r2 < rmin2) {
                    n_coinc++;
                    continue;
                }
                const fsi_real f = wcsph_kernel_f(WC_KER, &kf, sqrt(r2)); /* 0 beyond 2h */
                const fsi_real rho_j = rhow[j], m_j = mws[j];
                drho_i += m_j * f * vr_w;
                const fsi_real vneg = wcsph_neg(vr);
                const fsi_real P =
                    f * (ac2h * vneg / ((r2 + eta2) * (rho_i + rho_j)) - (pr_i + prw[j]));
                fsi_real F0 = P * dx0, F1 = P * dx1, F2 = P * dx2;
                if (visc) {
                    const fsi_real L =
                        nu * (rho_i + rho_j) / (rho_i * rho_j) * r2 * f / (r2 + eta2);
                    F0 += L * dv0;
                    F1 += L * dv1;
                    F2 += L * dv2;
                }
                a0 += m_j * F0;
                a1 += m_j * F1;
                if (D == 3) {
                    a2 += m_j * F2;
                }
                { /* the reaction on the wall particle (a ghost's is summed into its owner) */
                    const fsi_real mm = m_i * m_j;
                    fsi_real *fj = fwall + (size_t)j * D;
                    fj[0] -= mm * F0;
                    fj[1] -= mm * F1;
                    if (D == 3) {
                        fj[D - 1] -= mm * F2;
                    }
                }
            }
        }
        /* i is complete: its lower-index pairs left their shares in acc[i] and drho[i] */
        const fsi_real a[3] = {a0, a1, a2};
        fsi_real *ai = acc + (size_t)i * D;
        const fsi_real drho_t = drho[i] + drho_i;
        bool ok = isfinite(drho_t);
        for (int d = 0; d < D; d++) {
            const fsi_real ad = ai[d] + a[d] + prm->gravity[d];
            ai[d] = ad;
            ok = ok && isfinite(ad);
        }
        drho[i] = drho_t;
        if (!ok && n_bad++ == 0) {
            first_bad = i;
        }
    }
    st->n_coincident += n_coinc;
    st->n_bad += n_bad;
    return first_bad;
}
