/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_eos.h - Tait equation of state for the weakly-compressible fluid (pointwise).
 *
 *   p(rho) = B ((rho/rho0)^gamma - 1) + p_b,   B = rho0 c0^2 / gamma          (Tait; Monaghan 1994)
 *
 * so that c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1) equals c0^2 at rho0. p_b >= 0 is a constant
 * background pressure (it changes no pressure gradient, only the reference level). Also the
 * inverse rho(p), the specific internal energy e(rho) = int_rho0^rho p/rho'^2 drho' (so that
 * d/dt sum m e = sum m p/rho^2 drho/dt, the work term of the continuity equation) and the exact
 * hydrostatic density under gravity g at a depth below a free surface where p = p_b. SI units.
 * All functions are static inline so the stage loops fold them; p(rho) takes an integer gamma
 * (7 by default) by repeated squaring rather than pow (same value to a few ulp, ~4x cheaper). */
#ifndef FSI_WCSPH_EOS_H
#define FSI_WCSPH_EOS_H
#include <math.h>

#include "core/types.h"

/* The inverse EOS clamps (p - p_b)/B + 1 at this floor: an extrapolated wall pressure far below
 * -B (strong tension) still gives a positive density (rho >= rho0 * 1e-6^(1/gamma)). */
#define FSI_WCSPH_EOS_MIN_BASE 1e-6

struct fsi_wcsph_eos {
    fsi_real rho0;  /* reference density [kg/m^3] */
    fsi_real c0;    /* reference sound speed [m/s] */
    fsi_real gamma; /* Tait exponent (>= 1) */
    fsi_real p_b;   /* background pressure [Pa] */
    fsi_real B;     /* rho0 c0^2 / gamma [Pa] */
    int n_gamma;    /* gamma when it is an integer in [1, 16] (7 by default), else 0 */
};

static inline struct fsi_wcsph_eos fsi_wcsph_eos_make(fsi_real rho0, fsi_real c0, fsi_real gamma,
                                                      fsi_real p_b)
{
    const int n = gamma >= 1 && gamma <= 16 && gamma == floor(gamma) ? (int)gamma : 0;
    struct fsi_wcsph_eos e = {rho0, c0, gamma, p_b, rho0 * c0 * c0 / gamma, n};
    return e;
}

/** s^n for n >= 1 by repeated squaring (within a few ulp of pow, several times faster). */
static inline fsi_real fsi_wcsph_eos_ipow(fsi_real s, int n)
{
    fsi_real r = 1.0;
    for (;;) {
        if (n & 1) {
            r *= s;
        }
        n >>= 1;
        if (n == 0) {
            return r;
        }
        s *= s;
    }
}

/** p(rho) [Pa]. */
static inline fsi_real fsi_wcsph_eos_pressure(const struct fsi_wcsph_eos *e, fsi_real rho)
{
    const fsi_real s = rho / e->rho0;
    const fsi_real sg = e->n_gamma > 0 ? fsi_wcsph_eos_ipow(s, e->n_gamma) : pow(s, e->gamma);
    return e->B * (sg - 1.0) + e->p_b;
}

/** rho(p) [kg/m^3], the inverse of fsi_wcsph_eos_pressure (clamped, see above). */
static inline fsi_real fsi_wcsph_eos_density(const struct fsi_wcsph_eos *e, fsi_real p)
{
    fsi_real base = (p - e->p_b) / e->B + 1.0;
    base = base > FSI_WCSPH_EOS_MIN_BASE ? base : FSI_WCSPH_EOS_MIN_BASE;
    return e->rho0 * pow(base, 1.0 / e->gamma);
}

/** Sound speed c(rho) = sqrt(dp/drho) [m/s]. */
static inline fsi_real fsi_wcsph_eos_sound_speed(const struct fsi_wcsph_eos *e, fsi_real rho)
{
    return e->c0 * pow(rho / e->rho0, 0.5 * (e->gamma - 1.0));
}

/** Specific internal energy e(rho) = int_rho0^rho p / rho'^2 drho' [J/kg]:
 *  B/(rho0 (gamma-1)) ((rho/rho0)^(gamma-1) - 1) + (p_b - B)(1/rho0 - 1/rho),
 *  with B/rho0 ln(rho/rho0) for the first term when gamma = 1. */
static inline fsi_real fsi_wcsph_eos_energy(const struct fsi_wcsph_eos *e, fsi_real rho)
{
    const fsi_real s = rho / e->rho0;
    const fsi_real first =
        e->gamma > 1.0 ? e->B / (e->rho0 * (e->gamma - 1.0)) * (pow(s, e->gamma - 1.0) - 1.0)
                       : e->B / e->rho0 * log(s);
    return first + (e->p_b - e->B) * (1.0 / e->rho0 - 1.0 / rho);
}

/** Density at @p depth [m] below a free surface (p = p_b there) in a fluid at rest under gravity
 *  of magnitude @p g [m/s^2]: the solution of dp/dz = rho(p) g with the Tait EOS,
 *  rho = rho0 (1 + (gamma-1)/gamma rho0 g depth / B)^(1/(gamma-1))  (rho0 exp(rho0 g depth/B)
 *  when gamma = 1). Its pressure is close to, and slightly above, p_b + rho0 g depth. */
static inline fsi_real fsi_wcsph_eos_hydrostatic_density(const struct fsi_wcsph_eos *e, fsi_real g,
                                                         fsi_real depth)
{
    const fsi_real s = e->rho0 * g * depth / e->B;
    if (e->gamma > 1.0) {
        return e->rho0 * pow(1.0 + (e->gamma - 1.0) / e->gamma * s, 1.0 / (e->gamma - 1.0));
    }
    return e->rho0 * exp(s);
}

#endif /* FSI_WCSPH_EOS_H */
