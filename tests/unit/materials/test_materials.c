/* SPDX-License-Identifier: MIT
 * tests/unit/materials/test_materials.c - conformance suite for materials/material.h.
 *
 * Every expected stress is a closed form for a homogeneous F, written out here from the
 * model equations (docs/materials.md), not obtained from the library's own helpers. Tensors are
 * 3x3 row-major. The 3x3 products, inverse, rotations and von Mises used for checking are
 * local to this file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "materials/material.h"
#include "testutil.h"

#define E_STEEL 2.0e11
#define NU_STEEL 0.3
#define RHO_STEEL 7800.0
#define YIELD_STEEL 2.5e8
#define H_STEEL 2.0e9
#define PI 3.14159265358979323846

/* ---- checking helpers ------------------------------------------------------------------- */

static const double ZERO9[9] = {0};
static const double I9[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

static void mul(const double *a, const double *b, double *c)
{
    for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
            c[r * 3 + s] = a[r * 3] * b[s] + a[r * 3 + 1] * b[3 + s] + a[r * 3 + 2] * b[6 + s];
        }
    }
}

static void transpose(const double *a, double *at)
{
    for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
            at[s * 3 + r] = a[r * 3 + s];
        }
    }
}

static double maxabs(const double *a)
{
    double m = 0;
    for (int k = 0; k < 9; k++) {
        m = fmax(m, fabs(a[k]));
    }
    return m;
}

static void diag(double a, double b, double c, double *m)
{
    memset(m, 0, 9 * sizeof(*m));
    m[0] = a;
    m[4] = b;
    m[8] = c;
}

/* Rotation by @p angle about unit(axis), Rodrigues: R = I + sin t K + (1 - cos t) K^2. */
static void rotation(double ax, double ay, double az, double angle, double *R)
{
    const double n = sqrt(ax * ax + ay * ay + az * az);
    ax /= n;
    ay /= n;
    az /= n;
    const double K[9] = {0, -az, ay, az, 0, -ax, -ay, ax, 0};
    double K2[9];
    mul(K, K, K2);
    for (int k = 0; k < 9; k++) {
        R[k] = I9[k] + sin(angle) * K[k] + (1.0 - cos(angle)) * K2[k];
    }
}

/* Von Mises sqrt(3/2 s:s) of a symmetric S, s = dev S. */
static double von_mises(const double *S)
{
    const double p = (S[0] + S[4] + S[8]) / 3.0;
    double ss = 0;
    for (int k = 0; k < 9; k++) {
        const double s = S[k] - (k % 4 == 0 ? p : 0.0);
        ss += s * s;
    }
    return sqrt(1.5 * ss);
}

static struct fsi_material make(int model, double young, double nu, double yield, double hard)
{
    struct fsi_material_params prm = {.model = model,
                                      .rho0 = RHO_STEEL,
                                      .young = young,
                                      .poisson = nu,
                                      .yield = yield,
                                      .hardening = hard};
    struct fsi_material mat;
    memset(&mat, 0, sizeof mat);
    fsi_err_clear();
    assert_int_equal(fsi_material_init(&prm, &mat), FSI_OK);
    return mat;
}

static struct fsi_material make_steel(int model)
{
    return make(model, E_STEEL, NU_STEEL, YIELD_STEEL, H_STEEL);
}

/* Hand Lame constants of steel. */
static const double LAM_STEEL = E_STEEL * NU_STEEL / ((1 + NU_STEEL) * (1 - 2 * NU_STEEL));
static const double MU_STEEL = E_STEEL / (2 * (1 + NU_STEEL));
static const double K_STEEL = E_STEEL / (3 * (1 - 2 * NU_STEEL));

/* ---- fsi_material_init ------------------------------------------------------------------- */

/* Steel: derived constants match hand values (c0 = sqrt((lambda + 2G)/rho) = 5875.10 m/s). */
static void test_init_steel(void **state)
{
    (void)state;
    for (int m = 0; m < FSI_MAT_COUNT; m++) {
        struct fsi_material mat = make_steel(m);
        assert_int_equal(mat.prm.model, m);
        assert_close(mat.lambda, 1.1538461538461538e11, 1e-12 * E_STEEL);
        assert_close(mat.mu, 7.6923076923076923e10, 1e-12 * E_STEEL);
        assert_close(mat.bulk, 1.6666666666666667e11, 1e-12 * E_STEEL);
        assert_close(mat.c0, 5875.10, 1e-4 * 5875.10);
        assert_close(mat.prm.young, E_STEEL, 0);
    }
    /* Near the admissible bounds of nu, and elastic models ignore yield/hardening. */
    struct fsi_material_params prm = {FSI_MAT_NEOHOOKE, 1000.0, 1e6, 0.499, 0.0, -1.0};
    struct fsi_material mat;
    assert_int_equal(fsi_material_init(&prm, &mat), FSI_OK);
    prm.poisson = -0.99;
    assert_int_equal(fsi_material_init(&prm, &mat), FSI_OK);
    assert_close(mat.c0, sqrt((mat.bulk + 4.0 * mat.mu / 3.0) / 1000.0), 1e-12 * mat.c0);
    /* Perfect plasticity (H = 0) is allowed. */
    make(FSI_MAT_J2, E_STEEL, NU_STEEL, YIELD_STEEL, 0.0);
}

