/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph.c - the total-Lagrangian SPH solid (solid_tlsph/tlsph.h).
 *
 * Bodies are built as the app builds them: a box lattice from fsi_lattice_fill, masses
 * rho0 dp^dim, h = 1.3 dp, then fsi_tlsph_create. Every expected value is derived by hand from
 * the formulation (solid_tlsph/tlsph.h) or from an O(N^2) loop over reference pairs; the
 * 3x3 algebra and the St Venant-Kirchhoff law used for checking are local to this file. Lattice
 * index k_d of a particle is (X_d / dp - 1/2); the body surface lies dp/2 outside the outer
 * layer. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/geometry.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/particles.h"
#include "materials/material.h"
#include "solid_tlsph/tlsph.h"

#define DP 0.1
#define HFAC 1.3
#define RHO0 1000.0
#define YOUNG 1.0e7
#define NU 0.3
#define PI 3.14159265358979323846

/* ---- helpers --------------------------------------------------------------------------------- */

struct body {
    int dim;
    int nk[3];  /* lattice points per direction */
    fsi_idx n;  /* particles */
    fsi_real m; /* particle mass rho0 dp^dim */
    struct fsi_particles *ps;
    fsi_tlsph *t;
};

static struct fsi_tlsph_params params(int kernel, int model)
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

/* A particle set holding the box lattice nx x ny (x nz) with spacing DP; no model yet. */
static void body_fill(struct body *b, int dim, int nx, int ny, int nz)
{
    memset(b, 0, sizeof *b);
    b->dim = dim;
    b->nk[0] = nx;
    b->nk[1] = ny;
    b->nk[2] = dim == 3 ? nz : 1;
    struct fsi_shape box = {
        .kind = FSI_SHAPE_BOX, .a = {0, 0, 0}, .b = {nx * DP, ny * DP, nz * DP}};
    fsi_real *x = NULL;
    fsi_idx n = 0;
    assert_int_equal(fsi_lattice_fill(dim, DP, &box, 1, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, b->nk[0] * b->nk[1] * b->nk[2]);
    b->n = n;
    assert_int_equal(fsi_particles_create(dim, n, &b->ps), FSI_OK);
    assert_int_equal(fsi_particles_add(b->ps, n, NULL), FSI_OK);
    memcpy(fsi_particles_real(b->ps, b->ps->f_x), x, sizeof(fsi_real) * (size_t)n * dim);
    fsi_free(x);
    b->m = RHO0 * pow(DP, dim);
    fsi_real *m = fsi_particles_real(b->ps, b->ps->f_m);
    for (fsi_idx i = 0; i < n; i++) {
        m[i] = b->m;
    }
}

static void body_make(struct body *b, const struct fsi_tlsph_params *p, int dim, int nx, int ny,
                      int nz)
{
    body_fill(b, dim, nx, ny, nz);
    assert_int_equal(fsi_tlsph_create(p, b->ps, &b->t), FSI_OK);
    assert_non_null(b->t);
}

static void body_free(struct body *b)
{
    fsi_tlsph_destroy(&b->t);
    assert_null(b->t);
    fsi_tlsph_destroy(&b->t); /* NULL-safe */
    fsi_tlsph_destroy(NULL);
    fsi_particles_destroy(&b->ps);
}

static fsi_real *fld(const struct body *b, const char *name)
{
    int id = fsi_particles_find(b->ps, name);
    assert_true(id >= 0);
    return fsi_particles_real(b->ps, id);
}

static fsi_real *pos(const struct body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_x);
}

static fsi_real *vel(const struct body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_v);
}

/* Lattice index of particle i along d, from its reference position. */
static int lat(const struct body *b, fsi_idx i, int d)
{
    const fsi_real *X = fld(b, FSI_TLSPH_F_REF);
    return (int)lround(X[(size_t)i * b->dim + d] / DP - 0.5);
}

/* Layers between particle i and the nearest surface (0 on the surface layer). */
static int depth(const struct body *b, fsi_idx i)
{
    int dmin = 1 << 20;
    for (int d = 0; d < b->dim; d++) {
        int k = lat(b, i, d), e = k < b->nk[d] - 1 - k ? k : b->nk[d] - 1 - k;
        dmin = e < dmin ? e : dmin;
    }
    return dmin;
}

/* x = A X + c for the particles with sel(X) (all if sel is NULL). */
static void set_affine(struct body *b, const fsi_real *A, const fsi_real *c,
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

/* Acceleration scale of a stress s: s dp^(dim-1) / m (force per particle / mass). */
static fsi_real acc_scale(const struct body *b, fsi_real s)
{
    return s * pow(DP, b->dim - 1) / b->m;
}

static fsi_real vnorm(int dim, const fsi_real *a)
{
    fsi_real s = 0;
    for (int d = 0; d < dim; d++) {
        s += a[d] * a[d];
    }
    return sqrt(s);
}

static fsi_real max_acc(const struct body *b)
{
    const fsi_real *a = fld(b, FSI_TLSPH_F_ACC);
    fsi_real amax = 0;
    for (fsi_idx i = 0; i < b->n; i++) {
        amax = fmax(amax, vnorm(b->dim, a + (size_t)i * b->dim));
    }
    return amax;
}

static void mul3(const double *a, const double *b, double *c)
{
    for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
            c[r * 3 + s] = a[r * 3] * b[s] + a[r * 3 + 1] * b[3 + s] + a[r * 3 + 2] * b[6 + s];
        }
    }
}

/* 3x3 completion of an in-plane F (F33 = 1) */
static void complete3(int dim, const double *F, double *F3)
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

static double det3(const double *a)
{
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
}

/* St Venant-Kirchhoff by hand: E = (F^T F - I)/2, S = lambda tr(E) I + 2 mu E, P = F S */
static void svk_ref(const struct fsi_material *mat, const double *F, double *E, double *S,
                    double *P)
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

/* Rotation by @p ang about the unit axis @p n (Rodrigues). */
static void rotation3(const double *n, double ang, double *R)
{
    const double c = cos(ang), s = sin(ang);
    const double K[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
    for (int r = 0; r < 3; r++) {
        for (int q = 0; q < 3; q++) {
            R[r * 3 + q] = c * (r == q) + s * K[r * 3 + q] + (1 - c) * n[r] * n[q];
        }
    }
}

/* Deterministic uniform numbers in [-1, 1). */
static double urand(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

static const int kernels[2] = {FSI_KERNEL_CUBIC, FSI_KERNEL_WENDLAND_C2};

/* ---- 1. affine deformation ------------------------------------------------------------------ */

/* x = A X + b with a non-symmetric A (det > 0): the corrected F equals A at every particle,
 * surface and corners included; P is the SVK law at A; the hourglass force vanishes (the
 * accelerations with hourglass 1 and 0 agree); the strain energy is N V0 W(A), the kinetic
 * energy 1/2 N m |u|^2 for a uniform velocity u and the hourglass energy is zero. */
/* The internal forces m a of body @p b (no external force) sum to zero (1e-12 of sum |f|) and
 * so does their torque about the origin (1e-10 of sum |x| |f|). */
static void assert_momentum_free(const struct body *b)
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
        smom += vnorm(3, f);
        stq += vnorm(3, r) * vnorm(3, f);
    }
    assert_true(smom > 0);
    for (int d = 0; d < 3; d++) {
        assert_true(fabs(mom[d]) < 1e-12 * smom);
        assert_true(fabs(tq[d]) < 1e-10 * stq);
    }
}

