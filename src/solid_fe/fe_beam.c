/* SPDX-License-Identifier: MIT
 * solid_fe/fe_beam.c - the 2-node co-rotational Euler-Bernoulli beam (docs/fe.md, "Beam").
 *
 * A plate of thickness h in cylindrical bending, unit depth: A = h, I = h^3/12, the fibres in
 * plane strain (materials/material.h, fsi_material_fibre: E' = E/(1 - nu^2) when elastic).
 * Co-rotational kinematics (Crisfield, Non-linear Finite Element Analysis of Solids and
 * Structures, vol. 1, ch. 7): chord d = x1 - x0 of length l and angle beta; the rigid rotation
 * of the chord alpha = beta - beta0; local rotations th_I = theta_I - alpha (wrapped to
 * (-pi, pi]); the axial strain with the shallow-arch term (Crisfield, vol. 1, ch. 7: the mean of
 * w'^2/2 of the local Hermite deflection, so that an arc bent at constant curvature has no
 * axial strain to second order)
 *   eps_a = (l - L0) / L0 + (2 th_0^2 - th_0 th_1 + 2 th_1^2) / 30;
 * in the local frame the cubic Hermite deflection gives the curvature
 *   kappa(s) = (th_0 (6 s - 4) + th_1 (6 s - 2)) / L0,   s = x / L0 in [0, 1],
 * integrated at the two Gauss points s = 1/2 -+ 1/(2 sqrt 3) (exact for the elastic energy).
 * Section: N = int sigma dA, M = -int sigma y dA with the fibre strain eps_a - y kappa (J2:
 * Gauss-Lobatto fibres on each half of h; elastic: N = E' A eps_a, M = E' I kappa in closed form).
 * Local forces, conjugate to (l, th_0, th_1): Nb = mean N, and
 * M_I = int_0^1 M dkappa/dth_I L0 ds + L0 Nb deps_a/dth_I, deps_a/dth_0 = (4 th_0 - th_1)/30;
 * global forces f = Nb dl/du + M_0 dth_0/du + M_1 dth_1/du with dl/du = (-c, -s, 0, c, s, 0) and
 * dth_I/du = e_theta_I - (s, -c, 0, -s, c, 0) / l. The forces have zero sum and zero total moment
 * (sum x_I x f_I + M_0 + M_1 = 0) for any section forces, so leapfrog keeps linear and angular
 * momentum. */
#include <math.h>
#include <string.h>

#include "solid_fe/fe_impl.h"

static const fsi_real GAUSS_S[2] = {0.5 - 0.28867513459481288225, 0.5 + 0.28867513459481288225};

static fsi_real wrap(fsi_real a)
{
    return atan2(sin(a), cos(a));
}

/* Kinematics of beam k: chord cos, sin, length, local rotations. */
struct beam_kin {
    fsi_real c, s, l, th[2];
};

static void beam_kinematics(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx k,
                            struct beam_kin *b)
{
    const fsi_idx n0 = fe->bm.conn[2 * (size_t)k], n1 = fe->bm.conn[2 * (size_t)k + 1];
    const fsi_real dx = w->x[2 * (size_t)n1] - w->x[2 * (size_t)n0];
    const fsi_real dy = w->x[2 * (size_t)n1 + 1] - w->x[2 * (size_t)n0 + 1];
    b->l = sqrt(dx * dx + dy * dy);
    b->c = dx / b->l;
    b->s = dy / b->l;
    const fsi_real c0 = fe->bm.cs0[2 * (size_t)k], s0 = fe->bm.cs0[2 * (size_t)k + 1];
    const fsi_real alpha = atan2(c0 * b->s - s0 * b->c, c0 * b->c + s0 * b->s);
    b->th[0] = wrap(w->th[n0] - alpha);
    b->th[1] = wrap(w->th[n1] - alpha);
}

