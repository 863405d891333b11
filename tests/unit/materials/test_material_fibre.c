/* SPDX-License-Identifier: MIT
 * tests/unit/materials/test_material_fibre.c - the plane-strain fibre of materials/material.h
 * (fsi_material_fibre: sigma_yy = 0, eps_zz = 0, small strain), the section update of a beam
 * standing for a plate. Expected values: Hooke's law in closed form for the elastic laws; for
 * J2 an independent integration of the rate equations written here (forward Euler with the
 * continuum elastoplastic tangent, its substep count doubled to show it converged), first
 * yield and the fully plastic stress from the yield condition by hand. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "materials/material.h"
#include "testutil.h"

#define E0 2.0e11
#define NU0 0.3
#define SY 2.5e8

static struct fsi_material make(int model, double nu, double hard)
{
    struct fsi_material_params p = {
        .model = model, .rho0 = 7800, .young = E0, .poisson = nu, .yield = SY, .hardening = hard};
    struct fsi_material m;
    assert_int_equal(fsi_material_init(&p, &m), FSI_OK);
    return m;
}

/* Elastic laws: sigma_xx = E/(1 - nu^2) eps, sigma_zz = nu sigma_xx, energy E' eps^2 / 2; at
 * nu = 0.34 the plate is 1/(1 - 0.34^2) = 1.1307 times stiffer than a uniaxial fibre (the 13 %
 * a uniaxial update would add to a plate's deflection). */
static void test_fibre_elastic_plane_strain(void **state)
{
    (void)state;
    const int models[3] = {FSI_MAT_LINEAR_ELASTIC, FSI_MAT_SVK, FSI_MAT_NEOHOOKE};
    for (int k = 0; k < 3; k++) {
        for (double nu = 0.0; nu < 0.45; nu += 0.17) {
            struct fsi_material m = make(models[k], nu, 0);
            const double eps = -3.7e-4, Ep = E0 / (1 - nu * nu);
            double sig[2];
            assert_int_equal(fsi_material_fibre(&m, eps, NULL, sig), 0);
            assert_close(sig[0], Ep * eps, 1e-12 * Ep * fabs(eps));
            assert_close(sig[1], nu * Ep * eps, 1e-12 * Ep * fabs(eps));
            assert_close(fsi_material_fibre_energy(&m, sig), 0.5 * Ep * eps * eps,
                         1e-12 * Ep * eps * eps);
        }
    }
    struct fsi_material m = make(FSI_MAT_SVK, 0.34, 0);
    double sig[2];
    fsi_material_fibre(&m, 1e-3, NULL, sig);
    assert_close(sig[0] / (E0 * 1e-3), 1.0 / (1 - 0.34 * 0.34), 1e-12);
    assert_close(sig[0] / (E0 * 1e-3), 1.1307, 1e-4);
}

/* One forward-Euler substep of the rate equations on diagonal (xx yy zz) tensors, the yy strain
 * increment chosen so that d sigma_yy = 0 and eps_zz fixed: d sigma = C de, minus, when yielding
 * and loading, 6 mu^2 (n . de) / (3 mu + H) n; d alpha = sqrt(3/2) 2 mu (n . de) / (3 mu + H). */
static void rate_step(const struct fsi_material *m, double s[3], double *alpha, double dexx)
{
    const double lam = m->lambda, mu = m->mu, H = m->prm.hardening;
    const double p = (s[0] + s[1] + s[2]) / 3;
    double n[3], nn = 0;
    for (int d = 0; d < 3; d++) {
        n[d] = s[d] - p;
        nn += n[d] * n[d];
    }
    nn = sqrt(nn);
    for (int d = 0; d < 3; d++) {
        n[d] = nn > 0 ? n[d] / nn : 0;
    }
    const bool on_surface = sqrt(1.5) * nn >= SY + H * *alpha - 1e-9 * SY;
    double D[3][3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            D[i][j] = lam + (i == j) * 2 * mu;
        }
    }
    double de[3] = {dexx, -D[1][0] * dexx / D[1][1], 0};
    const bool plastic = on_surface && n[0] * de[0] + n[1] * de[1] > 0;
    if (plastic) {
        const double c = 6 * mu * mu / (3 * mu + H);
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                D[i][j] -= c * n[i] * n[j];
            }
        }
        de[1] = -D[1][0] * dexx / D[1][1];
        *alpha += sqrt(1.5) * 2 * mu * (n[0] * de[0] + n[1] * de[1]) / (3 * mu + H);
    }
    for (int i = 0; i < 3; i++) {
        s[i] += D[i][0] * de[0] + D[i][1] * de[1];
    }
}

/* A strain path of segments (targets), integrated both ways; the worst difference of sigma_xx
 * at the segment ends relative to the yield stress, and of the reference with itself. */
static void check_path(const struct fsi_material *m, const double *targets, int n, int steps,
                       double *err, double *ref_err)
{
    double hist[FSI_MAT_NHIST] = {0}, eps = 0;
    double r1[3] = {0, 0, 0}, a1 = 0, r2[3] = {0, 0, 0}, a2 = 0;
    *err = *ref_err = 0;
    for (int k = 0; k < n; k++) {
        const double d = (targets[k] - eps) / steps;
        double sig[2];
        for (int q = 0; q < steps; q++) {
            eps += d;
            assert_int_equal(fsi_material_fibre(m, eps, hist, sig), 0);
        }
        for (int q = 0; q < 1000 * steps; q++) {
            rate_step(m, r1, &a1, d / 1000);
        }
        for (int q = 0; q < 2000 * steps; q++) {
            rate_step(m, r2, &a2, d / 2000);
        }
        *err = fmax(*err, fabs(sig[0] - r2[0]) / SY);
        *err = fmax(*err, fabs(sig[1] - r2[2]) / SY);
        *ref_err = fmax(*ref_err, fabs(r1[0] - r2[0]) / SY);
        assert_close(hist[6], a2, 1e-2 * a2 + 1e-12);
    }
}