struct bad_case {
    int model;
    double rho0, young, poisson, yield, hardening;
    fsi_err code;
    const char *msg; /* expected substring of the message */
};

/* Bad parameters give FSI_ERR_CONFIG and a message naming the parameter (and its value). */
static void test_init_rejects(void **state)
{
    (void)state;
    const double nan = NAN, inf = INFINITY;
    const struct bad_case cases[] = {
        {FSI_MAT_SVK, 7800, 0.0, 0.3, 0, 0, FSI_ERR_CONFIG, "Young's modulus 0"},
        {FSI_MAT_SVK, 7800, -2e11, 0.3, 0, 0, FSI_ERR_CONFIG, "Young's modulus -2e+11"},
        {FSI_MAT_SVK, 7800, nan, 0.3, 0, 0, FSI_ERR_CONFIG, "Young's modulus"},
        {FSI_MAT_SVK, 7800, inf, 0.3, 0, 0, FSI_ERR_CONFIG, "Young's modulus"},
        {FSI_MAT_LINEAR_ELASTIC, 7800, 2e11, 0.5, 0, 0, FSI_ERR_CONFIG,
         "poisson ratio 0.5 outside (-1, 0.5)"},
        {FSI_MAT_LINEAR_ELASTIC, 7800, 2e11, -1.0, 0, 0, FSI_ERR_CONFIG,
         "poisson ratio -1 outside (-1, 0.5)"},
        {FSI_MAT_NEOHOOKE, 7800, 2e11, 0.6, 0, 0, FSI_ERR_CONFIG,
         "poisson ratio 0.6 outside (-1, 0.5)"},
        {FSI_MAT_NEOHOOKE, 7800, 2e11, nan, 0, 0, FSI_ERR_CONFIG, "poisson ratio"},
        {FSI_MAT_SVK, 0.0, 2e11, 0.3, 0, 0, FSI_ERR_CONFIG, "rho0 0"},
        {FSI_MAT_SVK, -1.0, 2e11, 0.3, 0, 0, FSI_ERR_CONFIG, "rho0 -1"},
        {FSI_MAT_SVK, nan, 2e11, 0.3, 0, 0, FSI_ERR_CONFIG, "rho0"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, 0.0, 1e9, FSI_ERR_CONFIG, "yield stress 0"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, -1e8, 1e9, FSI_ERR_CONFIG, "yield stress -1e+08"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, nan, 1e9, FSI_ERR_CONFIG, "yield stress"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, 2.5e8, -1.0, FSI_ERR_CONFIG, "hardening modulus -1"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, 2.5e8, nan, FSI_ERR_CONFIG, "hardening modulus"},
        {FSI_MAT_J2, 7800, 2e11, 0.3, 2.5e8, inf, FSI_ERR_CONFIG, "hardening modulus"},
        {-1, 7800, 2e11, 0.3, 2.5e8, 0, FSI_ERR_CONFIG, "model -1"},
        {FSI_MAT_COUNT, 7800, 2e11, 0.3, 2.5e8, 0, FSI_ERR_CONFIG, "model"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const struct bad_case *b = &cases[c];
        struct fsi_material_params prm = {b->model,   b->rho0,  b->young,
                                          b->poisson, b->yield, b->hardening};
        struct fsi_material mat;
        fsi_err_clear();
        const fsi_err e = fsi_material_init(&prm, &mat);
        if (e != b->code || strstr(fsi_err_first(), b->msg) == NULL) {
            print_error("case %zu: got %d \"%s\", expected %d with \"%s\"\n", c, (int)e,
                        fsi_err_first(), (int)b->code, b->msg);
            fail();
        }
    }
    struct fsi_material_params good = {FSI_MAT_SVK, 7800, 2e11, 0.3, 0, 0};
    struct fsi_material mat;
    fsi_err_clear();
    assert_int_equal(fsi_material_init(NULL, &mat), FSI_ERR_ARG);
    assert_int_equal(fsi_material_init(&good, NULL), FSI_ERR_ARG);
    fsi_err_clear();
}

/* ---- every model: reference state, invalid F ---------------------------------------------- */

/* F = I: P = 0 (to 1e-12 E), energy 0, J2 history untouched. */
static void test_identity_zero_stress(void **state)
{
    (void)state;
    for (int m = 0; m < FSI_MAT_COUNT; m++) {
        struct fsi_material mat = make_steel(m);
        double hist[FSI_MAT_NHIST] = {0}, P[9];
        assert_int_equal(fsi_material_pk1(&mat, I9, hist, P), 0);
        assert_close_n(P, ZERO9, 9, 1e-12 * E_STEEL);
        assert_close(fsi_material_energy(&mat, I9, hist), 0.0, 1e-12 * E_STEEL);
        for (int k = 0; k < FSI_MAT_NHIST; k++) {
            assert_close(hist[k], 0.0, 0.0);
        }
    }
}

/* det F <= 0 or a non-finite F: -1, P = 0, history unchanged, energy NaN, Cauchy zero. */
static void test_invalid_deformation(void **state)
{
    (void)state;
    double bad[5][9];
    diag(-1, 1, 1, bad[0]);           /* reflection, det -1 */
    memset(bad[1], 0, sizeof bad[1]); /* collapsed */
    diag(1, 1, 0, bad[2]);            /* flattened, det 0 */
    memcpy(bad[3], I9, sizeof bad[3]);
    bad[3][5] = NAN;
    memcpy(bad[4], I9, sizeof bad[4]);
    bad[4][1] = INFINITY;
    for (int m = 0; m < FSI_MAT_COUNT; m++) {
        struct fsi_material mat = make_steel(m);
        for (int b = 0; b < 5; b++) {
            double hist[FSI_MAT_NHIST] = {1e-3, -5e-4, -5e-4, 0, 0, 2e-4, 1e-3};
            double hist0[FSI_MAT_NHIST], P[9], sig[9];
            memcpy(hist0, hist, sizeof hist);
            for (int k = 0; k < 9; k++) {
                P[k] = 123.0;
                sig[k] = 123.0;
            }
            assert_int_equal(fsi_material_pk1(&mat, bad[b], hist, P), -1);
            assert_close_n(P, ZERO9, 9, 0.0);
            assert_memory_equal(hist, hist0, sizeof hist);
            assert_true(isnan(fsi_material_energy(&mat, bad[b], hist)));
            fsi_material_cauchy(bad[b], I9, sig);
            assert_close_n(sig, ZERO9, 9, 0.0);
        }
    }
}

/* ---- linear elastic --------------------------------------------------------------------- */

/* Uniaxial strain: P11 = (lambda + 2 mu) e, P22 = P33 = lambda e (the last is the plane-strain
 * out-of-plane stress). Uniaxial stress F = diag(1 + e, 1 - nu e, 1 - nu e): P11 = E e, P22 = 0. */
static void test_linear_uniaxial(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_LINEAR_ELASTIC);
    const double e = 1e-4, tol = 1e-10 * E_STEEL * e;
    double F[9], P[9], want[9];
    diag(1 + e, 1, 1, F);
    assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
    diag((LAM_STEEL + 2 * MU_STEEL) * e, LAM_STEEL * e, LAM_STEEL * e, want);
    assert_close_n(P, want, 9, tol);
    assert_close(fsi_material_energy(&mat, F, NULL), 0.5 * (LAM_STEEL + 2 * MU_STEEL) * e * e,
                 1e-10 * E_STEEL * e * e);

    diag(1 + e, 1 - NU_STEEL * e, 1 - NU_STEEL * e, F);
    assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
    diag(E_STEEL * e, 0, 0, want);
    assert_close_n(P, want, 9, tol);
}

