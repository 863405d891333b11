/* SPDX-License-Identifier: MIT
 * tests/unit/ulsph/test_ulsph.c - the classic UL SPH solid (solid_ulsph/ulsph.h).
 *
 * Exact checks: the artificial-stress tensor against a tensor built from known principal axes;
 * the corrected gradient reproduces a linear velocity field on a perturbed lattice (so one
 * stress update equals 2 G dt dev(A) and the density rate -rho tr A); linear momentum is
 * conserved by the forces of every variant (stress points included: n-1 per direction cells) and
 * by conservative smoothing; the energy and the
 * time step follow their formulas; bad parameters are refused. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/fields.h"
#include "core/geometry.h"
#include "core/mem.h"
#include "core/particles.h"
#include "solid_ulsph/ulsph.h"
#include "solid_ulsph/ulsph_impl.h" /* ulsph_art_stress */
#include "materials/material.h"
#include "testutil.h"

#define DP 0.01
#define RHO0 7800.0

static struct fsi_ulsph_params params(int stab)
{
    struct fsi_ulsph_params p;
    memset(&p, 0, sizeof p);
    p.kernel = FSI_KERNEL_WENDLAND_C2;
    p.dp = DP;
    p.h = 1.3 * DP;
    struct fsi_material_params mp = {FSI_MAT_LINEAR_ELASTIC, RHO0, 2e11, 0.3, 0, 0};
    assert_int_equal(fsi_material_init(&mp, &p.mat), FSI_OK);
    p.stab = stab;
    p.cs_alpha = 0.2;
    p.as_eta = 0.3;
    p.as_n = 4;
    return p;
}

/* A block of n^dim lattice particles (mass rho0 dp^dim), positions jittered by @p jitter dp. */
static struct fsi_particles *block(int dim, int n, double jitter)
{
    const int nk[3] = {n, n, n};
    struct fsi_particles *ps = tu_lattice_set(dim, DP, nk, RHO0 * pow(DP, dim), 0);
    fsi_real *px = fsi_particles_real(ps, ps->f_x);
    for (fsi_idx k = 0; k < ps->n_owned * dim; k++) {
        px[k] += jitter * DP * tu_srand1();
    }
    return ps;
}

static void test_art_stress_tensor(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int trial = 0; trial < 50; trial++) {
            /* Q from Gram-Schmidt of random vectors; eigenvalues of mixed sign */
            double Q[9] = {0}, lam[3];
            for (int e = 0; e < dim; e++) {
                double q[3];
                for (int d = 0; d < dim; d++) {
                    q[d] = tu_srand1();
                }
                for (int f = 0; f < e; f++) {
                    double dot = 0;
                    for (int d = 0; d < dim; d++) {
                        dot += q[d] * Q[d * dim + f];
                    }
                    for (int d = 0; d < dim; d++) {
                        q[d] -= dot * Q[d * dim + f];
                    }
                }
                double nn = 0;
                for (int d = 0; d < dim; d++) {
                    nn += q[d] * q[d];
                }
                for (int d = 0; d < dim; d++) {
                    Q[d * dim + e] = q[d] / sqrt(nn);
                }
                lam[e] = 1e9 * tu_srand1();
            }
            double sig[9] = {0}, Rexp[9] = {0}, R[9];
            const double coef = 0.3 / (RHO0 * RHO0);
            for (int a = 0; a < dim; a++) {
                for (int b = 0; b < dim; b++) {
                    for (int e = 0; e < dim; e++) {
                        sig[a * dim + b] += lam[e] * Q[a * dim + e] * Q[b * dim + e];
                        Rexp[a * dim + b] += (lam[e] > 0 ? -coef * lam[e] : 0) * Q[a * dim + e] *
                                             Q[b * dim + e];
                    }
                }
            }
            ulsph_art_stress(dim, sig, coef, R);
            for (int k = 0; k < dim * dim; k++) {
                assert_close(R[k], Rexp[k], 1e-9 * coef * 1e9);
            }
        }
    }
}

