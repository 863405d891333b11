/* SPDX-License-Identifier: MIT
 * tests/unit/core/test_core.c - kernels, neighbour search, particle registry, geometry (lattice
 * and shells), expressions and error propagation. */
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
#include "core/expr.h"
#include "core/geometry.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "core/tensor.h"

/* sum_j V W(x_i - x_j) = 1 to 1e-3 on a regular lattice, both kernels, 2D and 3D. The lattice
 * sum converges to 1 as h/dp grows, slower for Wendland C2: h = 1.2 dp (cubic), 2.2 dp (C2). */
static void test_kernel_normalisation(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        for (int dim = 2; dim <= 3; dim++) {
            const double dp = 0.1, h = (kind == FSI_KERNEL_CUBIC ? 1.2 : 2.2) * dp;
            struct fsi_kernel k = fsi_kernel_make(kind, dim, h);
            double sum = 0, vol = dim == 2 ? dp * dp : dp * dp * dp;
            int lim = 6;
            for (int a = -lim; a <= lim; a++) {
                for (int b = -lim; b <= lim; b++) {
                    for (int c = (dim == 3 ? -lim : 0); c <= (dim == 3 ? lim : 0); c++) {
                        double r = dp * sqrt((double)(a * a + b * b + c * c));
                        sum += vol * fsi_kernel_w(&k, r);
                    }
                }
            }
            assert_true(fabs(sum - 1.0) < 1e-3);
        }
    }
}

/* dW/dr is the derivative of W (central differences) and W vanishes at the support radius */
static void test_kernel_derivative(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        for (int dim = 2; dim <= 3; dim++) {
            struct fsi_kernel k = fsi_kernel_make(kind, dim, 0.7);
            for (double r = 0.05; r < 1.4; r += 0.1) {
                double e = 1e-6;
                double fd = (fsi_kernel_w(&k, r + e) - fsi_kernel_w(&k, r - e)) / (2 * e);
                assert_true(fabs(fd - fsi_kernel_dwdr(&k, r)) < 1e-6 * (1 + fabs(fd)));
            }
            assert_true(fsi_kernel_w(&k, 1.4) == 0.0);
            assert_true(fsi_kernel_dwdr(&k, 1.4) == 0.0);
            assert_true(fsi_kernel_w(&k, 2.0) == 0.0);
        }
    }
    /* the seed's normalisation constants, cubic B-spline at r = 0: C / h^d */
    struct fsi_kernel c2 = fsi_kernel_make(FSI_KERNEL_CUBIC, 2, 2.0);
    assert_true(fabs(fsi_kernel_w(&c2, 0) - 10.0 / (7.0 * M_PI * 4.0)) < 1e-15);
    struct fsi_kernel c3 = fsi_kernel_make(FSI_KERNEL_CUBIC, 3, 2.0);
    assert_true(fabs(fsi_kernel_w(&c3, 0) - 1.0 / (M_PI * 8.0)) < 1e-15);
}

/* The shapes of core/kernel.h: the scaled forms with s = 1 are the plain shapes bit for bit,
 * w'(q)/q is dW/dq / q (and finite at q = 0), and everything is exactly 0 from q = 2 on (w +0). */
static void test_kernel_shapes(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        const bool wc2 = kind == FSI_KERNEL_WENDLAND_C2;
        const double s = 3.7;
        for (int i = 0; i <= 500; i++) {
            const double q = 2.5 * i / 500.0;
            const double w = wc2 ? fsi_wendland_w(q) : fsi_cubic_w(q);
            const double dwdq = wc2 ? fsi_wendland_dwdq(q) : fsi_cubic_dwdq(q);
            assert_true(fsi_kernel_shape_sw(kind, 1.0, q) == w);
            assert_true(fabs(fsi_kernel_shape_sw(kind, s, q) - s * w) <= 1e-15 * s);
            if (q > 0) {
                const double fq = fsi_kernel_shape_sfq(kind, s, q);
                assert_true(fabs(fq - s * dwdq / q) <= 1e-13 * s * (1 + fabs(dwdq / q)));
            }
            if (q >= 2.0) {
                assert_true(w == 0.0 && dwdq == 0.0 && fsi_kernel_shape_sfq(kind, s, q) == 0.0);
                assert_true(!signbit(w) && !signbit(fsi_kernel_shape_sw(kind, s, q)));
            }
        }
        /* w'(q)/q at q -> 0: -3 (cubic), -5 (Wendland C2) */
        assert_true(fsi_kernel_shape_sfq(kind, 1.0, 0.0) == (wc2 ? -5.0 : -3.0));
        assert_true(fsi_kernel_shape_sw(kind, 1.0, 0.0) == 1.0);
    }
    /* dW/dq = q (w'(q)/q) for Wendland C2, bit for bit */
    for (double q = 0.01; q < 2.0; q += 0.037) {
        assert_true(fsi_wendland_dwdq(q) == fsi_wendland_sfq(q, q));
    }
}

