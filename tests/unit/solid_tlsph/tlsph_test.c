/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/tlsph_test.c - the helpers of tlsph_test.h. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/kernel.h"
#include "core/particles.h"
#include "materials/material.h"
#include "solid_tlsph/tlsph.h"
#include "testutil.h"
#include "tlsph_test.h"

struct fsi_tlsph_params params(int kernel, int model)
{
    struct fsi_tlsph_params p;
    memset(&p, 0, sizeof p);
    p.kernel = kernel;
    p.dp = DP;
    p.h = HFAC * DP;
    struct fsi_material_params mp = {
        .model = model, .rho0 = RHO0, .young = YOUNG, .poisson = NU, .yield = 1e5};
    assert_int_equal(fsi_material_init(&mp, &p.mat), FSI_OK);
    return p;
}

void body_fill(struct body *b, int dim, int nx, int ny, int nz)
{
    memset(b, 0, sizeof *b);
    b->dim = dim;
    b->nk[0] = nx;
    b->nk[1] = ny;
    b->nk[2] = dim == 3 ? nz : 1;
    b->m = RHO0 * pow(DP, dim);
    b->ps = tu_lattice_set(dim, DP, b->nk, b->m, TU_NO_GID);
    b->n = b->ps->n_owned;
}

void body_make(struct body *b, const struct fsi_tlsph_params *p, int dim, int nx, int ny, int nz)
{
    body_fill(b, dim, nx, ny, nz);
    assert_int_equal(fsi_tlsph_create(p, b->ps, &b->t), FSI_OK);
    assert_non_null(b->t);
}

void body_free(struct body *b)
{
    fsi_tlsph_destroy(&b->t);
    assert_null(b->t);
    fsi_tlsph_destroy(&b->t); /* NULL-safe */
    fsi_tlsph_destroy(NULL);
    fsi_particles_destroy(&b->ps);
}

fsi_real *fld(const struct body *b, const char *name)
{
    return tu_field(b->ps, name);
}

fsi_real *pos(const struct body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_x);
}

fsi_real *vel(const struct body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_v);
}

int lat(const struct body *b, fsi_idx i, int d)
{
    const fsi_real *X = fld(b, FSI_TLSPH_F_REF);
    return (int)lround(X[(size_t)i * b->dim + d] / DP - 0.5);
}

int depth(const struct body *b, fsi_idx i)
{
    int dmin = 1 << 20;
    for (int d = 0; d < b->dim; d++) {
        int k = lat(b, i, d), e = k < b->nk[d] - 1 - k ? k : b->nk[d] - 1 - k;
        dmin = e < dmin ? e : dmin;
    }
    return dmin;
}

void set_affine(struct body *b, const fsi_real *A, const fsi_real *c,
                bool (*sel)(const fsi_real *X))
{
    const int dim = b->dim;
    const fsi_real *X = fld(b, FSI_TLSPH_F_REF);
    fsi_real *x = pos(b);
    for (fsi_idx i = 0; i < b->n; i++) {
        const fsi_real *Xi = X + (size_t)i * dim;
        if (sel && !sel(Xi)) {
            continue;
        }
        for (int r = 0; r < dim; r++) {
            fsi_real s = c[r];
            for (int k = 0; k < dim; k++) {
                s += A[r * dim + k] * Xi[k];
            }
            x[(size_t)i * dim + r] = s;
        }
    }
}

fsi_real acc_scale(const struct body *b, fsi_real s)
{
    return s * pow(DP, b->dim - 1) / b->m;
}

fsi_real max_acc(const struct body *b)
{
    const fsi_real *a = fld(b, FSI_TLSPH_F_ACC);
    fsi_real amax = 0;
    for (fsi_idx i = 0; i < b->n; i++) {
        amax = fmax(amax, tu_norm(b->dim, a + (size_t)i * b->dim));
    }
    return amax;
}

void mul3(const double *a, const double *b, double *c)
{
    for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
            c[r * 3 + s] = a[r * 3] * b[s] + a[r * 3 + 1] * b[3 + s] + a[r * 3 + 2] * b[6 + s];
        }
    }
}

void complete3(int dim, const double *F, double *F3)
{
    for (int k = 0; k < 9; k++) {
        F3[k] = k == 8;
    }
    for (int r = 0; r < dim; r++) {
        for (int c = 0; c < dim; c++) {
            F3[r * 3 + c] = F[r * dim + c];
        }
    }
}