static void test_affine(void **state)
{
    (void)state;
    const fsi_real A2[4] = {1.1, 0.23, -0.17, 0.94};
    const fsi_real A3[9] = {1.05, 0.12, -0.07, -0.09, 0.97, 0.11, 0.04, -0.13, 1.08};
    const fsi_real c[3] = {0.3, -0.2, 0.1}, u[3] = {1.5, -2.0, 0.5};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        const fsi_real *A = dim == 2 ? A2 : A3;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            struct body b[2]; /* hourglass 1 and 0 */
            for (int hg = 0; hg < 2; hg++) {
                p.hourglass = hg == 0 ? 1.0 : 0.0;
                body_make(&b[hg], &p, dim, 9, 8, 7);
                set_affine(&b[hg], A, c, NULL);
                fsi_real *v = vel(&b[hg]);
                for (fsi_idx i = 0; i < b[hg].n; i++) {
                    memcpy(v + (size_t)i * dim, u, sizeof(fsi_real) * dim);
                }
                assert_int_equal(fsi_tlsph_compute_stress(b[hg].t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b[hg].t), FSI_OK);
            }
            const fsi_idx n = b[0].n;
            double A3c[9], E[9], S[9], Pref[9];
            complete3(dim, A, A3c);
            svk_ref(&p.mat, A3c, E, S, Pref);
            double pmax = 0;
            for (int k = 0; k < 9; k++) {
                pmax = fmax(pmax, fabs(Pref[k]));
            }
            const fsi_real *F = fld(&b[0], FSI_TLSPH_F_DEFGRAD), *P = fld(&b[0], FSI_TLSPH_F_PK1);
            for (fsi_idx i = 0; i < n; i++) {
                for (int r = 0; r < dim; r++) {
                    for (int q = 0; q < dim; q++) {
                        assert_true(fabs(F[(size_t)i * dd + r * dim + q] - A[r * dim + q]) < 1e-10);
                        assert_true(fabs(P[(size_t)i * dd + r * dim + q] - Pref[r * 3 + q]) <
                                    1e-10 * pmax);
                    }
                }
            }
            /* hourglass on or off: the same accelerations (the surface ones are not zero) */
            const fsi_real *a1 = fld(&b[0], FSI_TLSPH_F_ACC), *a0 = fld(&b[1], FSI_TLSPH_F_ACC);
            const fsi_real amax = max_acc(&b[1]);
            assert_true(amax > 1e-3 * acc_scale(&b[1], pmax));
            for (fsi_idx i = 0; i < n * dim; i++) {
                assert_true(fabs(a1[i] - a0[i]) <= 1e-9 * amax);
            }
            /* energies */
            const double V0 = pow(DP, dim);
            double W = 0.5 * p.mat.lambda * (E[0] + E[4] + E[8]) * (E[0] + E[4] + E[8]);
            for (int k = 0; k < 9; k++) {
                W += p.mat.mu * E[k] * E[k];
            }
            for (int hg = 0; hg < 2; hg++) {
                struct fsi_tlsph_energy e;
                fsi_tlsph_compute_energy(b[hg].t, &e);
                assert_true(fabs(e.strain - n * V0 * W) < 1e-10 * n * V0 * W);
                const double u2 = u[0] * u[0] + u[1] * u[1] + (dim == 3 ? u[2] * u[2] : 0);
                assert_true(fabs(e.kinetic - 0.5 * n * b[hg].m * u2) < 1e-12 * n * b[hg].m * u2);
                assert_true(e.hourglass >= 0 && e.hourglass < 1e-20 * YOUNG * n * V0);
            }
            body_free(&b[0]);
            body_free(&b[1]);
        }
    }
}

/* ---- 1b. quadratic gradients ------------------------------------------------------------------ */

/* gradient: quadratic. For x = X + u(X) with u quadratic (a bending-like field), F_i equals the
 * exact I + grad u(X_i) at every particle, surfaces and edges included (the first-order L g is
 * off by O(h) there: checked too, so the test knows what it measures); the internal forces keep
 * momentum and angular momentum exact. */
static void test_quadratic_gradient(void **state)
{
    (void)state;
    uint64_t seed = 77;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            fsi_real err[2] = {0, 0};
            for (int quad = 0; quad < 2; quad++) {
                struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
                p.quadratic = quad == 1;
                struct body b;
                body_make(&b, &p, dim, 9, 6, 5);
                const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
                fsi_real *x = pos(&b);
                /* u_0 = -k X0 X1 + c X2^2, u_1 = k X0^2 / 2 + c X0 X2, u_2 = c X0 X1 (k, c in 1/m) */
                const fsi_real k = 0.3, c = dim == 3 ? 0.2 : 0.0;
                for (fsi_idx i = 0; i < b.n; i++) {
                    const fsi_real *Xi = X + (size_t)i * dim;
                    const fsi_real X2 = dim == 3 ? Xi[2] : 0;
                    x[(size_t)i * dim + 0] = Xi[0] - k * Xi[0] * Xi[1] + c * X2 * X2;
                    x[(size_t)i * dim + 1] = Xi[1] + 0.5 * k * Xi[0] * Xi[0] + c * Xi[0] * X2;
                    if (dim == 3) {
                        x[(size_t)i * dim + 2] = Xi[2] + c * Xi[0] * Xi[1];
                    }
                }
                assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
                for (fsi_idx i = 0; i < b.n; i++) {
                    const fsi_real *Xi = X + (size_t)i * dim;
                    const fsi_real X2 = dim == 3 ? Xi[2] : 0;
                    fsi_real G[9] = {1 - k * Xi[1], -k * Xi[0], 2 * c * X2,
                                     k * Xi[0] + c * X2, 1, c * Xi[0],
                                     c * Xi[1], c * Xi[0], 1};
                    for (int r = 0; r < dim; r++) {
                        for (int q = 0; q < dim; q++) {
                            err[quad] = fmax(err[quad], fabs(F[(size_t)i * dd + r * dim + q] -
                                                             G[r * 3 + q]));
                        }
                    }
                }
                if (quad) {
                    /* momentum and angular momentum of the internal forces, perturbed state */
                    fsi_real *v = vel(&b);
                    for (fsi_idx i = 0; i < b.n * dim; i++) {
                        x[i] += 0.03 * DP * urand(&seed);
                        v[i] = 0;
                    }
                    assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                    assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                    assert_momentum_free(&b);
                }
                body_free(&b);
            }
            printf("dim %d kernel %d: max |F - F_exact| linear %.3e, quadratic %.3e\n", dim, kk,
                   err[0], err[1]);
            assert_true(err[1] < 1e-10);
            assert_true(err[0] > 1e-3); /* the first-order gradient misses at the surfaces */
        }
    }
}