/* The corrected gradient of a linear field is exact at every lattice point, boundary included */
static void test_corrected_gradient_linear(void **state)
{
    (void)state;
    const int dim = 2;
    const double dp = 0.1, h = 1.3 * dp;
    struct fsi_shape box = {.kind = FSI_SHAPE_BOX, .a = {0, 0}, .b = {1.0, 0.5}};
    double *x;
    fsi_idx n;
    assert_int_equal(fsi_lattice_fill(dim, dp, &box, 1, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 50);
    struct fsi_kernel k = fsi_kernel_make(FSI_KERNEL_WENDLAND_C2, dim, h);
    const double gx = 2.5, gy = -1.5;
    for (fsi_idx i = 0; i < n; i++) {
        double M[4] = {0}, L[4] = {0}, G[2] = {0};
        for (fsi_idx j = 0; j < n; j++) {
            double R[2] = {x[2 * j] - x[2 * i], x[2 * j + 1] - x[2 * i + 1]};
            double r = hypot(R[0], R[1]);
            if (j == i || r >= 2 * h) {
                continue;
            }
            double g[2] = {fsi_kernel_dwdr(&k, r) * R[0] / r, fsi_kernel_dwdr(&k, r) * R[1] / r};
            for (int a = 0; a < 2; a++) {
                for (int b = 0; b < 2; b++) {
                    M[a * 2 + b] += dp * dp * g[a] * R[b];
                }
            }
        }
        assert_true(fsi_mat_inv(2, M, L) != 0);
        for (fsi_idx j = 0; j < n; j++) {
            double R[2] = {x[2 * j] - x[2 * i], x[2 * j + 1] - x[2 * i + 1]};
            double r = hypot(R[0], R[1]);
            if (j == i || r >= 2 * h) {
                continue;
            }
            double g[2] = {fsi_kernel_dwdr(&k, r) * R[0] / r, fsi_kernel_dwdr(&k, r) * R[1] / r};
            double Lg[2];
            fsi_mat_vec(2, L, g, Lg);
            double df = gx * R[0] + gy * R[1]; /* f_j - f_i */
            G[0] += dp * dp * df * Lg[0];
            G[1] += dp * dp * df * Lg[1];
        }
        assert_true(fabs(G[0] - gx) < 1e-10 && fabs(G[1] - gy) < 1e-10);
    }
    fsi_free(x);
}

static int cmp_int(const void *a, const void *b)
{
    return *(const fsi_idx *)a - *(const fsi_idx *)b;
}

/* Cell-list neighbours equal an O(N^2) loop, for random points in 2D and 3D, including query
 * points outside the binned set's box and a second set. */
static void test_nlist_bruteforce(void **state)
{
    (void)state;
    srand(12345);
    for (int dim = 2; dim <= 3; dim++) {
        const fsi_idx nb = 700, na = 300;
        double *xb = malloc(sizeof(double) * nb * dim), *xa = malloc(sizeof(double) * na * dim);
        for (fsi_idx i = 0; i < nb * dim; i++) {
            xb[i] = (double)rand() / RAND_MAX;
        }
        for (fsi_idx i = 0; i < na * dim; i++) {
            xa[i] = 1.4 * (double)rand() / RAND_MAX - 0.2;
        }
        const double rc = 0.13;
        struct fsi_cellgrid g = {0};
        struct fsi_nlist nl = {0};
        for (int self = 0; self < 2; self++) {
            const double *q = self ? xb : xa;
            fsi_idx nq = self ? nb : na;
            assert_int_equal(fsi_cellgrid_build(&g, dim, xb, nb, rc), FSI_OK);
            assert_int_equal(fsi_nlist_build(&nl, &g, q, nq, xb, rc, self), FSI_OK);
            long total = 0;
            for (fsi_idx i = 0; i < nq; i++) {
                fsi_idx ref[1000], m = 0;
                for (fsi_idx j = 0; j < nb; j++) {
                    double r2 = 0;
                    for (int d = 0; d < dim; d++) {
                        r2 +=
                            (q[i * dim + d] - xb[j * dim + d]) * (q[i * dim + d] - xb[j * dim + d]);
                    }
                    if (r2 < rc * rc && !(self && i == j)) {
                        ref[m++] = j;
                    }
                }
                qsort(ref, (size_t)m, sizeof(fsi_idx), cmp_int);
                assert_int_equal(nl.offset[i + 1] - nl.offset[i], m);
                /* the order within a list is unspecified: compare a sorted copy */
                fsi_idx got[1000];
                memcpy(got, nl.nbr + nl.offset[i], sizeof(fsi_idx) * (size_t)m);
                qsort(got, (size_t)m, sizeof(fsi_idx), cmp_int);
                assert_memory_equal(got, ref, sizeof(fsi_idx) * (size_t)m);
                total += m;
            }
            assert_true(total > 0);
        }
        fsi_nlist_finalize(&nl);
        fsi_cellgrid_finalize(&g);
        free(xa);
        free(xb);
    }
    struct fsi_cellgrid g = {0};
    double p[2] = {0, 0};
    assert_int_equal(fsi_cellgrid_build(&g, 2, p, 1, -1.0), FSI_ERR_ARG);
    assert_int_equal(fsi_cellgrid_build(&g, 4, p, 1, 1.0), FSI_ERR_ARG);
    fsi_err_clear();
    fsi_cellgrid_finalize(&g);
}

static void test_particles_registry(void **state)
{
    (void)state;
    struct fsi_particles *ps = NULL;
    assert_int_equal(fsi_particles_create(4, 10, &ps), FSI_ERR_ARG);
    fsi_err_clear();
    assert_int_equal(fsi_particles_create(2, 0, &ps), FSI_OK);
    int id;
    assert_int_equal(fsi_particles_register(ps, "pressure", FSI_T_REAL, 1, "Pa", FSI_F_OUTPUT, &id),
                     FSI_OK);
    assert_int_equal(fsi_particles_register(ps, "pressure", FSI_T_REAL, 1, "Pa", 0, NULL),
                     FSI_ERR_ARG);
    assert_int_equal(fsi_particles_register(ps, "bad", FSI_T_REAL, 0, "1", 0, NULL), FSI_ERR_ARG);
    fsi_err_clear();
    assert_int_equal(fsi_particles_find(ps, "pressure"), id);
    assert_int_equal(fsi_particles_find(ps, "nope"), -1);
    fsi_idx first;
    assert_int_equal(fsi_particles_add(ps, 100, &first), FSI_OK);
    assert_int_equal(first, 0);
    assert_int_equal(ps->n_owned, 100);
    assert_true(ps->capacity >= 100);
    fsi_real *x = fsi_particles_real(ps, ps->f_x), *p = fsi_particles_real(ps, id);
    fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    for (int i = 0; i < 100; i++) {
        x[2 * i] = i;
        x[2 * i + 1] = -i;
        p[i] = 10.0 * i;
        gid[i] = 1000 + i;
    }
    fsi_idx perm[100];
    for (int i = 0; i < 100; i++) {
        perm[i] = 99 - i;
    }
    assert_int_equal(fsi_particles_permute(ps, perm), FSI_OK);
    x = fsi_particles_real(ps, ps->f_x);
    p = fsi_particles_real(ps, id);
    gid = fsi_particles_gid(ps, ps->f_gid);
    for (int i = 0; i < 100; i++) {
        assert_true(x[2 * i] == 99 - i && x[2 * i + 1] == -(99 - i) && p[i] == 10.0 * (99 - i));
        assert_int_equal(gid[i], 1000 + 99 - i);
    }
    assert_int_equal(fsi_particles_add(ps, 5, &first), FSI_OK);
    assert_int_equal(first, 100);
    assert_true(fsi_particles_real(ps, id)[102] == 0.0);
    assert_true(fsi_particles_bytes(ps) > 0);
    fsi_particles_destroy(&ps);
    assert_null(ps);
    fsi_particles_destroy(&ps); /* NULL-safe */
}

static void test_geometry(void **state)
{
    (void)state;
    double *x;
    fsi_idx n;
    /* box: exact count */
    struct fsi_shape box = {.kind = FSI_SHAPE_BOX, .a = {0, 0, 0}, .b = {1.0, 0.1, 0.1}};
    assert_int_equal(fsi_lattice_fill(3, 0.025, &box, 1, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 40 * 4 * 4);
    assert_true(fabs(x[0] - 0.0125) < 1e-12);
    fsi_free(x);
    /* disc: count approximates pi r^2 / dp^2 */
    struct fsi_shape disc = {.kind = FSI_SHAPE_SPHERE, .a = {0, 0}, .r0 = 1.0};
    assert_int_equal(fsi_lattice_fill(2, 0.01, &disc, 1, NULL, &x, &n), FSI_OK);
    assert_true(fabs(n - M_PI * 1e4) / (M_PI * 1e4) < 5e-3);
    fsi_free(x);
    /* ring = annulus area */
    struct fsi_shape ring = {.kind = FSI_SHAPE_RING, .a = {0, 0}, .r0 = 0.03, .r1 = 0.04};
    assert_int_equal(fsi_lattice_fill(2, 0.0005, &ring, 1, NULL, &x, &n), FSI_OK);
    double area = M_PI * (0.04 * 0.04 - 0.03 * 0.03) / (0.0005 * 0.0005);
    assert_true(fabs(n - area) / area < 1e-2);
    fsi_free(x);
    /* polygon triangle, and a box with a subtracted notch */
    struct fsi_shape tri = {
        .kind = FSI_SHAPE_POLYGON, .npoly = 3, .poly = {{0, 0}, {1, 0}, {0, 1}}};
    assert_int_equal(fsi_lattice_fill(2, 0.01, &tri, 1, NULL, &x, &n), FSI_OK);
    assert_true(fabs(n - 5000.0) / 5000.0 < 2e-2);
    fsi_free(x);
    struct fsi_shape two[2] = {
        {.kind = FSI_SHAPE_BOX, .a = {0, 0}, .b = {1, 1}},
        {.kind = FSI_SHAPE_BOX, .subtract = true, .a = {0.41, -1}, .b = {0.49, 0.5}},
    };
    assert_int_equal(fsi_lattice_fill(2, 0.1, two, 2, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 100 - 5); /* column x = 0.45, rows y < 0.5 */
    fsi_free(x);
    /* 3D sphere and cylinder volumes */
    struct fsi_shape sph = {.kind = FSI_SHAPE_SPHERE, .a = {0, 0, 0}, .r0 = 1.0};
    assert_int_equal(fsi_lattice_fill(3, 0.05, &sph, 1, NULL, &x, &n), FSI_OK);
    double vs = 4.0 / 3.0 * M_PI / (0.05 * 0.05 * 0.05);
    assert_true(fabs(n - vs) / vs < 1e-2);
    fsi_free(x);
    struct fsi_shape cyl = {.kind = FSI_SHAPE_CYLINDER, .a = {0, 0, 0}, .b = {0, 0, 2}, .r0 = 0.5};
    assert_int_equal(fsi_lattice_fill(3, 0.05, &cyl, 1, NULL, &x, &n), FSI_OK);
    double vc = M_PI * 0.25 * 2 / (0.05 * 0.05 * 0.05);
    assert_true(fabs(n - vc) / vc < 2e-2);
    fsi_free(x);
    /* half-space region */
    struct fsi_shape hs = {.kind = FSI_SHAPE_HALFSPACE, .a = {0.5, 0}, .b = {1, 0}};
    double p1[2] = {0.6, 3}, p2[2] = {0.4, 3};
    assert_true(fsi_shape_contains(&hs, 2, p1, 0));
    assert_false(fsi_shape_contains(&hs, 2, p2, 0));
    assert_int_equal(fsi_lattice_fill(2, -1, &box, 1, NULL, &x, &n), FSI_ERR_ARG);
    fsi_err_clear();
}

/* Ordered CSG: the last shape containing a lattice point decides. A tank wall (outer box minus
 * inner box) with an obstacle box standing inside the tank, and the same shapes reordered. All
 * lattice points lie dp/2 off every face, so the counts are exact. */
static fsi_idx count_in(const double *x, fsi_idx n, int dim, const double *lo, const double *hi)
{
    fsi_idx c = 0;
    for (fsi_idx i = 0; i < n; i++) {
        bool in = true;
        for (int d = 0; d < dim; d++) {
            in = in && x[(size_t)i * dim + d] > lo[d] && x[(size_t)i * dim + d] < hi[d];
        }
        c += in;
    }
    return c;
}

static void test_geometry_ordered_csg(void **state)
{
    (void)state;
    double *x;
    fsi_idx n;
    /* 2D, dp = 0.1: A = [0,1]^2 (100 points), B = [0.2,0.8] x [0.2,1.1] (6 x 8 = 48 points of A),
     * C = [0.4,0.6] x [0.2,0.4] (2 x 2 = 4 points, all inside B) */
    const struct fsi_shape A = {.kind = FSI_SHAPE_BOX, .a = {0, 0}, .b = {1, 1}};
    const struct fsi_shape B = {
        .kind = FSI_SHAPE_BOX, .subtract = true, .a = {0.2, 0.2}, .b = {0.8, 1.1}};
    const struct fsi_shape C = {.kind = FSI_SHAPE_BOX, .a = {0.4, 0.2}, .b = {0.6, 0.4}};
    const double clo[2] = {0.4, 0.2}, chi[2] = {0.6, 0.4};
    const struct fsi_shape abc[3] = {A, B, C}, acb[3] = {A, C, B}, bac[3] = {B, A, C};
    assert_int_equal(fsi_lattice_fill(2, 0.1, abc, 3, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 100 - 48 + 4); /* (A - B) + C */
    assert_int_equal(count_in(x, n, 2, clo, chi), 4);
    fsi_free(x);
    assert_int_equal(fsi_lattice_fill(2, 0.1, acb, 3, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 100 - 48); /* (A + C) - B: the obstacle is cut away with the hole */
    assert_int_equal(count_in(x, n, 2, clo, chi), 0);
    fsi_free(x);
    assert_int_equal(fsi_lattice_fill(2, 0.1, bac, 3, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 100); /* a subtract before every add removes nothing */
    fsi_free(x);
    /* 3D tank, dp = 0.1: outer [-0.3,1.3]^2 x [-0.3,1] (16 x 16 x 13 = 3328 points), minus the
     * inside [0,1]^2 x [0,1.5] (10 x 10 x 10 = 1000), plus a box obstacle on the floor
     * [0.4,0.6] x [0.2,0.8] x [0,0.3] (2 x 6 x 3 = 36) */
    const struct fsi_shape tank[3] = {
        {.kind = FSI_SHAPE_BOX, .a = {-0.3, -0.3, -0.3}, .b = {1.3, 1.3, 1.0}},
        {.kind = FSI_SHAPE_BOX, .subtract = true, .a = {0, 0, 0}, .b = {1, 1, 1.5}},
        {.kind = FSI_SHAPE_BOX, .a = {0.4, 0.2, 0}, .b = {0.6, 0.8, 0.3}},
    };
    const double olo[3] = {0.4, 0.2, 0}, ohi[3] = {0.6, 0.8, 0.3};
    const double ilo[3] = {0, 0, 0}, ihi[3] = {1, 1, 1};
    assert_int_equal(fsi_lattice_fill(3, 0.1, tank, 3, NULL, &x, &n), FSI_OK);
    assert_int_equal(n, 3328 - 1000 + 36);
    assert_int_equal(count_in(x, n, 3, olo, ohi), 36);
    assert_int_equal(count_in(x, n, 3, ilo, ihi), 36); /* inside the tank: the obstacle only */
    fsi_free(x);
}

/* Shell packing of spheres and discs (fsi_shells_fill): the volumes sum to the shape's exactly,
 * every point lies inside it (the surface shell dp/2 inside the surface, flagged 0), points lie
 * about dp apart (none closer than 0.75 dp, each with one within 1.2 dp: O(N^2) checks), the
 * count is fsi_shells_count's, for radii that are whole spacings and that leave cores above and
 * below dp/2; bad arguments are refused. */
static void test_shells(void **state)
{
    (void)state;
    const double dp = 0.01, radii[] = {0.06, 0.0631, 0.0668, 0.0049};
    for (int dim = 2; dim <= 3; dim++) {
        for (int r = 0; r < 4; r++) {
            struct fsi_shape s = {.kind = FSI_SHAPE_SPHERE, .a = {0.1, -0.2, 0.3}, .r0 = radii[r]};
            double *x, *vol;
            int32_t *shell;
            fsi_idx n;
            assert_int_equal(fsi_shells_fill(dim, dp, &s, &x, &vol, &shell, &n), FSI_OK);
            assert_int_equal(n, (fsi_idx)fsi_shells_count(dim, dp, &s));
            const double exact = dim == 3 ? 4.0 / 3.0 * M_PI * pow(s.r0, 3) : M_PI * s.r0 * s.r0;
            double sum = 0, near_max = 0, near_min = INFINITY;
            for (fsi_idx i = 0; i < n; i++) {
                sum += vol[i];
                double ri = 0, nearest = INFINITY;
                for (int d = 0; d < dim; d++) {
                    ri += pow(x[(size_t)i * dim + d] - s.a[d], 2);
                }
                ri = sqrt(ri);
                assert_true(ri <= s.r0 - 0.5 * dp + 1e-12 || n == 1);
                if (shell[i] == 0 && n > 1) {
                    assert_true(fabs(ri - (s.r0 - 0.5 * dp)) < 1e-12);
                }
                for (fsi_idx j = 0; j < n; j++) {
                    double r2 = 0;
                    for (int d = 0; d < dim && j != i; d++) {
                        r2 += pow(x[(size_t)i * dim + d] - x[(size_t)j * dim + d], 2);
                    }
                    nearest = j != i ? fmin(nearest, sqrt(r2)) : nearest;
                }
                near_max = n > 1 ? fmax(near_max, nearest) : near_max;
                near_min = fmin(near_min, nearest);
            }
            assert_true(fabs(sum - exact) <= 1e-12 * exact);
            assert_true(near_min >= 0.75 * dp);
            assert_true(near_max <= 1.2 * dp);
            fsi_free(x);
            fsi_free(vol);
            fsi_free(shell);
        }
    }
    /* a radius below dp: one particle at the centre with the whole volume */
    struct fsi_shape tiny = {.kind = FSI_SHAPE_SPHERE, .r0 = 0.004};
    double *x, *vol;
    fsi_idx n;
    assert_int_equal(fsi_shells_fill(3, dp, &tiny, &x, &vol, NULL, &n), FSI_OK);
    assert_int_equal(n, 1);
    assert_true(fabs(vol[0] - 4.0 / 3.0 * M_PI * pow(0.004, 3)) < 1e-20);
    fsi_free(x);
    fsi_free(vol);
    struct fsi_shape box = {.kind = FSI_SHAPE_BOX, .b = {1, 1, 1}};
    assert_int_equal(fsi_shells_fill(3, dp, &box, &x, &vol, NULL, &n), FSI_ERR_ARG);
    assert_int_equal(fsi_shells_fill(3, -dp, &tiny, &x, &vol, NULL, &n), FSI_ERR_ARG);
    assert_int_equal(fsi_shells_fill(4, dp, &tiny, &x, &vol, NULL, &n), FSI_ERR_ARG);
    assert_int_equal(fsi_shells_fill(3, dp, &tiny, NULL, &vol, NULL, &n), FSI_ERR_ARG);
    assert_true(fsi_shells_count(3, dp, &box) < 0);
    fsi_err_clear();
}

static void test_expr(void **state)
{
    (void)state;
    fsi_expr *e = NULL;
    assert_int_equal(fsi_expr_create("5*(x/1.0)^2 + sin(t)", &e), FSI_OK);
    assert_true(fabs(fsi_expr_eval(e, 0.5, 0, 0, 0.3) - (1.25 + sin(0.3))) < 1e-14);
    assert_false(fsi_expr_is_uniform(e));
    fsi_expr_destroy(&e);
    assert_null(e);
    assert_int_equal(fsi_expr_create("t/2", &e), FSI_OK);
    assert_true(fsi_expr_is_uniform(e));
    fsi_expr_destroy(&e);
    assert_int_equal(fsi_expr_create("3*q", &e), FSI_ERR_CONFIG);
    assert_non_null(strstr(fsi_err_first(), "unknown variable 'q'"));
    fsi_err_clear();
    assert_int_equal(fsi_expr_create("3*(", &e), FSI_ERR_CONFIG);
    fsi_err_clear();
    /* the libmatheval language the decks were written in: step(0) = 1, its constants */
    assert_int_equal(fsi_expr_create("step(x)", &e), FSI_OK);
    assert_true(fsi_expr_eval(e, 0, 0, 0, 0) == 1.0);
    assert_true(fsi_expr_eval(e, -0.0, 0, 0, 0) == 1.0);
    assert_true(fsi_expr_eval(e, -1e-300, 0, 0, 0) == 0.0);
    fsi_expr_destroy(&e);
    assert_int_equal(fsi_expr_create("pi + e + 1_pi + sqrt2 - 2*y*z + abs(-2)^3", &e), FSI_OK);
    assert_true(fsi_expr_eval(e, 0, 1, 0.5, 0) == 3.14159265358979323846 + 2.7182818284590452354 +
                                                      0.31830988618379067154 +
                                                      1.41421356237309504880 - 1.0 + 8.0);
    fsi_expr_destroy(&e);
    assert_int_equal(fsi_expr_create("-2^2 + 2^3^2 + sech(0) + log(1)", &e), FSI_OK);
    assert_true(fsi_expr_eval(e, 0, 0, 0, 0) == -4.0 + 512.0 + 1.0); /* ^ is right-associative */
    fsi_expr_destroy(&e);
    assert_int_equal(fsi_expr_create("stepp(x)", &e), FSI_ERR_CONFIG);
    assert_non_null(strstr(fsi_err_first(), "unknown function 'stepp'"));
    fsi_err_clear();
    assert_int_equal(fsi_expr_create("x = 2", &e), FSI_ERR_CONFIG); /* no assignments */
    fsi_err_clear();
    assert_int_equal(fsi_expr_create("x, 2", &e), FSI_ERR_CONFIG); /* one value */
    fsi_err_clear();
    assert_int_equal(fsi_expr_create("_pi", &e), FSI_ERR_CONFIG); /* muparser's own constants */
    fsi_err_clear();
    assert_int_equal(fsi_expr_create("x <= 1", &e), FSI_OK);
    assert_true(fsi_expr_eval(e, 1, 0, 0, 0) == 1.0 && fsi_expr_eval(e, 2, 0, 0, 0) == 0.0);
    fsi_expr_destroy(&e);
    assert_null(e);
}

static fsi_err inner(int v)
{
    FSI_CHECK(v > 0, FSI_ERR_ARG, "v = %d must be positive", v);
    return FSI_OK;
}

static fsi_err outer(int v)
{
    FSI_CALL(inner(v));
    return FSI_OK;
}

static void test_errors(void **state)
{
    (void)state;
    fsi_err_clear();
    assert_int_equal(outer(1), FSI_OK);
    assert_int_equal(outer(-2), FSI_ERR_ARG);
    assert_string_equal(fsi_err_first(), "v = -2 must be positive");
    const char *m = fsi_err_message();
    assert_non_null(strstr(m, "test_core.c"));
    assert_non_null(strstr(m, "inner()"));
    assert_non_null(strstr(m, "outer()"));
    assert_string_equal(fsi_err_str(FSI_ERR_CONFIG), "invalid input deck");
    fsi_err_clear();
    assert_string_equal(fsi_err_message(), "");
}

static void test_tensor(void **state)
{
    (void)state;
    double a[9] = {2, 1, 0, 1, 3, 1, 0, 1, 4}, inv[9], id[9];
    double det = fsi_mat_inv(3, a, inv);
    assert_true(fabs(det - 18.0) < 1e-14);
    fsi_mat_mul(3, a, inv, id);
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            assert_true(fabs(id[r * 3 + c] - (r == c)) < 1e-14);
        }
    }
    double s[9] = {100, 0, 0, 0, 0, 0, 0, 0, 0};
    assert_true(fabs(fsi_von_mises3(s) - 100) < 1e-12);
    double sh[9] = {0, 50, 0, 50, 0, 0, 0, 0, 0};
    assert_true(fabs(fsi_von_mises3(sh) - 50 * sqrt(3)) < 1e-12);
}

/* The conditioned inverse of a moment matrix: an accepted matrix gets fsi_mat_inv's inverse bit
 * for bit; a rejected one (wrong trace sign, near singular, indefinite with signed_det) gets the
 * caller's fallback: I, sign I / m with m = sign tr/dim (or sign I), or 0. */
static void test_mat_inv_cond(void **state)
{
    (void)state;
    const struct fsi_inv_cond ul = {1, false, 0.05, FSI_INV_FALLBACK_IDENTITY};
    const struct fsi_inv_cond tl = {-1, false, 0.05, FSI_INV_FALLBACK_ISOTROPIC};
    const struct fsi_inv_cond wc = {1, true, 0.05, FSI_INV_FALLBACK_ZERO};
    for (int dim = 2; dim <= 3; dim++) {
        const int dd = dim * dim;
        double a[9], neg[9], inv[9], ref[9];
        for (int k = 0; k < dd; k++) { /* near I, not symmetric */
            a[k] = (k % (dim + 1) == 0 ? 1.0 : 0.0) + 0.03 * (k + 1) - 0.1 * (k % 2);
            neg[k] = -a[k];
        }
        assert_true(fsi_mat_inv(dim, a, ref) != 0);
        assert_true(fsi_mat_inv_cond(dim, a, ul, inv));
        assert_memory_equal(inv, ref, sizeof(double) * dd);
        assert_true(fsi_mat_inv_cond(dim, a, wc, inv));
        assert_memory_equal(inv, ref, sizeof(double) * dd);
        assert_true(fsi_mat_inv_cond(dim, neg, tl, inv));
        assert_true(fsi_mat_inv(dim, neg, ref) != 0);
        assert_memory_equal(inv, ref, sizeof(double) * dd);
        /* the wrong trace sign: each fallback */
        assert_false(fsi_mat_inv_cond(dim, neg, ul, inv));
        for (int k = 0; k < dd; k++) {
            assert_true(inv[k] == (k % (dim + 1) == 0));
        }
        assert_false(fsi_mat_inv_cond(dim, neg, wc, inv));
        for (int k = 0; k < dd; k++) {
            assert_true(inv[k] == 0.0);
        }
        assert_false(fsi_mat_inv_cond(dim, a, tl, inv)); /* trace > 0 for sign -1: -I */
        for (int k = 0; k < dd; k++) {
            assert_true(inv[k] == (k % (dim + 1) == 0 ? -1.0 : 0.0));
        }
        /* near singular, trace right: TLSPH's -I/m with m = -tr/dim */
        double sing[9] = {0};
        sing[0] = -2.0; /* one direction only (a thin fragment) */
        assert_false(fsi_mat_inv_cond(dim, sing, tl, inv));
        for (int k = 0; k < dd; k++) {
            assert_true(inv[k] == (k % (dim + 1) == 0 ? -1.0 / (2.0 / dim) : 0.0));
        }
        sing[0] = 2.0;
        assert_false(fsi_mat_inv_cond(dim, sing, ul, inv));
        assert_false(fsi_mat_inv_cond(dim, sing, wc, inv));
        /* the conditioning threshold: diag(1, e[, 1]) passes for det > 0.05 (tr/dim)^dim */
        double d[9] = {0};
        for (int k = 0; k < dim; k++) {
            d[k * (dim + 1)] = 1.0;
        }
        d[dim + 1] = 0.06;
        assert_true(fsi_mat_inv_cond(dim, d, ul, inv));
        d[dim + 1] = 0.01;
        assert_false(fsi_mat_inv_cond(dim, d, ul, inv));
        /* indefinite with a positive trace: |det| passes, the signed test does not */
        double ind[9] = {0};
        for (int k = 0; k < dim; k++) {
            ind[k * (dim + 1)] = 1.0;
        }
        ind[0] = -0.5;
        ind[dim + 1] = 2.0;
        assert_true(fsi_mat_inv_cond(dim, ind, ul, inv));
        assert_false(fsi_mat_inv_cond(dim, ind, wc, inv));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kernel_normalisation),
        cmocka_unit_test(test_kernel_derivative),
        cmocka_unit_test(test_kernel_shapes),
        cmocka_unit_test(test_corrected_gradient_linear),
        cmocka_unit_test(test_nlist_bruteforce),
        cmocka_unit_test(test_particles_registry),
        cmocka_unit_test(test_geometry),
        cmocka_unit_test(test_geometry_ordered_csg),
        cmocka_unit_test(test_shells),
        cmocka_unit_test(test_expr),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_tensor),
        cmocka_unit_test(test_mat_inv_cond),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
