/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph_forces.c - TLSPH, the internal forces: momentum and angular
 * momentum conserved; hourglass control and artificial viscosity against an O(N^2) evaluation
 * of their pair forces, the energy form against the gradient of its energy (program test_tlsph). */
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

/* A free body with a random small displacement and a random velocity, hourglass control and
 * artificial viscosity (alpha = beta = 1) on: every pair force is antisymmetric, so
 * sum m_i a_i = 0; stress forces give sum x_i x f_i = -sum V0 skew(P F^T) = 0 (P F^T = J sigma
 * is symmetric) and the hourglass and viscous forces are central, so the torque vanishes. */
void test_conservation(void **state)
{
    (void)state;
    const int models[2] = {FSI_MAT_SVK, FSI_MAT_NEOHOOKE};
    uint64_t seed = 2024;
    for (int dim = 2; dim <= 3; dim++) {
        for (int kk = 0; kk < 2; kk++) {
            for (int mm = 0; mm < 2; mm++) {
                struct fsi_tlsph_params p = params(kernels[kk], models[mm]);
                p.hourglass = 1.0;
                p.av_alpha = 1.0;
                p.av_beta = 1.0;
                struct body b;
                body_make(&b, &p, dim, 9, 8, 6);
                fsi_real *x = pos(&b), *v = vel(&b);
                for (fsi_idx i = 0; i < b.n * dim; i++) {
                    x[i] += 0.05 * DP * tu_lcg_srand1(&seed);
                    v[i] = 0.05 * p.mat.c0 * tu_lcg_srand1(&seed);
                }
                assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
                assert_momentum_free(&b);
                struct fsi_tlsph_energy e;
                fsi_tlsph_compute_energy(b.t, &e);
                assert_true(e.hourglass > 0 && e.strain > 0 && e.kinetic > 0);
                /* the viscosity is active: resting the velocities changes the accelerations */
                fsi_real *a_keep = malloc(sizeof(fsi_real) * (size_t)b.n * dim);
                assert_non_null(a_keep);
                memcpy(a_keep, a, sizeof(fsi_real) * (size_t)b.n * dim);
                memset(v, 0, sizeof(fsi_real) * (size_t)b.n * dim);
                assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                double diff = 0;
                for (fsi_idx i = 0; i < b.n * dim; i++) {
                    diff = fmax(diff, fabs(a_keep[i] - a[i]));
                }
                assert_true(diff > 1e-3 * max_acc(&b));
                free(a_keep);
                body_free(&b);
            }
        }
    }
}

/* A random displacement (0.05 dp) and velocity (2 m/s) from @p seed. */
static void hg_av_state(struct body *b, uint64_t seed)
{
    fsi_real *x = pos(b), *v = vel(b);
    for (fsi_idx i = 0; i < b->n * b->dim; i++) {
        x[i] += 0.05 * DP * tu_lcg_srand1(&seed);
        v[i] = 2.0 * tu_lcg_srand1(&seed);
    }
}

/* The hourglass and viscous accelerations (a with the term on minus a with it off, same state)
 * equal an O(N^2) evaluation of the documented pair forces, with F from the defgrad field:
 *   hourglass  f_i = -sum_j alpha E V0_i V0_j W(|R|) / |R|^2 eps_ij e_ij,
 *              eps_ij = (1/2 (F_i + F_j) R_ij - r_ij) . e_ij, e_ij = r_ij / |r_ij|,
 *              energy sum_pairs 1/2 alpha E V0_i V0_j W / |R|^2 eps^2;
 *   viscosity  f_i = -sum_j m_i m_j Pi_ij |dW/dr(|R|)| e_ij for (v_j - v_i) . r_ij < 0,
 *              Pi = (-alpha c0 mu + beta mu^2) / rho0, mu = h (v_j - v_i) . r_ij / (r^2 + h^2/100).
 * Physical signs, independent of that transcription: one particle pushed off the lattice is
 * pulled back by the hourglass force; viscosity pushes the +x face of a compressing body
 * outward (+x) and does nothing in an expanding one. */