/* ---- 2. uniform stress: interior equilibrium ------------------------------------------------ */

/* Under a homogeneous affine F the stress P is uniform, so m_i a_i = 2 V0^2 P L sum_j g_ij = 0
 * wherever the particle and all its neighbours have the full lattice support (then L_j = L_i
 * and sum_j g_ij = 0 by symmetry). With support 2h = 2.6 dp a particle needs 2 layers to the
 * surface for a full support, so the equilibrium holds from depth 4 (4.5 dp from the surface);
 * shallower particles feel the truncated L_j of their neighbours. The surface layer carries
 * the unbalanced traction, so it is not in equilibrium. */
static void test_interior_equilibrium(void **state)
{
    (void)state;
    const fsi_real A2[4] = {1.03, 0.02, -0.015, 0.985};
    const fsi_real A3[9] = {1.02, 0.01, -0.005, 0.008, 0.99, 0.012, -0.01, 0.004, 1.015};
    const fsi_real c[3] = {-0.1, 0.2, 0.05};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            p.hourglass = 1.0;
            struct body b;
            if (dim == 2) {
                body_make(&b, &p, 2, 12, 11, 1);
            } else {
                body_make(&b, &p, 3, 11, 10, 10);
            }
            set_affine(&b, dim == 2 ? A2 : A3, c, NULL);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *a = fld(&b, FSI_TLSPH_F_ACC);
            fsi_real pn = 0;
            for (int k = 0; k < dd; k++) {
                pn += P[k] * P[k];
            }
            const fsi_real scale = acc_scale(&b, sqrt(pn));
            int n_in = 0;
            fsi_real surf = 0;
            for (fsi_idx i = 0; i < b.n; i++) {
                const fsi_real ai = vnorm(dim, a + (size_t)i * dim);
                if (depth(&b, i) >= 4) {
                    assert_true(ai < 1e-8 * scale);
                    n_in++;
                } else if (depth(&b, i) == 0) {
                    surf = fmax(surf, ai);
                }
            }
            assert_int_equal(n_in, dim == 2 ? 4 * 3 : 3 * 2 * 2);
            assert_true(surf > 1e-2 * scale);
            body_free(&b);
        }
    }
}

/* ---- 3. rigid motion ------------------------------------------------------------------------ */

/* x = R X + c (30 degrees in 2D, 40 degrees about (1, 2, 2)/3 in 3D): F = R, and both SVK and
 * Neo-Hookean give P = 0 and a = 0 to round-off, hourglass and viscosity on. */
static void test_rigid_rotation(void **state)
{
    (void)state;
    const double th = PI / 6;
    const fsi_real R2[4] = {cos(th), -sin(th), sin(th), cos(th)};
    const double ax[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
    fsi_real R3[9];
    rotation3(ax, 40.0 * PI / 180, R3);
    const fsi_real c[3] = {0.7, -0.4, 0.25};
    const int models[2] = {FSI_MAT_SVK, FSI_MAT_NEOHOOKE};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        const fsi_real *R = dim == 2 ? R2 : R3;
        for (int kk = 0; kk < 2; kk++) {
            for (int mm = 0; mm < 2; mm++) {
                struct fsi_tlsph_params p = params(kernels[kk], models[mm]);
                p.hourglass = 1.0;
                p.av_alpha = 1.0;
                p.av_beta = 1.0;
                struct body b;
                body_make(&b, &p, dim, 8, 7, 6);
                set_affine(&b, R, c, NULL);
                assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
                assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
                const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD), *P = fld(&b, FSI_TLSPH_F_PK1);
                for (fsi_idx i = 0; i < b.n; i++) {
                    for (int k = 0; k < dd; k++) {
                        assert_true(fabs(F[(size_t)i * dd + k] - R[k]) < 1e-10);
                        assert_true(fabs(P[(size_t)i * dd + k]) < 1e-10 * YOUNG);
                    }
                }
                assert_true(max_acc(&b) < 1e-10 * acc_scale(&b, YOUNG));
                struct fsi_tlsph_energy e;
                fsi_tlsph_compute_energy(b.t, &e);
                /* Neo-Hookean: mu/2 (tr C - 3) cancels to round-off of tr C only */
                assert_true(fabs(e.strain) < 1e-13 * YOUNG * b.n * pow(DP, dim));
                body_free(&b);
            }
        }
    }
}

/* ---- 4. conservation ------------------------------------------------------------------------ */

/* A free body with a random small displacement and a random velocity, hourglass control and
 * artificial viscosity (alpha = beta = 1) on: every pair force is antisymmetric, so
 * sum m_i a_i = 0; stress forces give sum x_i x f_i = -sum V0 skew(P F^T) = 0 (P F^T = J sigma
 * is symmetric) and the hourglass and viscous forces are central, so the torque vanishes. */
static void test_conservation(void **state)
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
                    x[i] += 0.05 * DP * urand(&seed);
                    v[i] = 0.05 * p.mat.c0 * urand(&seed);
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

/* ---- 4b. hourglass control and artificial viscosity ------------------------------------------ */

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
static void hg_av_state(struct body *b, uint64_t seed)
{
    fsi_real *x = pos(b), *v = vel(b);
    for (fsi_idx i = 0; i < b->n * b->dim; i++) {
        x[i] += 0.05 * DP * urand(&seed);
        v[i] = 2.0 * urand(&seed);
    }
}

static void test_hourglass_viscosity(void **state)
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

/* ---- 5. fracture ---------------------------------------------------------------------------- */

static fsi_real g_cut; /* x of the cut plane, between two lattice layers */

static bool far_side(const fsi_real *X)
{
    return X[0] > g_cut;
}

static bool near_side(const fsi_real *X)
{
    return X[0] < g_cut;
}

struct pair_count {
    long pairs, crossing, broken; /* reference pairs within 2h; crossing the cut; s > crit */
    double smax;                  /* largest stretch among the unbroken pairs */
    double margin;                /* smallest |s - crit| */
};

/* O(N^2) over reference pairs within the support: the stretch of the current positions; the
 * lost bonds per particle (lost may be NULL) */