/* With the corrected gradient, v = A x is differentiated exactly on a jittered block: one
 * stress update from S = 0 gives S = 2 G dt dev(sym A) and rho = rho0 (1 - dt tr A); alone
 * (variant 0), and joined to none (1) or to artificial stress (2), which adds forces only. Without
 * it (variant 3) the block's surface and jitter make the same update wrong by far more. */
static void test_corrected_linear_field(void **state)
{
    (void)state;
    for (int run = 0; run < 8; run++) {
        const int variant = run / 2, dim = 2 + run % 2;
        struct fsi_particles *ps = block(dim, dim == 2 ? 8 : 5, 0.1);
        static const int stab[4] = {FSI_UL_CORRECTED_GRADIENT, FSI_UL_NONE,
                                    FSI_UL_ARTIFICIAL_STRESS, FSI_UL_NONE};
        struct fsi_ulsph_params p = params(stab[variant]);
        p.corrected = variant == 1 || variant == 2;
        fsi_ulsph *u = NULL;
        assert_int_equal(fsi_ulsph_create(&p, ps, &u), FSI_OK);
        double A[9] = {0};
        for (int k = 0; k < dim * dim; k++) {
            A[k] = 100 * tu_srand1();
        }
        const fsi_real *x = fsi_particles_real(ps, ps->f_x);
        fsi_real *v = fsi_particles_real(ps, ps->f_v);
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            for (int a = 0; a < dim; a++) {
                v[i * dim + a] = 0;
                for (int b = 0; b < dim; b++) {
                    v[i * dim + a] += A[a * dim + b] * x[i * dim + b];
                }
            }
        }
        const double dt = 1e-9, G = p.mat.mu;
        assert_int_equal(fsi_ulsph_compute_stress(u, dt), FSI_OK);
        const fsi_real *S = fsi_particles_real(ps, fsi_particles_find(ps, FSI_ULSPH_F_DEV));
        const fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_DENSITY));
        double trA = 0;
        for (int d = 0; d < dim; d++) {
            trA += A[d * dim + d];
        }
        double worst = 0;
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    double Dab = a < dim && b < dim ? 0.5 * (A[a * dim + b] + A[b * dim + a]) : 0;
                    double ex = 2 * G * dt * (Dab - (a == b ? trA / 3 : 0));
                    double err = fabs(S[i * 9 + a * 3 + b] - ex);
                    worst = err > worst ? err : worst;
                    if (variant < 3) {
                        assert_close(S[i * 9 + a * 3 + b], ex, 1e-8 * 2 * G * dt * 100);
                    }
                }
            }
            /* the change (~1e-4) to 1e-8 relative, plus the round-off of adding it to rho0 */
            if (variant < 3) {
                assert_close(rho[i], RHO0 * (1 - dt * trA), 1e-8 * RHO0 * dt * fabs(trA) + 1e-11);
            }
        }
        if (variant == 3) { /* uncorrected: surface particles miss a large part of the gradient */
            assert_true(worst > 0.1 * 2 * G * dt * 100 * 0.5);
        }
        fsi_ulsph_destroy(&u);
        fsi_particles_destroy(&ps);
    }
}

/* The uncorrected density rate -sum_j m_j (v_j - v_i) . grad_i W_ij of every particle of a
 * jittered block with random velocities equals the direct O(N^2) sum with fsi_kernel_dwdr, for
 * both kernels (the stages evaluate dW/dr / r their own way). */
