/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_rates.h - the rate stage kernel, included by wcsph_stages.h once per setting of
 * WC_GRAD (Antuono gradient correction on) and WC_VISC (Morris viscosity on), so that neither is
 * tested inside the pair loop, with WC_RATES naming the function (FSI_DIM, DIM, WC_KER and WC_FN
 * as in wcsph_stages.h). The pair terms are the helpers of wcsph_pair.h, shared by the
 * fluid-fluid and fluid-wall loops and by 2D and 3D. No allocation, I/O or MPI. */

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
 * (continuity) and v_ib = v_i - v~_w with the no-slip velocity (viscous terms); with the slip
 * form (prm->wall_av) a fixed wall's mu_iw takes (v_ib . n)(dx . n) for v_ib . dx, n the fixed
 * walls' unit normal at i (wall_normal, wcsph_stages.h), so it brakes no motion along the wall;
 * prm->solid_av does the same at the mirrors of coupled solids with their own normal (and
 * drops their Morris term). Each fluid-wall
 * pair also adds -m_i m*_w F to the wall's "fluid_force" (action = reaction).
 * A fluid pair (i < j, from the compact half list with f cached) gives, with the symmetric
 *   P = f (-(p_i/rho_i^2 + p_j/rho_j^2) - Pi_ij)                (pressure, wcsph_pressure_factor),
 *   L = nu (rho_i + rho_j)/(rho_i rho_j) r^2 f/(r^2 + eta^2)    (viscous, wcsph_viscous_factor),
 *   F = P dx + L v_ij                                               (force, wcsph_pair_force),
 * a_i += m_j F and a_j -= m_i F (so m_i a_i + m_j a_j gains nothing: internal forces conserve
 * momentum), the continuity term m_j f v_ij . dx to i and m_i f v_ij . dx to j, and with the
 * diffusion D = f (-2 (rho_j - rho_i) - (G_i + G_j) . dx) (wcsph_diffusion), V_j D to i and
 * -V_i D to j (psi is symmetric, grad W antisymmetric). Returns the local index of the first
 * particle with a non-finite rate (-1 if none). */