static struct pair_count count_pairs(const struct body *b, double crit, fsi_idx *nb, fsi_idx *lost)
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

/* Move the far part (X > x0) by 0.3 dp in x with crit_stretch 0.2: of the crossing bonds only
 * the axial nearest neighbours (stretch 0.3) break; the (1,1) diagonal is next with stretch
 * sqrt(2.69/2) - 1 = 0.1597 and stays, as do all bonds within a part (stretch 0). The count
 * equals the O(N^2) count and the cross-section ny (nz) of the cut; damage = lost / initial
 * bonds per particle; a second call breaks nothing more. */
static void test_fracture_partial(void **state)
{
    (void)state;
    const double crit = 0.2;
    for (int dim = 2; dim <= 3; dim++) {
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
        p.hourglass = 1.0;
        p.crit_stretch = crit;
        struct body b;
        if (dim == 2) {
            body_make(&b, &p, 2, 12, 6, 1);
            g_cut = 6 * DP;
        } else {
            body_make(&b, &p, 3, 8, 5, 4);
            g_cut = 4 * DP;
        }
        const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
        const fsi_real sh[3] = {0.3 * DP, 0, 0};
        set_affine(&b, dim == 2 ? I2 : I, sh, far_side);
        fsi_idx *nb = malloc(sizeof(fsi_idx) * (size_t)b.n);
        fsi_idx *lost = malloc(sizeof(fsi_idx) * (size_t)b.n);
        assert_true(nb && lost);
        struct pair_count pc = count_pairs(&b, crit, nb, lost);
        assert_true(pc.margin > 1e-3);
        assert_int_equal(pc.broken, b.nk[1] * b.nk[2]);
        assert_true(fabs(pc.smax - (sqrt(2.69 / 2) - 1)) < 1e-12);

        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_broken_new, 2 * pc.broken); /* bond ends */
        assert_int_equal(st->n_broken_total, 2 * pc.broken);
        assert_true(fabs(st->max_stretch - pc.smax) < 1e-12);
        assert_int_equal(st->n_bad_det, 0);
        assert_int_equal(st->first_bad, -1);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE);
        for (fsi_idx i = 0; i < b.n; i++) {
            assert_true(fabs(dmg[i] - (double)lost[i] / nb[i]) < 1e-15);
        }
        /* nothing new on the next call; the bond count still includes the broken ones */
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(st->n_broken_new, 0);
        assert_int_equal(st->n_broken_total, 2 * pc.broken);
        int64_t npairs;
        fsi_tlsph_bond_counts(b.t, &npairs, NULL);
        assert_int_equal(npairs, pc.pairs);
        free(nb);
        free(lost);
        body_free(&b);
    }
}

/* Move the far part by 5 dp: every crossing bond exceeds the criterion (stretch > 1.3) and
 * breaks (O(N^2) count); the correction of the particles that lost bonds is recomputed, so
 * F = I on both sides and a = 0 everywhere to round-off. Then deform the near part by a
 * homogeneous A (stretch < crit) and rotate the far part rigidly: F = A on the near part
 * (new cut surface included, as for a free surface) and F = R on the far part, which feels no
 * force from the near one (a = 0 there). */
static void test_fracture_separation(void **state)
{
    (void)state;
    const double crit = 0.5;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_NEOHOOKE);
            p.hourglass = 1.0;
            p.av_alpha = 1.0;
            p.av_beta = 1.0;
            p.crit_stretch = crit;
            struct body b;
            if (dim == 2) {
                body_make(&b, &p, 2, 12, 6, 1);
                g_cut = 5 * DP;
            } else {
                body_make(&b, &p, 3, 8, 5, 4);
                g_cut = 3 * DP;
            }
            const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
            const fsi_real *Id = dim == 2 ? I2 : I;
            const fsi_real sh[3] = {5 * DP, 0, 0};
            set_affine(&b, Id, sh, far_side);
            struct pair_count pc = count_pairs(&b, crit, NULL, NULL);
            assert_int_equal(pc.broken, pc.crossing);
            assert_true(pc.crossing > 0);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
            assert_int_equal(st->n_broken_new, 2 * pc.crossing); /* bond ends */
            assert_int_equal(st->n_broken_total, 2 * pc.crossing);
            const fsi_real *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
            for (fsi_idx i = 0; i < b.n; i++) {
                for (int k = 0; k < dd; k++) {
                    assert_true(fabs(F[(size_t)i * dd + k] - Id[k]) < 1e-12);
                }
            }
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real sc = acc_scale(&b, YOUNG);
            assert_true(max_acc(&b) < 1e-10 * sc);

            /* near part stretched, far part rotated rigidly about its reference centre */
            const fsi_real A2[4] = {1.04, 0.03, -0.02, 0.97};
            const fsi_real A3[9] = {1.04, 0.03, 0.01, -0.02, 0.97, 0.02, 0.015, -0.01, 1.03};
            const double th = 0.35, ax[3] = {0.6, 0.0, 0.8};
            fsi_real R2[4] = {cos(th), -sin(th), sin(th), cos(th)}, R3[9];
            rotation3(ax, th, R3);
            const fsi_real *A = dim == 2 ? A2 : A3, *R = dim == 2 ? R2 : R3;
            fsi_real ctr[3] = {(g_cut + b.nk[0] * DP) / 2, b.nk[1] * DP / 2, b.nk[2] * DP / 2};
            fsi_real cr[3] = {0, 0, 0}; /* x = R (X - ctr) + ctr + shift */
            for (int r = 0; r < dim; r++) {
                cr[r] = ctr[r] + sh[r];
                for (int k = 0; k < dim; k++) {
                    cr[r] -= R[r * dim + k] * ctr[k];
                }
            }
            const fsi_real zero[3] = {0, 0, 0};
            set_affine(&b, A, zero, near_side);
            set_affine(&b, R, cr, far_side);
            assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
            assert_int_equal(st->n_broken_new, 0);
            assert_int_equal(st->n_broken_total, 2 * pc.crossing);
            assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
            const fsi_real *X = fld(&b, FSI_TLSPH_F_REF), *a = fld(&b, FSI_TLSPH_F_ACC);
            fsi_real anear = 0;
            for (fsi_idx i = 0; i < b.n; i++) {
                const bool far = far_side(X + (size_t)i * dim);
                const fsi_real *Fe = far ? R : A;
                for (int k = 0; k < dd; k++) {
                    assert_true(fabs(F[(size_t)i * dd + k] - Fe[k]) < 1e-10);
                }
                const fsi_real ai = vnorm(dim, a + (size_t)i * dim);
                if (far) {
                    assert_true(ai < 1e-10 * sc);
                } else {
                    anear = fmax(anear, ai);
                }
            }
            assert_true(anear > 1e-4 * sc); /* the deformed near part does have forces */
            body_free(&b);
        }
    }
}