void fe_beam_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                    fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st)
{
    const struct fe_beams *bm = &fe->bm;
    const struct fsi_material *mat = &fe->prm.mat;
    const bool j2 = mat->prm.model == FSI_MAT_J2;
    const fsi_real h = fe->prm.thickness, A = h, I = h * h * h / 12.0, Ep = fe->ep;
    const fsi_real beta = fe->prm.rayleigh_beta;
    const int nf = fe->n_fibres;
    for (fsi_idx k = 0; k < bm->n; k++) {
        const fsi_idx n0 = bm->conn[2 * (size_t)k], n1 = bm->conn[2 * (size_t)k + 1];
        const fsi_real L0 = bm->L0[k];
        struct beam_kin b;
        beam_kinematics(fe, w, k, &b);
        const fsi_real arch =
            (2 * b.th[0] * b.th[0] - b.th[0] * b.th[1] + 2 * b.th[1] * b.th[1]) / 30;
        const fsi_real ea = (b.l - L0) / L0 + arch;
        const fsi_real dea[2] = {(4 * b.th[0] - b.th[1]) / 30, (4 * b.th[1] - b.th[0]) / 30};
        fsi_real N[2], M[2], top = 0, bot = 0, W = 0, wp = 0;
        bool bad = !(b.l > 0) || !isfinite(b.th[0] + b.th[1]);
        for (int g = 0; g < 2 && !bad; g++) {
            const fsi_real sg = GAUSS_S[g];
            const fsi_real kap = (b.th[0] * (6 * sg - 4) + b.th[1] * (6 * sg - 2)) / L0;
            if (!j2) {
                N[g] = Ep * A * ea;
                M[g] = Ep * I * kap;
                W += 0.5 * L0 * (0.5 * Ep * A * ea * ea + 0.5 * Ep * I * kap * kap);
                top += 0.5 * Ep * (ea - 0.5 * h * kap);
                bot += 0.5 * Ep * (ea + 0.5 * h * kap);
                continue;
            }
            N[g] = M[g] = 0;
            fsi_real *hist = bm->hist + ((size_t)k * 2 + g) * nf * FSI_MAT_NHIST;
            for (int f = 0; f < nf; f++) {
                fsi_real *hf = hist + (size_t)f * FSI_MAT_NHIST, h0[3], sig[2];
                const fsi_real y = 0.5 * h * fe->fib_eta[f], dA = 0.5 * h * fe->fib_w[f];
                memcpy(h0, hf, sizeof h0);
                if (fsi_material_fibre(mat, ea - y * kap, hf, sig) != 0) {
                    bad = true;
                    break;
                }
                N[g] += dA * sig[0];
                M[g] -= dA * sig[0] * y;
                W += 0.5 * L0 * dA * fsi_material_fibre_energy(mat, sig);
                wp += 0.5 * L0 * dA * (sig[0] * (hf[0] - h0[0]) + sig[1] * (hf[2] - h0[2]));
                top += f == nf - 1 ? 0.5 * sig[0] : 0; /* the surface fibres (eta = +-1) */
                bot += f == 0 ? 0.5 * sig[0] : 0;
            }
        }
        if (bad) {
            if (st->n_bad++ == 0) {
                st->first_bad = first + k;
            }
            continue;
        }
        /* Rayleigh stiffness damping: beta E'A d(eps_a)/dt, beta E'I d(kappa)/dt */
        fsi_real Nd = 0, Md[2] = {0, 0};
        if (beta > 0) {
            const fsi_real dvx = w->v[2 * (size_t)n1] - w->v[2 * (size_t)n0];
            const fsi_real dvy = w->v[2 * (size_t)n1 + 1] - w->v[2 * (size_t)n0 + 1];
            const fsi_real bdot = (-b.s * dvx + b.c * dvy) / b.l;
            const fsi_real t0 = w->om[n0] - bdot, t1 = w->om[n1] - bdot;
            Nd = beta * Ep * A * ((b.c * dvx + b.s * dvy) / L0 + dea[0] * t0 + dea[1] * t1);
            for (int g = 0; g < 2; g++) {
                const fsi_real sg = GAUSS_S[g];
                Md[g] = beta * Ep * I * (t0 * (6 * sg - 4) + t1 * (6 * sg - 2)) / L0;
            }
        }
        fsi_real loc[2][3]; /* [material, damping] x (Nb, M_0, M_1) */
        const fsi_real Ng[2][2] = {{N[0], N[1]}, {Nd, Nd}},
                       Mg[2][2] = {{M[0], M[1]}, {Md[0], Md[1]}};
        for (int p = 0; p < 2; p++) {
            loc[p][0] = 0.5 * (Ng[p][0] + Ng[p][1]);
            loc[p][1] = loc[p][2] = 0;
            for (int g = 0; g < 2; g++) {
                loc[p][1] += 0.5 * Mg[p][g] * (6 * GAUSS_S[g] - 4);
                loc[p][2] += 0.5 * Mg[p][g] * (6 * GAUSS_S[g] - 2);
            }
            loc[p][1] += L0 * loc[p][0] * dea[0];
            loc[p][2] += L0 * loc[p][0] * dea[1];
        }
        for (int p = 0; p < 2; p++) {
            const fsi_real Nb = loc[p][0], Ms = (loc[p][1] + loc[p][2]) / b.l;
            const fsi_real f0[2] = {-b.c * Nb - b.s * Ms, -b.s * Nb + b.c * Ms};
            w->fint[2 * (size_t)n0] += f0[0];
            w->fint[2 * (size_t)n0 + 1] += f0[1];
            w->fint[2 * (size_t)n1] -= f0[0];
            w->fint[2 * (size_t)n1 + 1] -= f0[1];
            w->mint[n0] += loc[p][1];
            w->mint[n1] += loc[p][2];
            if (p == 1) {
                w->fdamp[3 * (size_t)n0] += f0[0];
                w->fdamp[3 * (size_t)n0 + 1] += f0[1];
                w->fdamp[3 * (size_t)n1] -= f0[0];
                w->fdamp[3 * (size_t)n1 + 1] -= f0[1];
                w->fdamp[3 * (size_t)n0 + 2] += loc[p][1];
                w->fdamp[3 * (size_t)n1 + 2] += loc[p][2];
            }
        }
        fsi_real *sect = bm->sect + FE_SECT * (size_t)k;
        sect[0] = loc[0][0];
        sect[1] = M[0];
        sect[2] = M[1];
        sect[3] = top;
        sect[4] = bot;
        e_strain[first + k] = W;
        plastic_work[first + k] += wp;
    }
}