static fsi_idx WC_RATES(const struct wcsph_view *w, struct fsi_wcsph_stats *st)
{
    const bool use_grad = WC_GRAD, visc = WC_VISC;
    const struct fsi_wcsph_params *prm = w->prm;
    const fsi_real *restrict x = w->xf, *restrict v = w->vf, *restrict m = w->mf;
    const fsi_real *restrict rho = w->rhof, *restrict vol = w->vol_f;
    const fsi_real *restrict p_over_rho2 = w->p_over_rho2_f;
    const fsi_real *restrict grad = w->gradrho;
    fsi_real *restrict acc = w->acc, *restrict drho = w->drho;
    const fsi_idx *restrict off = w->pair_off, *restrict nbr = w->pair_nbr;
    const fsi_real *restrict pair_f = w->pair_f;
    const struct wcsph_kfac kf = w->kf;
    const fsi_real h = kf.h;
    const fsi_real rmin2 = WCSPH_R_MIN * WCSPH_R_MIN * h * h; /* fluid-wall pairs */
    const struct wcsph_pair_consts pc = {
        .eta2 = WCSPH_ETA2 * h * h,
        .ac2h = 2.0 * prm->alpha * prm->c0 * h,
        .nu = prm->nu,
        .kdelta = prm->delta * h * prm->c0,
    };
    const bool diffusion = use_grad || pc.kdelta > 0;
    const bool slip = prm->wall_av == FSI_WCSPH_WALL_AV_SLIP;
    const bool slip_s = prm->solid_av == FSI_WCSPH_WALL_AV_SLIP && w->wsolid;
    const fsi_idx nf = w->nf;
    /* the j shares of the pairs accumulate in acc and drho until the loop reaches j */
    if (nf > 0) {
        memset(acc, 0, sizeof(fsi_real) * (size_t)nf * DIM);
        memset(drho, 0, sizeof(fsi_real) * (size_t)nf);
    }
    fsi_real *restrict fwall = w->fwall;
    if (w->walls && w->nwt > 0) { /* ghost walls too: their shares go back to the owners */
        memset(fwall, 0, sizeof(fsi_real) * (size_t)w->nwt * DIM);
    }
    const fsi_real zero[DIM] = {0};
    fsi_idx n_coinc = 0, n_bad = 0, first_bad = -1;
    for (fsi_idx i = 0; i < nf; i++) {
        fsi_real xi[DIM], vi[DIM]; /* local copies: no store in the loops can change them */
        memcpy(xi, x + (size_t)i * DIM, sizeof xi);
        memcpy(vi, v + (size_t)i * DIM, sizeof vi);
        const fsi_real rho_i = rho[i], p_over_rho2_i = p_over_rho2[i];
        const fsi_real m_i = m[i], vol_i = vol[i];
        const fsi_real *grad_i = use_grad ? grad + (size_t)i * DIM : zero;
        fsi_real drho_i = 0, acc_i[DIM] = {0};
        const fsi_idx k1 = off[i + 1];
        for (fsi_idx k = off[i]; k < k1; k++) { /* fluid pairs, i < j */
            const fsi_idx j = nbr[k];
            fsi_real dx[DIM], dv[DIM];
            wcsph_sub(DIM, xi, x + (size_t)j * DIM, dx);
            wcsph_sub(DIM, vi, v + (size_t)j * DIM, dv);
            const fsi_real r2 = wcsph_dot(DIM, dx, dx), vr = wcsph_dot(DIM, dv, dx);
            const fsi_real f = pair_f[k];
            const fsi_real m_j = m[j], rho_j = rho[j];
            const fsi_real fvr = f * vr; /* v_ij . grad_i W_ij */
            drho_i += m_j * fvr;
            fsi_real drho_j = m_i * fvr;
            if (diffusion) {
                const fsi_real *grad_j = use_grad ? grad + (size_t)j * DIM : zero;
                const fsi_real dif =
                    wcsph_diffusion(DIM, use_grad, &pc, f, rho_j - rho_i, dx, grad_i, grad_j);
                drho_i += vol[j] * dif;
                drho_j -= vol_i * dif;
            }
            const fsi_real pressure =
                wcsph_pressure_factor(&pc, f, r2, vr, rho_i, rho_j, p_over_rho2_i + p_over_rho2[j]);
            const fsi_real viscous = visc ? wcsph_viscous_factor(&pc, f, r2, rho_i, rho_j) : 0;
            fsi_real force[DIM];
            wcsph_pair_force(DIM, visc, pressure, viscous, dx, dv, force);
            wcsph_axpy(DIM, m_j, force, acc_i);
            if (j < nf) {
                wcsph_sub_scaled(DIM, m_i, force, acc + (size_t)j * DIM);
                drho[j] += drho_j;
            }
        }
        if (w->walls) {
            const fsi_idx *restrict woff = w->fw->offset, *restrict wnbr = w->fw->nbr;
            const fsi_real *restrict xw = w->xw, *restrict vw = w->vw, *restrict ve = w->vext;
            const fsi_real *restrict rhow = w->rhow, *restrict m_star = w->m_star_w;
            const fsi_real *restrict p_over_rho2_w = w->p_over_rho2_w;
            const fsi_idx kw1 = woff[i + 1];
            fsi_real nrm[DIM] = {0}, nrm_s[DIM] = {0};
            if (slip || slip_s) {
                WC_FN(wall_normal)(w, xi, woff[i], kw1, slip ? nrm : NULL, slip_s ? nrm_s : NULL);
            }
            for (fsi_idx k = woff[i]; k < kw1; k++) { /* wall neighbours, from the fluid side */
                const fsi_idx j = wnbr[k];
                fsi_real dx[DIM], dv[DIM], dv_w[DIM];
                wcsph_sub(DIM, xi, xw + (size_t)j * DIM, dx);
                wcsph_sub(DIM, vi, ve + (size_t)j * DIM, dv);   /* against the no-slip velocity */
                wcsph_sub(DIM, vi, vw + (size_t)j * DIM, dv_w); /* against the wall's own */
                const fsi_real r2 = wcsph_dot(DIM, dx, dx), vr = wcsph_dot(DIM, dv, dx);
                const fsi_real vr_w = wcsph_dot(DIM, dv_w, dx);
                if (r2 < rmin2) {
                    n_coinc++;
                    continue;
                }
                const fsi_real f = wcsph_kernel_f(WC_KER, &kf, sqrt(r2)); /* 0 beyond 2h */
                const fsi_real rho_j = rhow[j], m_j = m_star[j];
                drho_i += m_j * f * vr_w;
                /* slip: the artificial viscosity acts on the approach along the normal of the
                 * walls of j's kind only (no friction along them); at a slip mirror the Morris
                 * viscous term is left out too (no shear stress on the solid) */
                const bool mirror = w->wsolid && w->wsolid[j] != 0;
                const bool normal_only = mirror ? slip_s : slip;
                const fsi_real *n_j = mirror ? nrm_s : nrm;
                const fsi_real vr_av =
                    normal_only ? wcsph_dot(DIM, dv, n_j) * wcsph_dot(DIM, dx, n_j) : vr;
                const fsi_real pressure = wcsph_pressure_factor(&pc, f, r2, vr_av, rho_i, rho_j,
                                                                p_over_rho2_i + p_over_rho2_w[j]);
                const fsi_real viscous = visc && !(mirror && slip_s)
                                             ? wcsph_viscous_factor(&pc, f, r2, rho_i, rho_j)
                                             : 0;
                fsi_real force[DIM];
                wcsph_pair_force(DIM, visc, pressure, viscous, dx, dv, force);
                /* the reaction on the wall particle (a ghost's is summed into its owner) */
                const fsi_real mm = m_i * m_j;
                fsi_real *fwall_j = fwall + (size_t)j * DIM;
                wcsph_axpy(DIM, m_j, force, acc_i);
                wcsph_sub_scaled(DIM, mm, force, fwall_j);
            }
        }
        /* i is complete: its lower-index pairs left their shares in acc[i] and drho[i] */
        fsi_real *ai = acc + (size_t)i * DIM;
        const fsi_real drho_t = drho[i] + drho_i;
        bool ok = isfinite(drho_t);
        for (int d = 0; d < DIM; d++) {
            const fsi_real ad = ai[d] + acc_i[d] + prm->gravity[d];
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