/* ---- 6. bonds, time step, bytes ------------------------------------------------------------- */

/* Bond pairs equal the O(N^2) count of reference pairs closer than 2h, mean = 2 pairs / N; the
 * time step is cfl h / (c0 sqrt(1 + hourglass) + vmax) with zero accelerations and
 * 0.25 sqrt(h / amax) once that is smaller; fsi_tlsph_bytes follows the documented layout. */
static void test_bonds_and_dt(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        for (int kk = 0; kk < 2; kk++) {
            struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
            p.hourglass = 0.5;
            struct body b;
            body_make(&b, &p, dim, 7, 6, 5);
            g_cut = -1;
            struct pair_count pc = count_pairs(&b, 0, NULL, NULL);
            int64_t npairs = -1;
            fsi_real mean = -1;
            fsi_tlsph_bond_counts(b.t, &npairs, &mean);
            assert_int_equal(npairs, pc.pairs);
            assert_true(fabs(mean - 2.0 * pc.pairs / b.n) < 1e-12);
            fsi_tlsph_bond_counts(b.t, NULL, NULL);
            /* by lattice offsets o (0 < |o|^2 <= 6 in units of dp^2, i.e. |o| < 2.6 dp): each
             * offset of a half-space joins prod_d (n_d - |o_d|) pairs; a full support has 20
             * bonds in 2D and 80 in 3D */
            long lat_pairs = 0, full = 0;
            for (int ox = -2; ox <= 2; ox++) {
                for (int oy = -2; oy <= 2; oy++) {
                    for (int oz = (dim == 3 ? -2 : 0); oz <= (dim == 3 ? 2 : 0); oz++) {
                        const int r2 = ox * ox + oy * oy + oz * oz;
                        if (r2 == 0 || r2 > 6) {
                            continue;
                        }
                        full++;
                        const bool half = ox > 0 || (ox == 0 && (oy > 0 || (oy == 0 && oz > 0)));
                        if (half) {
                            lat_pairs += (long)(b.nk[0] - abs(ox)) * (b.nk[1] - abs(oy)) *
                                         (b.nk[2] - abs(oz));
                        }
                    }
                }
            }
            assert_int_equal(full, dim == 2 ? 20 : 80);
            assert_int_equal(pc.pairs, lat_pairs);
            const fsi_real h = HFAC * DP, cfl = 0.3;
            fsi_real *v = vel(&b);
            v[7 * dim] = 1.5;
            v[7 * dim + dim - 1] = 2.0; /* |v| = 2.5 */
            v[2 * dim] = -1.0;
            const fsi_real dt0 = cfl * h / (p.mat.c0 * sqrt(1.5) + 2.5);
            assert_true(fabs(fsi_tlsph_stable_dt(b.t, cfl) - dt0) < 1e-14 * dt0);
            fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
            a[3 * dim] = 6e5;
            a[3 * dim + 1] = -8e5; /* |a| = 1e6: 0.25 sqrt(h / 1e6) < dt0 */
            const fsi_real dt1 = 0.25 * sqrt(h / 1e6);
            assert_true(dt1 < dt0);
            assert_true(fabs(fsi_tlsph_stable_dt(b.t, cfl) - dt1) < 1e-14 * dt1);
            const size_t nb = (size_t)(2 * pc.pairs), n = (size_t)b.n;
            size_t bytes = (3 * n + 1) * sizeof(fsi_idx) +
                           nb * (sizeof(fsi_idx) + (size_t)(dim + 1) * sizeof(fsi_real) + 1) +
                           2 * (size_t)b.ps->capacity * (size_t)(dim * dim) * sizeof(fsi_real);
            assert_int_equal(fsi_tlsph_bytes(b.t), bytes);
            body_free(&b);
        }
    }
}

/* ---- 7. bad arguments and inverted deformation ---------------------------------------------- */

static void expect_create_fails(const struct fsi_tlsph_params *p, struct fsi_particles *ps)
{
    fsi_tlsph *t = NULL;
    assert_int_equal(fsi_tlsph_create(p, ps, &t), FSI_ERR_ARG);
    assert_null(t);
    assert_true(strlen(fsi_err_message()) > 0);
    fsi_err_clear();
}

static void test_bad_arguments(void **state)
{
    (void)state;
    struct fsi_tlsph_params p = params(FSI_KERNEL_CUBIC, FSI_MAT_SVK);
    struct body b;
    body_fill(&b, 2, 5, 4, 1);
    fsi_tlsph *t = NULL;
    expect_create_fails(NULL, b.ps);
    expect_create_fails(&p, NULL);
    assert_int_equal(fsi_tlsph_create(&p, b.ps, NULL), FSI_ERR_ARG);
    fsi_err_clear();
    struct fsi_tlsph_params q = p;
    q.h = 0.49 * DP;
    expect_create_fails(&q, b.ps);
    q = p;
    q.dp = 0;
    expect_create_fails(&q, b.ps);
    q = p;
    q.hourglass = -0.1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.av_alpha = -1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.av_beta = -1;
    expect_create_fails(&q, b.ps);
    q = p;
    q.kernel = 7;
    expect_create_fails(&q, b.ps);
    q = p;
    memset(&q.mat, 0, sizeof q.mat); /* not initialised */
    expect_create_fails(&q, b.ps);
    /* a zero mass */
    fsi_real *m = fsi_particles_real(b.ps, b.ps->f_m);
    m[3] = 0;
    expect_create_fails(&p, b.ps);
    /* fixed, the same set builds (the fields registered by the failed call are reused) */
    m[3] = b.m;
    q = p;
    q.h = 0.5 * DP; /* the limit is allowed */
    assert_int_equal(fsi_tlsph_create(&q, b.ps, &t), FSI_OK);
    fsi_tlsph_destroy(&t);
    assert_null(t);
    fsi_particles_destroy(&b.ps);
    /* no particles */
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(3, 0, &ps), FSI_OK);
    expect_create_fails(&p, ps);
    fsi_particles_destroy(&ps);
    /* NULL model */
    assert_int_equal(fsi_tlsph_compute_stress(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_tlsph_compute_accel(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_tlsph_compute_output(NULL), FSI_ERR_ARG);
    fsi_err_clear();
}

/* Mirror the body (2D: x -> -x of the first coordinate; 3D: x -> -x) so that F = diag(-1, 1..)
 * or -I: every particle has det F < 0, compute_stress returns FSI_ERR_NUMERIC with
 * first_bad = 0 and P = 0. Folding only the far part over the plane x0 gives bad particles
 * there only: n_bad_det and first_bad equal the count and the first index of det F <= 0. */
static void test_inverted(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_NEOHOOKE);
        struct body b;
        body_make(&b, &p, dim, 8, 6, 5);
        fsi_real M2[4] = {-1, 0, 0, 1}, M3[9] = {-1, 0, 0, 0, -1, 0, 0, 0, -1};
        const fsi_real zero[3] = {0, 0, 0};
        set_affine(&b, dim == 2 ? M2 : M3, zero, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_ERR_NUMERIC);
        assert_true(strlen(fsi_err_message()) > 0);
        fsi_err_clear();
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_bad_det, b.n);
        assert_int_equal(st->first_bad, 0);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *F = fld(&b, FSI_TLSPH_F_DEFGRAD);
        for (fsi_idx i = 0; i < b.n * dd; i++) {
            assert_true(P[i] == 0.0);
        }
        /* fold the far part: x -> 2 x0 - x there */
        g_cut = 4 * DP;
        const fsi_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, I2[4] = {1, 0, 0, 1};
        set_affine(&b, dim == 2 ? I2 : I, zero, NULL);
        fsi_real Fold[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1}, Fold2[4] = {-1, 0, 0, 1};
        const fsi_real c[3] = {2 * g_cut, 0, 0};
        set_affine(&b, dim == 2 ? Fold2 : Fold, c, far_side);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_ERR_NUMERIC);
        fsi_err_clear();
        fsi_idx nbad = 0, first = -1;
        for (fsi_idx i = 0; i < b.n; i++) {
            double F3[9];
            complete3(dim, F + (size_t)i * dd, F3);
            if (!(det3(F3) > 0)) {
                first = nbad++ == 0 ? i : first;
                for (int k = 0; k < dd; k++) {
                    assert_true(P[(size_t)i * dd + k] == 0.0);
                }
            }
        }
        assert_true(nbad > 0 && nbad < b.n);
        assert_int_equal(st->n_bad_det, nbad);
        assert_int_equal(st->first_bad, first);
        /* the output marks inverted particles with density 0 */
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *rho = fld(&b, FSI_TLSPH_F_RHO);
        assert_true(rho[first] == 0.0);
        assert_true(rho[0] > 0.0); /* index 0 lies on the near side, unfolded */
        /* back to the reference: healthy again */
        set_affine(&b, dim == 2 ? I2 : I, zero, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(st->n_bad_det, 0);
        assert_int_equal(st->first_bad, -1);
        body_free(&b);
    }
}