/* Simple shear F = I + g e1 (x) e2: P12 = P21 = mu g, everything else zero. */
static void test_linear_simple_shear(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_LINEAR_ELASTIC);
    const double g = 1e-3;
    double F[9], P[9], want[9] = {0};
    memcpy(F, I9, sizeof F);
    F[1] = g;
    assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
    want[1] = want[3] = MU_STEEL * g;
    assert_close_n(P, want, 9, 1e-10 * MU_STEEL * g);
}

/* Documents that the small-strain law is NOT objective: a 30 degree rigid rotation about z has
 * eps = diag(c - 1, c - 1, 0), so P = diag(2 (lambda + mu), 2 (lambda + mu), 2 lambda)(c - 1),
 * about -0.13 E for steel. Use SVK/Neo-Hookean/J2 when rotations are not small. */
static void test_linear_rotation_not_objective(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_LINEAR_ELASTIC);
    double R[9], P[9], want[9];
    const double c = cos(PI / 6);
    rotation(0, 0, 1, PI / 6, R);
    assert_int_equal(fsi_material_pk1(&mat, R, NULL, P), 0);
    diag(2 * (LAM_STEEL + MU_STEEL) * (c - 1), 2 * (LAM_STEEL + MU_STEEL) * (c - 1),
         2 * LAM_STEEL * (c - 1), want);
    assert_close_n(P, want, 9, 1e-10 * E_STEEL);
    assert_true(maxabs(P) > 0.1 * E_STEEL);
}

/* ---- St Venant-Kirchhoff ------------------------------------------------------------------ */

/* Uniaxial stress, exact at large strain for SVK: lateral stretch
 * lam_t = sqrt(1 - nu (lam^2 - 1)) gives E22 = E33 = -nu E11, S22 = S33 = 0 and
 * P11 = E lam (lam^2 - 1)/2, including the compressive limit point P11 = -E/(3 sqrt 3). */
