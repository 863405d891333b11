/* SPDX-License-Identifier: MIT
 * materials/material.c - parameter validation, dispatch, Cauchy stress, energies and names for
 * the pointwise constitutive laws of materials/material.h.
 *
 * The stress kernels themselves are static inline in material_impl.h. Energies per reference
 * volume [J/m^3]:
 *   linear elastic  W = lambda/2 tr(eps)^2 + mu eps:eps,  eps = sym(F) - I
 *   SVK             W = lambda/2 tr(E)^2 + mu E:E,         E = (F^T F - I)/2
 *   Neo-Hookean     W = mu/2 (tr C - 3) - mu ln J + lambda/2 (ln J)^2,  C = F^T F, J = det F
 *                   (Ciarlet/Simo compressible form; reduces to Hooke's law for small strain)
 *   J2              W = lambda/2 tr(Ee)^2 + mu Ee:Ee,       Ee = E - Ep (stored elastic energy)
 * For an invalid F (non-finite, or det F <= 0) the energy is NaN, matching the -1 of pk1. */
#include "materials/material.h"

#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "materials/material_impl.h"

static const char *const model_names[FSI_MAT_COUNT] = {
    [FSI_MAT_LINEAR_ELASTIC] = "linear_elastic",
    [FSI_MAT_SVK] = "svk",
    [FSI_MAT_NEOHOOKE] = "neo_hookean",
    [FSI_MAT_J2] = "j2",
};

fsi_err fsi_material_init(const struct fsi_material_params *prm, struct fsi_material *mat)
{
    FSI_CHECK(prm != NULL && mat != NULL, FSI_ERR_ARG, "NULL material parameters or output");
    FSI_CHECK(prm->model >= 0 && prm->model < FSI_MAT_COUNT, FSI_ERR_CONFIG,
              "material model %d unknown", prm->model);
    const char *name = model_names[prm->model];
    FSI_CHECK(isfinite(prm->rho0) && prm->rho0 > 0, FSI_ERR_CONFIG,
              "%s: reference density rho0 %g must be finite and > 0", name, prm->rho0);
    FSI_CHECK(isfinite(prm->young) && prm->young > 0, FSI_ERR_CONFIG,
              "%s: Young's modulus %g must be finite and > 0", name, prm->young);
    FSI_CHECK(isfinite(prm->poisson) && prm->poisson > -1.0 && prm->poisson < 0.5, FSI_ERR_CONFIG,
              "%s: poisson ratio %g outside (-1, 0.5)", name, prm->poisson);
    if (prm->model == FSI_MAT_J2) {
        FSI_CHECK(isfinite(prm->yield) && prm->yield > 0, FSI_ERR_CONFIG,
                  "%s: yield stress %g must be finite and > 0", name, prm->yield);
        FSI_CHECK(isfinite(prm->hardening) && prm->hardening >= 0, FSI_ERR_CONFIG,
                  "%s: hardening modulus %g must be finite and >= 0", name, prm->hardening);
    }

    const fsi_real E = prm->young, nu = prm->poisson;
    mat->prm = *prm;
    mat->lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    mat->mu = E / (2.0 * (1.0 + nu));
    mat->bulk = E / (3.0 * (1.0 - 2.0 * nu));
    mat->c0 = sqrt((mat->bulk + 4.0 * mat->mu / 3.0) / prm->rho0);
    return FSI_OK;
}

int fsi_material_pk1(const struct fsi_material *mat, const fsi_real F[9], fsi_real *hist,
                     fsi_real P[9])
{
    FSI_ASSERT(mat != NULL && F != NULL && P != NULL);
    fsi_real J;
    if (!fsi_material_f_is_valid(F, &J)) {
        fsi_mat_zero(3, P);
        return -1;
    }
    switch (mat->prm.model) {
    case FSI_MAT_LINEAR_ELASTIC:
        fsi_material_pk1_linear(mat, F, P);
        return 0;
    case FSI_MAT_SVK:
        fsi_material_pk1_svk(mat, F, P);
        return 0;
    case FSI_MAT_NEOHOOKE:
        fsi_material_pk1_neohooke(mat, F, J, P);
        return 0;
    case FSI_MAT_J2:
        /* hist is required; a NULL hist (a caller bug) is treated as virgin, uncommitted. */
        FSI_ASSERT(hist != NULL);
        fsi_material_pk1_j2(mat, F, hist, P);
        return 0;
    default:
        FSI_ASSERT(0 && "material not initialised by fsi_material_init");
        fsi_mat_zero(3, P);
        return -1;
    }
}

void fsi_material_cauchy(const fsi_real F[9], const fsi_real P[9], fsi_real sigma[9])
{
    /* sigma = J^-1 P F^T; zero when F is invalid (the stress is then meaningless). */
    fsi_real J;
    if (!fsi_material_f_is_valid(F, &J)) {
        fsi_mat_zero(3, sigma);
        return;
    }
    fsi_mat_mult(3, P, F, sigma);
    const fsi_real s = 1.0 / J;
    for (int k = 0; k < 9; k++) {
        sigma[k] *= s;
    }
}

fsi_real fsi_material_energy(const struct fsi_material *mat, const fsi_real F[9],
                             const fsi_real *hist)
{
    FSI_ASSERT(mat != NULL && F != NULL);
    fsi_real J, E[9];
    if (!fsi_material_f_is_valid(F, &J)) {
        return NAN;
    }
    switch (mat->prm.model) {
    case FSI_MAT_LINEAR_ELASTIC:
        fsi_material_small_strain(F, E);
        return fsi_material_hooke_energy(mat->lambda, mat->mu, E);
    case FSI_MAT_SVK:
        fsi_material_green(F, E);
        return fsi_material_hooke_energy(mat->lambda, mat->mu, E);
    case FSI_MAT_NEOHOOKE: {
        fsi_real trc = 0;
        for (int k = 0; k < 9; k++) {
            trc += F[k] * F[k]; /* tr(F^T F) */
        }
        const fsi_real lnj = log(J);
        return 0.5 * mat->mu * (trc - 3.0) - mat->mu * lnj + 0.5 * mat->lambda * lnj * lnj;
    }
    case FSI_MAT_J2: {
        fsi_real Ep[9];
        fsi_material_green(F, E);
        fsi_material_hist_ep(hist, Ep);
        for (int k = 0; k < 9; k++) {
            E[k] -= Ep[k];
        }
        return fsi_material_hooke_energy(mat->lambda, mat->mu, E);
    }
    default:
        FSI_ASSERT(0 && "material not initialised by fsi_material_init");
        return NAN;
    }
}

const char *fsi_material_name(int model)
{
    if (model < 0 || model >= FSI_MAT_COUNT) {
        return "unknown";
    }
    return model_names[model];
}

int fsi_material_from_name(const char *name)
{
    if (name == NULL) {
        return -1;
    }
    for (int m = 0; m < FSI_MAT_COUNT; m++) {
        if (strcmp(name, model_names[m]) == 0) {
            return m;
        }
    }
    return -1;
}