double det3(const double *a)
{
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
}

void svk_ref(const struct fsi_material *mat, const double *F, double *E, double *S, double *P)
{
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int k = 0; k < 3; k++) {
                s += F[k * 3 + r] * F[k * 3 + c];
            }
            E[r * 3 + c] = 0.5 * (s - (r == c));
        }
    }
    const double tr = E[0] + E[4] + E[8];
    for (int k = 0; k < 9; k++) {
        S[k] = 2.0 * mat->mu * E[k] + (k % 4 == 0 ? mat->lambda * tr : 0.0);
    }
    mul3(F, S, P);
}

void rotation3(const double *n, double ang, double *R)
{
    const double c = cos(ang), s = sin(ang);
    const double K[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
    for (int r = 0; r < 3; r++) {
        for (int q = 0; q < 3; q++) {
            R[r * 3 + q] = c * (r == q) + s * K[r * 3 + q] + (1 - c) * n[r] * n[q];
        }
    }
}

const int kernels[2] = {FSI_KERNEL_CUBIC, FSI_KERNEL_WENDLAND_C2};

void assert_momentum_free(const struct body *b)
{
    const int dim = b->dim;
    const fsi_real *a = fld(b, FSI_TLSPH_F_ACC), *x = pos(b);
    const fsi_real *m = fsi_particles_real(b->ps, b->ps->f_m);
    double mom[3] = {0, 0, 0}, tq[3] = {0, 0, 0}, smom = 0, stq = 0;
    for (fsi_idx i = 0; i < b->n; i++) {
        double f[3] = {0, 0, 0}, r[3] = {0, 0, 0};
        for (int d = 0; d < dim; d++) {
            f[d] = m[i] * a[(size_t)i * dim + d];
            r[d] = x[(size_t)i * dim + d];
            mom[d] += f[d];
        }
        tq[0] += r[1] * f[2] - r[2] * f[1];
        tq[1] += r[2] * f[0] - r[0] * f[2];
        tq[2] += r[0] * f[1] - r[1] * f[0];
        smom += tu_norm(3, f);
        stq += tu_norm(3, r) * tu_norm(3, f);
    }
    assert_true(smom > 0);
    for (int d = 0; d < 3; d++) {
        assert_true(fabs(mom[d]) < 1e-12 * smom);
        assert_true(fabs(tq[d]) < 1e-10 * stq);
    }
}

fsi_real g_cut; /* x of the cut plane, between two lattice layers */

bool far_side(const fsi_real *X)
{
    return X[0] > g_cut;
}

bool near_side(const fsi_real *X)
{
    return X[0] < g_cut;
}

struct pair_count count_pairs(const struct body *b, double crit, fsi_idx *nb, fsi_idx *lost)
{
    const int dim = b->dim;
    const fsi_real *X = fld(b, FSI_TLSPH_F_REF), *x = pos(b);
    const double rc = 2 * HFAC * DP;
    struct pair_count pc = {0, 0, 0, -1, 1e300};
    for (fsi_idx i = 0; i < b->n; i++) {
        if (nb) {
            nb[i] = 0;
        }
        if (lost) {
            lost[i] = 0;
        }
    }
    for (fsi_idx i = 0; i < b->n; i++) {
        for (fsi_idx j = i + 1; j < b->n; j++) {
            double R2 = 0, r2 = 0;
            for (int d = 0; d < dim; d++) {
                double dX = X[(size_t)j * dim + d] - X[(size_t)i * dim + d];
                double dx = x[(size_t)j * dim + d] - x[(size_t)i * dim + d];
                R2 += dX * dX;
                r2 += dx * dx;
            }
            if (R2 >= rc * rc) {
                continue;
            }
            pc.pairs++;
            if (nb) {
                nb[i]++;
                nb[j]++;
            }
            const bool cross = (X[(size_t)i * dim] < g_cut) != (X[(size_t)j * dim] < g_cut);
            pc.crossing += cross;
            const double s = sqrt(r2 / R2) - 1.0;
            pc.margin = fmin(pc.margin, fabs(s - crit));
            if (s > crit) {
                pc.broken++;
                if (lost) {
                    lost[i]++;
                    lost[j]++;
                }
            } else {
                pc.smax = fmax(pc.smax, s);
            }
        }
    }
    return pc;
}