static void test_svk_uniaxial_stress(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_SVK);
    const double lams[] = {0.6, 1.0 / sqrt(3.0), 0.9, 0.999, 1.001, 1.2, 1.5};
    for (size_t c = 0; c < sizeof lams / sizeof lams[0]; c++) {
        const double lam = lams[c];
        const double lt = sqrt(1 - NU_STEEL * (lam * lam - 1));
        double F[9], P[9], want[9];
        diag(lam, lt, lt, F);
        assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
        diag(E_STEEL * lam * (lam * lam - 1) / 2, 0, 0, want);
        assert_close_n(P, want, 9, 1e-10 * E_STEEL);
        const double E11 = (lam * lam - 1) / 2;
        assert_close(fsi_material_energy(&mat, F, NULL), 0.5 * E_STEEL * E11 * E11,
                     1e-10 * E_STEEL * E11 * E11);
    }
    double F[9], P[9];
    const double lam = 1.0 / sqrt(3.0), lt = sqrt(1 - NU_STEEL * (lam * lam - 1));
    diag(lam, lt, lt, F);
    assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
    assert_close(P[0], -E_STEEL / (3 * sqrt(3.0)), 1e-10 * E_STEEL);
}

/* Hydrostatic F = l I: E = e I, e = (l^2 - 1)/2, S = 3 K e I, P = l S, W = 9 K e^2 / 2.
 * Equibiaxial F = diag(l, l, 1): S11 = S22 = 2 (lambda + mu) e, S33 = 2 lambda e. */
static void test_svk_hydrostatic_equibiaxial(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_SVK);
    const double ls[] = {0.8, 1.1};
    for (int c = 0; c < 2; c++) {
        const double l = ls[c], e = (l * l - 1) / 2;
        double F[9], P[9], want[9];
        diag(l, l, l, F);
        assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
        const double s = 3 * K_STEEL * e;
        diag(l * s, l * s, l * s, want);
        assert_close_n(P, want, 9, 1e-10 * E_STEEL);
        assert_close(fsi_material_energy(&mat, F, NULL), 4.5 * K_STEEL * e * e,
                     1e-10 * E_STEEL * e * e);

        diag(l, l, 1, F);
        assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
        diag(l * 2 * (LAM_STEEL + MU_STEEL) * e, l * 2 * (LAM_STEEL + MU_STEEL) * e,
             2 * LAM_STEEL * e, want);
        assert_close_n(P, want, 9, 1e-10 * E_STEEL);
    }
}

/* Plane strain (F33 = 1, no out-of-plane shear): out-of-plane shear stays zero and the
 * out-of-plane stress is P33 = S33 = lambda (E11 + E22) for SVK, lambda ln J for Neo-Hookean. */
static void test_plane_strain(void **state)
{
    (void)state;
    const double F[9] = {1.05, 0.1, 0, 0.02, 0.97, 0, 0, 0, 1};
    const double E11 = (1.05 * 1.05 + 0.02 * 0.02 - 1) / 2, E22 = (0.1 * 0.1 + 0.97 * 0.97 - 1) / 2;
    const double J = 1.05 * 0.97 - 0.1 * 0.02;
    struct fsi_material svk = make_steel(FSI_MAT_SVK), nh = make_steel(FSI_MAT_NEOHOOKE);
    double P[9];
    assert_int_equal(fsi_material_pk1(&svk, F, NULL, P), 0);
    assert_close(P[8], LAM_STEEL * (E11 + E22), 1e-10 * E_STEEL);
    assert_close(P[2], 0, 0);
    assert_close(P[5], 0, 0);
    assert_close(P[6], 0, 0);
    assert_close(P[7], 0, 0);
    assert_int_equal(fsi_material_pk1(&nh, F, NULL, P), 0);
    assert_close(P[8], LAM_STEEL * log(J), 1e-10 * E_STEEL);
    assert_close(P[2], 0, 1e-14 * E_STEEL);
    assert_close(P[5], 0, 1e-14 * E_STEEL);
    assert_close(P[6], 0, 1e-14 * E_STEEL);
    assert_close(P[7], 0, 1e-14 * E_STEEL);
}

/* ---- Neo-Hookean ------------------------------------------------------------------------ */

/* F = diag(l, 1, 1): P = mu (F - F^-T) + lambda ln J F^-T gives
 * P11 = mu (l - 1/l) + lambda ln l / l, P22 = P33 = lambda ln l,
 * W = mu/2 (l^2 - 1) - mu ln l + lambda/2 ln^2 l. Hydrostatic F = l I:
 * P = (mu (l - 1/l) + 3 lambda ln l / l) I. Small strain: P11 -> (lambda + 2 mu) e. */