static void test_kernel_gradient(void **state)
{
    (void)state;
    for (int run = 0; run < 4; run++) {
        const int dim = 2 + run % 2;
        struct fsi_particles *ps = block(dim, dim == 2 ? 8 : 5, 0.15);
        struct fsi_ulsph_params p = params(FSI_UL_NONE);
        p.kernel = run < 2 ? FSI_KERNEL_WENDLAND_C2 : FSI_KERNEL_CUBIC;
        fsi_ulsph *u = NULL;
        assert_int_equal(fsi_ulsph_create(&p, ps, &u), FSI_OK);
        const fsi_idx n = ps->n_owned;
        const fsi_real *x = fsi_particles_real(ps, ps->f_x), *m = fsi_particles_real(ps, ps->f_m);
        fsi_real *v = fsi_particles_real(ps, ps->f_v);
        for (size_t q = 0; q < (size_t)n * dim; q++) {
            v[q] = 10 * tu_srand1();
        }
        const struct fsi_kernel k = fsi_kernel_make(p.kernel, dim, p.h);
        const double dt = 1e-9;
        assert_int_equal(fsi_ulsph_compute_stress(u, dt), FSI_OK);
        const fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_DENSITY));
        for (fsi_idx i = 0; i < n; i++) {
            double drho = 0, scale = 0;
            for (fsi_idx j = 0; j < n; j++) {
                double xij[3], r2 = 0;
                for (int d = 0; d < dim; d++) {
                    xij[d] = x[i * dim + d] - x[j * dim + d];
                    r2 += xij[d] * xij[d];
                }
                const double r = sqrt(r2);
                if (j == i || r >= 2 * p.h) {
                    continue;
                }
                const double f = fsi_kernel_dwdr(&k, r) / r;
                for (int d = 0; d < dim; d++) {
                    const double t = m[j] * (v[j * dim + d] - v[i * dim + d]) * f * xij[d];
                    drho -= t;
                    scale += fabs(t);
                }
            }
            assert_true(scale > 0);
            assert_close((rho[i] - RHO0) / dt, drho, 1e-9 * scale + 1e-12 * RHO0 / dt);
        }
        fsi_ulsph_destroy(&u);
        fsi_particles_destroy(&ps);
    }
}

/* sum_i m_i a_i = 0 for a random state in every variant; smoothing keeps sum m v. */
static void test_momentum(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int stab = 0; stab < FSI_UL_STAB_COUNT; stab++) {
            /* the lattice at creation (stress points sit at its cell centres), then jittered */
            struct fsi_particles *ps = block(dim, dim == 2 ? 7 : 4, 0);
            struct fsi_ulsph_params p = params(stab);
            p.av_alpha = 1;
            p.av_beta = 1;
            fsi_ulsph *u = NULL;
            assert_int_equal(fsi_ulsph_create(&p, ps, &u), FSI_OK);
            if (stab == FSI_UL_STRESS_POINTS) {
                assert_true(fsi_ulsph_stress_point_count(u) == (dim == 2 ? 36 : 27));
            }
            const fsi_idx n = ps->n_owned;
            fsi_real *xx = fsi_particles_real(ps, ps->f_x);
            for (size_t q = 0; q < (size_t)n * dim; q++) {
                xx[q] += 0.2 * DP * tu_srand1();
            }
            fsi_real *v = fsi_particles_real(ps, ps->f_v), *m = fsi_particles_real(ps, ps->f_m);
            fsi_real *S = fsi_particles_real(ps, fsi_particles_find(ps, FSI_ULSPH_F_DEV));
            fsi_real *rho = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_DENSITY));
            for (fsi_idx i = 0; i < n; i++) {
                for (int d = 0; d < dim; d++) {
                    v[i * dim + d] = 10 * tu_srand1();
                }
                for (int a = 0; a < 3; a++) {
                    for (int b = a; b < 3; b++) {
                        S[i * 9 + a * 3 + b] = S[i * 9 + b * 3 + a] = 1e8 * tu_srand1();
                    }
                }
                rho[i] = RHO0 * (1 + 0.01 * tu_srand1());
            }
            double p0[3] = {0}, p1[3] = {0}, f[3] = {0}, fabs_sum = 0;
            for (fsi_idx i = 0; i < n; i++) {
                for (int d = 0; d < dim; d++) {
                    p0[d] += m[i] * v[i * dim + d];
                }
            }
            assert_int_equal(fsi_ulsph_compute_stress(u, 1e-8), FSI_OK);
            assert_int_equal(fsi_ulsph_compute_accel(u), FSI_OK);
            const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_ACC));
            for (fsi_idx i = 0; i < n; i++) {
                for (int d = 0; d < dim; d++) {
                    p1[d] += m[i] * v[i * dim + d];
                    f[d] += m[i] * a[i * dim + d];
                    fabs_sum += fabs(m[i] * a[i * dim + d]);
                }
            }
            assert_true(fabs_sum > 0);
            for (int d = 0; d < dim; d++) {
                assert_close(f[d], 0, 1e-12 * fabs_sum);
                assert_close(p1[d], p0[d], 1e-12 * (fabs(p0[d]) + 1));
            }
            fsi_ulsph_destroy(&u);
            fsi_particles_destroy(&ps);
        }
    }
}