void test_hourglass_viscosity(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            struct body b[3]; /* plain, hourglass 1.5, viscosity (0.8, 1.2) */
            for (int c = 0; c < 3; c++) {
                p.hourglass = c == 1 ? 1.5 : 0.0;
                p.av_alpha = c == 2 ? 0.8 : 0.0;
                p.av_beta = c == 2 ? 1.2 : 0.0;
                body_make(&b[c], &p, dim, 7, 6, 5);
                hg_av_state(&b[c], 77);
                assert_int_equal(fsi_tlsph_compute_stress(b[c].t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b[c].t), FSI_OK);
            }
            const fsi_idx n = b[0].n;
            const fsi_real *X = fld(&b[0], FSI_TLSPH_F_REF), *x = pos(&b[0]), *v = vel(&b[0]);
            const fsi_real *F = fld(&b[0], FSI_TLSPH_F_DEFGRAD);
            const fsi_real h = HFAC * DP, V0 = pow(DP, dim), m = b[0].m;
            struct fsi_kernel ker = fsi_kernel_make(kernels[kk], dim, h);
            double *fh = calloc((size_t)n * dim, sizeof(double));
            double *fv = calloc((size_t)n * dim, sizeof(double));
            assert_true(fh && fv);
            double ehg = 0;
            for (fsi_idx i = 0; i < n; i++) {
                for (fsi_idx j = 0; j < n; j++) {
                    double dX[3] = {0}, dx[3] = {0}, R2 = 0, r2 = 0, vr = 0;
                    for (int d = 0; d < dim; d++) {
                        dX[d] = X[(size_t)j * dim + d] - X[(size_t)i * dim + d];
                        dx[d] = x[(size_t)j * dim + d] - x[(size_t)i * dim + d];
                        R2 += dX[d] * dX[d];
                        r2 += dx[d] * dx[d];
                        vr += (v[(size_t)j * dim + d] - v[(size_t)i * dim + d]) * dx[d];
                    }
                    if (j == i || R2 >= 4 * h * h) {
                        continue;
                    }
                    const double r = sqrt(r2), R = sqrt(R2);
                    double eps = 0;
                    for (int d = 0; d < dim; d++) {
                        double pr = 0;
                        for (int c = 0; c < dim; c++) {
                            pr += 0.5 *
                                  (F[(size_t)i * dd + d * dim + c] +
                                   F[(size_t)j * dd + d * dim + c]) *
                                  dX[c];
                        }
                        eps += (pr - dx[d]) * dx[d] / r;
                    }
                    const double k = 1.5 * YOUNG * V0 * V0 * fsi_kernel_w(&ker, R) / R2;
                    ehg += j > i ? 0.5 * k * eps * eps : 0;
                    double pi = 0;
                    if (vr < 0) {
                        const double mu = h * vr / (r2 + 0.01 * h * h);
                        pi = (-0.8 * p.mat.c0 * mu + 1.2 * mu * mu) / RHO0;
                    }
                    for (int d = 0; d < dim; d++) {
                        fh[(size_t)i * dim + d] -= k * eps * dx[d] / r;
                        fv[(size_t)i * dim + d] -=
                            m * m * pi * fabs(fsi_kernel_dwdr(&ker, R)) * dx[d] / r;
                    }
                }
            }
            const fsi_real *a0 = fld(&b[0], FSI_TLSPH_F_ACC), *ah = fld(&b[1], FSI_TLSPH_F_ACC);
            const fsi_real *av = fld(&b[2], FSI_TLSPH_F_ACC);
            double hmax = 0, vmax = 0;
            for (fsi_idx k = 0; k < n * dim; k++) {
                hmax = fmax(hmax, fabs(fh[k] / m));
                vmax = fmax(vmax, fabs(fv[k] / m));
            }
            assert_true(hmax > 1e-6 * max_acc(&b[0]) && vmax > 1e-6 * max_acc(&b[0]));
            for (fsi_idx k = 0; k < n * dim; k++) {
                assert_true(fabs((ah[k] - a0[k]) - fh[k] / m) < 1e-8 * hmax);
                assert_true(fabs((av[k] - a0[k]) - fv[k] / m) < 1e-8 * vmax);
            }
            struct fsi_tlsph_energy e;
            fsi_tlsph_compute_energy(b[1].t, &e);
            assert_true(fabs(e.hourglass - ehg) < 1e-9 * ehg);
            fsi_tlsph_compute_energy(b[0].t, &e);
            assert_true(e.hourglass == 0.0);
            free(fh);
            free(fv);

            /* signs: an interior particle displaced by 0.1 dp in x, the rest on the lattice */
            fsi_idx k0 = -1;
            for (fsi_idx i = 0; i < n && k0 < 0; i++) {
                k0 = depth(&b[1], i) >= 2 ? i : -1;
            }
            assert_true(k0 >= 0);
            for (int c = 0; c < 3; c++) {
                memcpy(pos(&b[c]), X, sizeof(fsi_real) * (size_t)n * dim);
                pos(&b[c])[(size_t)k0 * dim] += 0.1 * DP;
                memset(vel(&b[c]), 0, sizeof(fsi_real) * (size_t)n * dim);
                assert_int_equal(fsi_tlsph_compute_stress(b[c].t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b[c].t), FSI_OK);
            }
            a0 = fld(&b[0], FSI_TLSPH_F_ACC);
            ah = fld(&b[1], FSI_TLSPH_F_ACC);
            assert_true(ah[(size_t)k0 * dim] - a0[(size_t)k0 * dim] < 0);
            /* uniform compression / expansion about the centre, v = -+ 5 (X - Xc) */
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                for (int c = 0; c < 3; c += 2) {
                    memcpy(pos(&b[c]), X, sizeof(fsi_real) * (size_t)n * dim);
                    fsi_real *vc = vel(&b[c]);
                    for (fsi_idx i = 0; i < n; i++) {
                        for (int d = 0; d < dim; d++) {
                            vc[(size_t)i * dim + d] =
                                sgn * 5.0 * (X[(size_t)i * dim + d] - 0.5 * b[c].nk[d] * DP);
                        }
                    }
                    assert_int_equal(fsi_tlsph_compute_stress(b[c].t), FSI_OK);
                    assert_int_equal(fsi_tlsph_compute_accel(b[c].t), FSI_OK);
                }
                a0 = fld(&b[0], FSI_TLSPH_F_ACC);
                av = fld(&b[2], FSI_TLSPH_F_ACC);
                for (fsi_idx i = 0; i < n; i++) {
                    const double dax = av[(size_t)i * dim] - a0[(size_t)i * dim];
                    if (sgn > 0) {
                        for (int d = 0; d < dim; d++) {
                            assert_true(av[(size_t)i * dim + d] == a0[(size_t)i * dim + d]);
                        }
                    } else if (lat(&b[2], i, 0) == b[2].nk[0] - 1) {
                        assert_true(dax > 0);
                    }
                }
            }
            for (int c = 0; c < 3; c++) {
                body_free(&b[c]);
            }
        }
    }
}

