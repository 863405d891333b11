/* SPDX-License-Identifier: MIT
 * materials/material.h - pointwise constitutive laws shared by the TLSPH and UL solids.
 *
 * Every law works on full 3x3 tensors (row-major): plane strain passes F with F[2][2] = 1 and
 * zero out-of-plane shear, and gets the out-of-plane stress back for output. Laws return the
 * first Piola-Kirchhoff stress P (force per reference area) from the deformation gradient F.
 * Units SI (Pa). History variables (plasticity) live in caller-owned per-particle arrays of
 * FSI_MAT_NHIST reals, zero-initialised. */
#ifndef FSI_MATERIAL_H
#define FSI_MATERIAL_H
#include "core/err.h"
#include "core/types.h"

enum fsi_material_model {
    FSI_MAT_LINEAR_ELASTIC = 0, /* small strain: P = sigma = lambda tr(eps) I + 2 mu eps,
                                   eps = sym(F) - I. Not frame invariant: small rotations only. */
    FSI_MAT_SVK = 1,            /* St Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, P = F S */
    FSI_MAT_NEOHOOKE = 2,       /* compressible Neo-Hookean (see material.c for the energy) */
    FSI_MAT_J2 = 3,             /* J2 plasticity, linear isotropic hardening, additive split of
                                   the Green-Lagrange strain E = Ee + Ep, S = C:(E - Ep) */
    FSI_MAT_COUNT
};

/* Plastic history per particle: Ep (6, Voigt order xx yy zz yz xz xy) + equivalent plastic
 * strain alpha. */
#define FSI_MAT_NHIST 7

struct fsi_material_params {
    int model;          /* enum fsi_material_model */
    fsi_real rho0;      /* reference density [kg/m^3], > 0 */
    fsi_real young;     /* E [Pa], > 0 */
    fsi_real poisson;   /* nu, in (-1, 0.5) */
    fsi_real yield;     /* initial yield stress [Pa] (J2 only), > 0 */
    fsi_real hardening; /* linear isotropic hardening modulus H [Pa] (J2 only), >= 0 */
};

struct fsi_material {
    struct fsi_material_params prm;
    fsi_real lambda, mu, bulk; /* Lame constants and bulk modulus [Pa] */
    fsi_real c0;               /* P-wave speed sqrt((K + 4 mu/3) / rho0) [m/s] */
};

/** Validate @p prm and fill @p mat with derived constants; FSI_ERR_CONFIG naming the bad value. */
fsi_err fsi_material_init(const struct fsi_material_params *prm, struct fsi_material *mat);

/** PK1 stress P (3x3) from F (3x3). @p hist: FSI_MAT_NHIST reals, updated in place (J2), may be
 *  NULL for elastic laws. Returns 0, or -1 if det F <= 0 (P is then set to zero). */
int fsi_material_pk1(const struct fsi_material *mat, const fsi_real F[9], fsi_real *hist,
                     fsi_real P[9]);

/** Cauchy stress sigma = P F^T / det F (3x3). */
void fsi_material_cauchy(const fsi_real F[9], const fsi_real P[9], fsi_real sigma[9]);

/** Strain energy density per reference volume [J/m^3] for the elastic part of the state
 *  (for J2, the stored elastic energy 1/2 (E-Ep):C:(E-Ep)). */
fsi_real fsi_material_energy(const struct fsi_material *mat, const fsi_real F[9],
                             const fsi_real *hist);

/* --- The plane-strain fibre: the section update of a beam that stands for a plate ---------------
 *
 * A fibre of a plate in cylindrical bending (a 2D beam of unit depth, in its co-rotated frame,
 * so small strain): axial strain eps = eps_xx given, no stress through the thickness
 * (sigma_yy = 0), no strain out of the plane (eps_zz = 0), no shear. Elastic laws (linear,
 * SVK, Neo-Hookean, all Hooke's law at small strain) give sigma_xx = E/(1 - nu^2) eps,
 * sigma_zz = nu sigma_xx. J2 is the small-strain form of the law above (additive split
 * eps = eps_e + eps_p, the same yield function and hardening), with the radial return done in
 * 3D at every trial eps_yy and a safeguarded Newton iteration on eps_yy for sigma_yy = 0. The
 * history is FSI_MAT_NHIST reals per fibre in the layout above (eps_p xx yy zz, zero shear, then
 * alpha), zero-initialised; every call commits the step, as fsi_material_pk1 does. */

/** Fibre stresses @p sig = (sigma_xx, sigma_zz) [Pa] from the axial strain @p eps; @p hist
 *  (elastic laws: may be NULL) is updated in place. Returns 0, or -1 if @p eps is not finite or
 *  the iteration failed (sig is then zero and hist untouched). */
int fsi_material_fibre(const struct fsi_material *mat, fsi_real eps, fsi_real *hist,
                       fsi_real sig[2]);

/** Stored elastic energy per volume [J/m^3] of a fibre at stresses @p sig (sigma_yy = 0):
 *  (sigma_xx^2 + sigma_zz^2 - 2 nu sigma_xx sigma_zz) / (2 E). */
fsi_real fsi_material_fibre_energy(const struct fsi_material *mat, const fsi_real sig[2]);

/** Name of a model as used in decks ("linear_elastic", "svk", "neo_hookean", "j2"). */
const char *fsi_material_name(int model);
/** Model from its deck name, or -1. */
int fsi_material_from_name(const char *name);

#endif /* FSI_MATERIAL_H */
