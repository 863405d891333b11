/* SPDX-License-Identifier: MIT
 * core/tensor.h - small dense tensors, row-major, a[r*dim + c]. Helpers take the dimension as an
 * argument; called with a compile-time constant inside a per-dimension kernel they unroll. */
#ifndef FSI_TENSOR_H
#define FSI_TENSOR_H
#include <math.h>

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

/** Von Mises equivalent of a symmetric 3x3 stress (plane strain passes its 3x3 completion). */
static inline fsi_real fsi_von_mises3(const fsi_real *s)
{
    fsi_real a = s[0] - s[4], b = s[4] - s[8], c = s[8] - s[0];
    fsi_real sh = s[1] * s[1] + s[2] * s[2] + s[5] * s[5];
    return sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * sh);
}

#endif /* FSI_TENSOR_H */