static void test_neohooke_uniaxial(void **state)
{
    (void)state;
    const double young = 1e7, nu = 0.45; /* rubber-like */
    struct fsi_material mat = make(FSI_MAT_NEOHOOKE, young, nu, 0, 0);
    const double lam = young * nu / ((1 + nu) * (1 - 2 * nu)), mu = young / (2 * (1 + nu));
    const double ls[] = {0.3, 0.9, 1.3, 2.5};
    for (int c = 0; c < 4; c++) {
        const double l = ls[c];
        double F[9], P[9], want[9];
        diag(l, 1, 1, F);
        assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
        diag(mu * (l - 1 / l) + lam * log(l) / l, lam * log(l), lam * log(l), want);
        assert_close_n(P, want, 9, 1e-10 * young);
        assert_close(fsi_material_energy(&mat, F, NULL),
                     mu / 2 * (l * l - 1) - mu * log(l) + lam / 2 * log(l) * log(l), 1e-10 * young);

        diag(l, l, l, F);
        assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
        const double p = mu * (l - 1 / l) + 3 * lam * log(l) / l;
        diag(p, p, p, want);
        assert_close_n(P, want, 9, 1e-10 * young);
    }
    const double e = 1e-6;
    double F[9], P[9];
    diag(1 + e, 1, 1, F);
    assert_int_equal(fsi_material_pk1(&mat, F, NULL, P), 0);
    assert_close(P[0], (lam + 2 * mu) * e, 1e-5 * (lam + 2 * mu) * e);
    assert_close(P[4], lam * e, 1e-5 * lam * e);
}

/* ---- objectivity ------------------------------------------------------------------------ */

/* Rigid rotations (30 degrees about z, 2 rad about (1, -2, 3)) give P = 0 for SVK, Neo-Hookean
 * and J2 (history stays zero), and P(R U) = R P(U) for a finite stretch U. */
static void test_rotation_objectivity(void **state)
{
    (void)state;
    double R[2][9];
    rotation(0, 0, 1, PI / 6, R[0]);
    rotation(1, -2, 3, 2.0, R[1]);
    const double U[9] = {1.1, 0.05, 0.02, 0.05, 0.95, -0.03, 0.02, -0.03, 1.02};
    const int models[] = {FSI_MAT_SVK, FSI_MAT_NEOHOOKE, FSI_MAT_J2};
    for (int m = 0; m < 3; m++) {
        struct fsi_material mat = make_steel(models[m]);
        for (int r = 0; r < 2; r++) {
            double hist[FSI_MAT_NHIST] = {0}, P[9];
            assert_int_equal(fsi_material_pk1(&mat, R[r], hist, P), 0);
            assert_close_n(P, ZERO9, 9, 1e-12 * E_STEEL);
            for (int k = 0; k < FSI_MAT_NHIST; k++) {
                assert_close(hist[k], 0.0, 0.0);
            }
            assert_close(fsi_material_energy(&mat, R[r], hist), 0.0, 1e-12 * E_STEEL);
            if (models[m] == FSI_MAT_J2) {
                continue; /* plastic objectivity: test_j2_objectivity */
            }
            double RU[9], PU[9], PRU[9], RPU[9];
            mul(R[r], U, RU);
            assert_int_equal(fsi_material_pk1(&mat, U, NULL, PU), 0);
            assert_int_equal(fsi_material_pk1(&mat, RU, NULL, PRU), 0);
            mul(R[r], PU, RPU);
            assert_close_n(PRU, RPU, 9, 1e-12 * E_STEEL);
            assert_close(fsi_material_energy(&mat, RU, NULL), fsi_material_energy(&mat, U, NULL),
                         1e-12 * E_STEEL);
        }
    }
}

/* J2 beyond yield: two plastic steps with U1, U2 give the same history and P(R U) = R P(U). */
static void test_j2_objectivity(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_J2);
    const double D[9] = {2e-3, 3e-3, 1e-3, 3e-3, -1e-3, 5e-4, 1e-3, 5e-4, -1e-3};
    double R[9];
    rotation(1, -2, 3, 2.0, R);
    double ha[FSI_MAT_NHIST] = {0}, hb[FSI_MAT_NHIST] = {0};
    for (int step = 1; step <= 2; step++) {
        double U[9], RU[9], PU[9], PRU[9], RPU[9];
        for (int k = 0; k < 9; k++) {
            U[k] = I9[k] + step * D[k];
        }
        mul(R, U, RU);
        assert_int_equal(fsi_material_pk1(&mat, U, ha, PU), 0);
        assert_int_equal(fsi_material_pk1(&mat, RU, hb, PRU), 0);
        mul(R, PU, RPU);
        assert_close_n(PRU, RPU, 9, 1e-9 * maxabs(PU));
        for (int k = 0; k < FSI_MAT_NHIST; k++) {
            assert_close(hb[k], ha[k], 1e-13);
        }
        assert_true(ha[6] > 0); /* both steps yield */
    }
}

/* ---- J2 plasticity ---------------------------------------------------------------------- */