/* Conservative smoothing damps a checkerboard velocity and leaves a uniform one alone. */
static void test_smoothing(void **state)
{
    (void)state;
    struct fsi_particles *ps = block(2, 10, 0);
    struct fsi_ulsph_params p = params(FSI_UL_CONSERVATIVE_SMOOTHING);
    fsi_ulsph *u = NULL;
    assert_int_equal(fsi_ulsph_create(&p, ps, &u), FSI_OK);
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    double e0 = 0, e1 = 0;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        int k = (int)floor(x[2 * i] / DP) + (int)floor(x[2 * i + 1] / DP);
        v[2 * i] = 3.0;
        v[2 * i + 1] = k % 2 ? 1.0 : -1.0;
        e0 += v[2 * i + 1] * v[2 * i + 1];
    }
    assert_int_equal(fsi_ulsph_compute_stress(u, 1e-9), FSI_OK);
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        assert_close(v[2 * i], 3.0, 1e-12);
        e1 += v[2 * i + 1] * v[2 * i + 1];
    }
    assert_true(e1 < 0.9 * e0);
    fsi_ulsph_destroy(&u);
    fsi_particles_destroy(&ps);
}

/* Verlet lists: a body whose lists are kept while no particle has moved skin h / 2 runs bitwise
 * as one whose lists are built at every step (the rows are in gid order, the entries beyond 2h
 * skipped), with fewer builds: particles drifting 0.7 h over 200 steps, every variant but
 * stress points (their own lists). */
static void test_verlet_lists(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int stab = 0; stab < FSI_UL_STRESS_POINTS; stab++) {
            struct fsi_particles *ps[2];
            fsi_ulsph *u[2];
            for (int c = 0; c < 2; c++) {
                tu_rng_seed(TU_SEED); /* the same state in both */
                ps[c] = block(dim, dim == 2 ? 9 : 5, 0.1);
                struct fsi_ulsph_params p = params(stab);
                p.av_alpha = 1;
                p.skin = c == 0 ? 0 : 0.4;
                assert_int_equal(fsi_ulsph_create(&p, ps[c], &u[c]), FSI_OK);
                fsi_real *v = fsi_particles_real(ps[c], ps[c]->f_v);
                for (size_t q = 0; q < (size_t)ps[c]->n_owned * dim; q++) {
                    v[q] = (q % dim == 0 ? 90 : 0) + 2 * tu_srand1(); /* a drift and a stir */
                }
            }
            const fsi_idx n = ps[0]->n_owned;
            const double dt = 5e-7; /* 200 steps (below the CFL step) at 90 m/s: 9 mm = 0.7 h */
            for (int step = 0; step < 200; step++) {
                for (int c = 0; c < 2; c++) {
                    assert_int_equal(fsi_ulsph_compute_stress(u[c], step ? dt : 0), FSI_OK);
                    assert_int_equal(fsi_ulsph_compute_accel(u[c]), FSI_OK);
                    fsi_real *x = fsi_particles_real(ps[c], ps[c]->f_x);
                    fsi_real *v = fsi_particles_real(ps[c], ps[c]->f_v);
                    const fsi_real *a =
                        fsi_particles_real(ps[c], fsi_particles_find(ps[c], FSI_FLD_ACC));
                    for (size_t q = 0; q < (size_t)n * dim; q++) {
                        v[q] += dt * a[q];
                        x[q] += dt * v[q];
                    }
                }
                const int fa = fsi_particles_find(ps[0], FSI_FLD_ACC);
                const int fS = fsi_particles_find(ps[0], FSI_ULSPH_F_DEV);
                assert_memory_equal(fsi_particles_real(ps[0], fa), fsi_particles_real(ps[1], fa),
                                    (size_t)n * dim * sizeof(fsi_real));
                assert_memory_equal(fsi_particles_real(ps[0], fS), fsi_particles_real(ps[1], fS),
                                    (size_t)n * 9 * sizeof(fsi_real));
            }
            const int64_t b0 = fsi_ulsph_get_stats(u[0])->n_builds;
            const int64_t b1 = fsi_ulsph_get_stats(u[1])->n_builds;
            assert_true(b0 == 200); /* create + 199 steps that moved */
            if (!(b1 >= 2 && b1 <= 10)) {
                fail_msg("dim %d, stab %d: %lld builds with the skin", dim, stab, (long long)b1);
            }
            assert_true(fsi_ulsph_get_stats(u[0])->mean_neighbours ==
                        fsi_ulsph_get_stats(u[1])->mean_neighbours || b1 < b0);
            for (int c = 0; c < 2; c++) {
                fsi_ulsph_destroy(&u[c]);
                fsi_particles_destroy(&ps[c]);
            }
        }
    }
}

