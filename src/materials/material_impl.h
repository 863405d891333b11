/* SPDX-License-Identifier: MIT
 * materials/material_impl.h - private pointwise stress kernels behind materials/material.h.
 *
 * One static inline function per model, on full 3x3 row-major tensors, so that a solver kernel
 * that has chosen its model outside the particle loop can call the law directly instead of going
 * through the switch in fsi_material_pk1(). The kernels assume a valid F (finite, det F > 0);
 * fsi_material_f_is_valid() is the check that fsi_material_pk1() applies first. Units SI (Pa). */
#ifndef FSI_MATERIAL_IMPL_H
#define FSI_MATERIAL_IMPL_H
#include <math.h>

#include "core/tensor.h"
#include "materials/material.h"

/* Offsets into the per-particle history array (FSI_MAT_NHIST reals). */
#define FSI_MAT_HIST_EP 0    /* plastic Green-Lagrange strain, Voigt xx yy zz yz xz xy (tensor) */
#define FSI_MAT_HIST_ALPHA 6 /* equivalent plastic strain alpha = int sqrt(2/3 dEp:dEp) */

/** Row-major index of Voigt slot @p v (xx yy zz yz xz xy): the upper-triangle entry. */
static inline int fsi_material_voigt_rc(int v)
{
    static const int rc[6] = {0, 4, 8, 5, 2, 1};
    return rc[v];
}

/** Row-major index of the transpose of Voigt slot @p v (lower-triangle entry). */
static inline int fsi_material_voigt_cr(int v)
{
    static const int cr[6] = {0, 4, 8, 7, 6, 3};
    return cr[v];
}

/** True if every entry of F is finite and det F is positive and finite; stores det F in @p J. */
static inline bool fsi_material_f_is_valid(const fsi_real F[9], fsi_real *J)
{
    for (int k = 0; k < 9; k++) {
        if (!isfinite(F[k])) {
            *J = 0;
            return false;
        }
    }
    *J = fsi_mat_det(3, F);
    return isfinite(*J) && *J > 0;
}

/** Green-Lagrange strain E = (F^T F - I) / 2. */
static inline void fsi_material_green(const fsi_real F[9], fsi_real E[9])
{
    fsi_mat_tmul(3, F, F, E);
    for (int k = 0; k < 9; k++) {
        E[k] *= 0.5;
    }
    for (int d = 0; d < 3; d++) {
        E[d * 4] -= 0.5;
    }
}

/** Isotropic linear law S = lambda tr(E) I + 2 mu E on a symmetric strain E. */
static inline void fsi_material_hooke(fsi_real lambda, fsi_real mu, const fsi_real E[9],
                                      fsi_real S[9])
{
    const fsi_real lt = lambda * (E[0] + E[4] + E[8]);
    for (int k = 0; k < 9; k++) {
        S[k] = 2.0 * mu * E[k];
    }
    for (int d = 0; d < 3; d++) {
        S[d * 4] += lt;
    }
}

/** Quadratic energy lambda/2 tr(E)^2 + mu E:E of a symmetric strain E [J/m^3]. */
static inline fsi_real fsi_material_hooke_energy(fsi_real lambda, fsi_real mu, const fsi_real E[9])
{
    const fsi_real tr = E[0] + E[4] + E[8];
    fsi_real ee = 0;
    for (int k = 0; k < 9; k++) {
        ee += E[k] * E[k];
    }
    return 0.5 * lambda * tr * tr + mu * ee;
}

/** Small-strain tensor eps = (F + F^T)/2 - I. */
static inline void fsi_material_small_strain(const fsi_real F[9], fsi_real eps[9])
{
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            eps[r * 3 + c] = 0.5 * (F[r * 3 + c] + F[c * 3 + r]) - (r == c);
        }
    }
}

/** Linear elastic: P = sigma = lambda tr(eps) I + 2 mu eps. Not frame invariant. */
static inline void fsi_material_pk1_linear(const struct fsi_material *mat, const fsi_real F[9],
                                           fsi_real P[9])
{
    fsi_real eps[9];
    fsi_material_small_strain(F, eps);
    fsi_material_hooke(mat->lambda, mat->mu, eps, P);
}

/** St Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, P = F S. */
static inline void fsi_material_pk1_svk(const struct fsi_material *mat, const fsi_real F[9],
                                        fsi_real P[9])
{
    fsi_real E[9], S[9];
    fsi_material_green(F, E);
    fsi_material_hooke(mat->lambda, mat->mu, E, S);
    fsi_mat_mul(3, F, S, P);
}