/* ---- 8. plane strain output ----------------------------------------------------------------- */

/* 2D SVK, F = diag(1 + e, 1) (uniaxial plane strain), plus a translation c: E11 = e + e^2/2,
 * E22 = E33 = 0, S11 = (lambda + 2 mu) E11, S22 = S33 = lambda E11, J = 1 + e; Cauchy
 * sigma = F S F^T / J: sigma11 = (1 + e) S11, sigma22 = sigma33 = lambda E11 / (1 + e), no shear;
 * von Mises |sigma11 - sigma22|; displacement (e X + c1, c2); density rho0 / J; damage 0. */
static void test_plane_strain_output(void **state)
{
    (void)state;
    for (int kk = 0; kk < 2; kk++) {
        struct fsi_tlsph_params p = params(kernels[kk], FSI_MAT_SVK);
        p.hourglass = 1.0;
        struct body b;
        body_make(&b, &p, 2, 9, 7, 1);
        const double e = 0.05;
        const fsi_real A[4] = {1 + e, 0, 0, 1}, c[2] = {0.02, -0.01};
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const double E11 = e + 0.5 * e * e, lam = p.mat.lambda, mu = p.mat.mu;
        double sig[9] = {0};
        sig[0] = (1 + e) * (lam + 2 * mu) * E11;
        sig[4] = lam * E11 / (1 + e);
        sig[8] = lam * E11 / (1 + e);
        const double tol = 1e-9 * sig[0];
        const fsi_real *s = fld(&b, FSI_TLSPH_F_STRESS), *vm = fld(&b, FSI_TLSPH_F_VM);
        const fsi_real *u = fld(&b, FSI_TLSPH_F_DISP), *rho = fld(&b, FSI_TLSPH_F_RHO);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE), *X = fld(&b, FSI_TLSPH_F_REF);
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int k = 0; k < 9; k++) {
                assert_true(fabs(s[(size_t)i * 9 + k] - sig[k]) < tol);
            }
            assert_true(fabs(vm[i] - (sig[0] - sig[4])) < tol);
            assert_true(fabs(u[2 * i] - (e * X[2 * i] + c[0])) < 1e-13);
            assert_true(fabs(u[2 * i + 1] - c[1]) < 1e-13);
            assert_true(fabs(rho[i] - RHO0 / (1 + e)) < 1e-10 * RHO0);
            assert_true(dmg[i] == 0.0);
        }
        body_free(&b);
    }
}

/* ---- 9. initial stress ---------------------------------------------------------------------- */

/* An undeformed body with an initial stress S0 (symmetric 3x3): P = F S0 = S0 (in-plane part),
 * the output Cauchy stress is S0 (all 9 components, J = 1), the interior is in equilibrium
 * (depth >= 4, as in test 2) while the surface is not. */
static void test_prestress(void **state)
{
    (void)state;
    const fsi_real S0[9] = {2e5, 3e4, -1e4, 3e4, -1e5, 5e4, -1e4, 5e4, 7e4};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct fsi_tlsph_params p = params(FSI_KERNEL_CUBIC, FSI_MAT_SVK);
        memcpy(p.S0, S0, sizeof S0);
        struct body b;
        if (dim == 2) {
            body_make(&b, &p, 2, 10, 9, 1);
        } else {
            body_make(&b, &p, 3, 9, 9, 9);
        }
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1), *s = fld(&b, FSI_TLSPH_F_STRESS);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        const double tol = 1e-9 * 2e5, sc = acc_scale(&b, 2e5);
        fsi_real surf = 0;
        int n_in = 0;
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int r = 0; r < dim; r++) {
                for (int q = 0; q < dim; q++) {
                    assert_true(fabs(P[(size_t)i * dd + r * dim + q] - S0[r * 3 + q]) < tol);
                }
            }
            for (int k = 0; k < 9; k++) {
                assert_true(fabs(s[(size_t)i * 9 + k] - S0[k]) < tol);
            }
            const fsi_real ai = vnorm(dim, a + (size_t)i * dim);
            if (depth(&b, i) >= 4) {
                assert_true(ai < 1e-8 * sc);
                n_in++;
            } else if (depth(&b, i) == 0) {
                surf = fmax(surf, ai);
            }
        }
        assert_int_equal(n_in, dim == 2 ? 2 : 1);
        assert_true(surf > 1e-2 * sc);
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b.t, &e);
        assert_true(fabs(e.strain) < 1e-9 * 2e5 * b.n * pow(DP, dim));
        /* homogeneous F = A: P = A (S_svk(E) + S0), energy N V0 (W(E) + S0 : E) */
        const fsi_real A2[4] = {1.03, 0.02, -0.015, 0.985};
        const fsi_real A3[9] = {1.02, 0.01, -0.005, 0.008, 0.99, 0.012, -0.01, 0.004, 1.015};
        const fsi_real *A = dim == 2 ? A2 : A3, c[3] = {0.01, 0.02, 0.03};
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        double F3[9], E[9], S[9], Pl[9], Pref[9];
        complete3(dim, A, F3);
        svk_ref(&p.mat, F3, E, S, Pl);
        for (int k = 0; k < 9; k++) {
            S[k] += S0[k];
        }
        mul3(F3, S, Pref);
        double W = 0.5 * p.mat.lambda * (E[0] + E[4] + E[8]) * (E[0] + E[4] + E[8]), pmax = 0;
        for (int k = 0; k < 9; k++) {
            W += p.mat.mu * E[k] * E[k] + S0[k] * E[k];
            pmax = fmax(pmax, fabs(Pref[k]));
        }
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int r = 0; r < dim; r++) {
                for (int q = 0; q < dim; q++) {
                    assert_true(fabs(P[(size_t)i * dd + r * dim + q] - Pref[r * 3 + q]) <
                                1e-10 * pmax);
                }
            }
        }
        fsi_tlsph_compute_energy(b.t, &e);
        const double Wtot = b.n * pow(DP, dim) * W;
        assert_true(fabs(e.strain - Wtot) < 1e-9 * fabs(Wtot));
        body_free(&b);
    }
}

