/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_pair.h - private: the WCSPH pair terms, written once for 2D and 3D. Each helper
 * takes the dimension as its first argument; the per-dimension stage loops (wcsph_stages.h,
 * wcsph_rates.h) pass the constant DIM, so the component loops unroll and the helpers fold into
 * the loop bodies. Standard C: the compiler packs the component operations into vector
 * instructions itself where it pays. Each helper performs its operations in a fixed order
 * (component 0 first, sums from left to right), which is part of the results. Notation as in
 * wcsph_stages.h: dx = x_i - x_j, f = W'(r)/r, grad_i W_ij = f dx. */
#ifndef FSI_WCSPH_PAIR_H
#define FSI_WCSPH_PAIR_H
#include "fluid_sph/wcsph_impl.h"

/** Component loops: element-wise, so vector lanes do the scalar operations (-fopenmp-simd). */
#define FSI_SIMD _Pragma("omp simd")

/** d = a - b, dim components. */
static inline void wcsph_sub(int dim, const fsi_real *restrict a, const fsi_real *restrict b,
                             fsi_real *restrict d)
{
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        d[c] = a[c] - b[c];
    }
}

/** d = s a, dim components. */
static inline void wcsph_scale(int dim, fsi_real s, const fsi_real *restrict a,
                               fsi_real *restrict d)
{
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        d[c] = s * a[c];
    }
}

/** a . b, summed from component 0 (the products component-wise, the sum in order). */
static inline fsi_real wcsph_dot(int dim, const fsi_real *a, const fsi_real *b)
{
    fsi_real ab[FSI_MAXDIM];
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        ab[c] = a[c] * b[c];
    }
    fsi_real s = ab[0];
    for (int c = 1; c < dim; c++) {
        s += ab[c];
    }
    return s;
}

/* The gradient sums of one particle (the pair stage, wcsph_stages.h): the upper triangle of the
 * tensor S = sum V f dx (x) dx, ordered by diagonals (S00 S11 [S22] S01 [S12 S02]: entries that
 * pair up lane by lane), then the vector s = sum V f (rho_j - rho_i) dx. WCSPH_NGSUM(dim) reals. */

/** Index of S_ab (a <= b) in the gradient sums. */
static inline int wcsph_gsum_index(int dim, int a, int b)
{
    const int k = b - a; /* the diagonal: entries 0..dim-k-1 of it */
    return k * dim - k * (k - 1) / 2 + a;
}

/** sums += vol (the pair's terms): T_ab = (f dx_a) dx_b by diagonals, then t_a = (rho_j - rho_i)
 * (f dx_a), with fdx = f dx and dx = xi - xj. Each diagonal is one contiguous component loop
 * (vector lanes); its dx_(a+k) is taken from the positions, not from the array dx, so that
 * no vector is loaded from a half-written stack slot. */
static inline void wcsph_gsum_add_pair(int dim, fsi_real vol, const fsi_real *fdx,
                                       const fsi_real *xi, const fsi_real *xj, fsi_real rho_diff,
                                       fsi_real *restrict sums)
{
    int q = 0;
    for (int k = 0; k < dim; k++) {
        FSI_SIMD
        for (int a = 0; a < dim - k; a++) {
            sums[q + a] += vol * (fdx[a] * (xi[a + k] - xj[a + k]));
        }
        q += dim - k;
    }
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        sums[q + c] += vol * (rho_diff * fdx[c]);
    }
}

/** sums += more, WCSPH_NGSUM(dim) entries, in the segments of wcsph_gsum_add_pair. */
static inline void wcsph_gsum_add(int dim, const fsi_real *restrict more, fsi_real *restrict sums)
{
    int q = 0;
    for (int k = 0; k <= dim; k++) {
        const int n = k < dim ? dim - k : dim;
        FSI_SIMD
        for (int a = 0; a < n; a++) {
            sums[q + a] += more[q + a];
        }
        q += n;
    }
}

/** The renormalisation matrix A = -S (A_ab = sum V f dx_a (x_j - x_i)_b, x_j - x_i = -dx) from
 * the gradient sums, dim x dim row-major. */
static inline void wcsph_gsum_matrix(int dim, const fsi_real *sums, fsi_real *a_mat)
{
    for (int a = 0; a < dim; a++) {
        for (int b = 0; b < dim; b++) {
            a_mat[a * dim + b] =
                -sums[a <= b ? wcsph_gsum_index(dim, a, b) : wcsph_gsum_index(dim, b, a)];
        }
    }
}