/* Symmetric stretch U with U^2 = I + 2 e (e1 (x) e2 + e2 (x) e1), i.e. the Green strain is exactly
 * pure shear E12 = e, and its inverse. */
static void pure_shear(double e, double *U, double *Uinv)
{
    const double p = sqrt(1 + 2 * e), m = sqrt(1 - 2 * e);
    const double a = (p + m) / 2, b = (p - m) / 2, det = p * m;
    const double u[9] = {a, b, 0, b, a, 0, 0, 0, 1};
    const double ui[9] = {a / det, -b / det, 0, -b / det, a / det, 0, 0, 0, 1};
    memcpy(U, u, sizeof u);
    memcpy(Uinv, ui, sizeof ui);
}

/* Monotonic pure shear E12 = e in 100 steps, unloading, reloading and reverse yielding.
 * With tau = S12: elastic tau = 2 mu e up to tau_y = yield/sqrt 3; then (radial return is exact
 * on this proportional path) sqrt 3 tau = yield + H alpha, Ep12 = sqrt 3 alpha / 2,
 * alpha = (2 sqrt 3 mu e - yield) / (3 mu + H), tangent dtau/de = 2 mu H / (3 mu + H), i.e.
 * dtau/dgamma = G (H/3) / (G + H/3) in engineering shear gamma = 2e. Unloading is elastic with
 * slope 2 mu until tau = -(yield + H alpha_max)/sqrt 3. */
static void test_j2_shear_path(void **state)
{
    (void)state;
    struct fsi_material mat = make_steel(FSI_MAT_J2);
    const double mu = MU_STEEL, H = H_STEEL, sy = YIELD_STEEL, s3 = sqrt(3.0);
    const double e_y = sy / (2 * s3 * mu), tang = 2 * mu * H / (3 * mu + H);
    const double stol = 1e-8 * sy;
    double hist[FSI_MAT_NHIST] = {0};
    double U[9], Ui[9], P[9], S[9];
    const int nload = 100;
    const double de = 5 * e_y / nload;
    double tau_prev = 0, e = 0;
    int nplastic = 0;

    for (int n = 1; n <= nload; n++) { /* loading */
        e = n * de;
        pure_shear(e, U, Ui);
        assert_int_equal(fsi_material_pk1(&mat, U, hist, P), 0);
        mul(Ui, P, S);
        const double alpha = fmax(0.0, (2 * s3 * mu * e - sy) / (3 * mu + H));
        const double tau = 2 * mu * (e - s3 * alpha / 2);
        const double want[9] = {0, tau, 0, tau, 0, 0, 0, 0, 0};
        assert_close_n(S, want, 9, fmax(stol, 1e-10 * tau));
        assert_close(hist[6], alpha, 1e-12 + 1e-9 * alpha);
        assert_close(hist[5], s3 * alpha / 2, 1e-12 + 1e-9 * alpha);
        for (int v = 0; v < 5; v++) {
            assert_close(hist[v], 0.0, 1e-15);
        }
        if (alpha > 0) {
            assert_close(von_mises(S), sy + H * alpha, 1e-9 * sy);
            assert_close(tau, (sy + H * alpha) / s3, 1e-9 * sy);
            if (e - de > e_y) {
                assert_close((S[1] - tau_prev) / de, tang, 1e-6 * tang);
                nplastic++;
            }
        } else {
            assert_close(S[1], 2 * mu * e, 1e-10 * sy);
            assert_true(von_mises(S) <= sy * (1 + 1e-12));
        }
        tau_prev = S[1];
    }
    assert_true(nplastic > 50);

    /* Unload to tau = -0.8 tau_max and reload: elastic, alpha frozen. */
    const double e_max = e, alpha_max = hist[6], ep_max = hist[5], tau_max = tau_prev;
    const double e_min = e_max - 1.8 * tau_max / (2 * mu);
    const int nun = 40;
    for (int n = 1; n <= 2 * nun; n++) {
        const double de_un = (e_max - e_min) / nun;
        e = n <= nun ? e_max - n * de_un : e_min + (n - nun) * de_un;
        pure_shear(e, U, Ui);
        assert_int_equal(fsi_material_pk1(&mat, U, hist, P), 0);
        mul(Ui, P, S);
        assert_close(S[1], tau_max - 2 * mu * (e_max - e), 1e-9 * sy);
        assert_close(hist[6], alpha_max, 0.0);
        assert_close(hist[5], ep_max, 0.0);
    }
    assert_close(S[1], tau_max, 1e-9 * sy);

    /* Reverse yield at -(yield + H alpha_max)/sqrt 3, then alpha grows again:
     * alpha = alpha_max + (2 sqrt 3 mu (Ep12_max - e) - yield - H alpha_max) / (3 mu + H). */
    const double e_rev = ep_max - (sy + H * alpha_max) / (s3 * 2 * mu);
    for (int n = 1; n <= 40; n++) {
        e = e_max - n * (e_max - (e_rev - 2 * e_y)) / 40;
        pure_shear(e, U, Ui);
        assert_int_equal(fsi_material_pk1(&mat, U, hist, P), 0);
        mul(Ui, P, S);
        const double da =
            fmax(0.0, (2 * s3 * mu * (ep_max - e) - sy - H * alpha_max) / (3 * mu + H));
        assert_close(hist[6], alpha_max + da, 1e-12 + 1e-9 * alpha_max);
        assert_close(hist[5], ep_max - s3 * da / 2, 1e-12 + 1e-9 * alpha_max);
        if (da > 0) {
            assert_close(S[1], -(sy + H * (alpha_max + da)) / s3, 1e-9 * sy);
        }
    }
    assert_true(hist[6] > alpha_max);
}