/** Compressible Neo-Hookean, W = mu/2 (tr C - 3) - mu ln J + lambda/2 (ln J)^2:
 *  S = mu (I - C^-1) + lambda ln J C^-1, so P = F S = mu (F - F^-T) + lambda ln J F^-T.
 *  @p J = det F > 0. */
static inline void fsi_material_pk1_neohooke(const struct fsi_material *mat, const fsi_real F[9],
                                             fsi_real J, fsi_real P[9])
{
    fsi_real Finv[9];
    fsi_mat_inv(3, F, Finv);
    const fsi_real mu = mat->mu;
    const fsi_real c = mat->lambda * log(J) - mu;
    for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
            P[r * 3 + s] = mu * F[r * 3 + s] + c * Finv[s * 3 + r]; /* F^-T[r][s] = F^-1[s][r] */
        }
    }
}

/** Plastic Green-Lagrange strain Ep (3x3) from the history array (NULL: virgin material). */
static inline void fsi_material_hist_ep(const fsi_real *hist, fsi_real Ep[9])
{
    fsi_mat_zero(3, Ep);
    if (hist == NULL) {
        return;
    }
    for (int v = 0; v < 6; v++) {
        Ep[fsi_material_voigt_rc(v)] = hist[FSI_MAT_HIST_EP + v];
        Ep[fsi_material_voigt_cr(v)] = hist[FSI_MAT_HIST_EP + v];
    }
}

/** J2 plasticity with linear isotropic hardening on the additive split E = Ee + Ep.
 *
 *  Trial S = C:(E - Ep_n), s = dev S, q = sqrt(3/2) |s|, f = q - (yield + H alpha_n).
 *  If f > 0 (radial return, exact for the linear law): dgamma = f / (3 mu + H), n = s / |s|,
 *  Ep = Ep_n + sqrt(3/2) dgamma n, alpha = alpha_n + dgamma, s <- (1 - 3 mu dgamma / q) s, so
 *  that the returned q equals yield + H alpha. P = F S. @p hist is updated in place: every call
 *  commits a step from the state stored there. */
static inline void fsi_material_pk1_j2(const struct fsi_material *mat, const fsi_real F[9],
                                       fsi_real *hist, fsi_real P[9])
{
    const fsi_real mu = mat->mu, H = mat->prm.hardening;
    fsi_real E[9], Ep[9], S[9];
    fsi_material_green(F, E);
    fsi_material_hist_ep(hist, Ep);
    for (int k = 0; k < 9; k++) {
        E[k] -= Ep[k]; /* elastic part Ee */
    }
    fsi_material_hooke(mat->lambda, mu, E, S);

    const fsi_real p = (S[0] + S[4] + S[8]) / 3.0;
    fsi_real s[9], ss = 0;
    for (int k = 0; k < 9; k++) {
        s[k] = S[k];
    }
    for (int d = 0; d < 3; d++) {
        s[d * 4] -= p;
    }
    for (int k = 0; k < 9; k++) {
        ss += s[k] * s[k];
    }
    const fsi_real snorm = sqrt(ss);
    const fsi_real q = sqrt(1.5) * snorm;
    const fsi_real alpha = hist != NULL ? hist[FSI_MAT_HIST_ALPHA] : 0.0;
    const fsi_real f = q - (mat->prm.yield + H * alpha);

    if (f > 0) { /* q >= f > 0, so snorm > 0 */
        const fsi_real dgamma = f / (3.0 * mu + H);
        if (hist != NULL) {
            const fsi_real c = sqrt(1.5) * dgamma / snorm; /* dEp = c s */
            for (int v = 0; v < 6; v++) {
                hist[FSI_MAT_HIST_EP + v] += c * s[fsi_material_voigt_rc(v)];
            }
            hist[FSI_MAT_HIST_ALPHA] = alpha + dgamma;
        }
        const fsi_real scale = 1.0 - 3.0 * mu * dgamma / q;
        for (int k = 0; k < 9; k++) {
            S[k] = scale * s[k];
        }
        for (int d = 0; d < 3; d++) {
            S[d * 4] += p;
        }
    }
    fsi_mat_mul(3, F, S, P);
}

#endif /* FSI_MATERIAL_IMPL_H */