/* Per-call constants of the momentum and continuity pair terms (wcsph_rates.h). */
struct wcsph_pair_consts {
    fsi_real eta2;   /* WCSPH_ETA2 h^2 [m^2] */
    fsi_real ac2h;   /* 2 alpha c0 h: the artificial viscosity's factor [m^2/s] */
    fsi_real nu;     /* kinematic viscosity [m^2/s] */
    fsi_real kdelta; /* delta h c0: the density diffusion's factor [m^2/s] */
};

/** The pressure and artificial-viscosity factor of a pair, symmetric in i and b:
 *   -f (p_i/rho_i^2 + p_b/rho_b^2 + Pi_ib),  Pi_ib = -alpha c0 mu_ib / ((rho_i + rho_b)/2),
 *   mu_ib = h min(v_ib . dx, 0) / (r^2 + eta^2),
 * so that the pair's force per unit masses is this times dx. p_over_rho2_sum = p_i/rho_i^2 +
 * p_b/rho_b^2, vr = v_ib . dx. */
static inline fsi_real wcsph_pressure_factor(const struct wcsph_pair_consts *c, fsi_real f,
                                             fsi_real r2, fsi_real vr, fsi_real rho_i,
                                             fsi_real rho_b, fsi_real p_over_rho2_sum)
{
    const fsi_real approach = wcsph_neg(vr);
    return f * (c->ac2h * approach / ((r2 + c->eta2) * (rho_i + rho_b)) - p_over_rho2_sum);
}

/** The Morris viscous factor of a pair, nu (rho_i + rho_b)/(rho_i rho_b) r^2 f/(r^2 + eta^2): the
 * pair's viscous force per unit masses is this times v_ib. */
static inline fsi_real wcsph_viscous_factor(const struct wcsph_pair_consts *c, fsi_real f,
                                            fsi_real r2, fsi_real rho_i, fsi_real rho_b)
{
    return c->nu * (rho_i + rho_b) / (rho_i * rho_b) * r2 * f / (r2 + c->eta2);
}

/** The pair's force per unit masses, force = pressure dx (+ viscous dv with the viscosity). */
static inline void wcsph_pair_force(int dim, bool visc, fsi_real pressure, fsi_real viscous,
                                    const fsi_real *dx, const fsi_real *dv,
                                    fsi_real *restrict force)
{
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        force[c] = pressure * dx[c];
    }
    if (visc) {
        FSI_SIMD
        for (int c = 0; c < dim; c++) {
            force[c] += viscous * dv[c];
        }
    }
}

/** The density diffusion of a fluid pair per unit volume (delta-SPH, Antuono et al. 2010):
 * kdelta f (-2 (rho_j - rho_i) - (G_i + G_j) . dx) = kdelta psi_ij . grad_i W_ij, with the
 * renormalised density gradients G (use_grad) or without them (Molteni & Colagrossi). */
static inline fsi_real wcsph_diffusion(int dim, bool use_grad, const struct wcsph_pair_consts *c,
                                       fsi_real f, fsi_real rho_diff, const fsi_real *dx,
                                       const fsi_real *grad_i, const fsi_real *grad_j)
{
    fsi_real gdx = 0;
    if (use_grad) {
        fsi_real g[FSI_MAXDIM];
        FSI_SIMD
        for (int d = 0; d < dim; d++) {
            g[d] = grad_i[d] + grad_j[d];
        }
        gdx = wcsph_dot(dim, g, dx);
    }
    return c->kdelta * f * (-2.0 * rho_diff - gdx);
}

/** acc += s v, dim components. */
static inline void wcsph_axpy(int dim, fsi_real s, const fsi_real *restrict v,
                              fsi_real *restrict acc)
{
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        acc[c] += s * v[c];
    }
}

/** acc -= s v, dim components (the reaction of a pair on its second particle). */
static inline void wcsph_sub_scaled(int dim, fsi_real s, const fsi_real *restrict v,
                                    fsi_real *restrict acc)
{
    FSI_SIMD
    for (int c = 0; c < dim; c++) {
        acc[c] -= s * v[c];
    }
}

#endif /* FSI_WCSPH_PAIR_H */
