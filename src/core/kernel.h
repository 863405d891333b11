/* SPDX-License-Identifier: MIT
 * core/kernel.h - SPH smoothing kernels W(r, h) and dW/dr, support radius 2h.
 *
 * Cubic B-spline (Monaghan & Lattanzio 1985, the seed paper's kernel):
 *   W = C / h^d * { 1 - 3/2 q^2 + 3/4 q^3   (0 <= q < 1)
 *                 { 1/4 (2 - q)^3            (1 <= q < 2),    q = r/h,
 *   C = 2/3, 10/(7 pi), 1/pi in 1, 2, 3 dimensions.
 * Wendland C2 (Wendland 1995) with the same support 2h:
 *   W = a_d (1 - q/2)^4 (1 + 2q),  a_d = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
 * All functions are static inline so that a loop with constant dim and kind folds them. */
#ifndef FSI_KERNEL_H
#define FSI_KERNEL_H
#include <math.h>

#include "core/types.h"

enum fsi_kernel_kind { FSI_KERNEL_CUBIC = 0, FSI_KERNEL_WENDLAND_C2 = 1 };

struct fsi_kernel {
    int kind;      /* enum fsi_kernel_kind */
    int dim;       /* 2 or 3 */
    fsi_real h;    /* smoothing length [m] */
    fsi_real norm; /* the dimensional constant divided by h^dim [1/m^dim] */
};

#define FSI_KERNEL_SUPPORT 2.0 /* support radius in units of h */

static inline struct fsi_kernel fsi_kernel_make(int kind, int dim, fsi_real h)
{
    const fsi_real pi = 3.14159265358979323846;
    struct fsi_kernel k = {kind, dim, h, 0};
    fsi_real hd = dim == 2 ? h * h : h * h * h;
    if (kind == FSI_KERNEL_CUBIC) {
        k.norm = (dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi) / hd;
    } else {
        k.norm = (dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi)) / hd;
    }
    return k;
}

static inline fsi_real fsi_cubic_w(fsi_real q)
{
    if (q < 1.0) {
        return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    }
    if (q < 2.0) {
        fsi_real t = 2.0 - q;
        return 0.25 * t * t * t;
    }
    return 0.0;
}

/* d/dq of the cubic shape. */
static inline fsi_real fsi_cubic_dwdq(fsi_real q)
{
    if (q < 1.0) {
        return -3.0 * q + 2.25 * q * q;
    }
    if (q < 2.0) {
        fsi_real t = 2.0 - q;
        return -0.75 * t * t;
    }
    return 0.0;
}

static inline fsi_real fsi_wendland_w(fsi_real q)
{
    if (q >= 2.0) {
        return 0.0;
    }
    fsi_real t = 1.0 - 0.5 * q;
    fsi_real t2 = t * t;
    return t2 * t2 * (1.0 + 2.0 * q);
}

static inline fsi_real fsi_wendland_dwdq(fsi_real q)
{
    if (q >= 2.0) {
        return 0.0;
    }
    fsi_real t = 1.0 - 0.5 * q;
    return -5.0 * q * t * t * t;
}

/** W(r) [1/m^dim]. */
static inline fsi_real fsi_kernel_w(const struct fsi_kernel *k, fsi_real r)
{
    fsi_real q = r / k->h;
    return k->norm * (k->kind == FSI_KERNEL_CUBIC ? fsi_cubic_w(q) : fsi_wendland_w(q));
}

/** dW/dr [1/m^(dim+1)]; the gradient with respect to the argument R is dW/dr * R / r. */
static inline fsi_real fsi_kernel_dwdr(const struct fsi_kernel *k, fsi_real r)
{
    fsi_real q = r / k->h;
    return k->norm / k->h *
           (k->kind == FSI_KERNEL_CUBIC ? fsi_cubic_dwdq(q) : fsi_wendland_dwdq(q));
}

/** Support radius [m]. */
static inline fsi_real fsi_kernel_support(const struct fsi_kernel *k)
{
    return FSI_KERNEL_SUPPORT * k->h;
}

#endif /* FSI_KERNEL_H */
