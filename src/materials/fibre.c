/* SPDX-License-Identifier: MIT
 * materials/fibre.c - the plane-strain fibre of materials/material.h: the section update of a
 * beam standing for a plate in cylindrical bending (sigma_yy = 0, eps_zz = 0, no shear).
 *
 * J2 (small strain, eps = eps_e + eps_p, sigma = lambda tr(eps_e) I + 2 mu eps_e):
 *   1. for a trial through-thickness strain e = eps_yy, the 3D radial return of the law in
 *      material_impl.h on the diagonal strain (eps, e, 0): q = sqrt(3/2) |dev sigma_tr|,
 *      f = q - (sigma_y + H alpha_n), dgamma = f / (3 mu + H), n = s / |s|;
 *   2. sigma_yy(e) is increasing in e, with slope C_yyyy between K and lambda + 2 mu (the
 *      algorithmic tangent K + 4/3 mu theta - 2 mu theta_bar n_yy^2, theta = 1 - 3 mu dgamma / q,
 *      theta_bar = 1/(1 + H/(3 mu)) - (1 - theta); Simo & Hughes, Computational Inelasticity,
 *      box 3.2), so the root lies within |sigma_yy(e0)| / K of any e0: Newton on that bracket,
 *      bisecting whenever a step leaves it;
 *   3. the return at the root is committed to the history. */
#include <math.h>

#include "materials/material.h"
#include "materials/material_impl.h"

/* The return at through-thickness strain e: diagonal stresses s3 (xx yy zz), the plastic
 * increment deps (xx yy zz) and dalpha, and dsigma_yy/de. */
struct fibre_trial {
    fsi_real s3[3], deps[3], dalpha, slope;
};

static void fibre_return(const struct fsi_material *mat, fsi_real eps, fsi_real e,
                         const fsi_real *hist, struct fibre_trial *t)
{
    const fsi_real lam = mat->lambda, mu = mat->mu, H = mat->prm.hardening;
    const fsi_real ee[3] = {eps - hist[FSI_MAT_HIST_EP], e - hist[FSI_MAT_HIST_EP + 1],
                            -hist[FSI_MAT_HIST_EP + 2]};
    const fsi_real tr = ee[0] + ee[1] + ee[2];
    fsi_real s[3], ss = 0;
    for (int d = 0; d < 3; d++) {
        t->s3[d] = lam * tr + 2.0 * mu * ee[d];
    }
    const fsi_real p = (t->s3[0] + t->s3[1] + t->s3[2]) / 3.0;
    for (int d = 0; d < 3; d++) {
        s[d] = t->s3[d] - p;
        ss += s[d] * s[d];
    }
    const fsi_real snorm = sqrt(ss), q = sqrt(1.5) * snorm;
    const fsi_real f = q - (mat->prm.yield + H * hist[FSI_MAT_HIST_ALPHA]);
    t->dalpha = 0;
    t->slope = lam + 2.0 * mu;
    for (int d = 0; d < 3; d++) {
        t->deps[d] = 0;
    }
    if (f <= 0) {
        return;
    }
    const fsi_real dgamma = f / (3.0 * mu + H);
    const fsi_real theta = 1.0 - 3.0 * mu * dgamma / q;
    const fsi_real theta_bar = 1.0 / (1.0 + H / (3.0 * mu)) - (1.0 - theta);
    const fsi_real n_yy = s[1] / snorm;
    for (int d = 0; d < 3; d++) {
        const fsi_real n = s[d] / snorm;
        t->deps[d] = sqrt(1.5) * dgamma * n;
        t->s3[d] = p + theta * s[d];
    }
    t->dalpha = dgamma;
    t->slope = mat->bulk + 4.0 / 3.0 * mu * theta - 2.0 * mu * theta_bar * n_yy * n_yy;
}

/* J2 fibre: the root of sigma_yy(e) = 0 and its commit. */
static int fibre_j2(const struct fsi_material *mat, fsi_real eps, fsi_real *hist, fsi_real sig[2])
{
    const fsi_real lam = mat->lambda, mu = mat->mu, K = mat->bulk;
    const fsi_real *ep = hist + FSI_MAT_HIST_EP;
    /* the elastic guess: sigma_yy = 0 with the current plastic strain */
    fsi_real e = ep[1] - lam * (eps - ep[0] - ep[2]) / (lam + 2.0 * mu);
    struct fibre_trial t;
    fibre_return(mat, eps, e, hist, &t);
    const fsi_real scale = fabs(t.s3[0]) + mat->prm.yield;
    fsi_real lo = e, hi = e;
    if (t.s3[1] > 0) {
        lo = e - t.s3[1] / K;
    } else {
        hi = e - t.s3[1] / K;
    }
    int it = 0;
    for (; it < 100 && fabs(t.s3[1]) > 1e-13 * scale; it++) {
        if (t.s3[1] > 0) {
            hi = e;
        } else {
            lo = e;
        }
        fsi_real next = e - t.s3[1] / t.slope;
        if (!(next > lo && next < hi)) {
            next = 0.5 * (lo + hi);
        }
        if (next == e) {
            break; /* the bracket is one ulp wide */
        }
        e = next;
        fibre_return(mat, eps, e, hist, &t);
    }
    if (it == 100 || !isfinite(t.s3[0])) {
        sig[0] = sig[1] = 0;
        return -1;
    }
    for (int d = 0; d < 3; d++) {
        hist[FSI_MAT_HIST_EP + d] += t.deps[d];
    }
    hist[FSI_MAT_HIST_ALPHA] += t.dalpha;
    sig[0] = t.s3[0];
    sig[1] = t.s3[2];
    return 0;
}

int fsi_material_fibre(const struct fsi_material *mat, fsi_real eps, fsi_real *hist,
                       fsi_real sig[2])
{
    FSI_ASSERT(mat != NULL && sig != NULL);
    if (!isfinite(eps)) {
        sig[0] = sig[1] = 0;
        return -1;
    }
    if (mat->prm.model == FSI_MAT_J2) {
        FSI_ASSERT(hist != NULL);
        return fibre_j2(mat, eps, hist, sig);
    }
    const fsi_real E = mat->prm.young, nu = mat->prm.poisson;
    sig[0] = E / (1.0 - nu * nu) * eps;
    sig[1] = nu * sig[0];
    return 0;
}

fsi_real fsi_material_fibre_energy(const struct fsi_material *mat, const fsi_real sig[2])
{
    const fsi_real E = mat->prm.young, nu = mat->prm.poisson;
    return (sig[0] * sig[0] + sig[1] * sig[1] - 2.0 * nu * sig[0] * sig[1]) / (2.0 * E);
}