/* Uniaxial strain E11 = e (F11 = sqrt(1 + 2e)), one big step and 50 small ones, with H > 0 and
 * H = 0: q = 2 mu (e - 3 alpha / 2) = yield + H alpha, so alpha = (2 mu e - yield) / (3 mu + H),
 * Ep = alpha (1, -1/2, -1/2), S11 = K e + 2q/3, S22 = S33 = K e - q/3. */
static void test_j2_uniaxial_strain(void **state)
{
    (void)state;
    const double Hs[] = {H_STEEL, 0.0};
    for (int c = 0; c < 2; c++) {
        const double H = Hs[c], sy = YIELD_STEEL, mu = MU_STEEL;
        struct fsi_material mat = make(FSI_MAT_J2, E_STEEL, NU_STEEL, sy, H);
        const double e = 5e-3;
        for (int nsteps = 1; nsteps <= 50; nsteps += 49) {
            double hist[FSI_MAT_NHIST] = {0}, F[9], P[9];
            for (int n = 1; n <= nsteps; n++) {
                diag(sqrt(1 + 2 * e * n / nsteps), 1, 1, F);
                assert_int_equal(fsi_material_pk1(&mat, F, hist, P), 0);
            }
            const double alpha = (2 * mu * e - sy) / (3 * mu + H), q = sy + H * alpha;
            double want[9];
            diag(F[0] * (K_STEEL * e + 2 * q / 3), K_STEEL * e - q / 3, K_STEEL * e - q / 3, want);
            assert_close_n(P, want, 9, 1e-9 * sy);
            assert_close(hist[6], alpha, 1e-9 * alpha);
            assert_close(hist[0], alpha, 1e-9 * alpha);
            assert_close(hist[1], -alpha / 2, 1e-9 * alpha);
            assert_close(hist[2], -alpha / 2, 1e-9 * alpha);
            assert_close(hist[3] + hist[4] + hist[5], 0.0, 1e-15);
            double S[9] = {0};
            S[0] = P[0] / F[0];
            S[4] = P[4];
            S[8] = P[8];
            assert_close(von_mises(S), q, 1e-9 * sy);
            /* Stored elastic energy: K/2 tr^2 + mu |dev Ee|^2 with |dev Ee| = q / (sqrt 6 mu). */
            assert_close(fsi_material_energy(&mat, F, hist),
                         0.5 * K_STEEL * e * e + q * q / (6 * mu), 1e-9 * sy * e);
        }
    }
}

/* ---- energy consistency ------------------------------------------------------------------- */

static void check_energy_gradient(const struct fsi_material *mat, const double *F,
                                  const double *hist)
{
    double P[9], dW[9], h0[FSI_MAT_NHIST] = {0}, h1[FSI_MAT_NHIST] = {0};
    if (hist != NULL) {
        memcpy(h0, hist, sizeof h0);
        memcpy(h1, hist, sizeof h1);
    }
    assert_int_equal(fsi_material_pk1(mat, F, h1, P), 0);
    assert_memory_equal(h0, h1, sizeof h0); /* elastic state: no history update */
    const double h = 1e-6;
    for (int k = 0; k < 9; k++) {
        double Fp[9], Fm[9];
        memcpy(Fp, F, sizeof Fp);
        memcpy(Fm, F, sizeof Fm);
        Fp[k] += h;
        Fm[k] -= h;
        dW[k] = (fsi_material_energy(mat, Fp, h0) - fsi_material_energy(mat, Fm, h0)) / (2 * h);
    }
    assert_close_n(dW, P, 9, 1e-6 * maxabs(P));
}

/* P = dW/dF by central differences (relative 1e-6) at finite strain for SVK and Neo-Hookean,
 * and at small strain for linear elastic and for J2 inside the yield surface (with Ep != 0). */