/* ---- 10. failed (detached) particles -------------------------------------------------------- */

/* Pull the corner particle 0 10 dp away with crit_stretch 0.5: all its bonds break (7 in 2D,
 * 19 in 3D by the O(N^2) count) and it is a free particle: stress-free, not an inverted
 * particle, damage 1, and its acceleration is fext / m only. With fext = m g everywhere the
 * rest of the (undeformed) body accelerates at g too. */
static void detach_corner(struct body *b, int dim, int kernel, fsi_real hourglass)
{
    struct fsi_tlsph_params p = params(kernel, FSI_MAT_SVK);
    p.crit_stretch = 0.5;
    p.hourglass = hourglass;
    body_make(b, &p, dim, 6, 5, 4);
    assert_int_equal(lat(b, 0, 0) + lat(b, 0, 1) + (dim == 3 ? lat(b, 0, 2) : 0), 0);
    pos(b)[0] -= 10 * DP;
}

static void test_detached_particle(void **state)
{
    (void)state;
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        struct body b;
        detach_corner(&b, dim, FSI_KERNEL_WENDLAND_C2, 0.0);
        fsi_idx *nb = malloc(sizeof(fsi_idx) * (size_t)b.n);
        assert_non_null(nb);
        g_cut = -1;
        (void)count_pairs(&b, 0.5, nb, NULL); /* reference bonds per particle */
        assert_int_equal(nb[0], dim == 2 ? 7 : 19);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        const struct fsi_tlsph_stats *st = fsi_tlsph_get_stats(b.t);
        assert_int_equal(st->n_broken_new, 2 * nb[0]); /* bond ends */
        assert_int_equal(st->n_bad_det, 0);
        const fsi_real *P = fld(&b, FSI_TLSPH_F_PK1);
        for (int k = 0; k < dd; k++) {
            assert_true(P[k] == 0.0);
        }
        const fsi_real g[3] = {0.3, -9.81, 0.5};
        fsi_real *fext = fld(&b, FSI_TLSPH_F_FEXT);
        for (fsi_idx i = 0; i < b.n; i++) {
            for (int d = 0; d < dim; d++) {
                fext[(size_t)i * dim + d] = b.m * g[d];
            }
        }
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        for (int d = 0; d < dim; d++) {
            assert_true(fabs(a[d] - g[d]) < 1e-14);
        }
        for (fsi_idx i = 1; i < b.n; i++) {
            for (int d = 0; d < dim; d++) {
                assert_true(fabs(a[(size_t)i * dim + d] - g[d]) < 1e-10 * acc_scale(&b, YOUNG));
            }
        }
        assert_int_equal(fsi_tlsph_compute_output(b.t), FSI_OK);
        const fsi_real *dmg = fld(&b, FSI_TLSPH_F_DAMAGE);
        assert_true(dmg[0] == 1.0);
        const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
        int n_nbr = 0;
        for (fsi_idx i = 1; i < b.n; i++) { /* the neighbours of 0 lost one bond each */
            double R2 = 0;
            for (int d = 0; d < dim; d++) {
                R2 += (X[(size_t)i * dim + d] - X[d]) * (X[(size_t)i * dim + d] - X[d]);
            }
            const bool nbr = R2 < 4 * HFAC * HFAC * DP * DP;
            n_nbr += nbr;
            assert_true(fabs(dmg[i] - (nbr ? 1.0 / nb[i] : 0.0)) < 1e-15);
        }
        assert_int_equal(n_nbr, nb[0]);
        free(nb);
        body_free(&b);
    }
}

/* The bug tests below keep their body here, so that the teardown frees it when an assertion
 * fails (cmocka leaves the test function by longjmp). */
static struct body g_bug;

static int bug_teardown(void **state)
{
    (void)state;
    fsi_tlsph_destroy(&g_bug.t);
    fsi_particles_destroy(&g_bug.ps);
    return 0;
}

/* BUG (src/solid_tlsph/tlsph.c, fsi_tlsph_compute_energy): the strain energy of a body with a
 * detached particle is NaN. The particle's F is 0 (no bonds), which tlsph_stress treats as
 * failed and stress-free, but compute_energy still evaluates the material energy at it and
 * fsi_material_energy returns NaN for det F <= 0. Expected: 0 for the otherwise undeformed
 * body. */
static void test_bug_energy_detached(void **state)
{
    (void)state;
    struct body *b = &g_bug;
    for (int dim = 2; dim <= 3; dim++) {
        detach_corner(b, dim, FSI_KERNEL_CUBIC, 0.0);
        assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b->t, &e);
        assert_true(isfinite(e.strain));
        assert_true(fabs(e.strain) < 1e-12 * YOUNG * b->n * pow(DP, dim));
        body_free(b);
    }
}

/* BUG (src/solid_tlsph/tlsph_stages.h, tlsph_forces): the hourglass force acts on a failed
 * particle at rest. Particle 0 (2D corner) is moved by (-2, 2) dp with crit_stretch 0.25: six
 * of its seven bonds stretch by more than 0.84 and break, the one to X0 + (0, 2) dp keeps its
 * length. Moved back, the whole body is in its reference configuration, so every acceleration
 * and the hourglass energy must vanish. But particle 0 has failed (1 bond <= dim), its
 * fallback correction gives F_0 = dim e (x) e with e = (0, 1), so the hourglass prediction
 * 1/2 (F_0 + I) R = 1.5 R misses the bond by eps = |R|/2 = dp and pushes particle 0 off. */