/* J2 fibres against the rate integration: monotonic tension, compression, and a cycle
 * (5 eps_y, -5 eps_y, back to 2 eps_y), with hardening and perfectly plastic; 20 increments per
 * segment in the fibre (its radial return is backward Euler), 20000 and 40000 substeps in the
 * reference. */
static void test_fibre_j2_against_rate_integration(void **state)
{
    (void)state;
    const double hards[2] = {2.0e9, 0.0};
    for (int h = 0; h < 2; h++) {
        struct fsi_material m = make(FSI_MAT_J2, NU0, hards[h]);
        const double ey = SY / (E0 / (1 - NU0 * NU0));
        const double mono[1] = {10 * ey}, comp[1] = {-10 * ey};
        const double cyc[3] = {5 * ey, -5 * ey, 2 * ey};
        double err, ref, err2, ref2;
        check_path(&m, mono, 1, 20, &err, &ref);
        printf("# fibre J2 (H = %.0e): tension to 10 eps_y: |sigma - sigma_ref| / sigma_y = "
               "%.1e (reference converged to %.1e)\n",
               hards[h], err, ref);
        assert_true(err < 1e-3 && ref < 1e-3);
        check_path(&m, comp, 1, 20, &err, &ref);
        assert_true(err < 1e-3 && ref < 1e-3);
        /* the cycle is not a radial path: the return mapping (backward Euler) is first order in
         * the increment, so ten times finer increments must cut the error about tenfold */
        check_path(&m, cyc, 3, 20, &err, &ref);
        check_path(&m, cyc, 3, 200, &err2, &ref2);
        printf("# fibre J2 (H = %.0e): cycle +-5 eps_y: %.1e with 20 increments per segment, "
               "%.1e with 200 (reference %.1e)\n",
               hards[h], err, err2, ref2);
        assert_true(ref < 1e-3 && ref2 < 1e-3);
        assert_true(err < 1e-2);
        assert_true(err2 < 0.2 * err + 2 * ref2);
    }
}

/* First yield: the elastic fibre has sigma_zz = nu sigma_xx, so q = |sigma| sqrt(1 - nu + nu^2)
 * reaches sigma_y at eps_1 = sigma_y / (E' sqrt(1 - nu + nu^2)): below it no plastic strain,
 * above it some. Perfectly plastic and far beyond: the flow keeps eps_zz^p = 0, so
 * sigma_zz = sigma_xx / 2 and sigma_xx = 2 sigma_y / sqrt 3. */
static void test_fibre_j2_first_yield_and_limit(void **state)
{
    (void)state;
    struct fsi_material m = make(FSI_MAT_J2, NU0, 0.0);
    const double Ep = E0 / (1 - NU0 * NU0), e1 = SY / (Ep * sqrt(1 - NU0 + NU0 * NU0));
    double hist[FSI_MAT_NHIST] = {0}, sig[2];
    assert_int_equal(fsi_material_fibre(&m, 0.999 * e1, hist, sig), 0);
    assert_close(hist[6], 0.0, 0);
    assert_int_equal(fsi_material_fibre(&m, 1.001 * e1, hist, sig), 0);
    assert_true(hist[6] > 0);
    for (int k = 1; k <= 200; k++) {
        fsi_material_fibre(&m, 1.001 * e1 + 0.5 * k * e1, hist, sig);
    }
    printf("# fibre J2, perfectly plastic at 100 eps_1: sigma_xx / (2 sigma_y / sqrt 3) = %.6f, "
           "sigma_zz / sigma_xx = %.6f\n",
           sig[0] / (2 * SY / sqrt(3.0)), sig[1] / sig[0]);
    assert_close(sig[0], 2 * SY / sqrt(3.0), 1e-4 * SY);
    assert_close(sig[1] / sig[0], 0.5, 1e-3);
}

/* Every call commits, and a repeated call at the same strain changes nothing (the returned state
 * lies on the yield surface); a non-finite strain returns -1 with zero stress and the history
 * untouched. */
static void test_fibre_j2_commit_and_bad_input(void **state)
{
    (void)state;
    struct fsi_material m = make(FSI_MAT_J2, NU0, 2.0e9);
    double hist[FSI_MAT_NHIST] = {0}, sig[2], sig2[2];
    assert_int_equal(fsi_material_fibre(&m, 5e-3, hist, sig), 0);
    double h1[FSI_MAT_NHIST];
    memcpy(h1, hist, sizeof h1);
    assert_int_equal(fsi_material_fibre(&m, 5e-3, hist, sig2), 0);
    assert_close_n(hist, h1, FSI_MAT_NHIST, 1e-12 * h1[6]);
    assert_close_n(sig2, sig, 2, 1e-9 * SY);
    assert_close(hist[3] + hist[4] + hist[5], 0.0, 0);             /* no shear */
    assert_close(hist[0] + hist[1] + hist[2], 0.0, 1e-12 * h1[6]); /* deviatoric flow */
    memcpy(h1, hist, sizeof h1);
    assert_int_equal(fsi_material_fibre(&m, NAN, hist, sig), -1);
    assert_close(sig[0], 0.0, 0);
    assert_memory_equal(hist, h1, sizeof h1);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fibre_elastic_plane_strain),
        cmocka_unit_test(test_fibre_j2_against_rate_integration),
        cmocka_unit_test(test_fibre_j2_first_yield_and_limit),
        cmocka_unit_test(test_fibre_j2_commit_and_bad_input),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