static void test_energy_dt_and_args(void **state)
{
    (void)state;
    struct fsi_particles *ps = block(3, 4, 0);
    struct fsi_ulsph_params p = params(FSI_UL_NONE);
    p.S0[0] = 1e8; /* uniaxial: S = dev, p0 = -1e8/3 */
    fsi_ulsph *u = NULL;
    assert_int_equal(fsi_ulsph_create(&p, ps, &u), FSI_OK);
    assert_int_equal(fsi_ulsph_compute_stress(u, 0), FSI_OK);
    struct fsi_ulsph_energy e;
    fsi_ulsph_compute_energy(u, &e);
    const double vol = 64 * DP * DP * DP, G = p.mat.mu;
    const double ss = pow(2e8 / 3, 2) + 2 * pow(1e8 / 3, 2);
    assert_close(e.strain, vol * ss / (4 * G), 1e-12 * vol * ss / G);
    assert_close(e.kinetic, 0, 0);
    assert_close(fsi_ulsph_stable_dt(u, 0.3), 0.3 * p.h / p.mat.c0, 1e-15);
    assert_int_equal(fsi_ulsph_compute_output(u), FSI_OK);
    const fsi_real *sig = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_STRESS));
    assert_close(sig[0], 1e8, 1e-6);
    assert_close(sig[4], 0, 1e-6);
    fsi_ulsph_destroy(&u);
    struct fsi_ulsph_params bad = params(FSI_UL_CONSERVATIVE_SMOOTHING);
    bad.cs_alpha = 0;
    assert_int_equal(fsi_ulsph_create(&bad, ps, &u), FSI_ERR_ARG);
    bad = params(FSI_UL_ARTIFICIAL_STRESS);
    bad.as_n = 0;
    assert_int_equal(fsi_ulsph_create(&bad, ps, &u), FSI_ERR_ARG);
    bad = params(FSI_UL_NONE);
    bad.skin = -0.1;
    assert_int_equal(fsi_ulsph_create(&bad, ps, &u), FSI_ERR_ARG);
    bad = params(FSI_UL_NONE);
    bad.h = 0.1 * DP;
    assert_int_equal(fsi_ulsph_create(&bad, ps, &u), FSI_ERR_ARG);
    assert_null(u);
    fsi_err_clear();
    fsi_particles_destroy(&ps);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_art_stress_tensor),
        cmocka_unit_test(test_corrected_linear_field),
        cmocka_unit_test(test_momentum),
        cmocka_unit_test(test_smoothing),
        cmocka_unit_test(test_kernel_gradient),
        cmocka_unit_test(test_verlet_lists),
        cmocka_unit_test(test_energy_dt_and_args),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
