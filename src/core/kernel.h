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

/* The shapes below are the q-dependent factors, each written once; fsi_kernel_w/dwdr multiply
 * them by the norm. The scaled forms (a factor s multiplied first) are for the pair loops that
 * fold their constant norms in, f = W'(r)/r = (norm/h^2) w'(q)/q: the order of the products is
 * part of each caller's numbers. Wendland's clamp (1 - q/2)^+ is exact and free of branches
 * (u + |u| is 2u or 0 exactly): a compiler must not speculate a conditional floating-point
 * expression, and a branch on a pair quantity near the support's edge is mispredicted about
 * every other pair. */

/** The cubic shape w(q): 0 from q = 2 on. */
static inline fsi_real fsi_cubic_w(fsi_real q)
{
    const fsi_real t = 2.0 - q;
    const fsi_real outer = q < 2.0 ? 0.25 * t * t * t : 0.0;
    return q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : outer;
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

/** s w'(q)/q of the cubic (finite at q = 0: -3 s), 0 from q = 2 on. */
static inline fsi_real fsi_cubic_sfq(fsi_real s, fsi_real q)
{
    if (q < 1.0) {
        return s * (-3.0 + 2.25 * q);
    }
    const fsi_real t = 2.0 - q;
    return q < 2.0 ? -0.75 * s * t * t / q : 0.0;
}

/* Wendland C2 below uses t2 = 2 (1 - q/2)^+ = u + |u|, u = 1 - q/2 (one product fewer than
 * (1 - q/2)^+ itself); the powers of 2 that it carries are exact, so the values are those of
 * the plain forms in the comments bit for bit. */

/** s w(q) of Wendland C2, s (1 - q/2)^4 (1 + 2q), s multiplied first; 0 from q = 2 on. */
static inline fsi_real fsi_wendland_sw(fsi_real s, fsi_real q)
{
    const fsi_real u = 1.0 - 0.5 * q, t2 = u + fabs(u), t4 = t2 * t2 * (t2 * t2);
    return 0.0625 * s * t4 * (1.0 + 2.0 * q); /* s t^4 (1 + 2q), t = t2/2 */
}

/** s w'(q)/q of Wendland C2, -5 s (1 - q/2)^3, (-5 s) multiplied first (no division, finite at
 * q = 0); 0 from q = 2 on. */
static inline fsi_real fsi_wendland_sfq(fsi_real s, fsi_real q)
{
    const fsi_real u = 1.0 - 0.5 * q, t2 = u + fabs(u);
    return -0.625 * s * t2 * t2 * t2; /* -5 s t t t, t = t2/2 */
}

/** The Wendland C2 shape w(q). */
static inline fsi_real fsi_wendland_w(fsi_real q)
{
    return fsi_wendland_sw(1.0, q);
}

/** d/dq of the Wendland C2 shape: q (w'(q)/q). */
static inline fsi_real fsi_wendland_dwdq(fsi_real q)
{
    if (q >= 2.0) {
        return 0.0;
    }
    return fsi_wendland_sfq(q, q);
}

/** s w(q) of kernel @p kind (enum fsi_kernel_kind; a constant in a per-kind loop folds it). */
static inline fsi_real fsi_kernel_shape_sw(int kind, fsi_real s, fsi_real q)
{
    return kind == FSI_KERNEL_WENDLAND_C2 ? fsi_wendland_sw(s, q) : s * fsi_cubic_w(q);
}

/** s w'(q)/q of kernel @p kind: with s = norm/h^2 this is f(r) = W'(r)/r, so that
 * grad_i W_ij = f (x_i - x_j); finite at r = 0. */
static inline fsi_real fsi_kernel_shape_sfq(int kind, fsi_real s, fsi_real q)
{
    return kind == FSI_KERNEL_WENDLAND_C2 ? fsi_wendland_sfq(s, q) : fsi_cubic_sfq(s, q);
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