void fe_beam_omega2(const struct fsi_fe *fe, const struct fe_view *w, fsi_real *om2, fsi_idx first)
{
    const struct fe_beams *bm = &fe->bm;
    const fsi_real h = fe->prm.thickness, I = h * h * h / 12.0, rho = fe->prm.mat.prm.rho0;
    const fsi_real Ep = fe->ep, js = fe->prm.rot_inertia_scale;
    for (fsi_idx k = 0; k < bm->n; k++) {
        struct beam_kin b;
        beam_kinematics(fe, w, k, &b);
        const fsi_real l = b.l, L0 = bm->L0[k];
        const fsi_real m = 0.5 * rho * h * L0, J = js * 0.5 * rho * I * L0;
        /* axial: the elongation (mass m/2) on E'A/L0; bending, in the local frame: the mode
         * (w, th, -w, th) with u^T K u = 12 E'I/l^3 (2w + l th)^2 over 2 m w^2 + 2 J th^2, and the
         * mode (0, th, 0, -th) of stiffness 2 E'I/l */
        const fsi_real ax = 2.0 * Ep * h / (L0 * m);
        const fsi_real bA = Ep * I / (l * l * l) * (24.0 / m + 6.0 * l * l / J);
        const fsi_real bB = 2.0 * Ep * I / (l * J);
        /* the shallow-arch term couples them: E'A L0 g g^T with g = (1/L0, deps/dth_0,
         * deps/dth_1) is bounded, split by Young's inequality with the weight sqrt(arch/ax), by
         * the axial part plus arch + sqrt(ax arch), arch = E'A L0 |deps/dth|^2 / J; the axial
         * force adds N L0 d2eps/dth2 (largest eigenvalue 5/30) on the rotations and N / l on the
         * transverse motion */
        const fsi_real d0 = (4 * b.th[0] - b.th[1]) / 30, d1 = (4 * b.th[1] - b.th[0]) / 30;
        const fsi_real arch = Ep * h * L0 * (d0 * d0 + d1 * d1) / J;
        const fsi_real N = fabs(bm->sect[FE_SECT * (size_t)k]);
        const fsi_real geo = N * L0 * (5.0 / 30.0) / J + 2.0 * N / (l * m);
        om2[first + k] = l > 0 ? fmax(ax, fmax(bA, bB)) + arch + sqrt(ax * arch) + geo : INFINITY;
    }
}