/* hourglass_form energy: the hourglass acceleration (hourglass on minus off, same state) is
 * -dE_hg/dx / m, E_hg the energy probe's hourglass term, by central differences of E_hg at
 * particles inside and on the surface, with first-order and quadratic gradient weights; the
 * total force and torque vanish (E_hg is translation- and rotation-invariant); the stable step
 * shrinks as alpha grows. */
void test_hourglass_energy_form(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int quad = 0; quad < 2; quad++) {
            struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
            p.quadratic = quad;
            p.hourglass_energy = true;
            struct body b[2]; /* hourglass off, on */
            for (int c = 0; c < 2; c++) {
                p.hourglass = c == 1 ? 2.0 : 0.0;
                body_make(&b[c], &p, dim, 6, 5, 4);
                hg_av_state(&b[c], 91);
                memset(vel(&b[c]), 0, sizeof(fsi_real) * (size_t)b[c].n * dim);
                assert_int_equal(fsi_tlsph_compute_stress(b[c].t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b[c].t), FSI_OK);
            }
            assert_momentum_free(&b[1]);
            const fsi_idx n = b[0].n;
            const fsi_real m = b[0].m;
            const fsi_real *a0 = fld(&b[0], FSI_TLSPH_F_ACC), *a1 = fld(&b[1], FSI_TLSPH_F_ACC);
            fsi_real *ahg = malloc(sizeof(fsi_real) * (size_t)n * dim);
            assert_non_null(ahg);
            double amax = 0;
            for (fsi_idx k = 0; k < n * dim; k++) {
                ahg[k] = a1[k] - a0[k];
                amax = fmax(amax, fabs(ahg[k]));
            }
            assert_true(amax > 1e-6 * max_acc(&b[0]));
            fsi_real *x = pos(&b[1]);
            const fsi_idx picks[3] = {0, n / 2, n - 3};
            for (int q = 0; q < 3; q++) {
                for (int d = 0; d < dim; d++) {
                    const size_t k = (size_t)picks[q] * dim + d;
                    const fsi_real x0 = x[k], dh = 1e-6 * DP;
                    double ep[2];
                    for (int s = 0; s < 2; s++) {
                        x[k] = x0 + (s ? dh : -dh);
                        assert_int_equal(fsi_tlsph_compute_stress(b[1].t), FSI_OK);
                        assert_int_equal(fsi_tlsph_compute_accel(b[1].t), FSI_OK);
                        struct fsi_tlsph_energy e;
                        fsi_tlsph_compute_energy(b[1].t, &e);
                        ep[s] = e.hourglass;
                    }
                    x[k] = x0;
                    const double fd = -(ep[1] - ep[0]) / (2 * dh) / m;
                    assert_true(fabs(fd - ahg[k]) < 1e-5 * amax);
                }
            }
            free(ahg);
            const fsi_real dt_off = fsi_tlsph_stable_dt(b[0].t, 0.3);
            const fsi_real dt_on = fsi_tlsph_stable_dt(b[1].t, 0.3);
            assert_true(dt_on < dt_off);
            body_free(&b[0]);
            body_free(&b[1]);
        }
    }
}