static void test_bug_hourglass_failed(void **state)
{
    (void)state;
    struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
    p.crit_stretch = 0.25;
    p.hourglass = 1.0;
    struct body *b = &g_bug;
    body_make(b, &p, 2, 6, 5, 1);
    fsi_real *x = pos(b);
    const fsi_real X0[2] = {x[0], x[1]};
    x[0] -= 2 * DP;
    x[1] += 2 * DP;
    assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_get_stats(b->t)->n_broken_new, 12); /* 6 pairs, 2 ends each */
    x[0] = X0[0];
    x[1] = X0[1];
    assert_int_equal(fsi_tlsph_compute_stress(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_compute_accel(b->t), FSI_OK);
    assert_int_equal(fsi_tlsph_compute_output(b->t), FSI_OK);
    assert_true(fabs(fld(b, FSI_TLSPH_F_DAMAGE)[0] - 6.0 / 7.0) < 1e-15);
    /* measured before the fix: a_0 = (0, -95.3) m/s^2, hourglass energy 47.6 J/m */
    assert_true(max_acc(b) < 1e-10 * acc_scale(b, YOUNG));
    struct fsi_tlsph_energy e;
    fsi_tlsph_compute_energy(b->t, &e);
    assert_true(e.hourglass < 1e-20 * YOUNG * b->n * DP * DP);
    body_free(b);
}

/* ---- stress points ----------------------------------------------------------------------------
 */

/* Stress points sit at the centres of full lattice cells: (nx-1)(ny-1)(nz-1) of them in a box.
 * Their F is exact for affine motions and the quadrature weights sum to the body's volume, so
 * for x = A X + b the strain energy is N V0 W(A) exactly; a rigid motion gives no force; and a
 * random state conserves momentum and angular momentum to round-off. */
static void test_stress_points(void **state)
{
    (void)state;
    uint64_t seed = 77;
    for (int dim = 2; dim <= 3; dim++) {
        struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
        p.stress_points = true;
        struct body b;
        body_make(&b, &p, dim, 9, 7, 5);
        const int nz = dim == 3 ? 4 : 1;
        assert_int_equal(fsi_tlsph_stress_point_count(b.t), 8 * 6 * nz);
        /* affine: energy = N V0 W(A) */
        const fsi_real A2[4] = {1.02, 0.03, -0.01, 0.97};
        const fsi_real A3[9] = {1.02, 0.03, 0.0, -0.01, 0.97, 0.02, 0.01, 0.0, 1.01};
        const fsi_real c[3] = {0.1, -0.2, 0.3};
        const fsi_real *A = dim == 2 ? A2 : A3;
        set_affine(&b, A, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        double F3[9], E[9], S[9], P9[9];
        complete3(dim, A, F3);
        svk_ref(&p.mat, F3, E, S, P9);
        double trE = E[0] + E[4] + E[8], EE = 0;
        for (int k = 0; k < 9; k++) {
            EE += E[k] * E[k];
        }
        const double W = 0.5 * p.mat.lambda * trE * trE + p.mat.mu * EE;
        struct fsi_tlsph_energy e;
        fsi_tlsph_compute_energy(b.t, &e);
        const double V0 = pow(DP, dim);
        assert_true(fabs(e.strain - b.n * V0 * W) < 1e-10 * b.n * V0 * W);
        /* rigid rotation + translation: no force */
        const double ang = 0.5, co = cos(ang), si = sin(ang);
        const fsi_real R2[4] = {co, -si, si, co};
        const fsi_real R3[9] = {co, -si, 0, si, co, 0, 0, 0, 1};
        set_affine(&b, dim == 2 ? R2 : R3, c, NULL);
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        assert_true(max_acc(&b) < 1e-9 * acc_scale(&b, YOUNG));
        /* random state: momentum and torque */
        fsi_real *x = pos(&b);
        const fsi_real *X = fld(&b, FSI_TLSPH_F_REF);
        for (fsi_idx i = 0; i < b.n * dim; i++) {
            x[i] = X[i] + 0.05 * DP * urand(&seed);
        }
        assert_int_equal(fsi_tlsph_compute_stress(b.t), FSI_OK);
        assert_int_equal(fsi_tlsph_compute_accel(b.t), FSI_OK);
        const fsi_real *a = fld(&b, FSI_TLSPH_F_ACC);
        double mom[3] = {0, 0, 0}, tq = 0, smom = 0, stq = 0;
        for (fsi_idx i = 0; i < b.n; i++) {
            double f[3] = {0, 0, 0};
            for (int d = 0; d < dim; d++) {
                f[d] = b.m * a[(size_t)i * dim + d];
                mom[d] += f[d];
            }
            tq += x[(size_t)i * dim] * f[1] - x[(size_t)i * dim + 1] * f[0];
            smom += vnorm(3, f);
            stq += vnorm(dim, x + (size_t)i * dim) * vnorm(3, f);
        }
        assert_true(smom > 0);
        for (int d = 0; d < 3; d++) {
            assert_true(fabs(mom[d]) < 1e-12 * smom);
        }
        assert_true(fabs(tq) < 1e-10 * stq);
        body_free(&b);
    }
    /* stress points and fracture are exclusive */
    struct fsi_tlsph_params p = params(FSI_KERNEL_WENDLAND_C2, FSI_MAT_SVK);
    p.stress_points = true;
    p.crit_stretch = 0.1;
    struct body b;
    body_fill(&b, 2, 5, 5, 1);
    assert_int_equal(fsi_tlsph_create(&p, b.ps, &b.t), FSI_ERR_ARG);
    fsi_err_clear();
    fsi_particles_destroy(&b.ps);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_affine),
        cmocka_unit_test(test_quadratic_gradient),
        cmocka_unit_test(test_stress_points),
        cmocka_unit_test(test_interior_equilibrium),
        cmocka_unit_test(test_rigid_rotation),
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_hourglass_viscosity),
        cmocka_unit_test(test_fracture_partial),
        cmocka_unit_test(test_fracture_separation),
        cmocka_unit_test(test_bonds_and_dt),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_inverted),
        cmocka_unit_test(test_plane_strain_output),
        cmocka_unit_test(test_prestress),
        cmocka_unit_test(test_detached_particle),
        /* these two fail until the bugs they describe are fixed in src/solid_tlsph */
        cmocka_unit_test_teardown(test_bug_energy_detached, bug_teardown),
        cmocka_unit_test_teardown(test_bug_hourglass_failed, bug_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
