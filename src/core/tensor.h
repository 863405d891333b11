/* SPDX-License-Identifier: MIT
 * core/tensor.h - small dense tensors, row-major, a[r*dim + c]. Helpers take the dimension as an
 * argument; called with a compile-time constant inside a per-dimension kernel they unroll. */
#ifndef FSI_TENSOR_H
#define FSI_TENSOR_H
#include <math.h>
#include <stdbool.h>

#include "core/types.h"

static inline void fsi_mat_zero(int dim, fsi_real *a)
{
    for (int k = 0; k < dim * dim; k++) {
        a[k] = 0;
    }
}

static inline void fsi_mat_identity(int dim, fsi_real *a)
{
    for (int r = 0; r < dim; r++) {
        for (int c = 0; c < dim; c++) {
            a[r * dim + c] = r == c;
        }
    }
}

/* c = a b */
static inline void fsi_mat_mul(int dim, const fsi_real *a, const fsi_real *b, fsi_real *c)
{
    for (int r = 0; r < dim; r++) {
        for (int s = 0; s < dim; s++) {
            fsi_real acc = 0;
            for (int k = 0; k < dim; k++) {
                acc += a[r * dim + k] * b[k * dim + s];
            }
            c[r * dim + s] = acc;
        }
    }
}

/* c = a^T b */
static inline void fsi_mat_tmul(int dim, const fsi_real *a, const fsi_real *b, fsi_real *c)
{
    for (int r = 0; r < dim; r++) {
        for (int s = 0; s < dim; s++) {
            fsi_real acc = 0;
            for (int k = 0; k < dim; k++) {
                acc += a[k * dim + r] * b[k * dim + s];
            }
            c[r * dim + s] = acc;
        }
    }
}

/* c = a b^T */
static inline void fsi_mat_mult(int dim, const fsi_real *a, const fsi_real *b, fsi_real *c)
{
    for (int r = 0; r < dim; r++) {
        for (int s = 0; s < dim; s++) {
            fsi_real acc = 0;
            for (int k = 0; k < dim; k++) {
                acc += a[r * dim + k] * b[s * dim + k];
            }
            c[r * dim + s] = acc;
        }
    }
}

/* y = a x */
static inline void fsi_mat_vec(int dim, const fsi_real *a, const fsi_real *x, fsi_real *y)
{
    for (int r = 0; r < dim; r++) {
        fsi_real acc = 0;
        for (int k = 0; k < dim; k++) {
            acc += a[r * dim + k] * x[k];
        }
        y[r] = acc;
    }
}

static inline fsi_real fsi_mat_det(int dim, const fsi_real *a)
{
    if (dim == 2) {
        return a[0] * a[3] - a[1] * a[2];
    }
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
}

/** inv = a^-1; returns the determinant (inv untouched when it is zero). */
static inline fsi_real fsi_mat_inv(int dim, const fsi_real *a, fsi_real *inv)
{
    fsi_real det = fsi_mat_det(dim, a);
    if (det == 0) {
        return 0;
    }
    fsi_real s = 1.0 / det;
    if (dim == 2) {
        inv[0] = a[3] * s;
        inv[1] = -a[1] * s;
        inv[2] = -a[2] * s;
        inv[3] = a[0] * s;
        return det;
    }
    inv[0] = (a[4] * a[8] - a[5] * a[7]) * s;
    inv[1] = (a[2] * a[7] - a[1] * a[8]) * s;
    inv[2] = (a[1] * a[5] - a[2] * a[4]) * s;
    inv[3] = (a[5] * a[6] - a[3] * a[8]) * s;
    inv[4] = (a[0] * a[8] - a[2] * a[6]) * s;
    inv[5] = (a[2] * a[3] - a[0] * a[5]) * s;
    inv[6] = (a[3] * a[7] - a[4] * a[6]) * s;
    inv[7] = (a[1] * a[6] - a[0] * a[7]) * s;
    inv[8] = (a[0] * a[4] - a[1] * a[3]) * s;
    return det;
}

static inline fsi_real fsi_mat_trace(int dim, const fsi_real *a)
{
    fsi_real t = 0;
    for (int d = 0; d < dim; d++) {
        t += a[d * dim + d];
    }
    return t;
}

/* The conditioned inverse of a moment matrix (the corrected-gradient or renormalisation matrix
 * of a particle, M = sum_j V_j grad W_ij (x) (x_j - x_i) or its transpose or negative): M is near
 * sign m I with m > 0 inside a full support, and near singular or badly conditioned where the
 * neighbourhood is thin (a free surface, a fragment, a detached droplet). What the caller does
 * then is its own choice, so it is a parameter. */
enum fsi_inv_fallback {
    FSI_INV_FALLBACK_IDENTITY,  /* inv = I: the uncorrected gradient (UL solid) */
    FSI_INV_FALLBACK_ISOTROPIC, /* inv = (sign I m)^-1 = sign I / m, m = sign tr/dim, or sign I
                                 * when sign tr <= 0 (TLSPH: -I/m) */
    FSI_INV_FALLBACK_ZERO,      /* inv = 0 (WCSPH: no density gradient, plain diffusion) */
};

/* When M is accepted: sign tr M > 0 and det M (sign^dim det M if signed_det, |det M| if not) >
 * rtol (|tr M|/dim)^dim, the value it has for a multiple of I scaled by rtol. */
struct fsi_inv_cond {
    int sign;        /* +1 or -1: the sign of M's diagonal inside a full support */
    bool signed_det; /* demand the determinant's sign of sign I too (rejects indefinite M) */
    fsi_real rtol;   /* e.g. 0.05 */
    int fallback;    /* enum fsi_inv_fallback */
};

/** inv = M^-1 (dim x dim) if M passes the test of @p c, returning true; otherwise inv = the
 * fallback of @p c, returning false. With a constant dim and c in a per-dimension kernel the test
 * and the fallback fold. */
static inline bool fsi_mat_inv_cond(int dim, const fsi_real *m, struct fsi_inv_cond c,
                                    fsi_real *inv)
{
    const fsi_real tr = fsi_mat_trace(dim, m), det = fsi_mat_det(dim, m);
    const fsi_real str = c.sign * tr;
    const fsi_real trd = fabs(tr) / dim;
    fsi_real trd_pow = trd, sdet = det;
    for (int d = 1; d < dim; d++) {
        trd_pow *= trd;
        sdet *= c.sign;
    }
    sdet = c.signed_det ? c.sign * sdet : fabs(det);
    if (str > 0 && sdet > c.rtol * trd_pow && fsi_mat_inv(dim, m, inv) != 0) {
        return true;
    }
    if (c.fallback == FSI_INV_FALLBACK_ZERO) {
        fsi_mat_zero(dim, inv);
    } else if (c.fallback == FSI_INV_FALLBACK_ISOTROPIC) {
        const fsi_real s = c.sign / (str > 0 ? str / dim : 1.0);
        fsi_mat_identity(dim, inv);
        for (int k = 0; k < dim * dim; k++) {
            inv[k] *= s;
        }
    } else {
        fsi_mat_identity(dim, inv);
    }
    return false;
}

/** Von Mises equivalent of a symmetric 3x3 stress (plane strain passes its 3x3 completion). */
static inline fsi_real fsi_von_mises3(const fsi_real *s)
{
    fsi_real a = s[0] - s[4], b = s[4] - s[8], c = s[8] - s[0];
    fsi_real sh = s[1] * s[1] + s[2] * s[2] + s[5] * s[5];
    return sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * sh);
}

#endif /* FSI_TENSOR_H */