static void test_energy_derivative(void **state)
{
    (void)state;
    const double F1[9] = {1.1, 0.2, -0.05, 0.03, 0.9, 0.1, 0.07, -0.12, 1.05};
    const double F2[9] = {1.6, 0.4, 0.1, -0.2, 0.7, 0.3, 0.1, 0.0, 1.3};
    const double M[9] = {1.0, 0.3, -0.5, 0.2, -0.7, 0.4, 0.6, -0.1, 0.5};
    double Fs[9];
    for (int k = 0; k < 9; k++) {
        Fs[k] = I9[k] + 1e-4 * M[k];
    }
    struct fsi_material svk = make_steel(FSI_MAT_SVK), nh = make(FSI_MAT_NEOHOOKE, 1e7, 0.45, 0, 0);
    struct fsi_material le = make_steel(FSI_MAT_LINEAR_ELASTIC), j2 = make_steel(FSI_MAT_J2);
    check_energy_gradient(&svk, F1, NULL);
    check_energy_gradient(&svk, F2, NULL);
    check_energy_gradient(&nh, F1, NULL);
    check_energy_gradient(&nh, F2, NULL);
    check_energy_gradient(&le, Fs, NULL);
    check_energy_gradient(&j2, Fs, NULL);
    const double hist[FSI_MAT_NHIST] = {1e-4, -5e-5, -5e-5, 1e-5, -2e-5, 2e-5, 1.5e-4};
    check_energy_gradient(&j2, Fs, hist);
}

/* ---- Cauchy stress, names ------------------------------------------------------------------- */

/* sigma = P F^T / det F for a hand example (det F = 3), and the Neo-Hookean uniaxial Cauchy
 * stress sigma = mu/J (b - I) + lambda ln J / J I: sigma11 = mu (l - 1/l) + lambda ln l / l,
 * sigma22 = lambda ln l / l; SVK Cauchy stress is symmetric for a general F. */
static void test_cauchy(void **state)
{
    (void)state;
    const double F[9] = {2, 0.5, 0, 0, 1, 0, 0, 0, 1.5};
    const double P[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const double want[9] = {1, 2.0 / 3, 1.5, 3.5, 5.0 / 3, 3, 6, 8.0 / 3, 4.5};
    double sig[9];
    fsi_material_cauchy(F, P, sig);
    assert_close_n(sig, want, 9, 1e-14);

    struct fsi_material nh = make_steel(FSI_MAT_NEOHOOKE);
    const double l = 1.4;
    double Fl[9], Pl[9], wl[9];
    diag(l, 1, 1, Fl);
    assert_int_equal(fsi_material_pk1(&nh, Fl, NULL, Pl), 0);
    fsi_material_cauchy(Fl, Pl, sig);
    diag(MU_STEEL * (l - 1 / l) + LAM_STEEL * log(l) / l, LAM_STEEL * log(l) / l,
         LAM_STEEL * log(l) / l, wl);
    assert_close_n(sig, wl, 9, 1e-10 * E_STEEL);

    struct fsi_material svk = make_steel(FSI_MAT_SVK);
    const double G[9] = {1.1, 0.2, -0.05, 0.03, 0.9, 0.1, 0.07, -0.12, 1.05};
    double PG[9], st[9];
    assert_int_equal(fsi_material_pk1(&svk, G, NULL, PG), 0);
    fsi_material_cauchy(G, PG, sig);
    transpose(sig, st);
    assert_close_n(sig, st, 9, 1e-12 * E_STEEL);
}

static void test_names(void **state)
{
    (void)state;
    const char *names[] = {"linear_elastic", "svk", "neo_hookean", "j2"};
    assert_int_equal(FSI_MAT_COUNT, 4);
    for (int m = 0; m < FSI_MAT_COUNT; m++) {
        assert_string_equal(fsi_material_name(m), names[m]);
        assert_int_equal(fsi_material_from_name(names[m]), m);
    }
    assert_string_equal(fsi_material_name(-1), "unknown");
    assert_string_equal(fsi_material_name(FSI_MAT_COUNT), "unknown");
    assert_int_equal(fsi_material_from_name("SVK"), -1);
    assert_int_equal(fsi_material_from_name(""), -1);
    assert_int_equal(fsi_material_from_name("j2 "), -1);
    assert_int_equal(fsi_material_from_name(NULL), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_steel),
        cmocka_unit_test(test_init_rejects),
        cmocka_unit_test(test_identity_zero_stress),
        cmocka_unit_test(test_invalid_deformation),
        cmocka_unit_test(test_linear_uniaxial),
        cmocka_unit_test(test_linear_simple_shear),
        cmocka_unit_test(test_linear_rotation_not_objective),
        cmocka_unit_test(test_svk_uniaxial_stress),
        cmocka_unit_test(test_svk_hydrostatic_equibiaxial),
        cmocka_unit_test(test_plane_strain),
        cmocka_unit_test(test_neohooke_uniaxial),
        cmocka_unit_test(test_rotation_objectivity),
        cmocka_unit_test(test_j2_objectivity),
        cmocka_unit_test(test_j2_shear_path),
        cmocka_unit_test(test_j2_uniaxial_strain),
        cmocka_unit_test(test_energy_derivative),
        cmocka_unit_test(test_cauchy),
        cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
