/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_patch.c - patch tests: a uniform stress state reproduced to
 * round-off on distorted quadrilateral and triangle meshes, directly (a linear displacement
 * imposed on every node: uniform stress in every element, zero force on interior nodes, the
 * consistent traction on the boundary) and through the solution (the boundary tractions of a
 * uniform stress applied, the interior found by dynamic relaxation); objectivity of the stress
 * and of the hourglass energy under a large rigid rotation. The St Venant-Kirchhoff law used
 * for the expected stress is written out here. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "fe_test.h"
#include "fe_tests.h"
#include "testutil.h"

/* SVK in plane strain by hand: F (2x2) -> P (2x2), Cauchy sigma (3x3). */
static void svk_by_hand(const fsi_real *F2, fsi_real P2[4], fsi_real sig[9])
{
    const fsi_real lam = YOUNG * NU / ((1 + NU) * (1 - 2 * NU)), mu = YOUNG / (2 * (1 + NU));
    fsi_real F[3][3] = {{F2[0], F2[1], 0}, {F2[2], F2[3], 0}, {0, 0, 1}}, E[3][3], S[3][3];
    fsi_real P[3][3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            E[i][j] = -0.5 * (i == j);
            for (int k = 0; k < 3; k++) {
                E[i][j] += 0.5 * F[k][i] * F[k][j];
            }
        }
    }
    const fsi_real tr = E[0][0] + E[1][1] + E[2][2];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            S[i][j] = 2 * mu * E[i][j] + (i == j) * lam * tr;
        }
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            P[i][j] = 0;
            for (int k = 0; k < 3; k++) {
                P[i][j] += F[i][k] * S[k][j];
            }
        }
    }
    const fsi_real J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            sig[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++) {
                sig[i * 3 + j] += P[i][k] * F[j][k] / J;
            }
        }
    }
    P2[0] = P[0][0], P2[1] = P[0][1], P2[2] = P[1][0], P2[3] = P[1][1];
}

/* A rectangle Lx x Ly of nx x ny cells with the interior nodes moved randomly by up to
 * 0.3 of a cell each way (fixed seed). */
static void distorted_rectangle(struct fsi_fe_mesh *m, int type, fsi_real Lx, fsi_real Ly, int nx,
                                int ny)
{
    const fsi_real x0[2] = {0, 0}, size[2] = {Lx, Ly};
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, nx, ny, type, m), FSI_OK);
    uint64_t seed = 12345;
    for (int j = 1; j < ny; j++) {
        for (int i = 1; i < nx; i++) {
            const fsi_idx k = j * (nx + 1) + i;
            m->X[2 * k] += 0.3 * Lx / nx * tu_lcg_srand1(&seed);
            m->X[2 * k + 1] += 0.3 * Ly / ny * tu_lcg_srand1(&seed);
        }
    }
}

/* Consistent nodal forces of the uniform P on the boundary lines of the mesh (counter-
 * clockwise line elements: outward normal times length (dY, -dX)), by particle index. */
static void boundary_forces(const struct fe_body *b, const fsi_real P[4], fsi_real *f,
                            uint8_t *on_boundary)
{
    const struct fsi_fe_mesh *m = &b->mesh;
    const fsi_real *X = fe_fld(b, FSI_FE_F_REF);
    memset(f, 0, 2 * sizeof(fsi_real) * (size_t)b->ps->n_owned);
    memset(on_boundary, 0, (size_t)b->ps->n_owned);
    for (fsi_idx e = 0; e < m->n_elems; e++) {
        if (m->type[e] != FSI_FE_LINE2) {
            continue;
        }
        /* the mesh nodes map to the particles of the same reference position */
        fsi_idx ab[2];
        for (int k = 0; k < 2; k++) {
            const fsi_real *Xm = m->X + 2 * m->conn[e * FSI_FE_MAXNODES + k];
            ab[k] = fe_node_at(b, Xm[0], Xm[1]);
        }
        const fsi_real N[2] = {X[2 * ab[1] + 1] - X[2 * ab[0] + 1], -(X[2 * ab[1]] - X[2 * ab[0]])};
        for (int k = 0; k < 2; k++) {
            f[2 * ab[k]] += 0.5 * (P[0] * N[0] + P[1] * N[1]);
            f[2 * ab[k] + 1] += 0.5 * (P[2] * N[0] + P[3] * N[1]);
            on_boundary[ab[k]] = 1;
        }
    }
}

/* Impose x = F X + c on every node; check the element stresses, the interior and boundary
 * forces and the hourglass energy against the hand values. */
static void direct_patch(struct fe_body *b, const char *what)
{
    const fsi_real F[4] = {1.0012, 3.0e-4, -7.0e-4, 0.9991}, c[2] = {0.3, -0.2};
    fsi_real P[4], sig[9];
    svk_by_hand(F, P, sig);
    const fsi_idx n = b->ps->n_owned;
    const fsi_real *X = fe_fld(b, FSI_FE_F_REF);
    fsi_real *x = fe_x(b);
    for (fsi_idx i = 0; i < n; i++) {
        x[2 * i] = F[0] * X[2 * i] + F[1] * X[2 * i + 1] + c[0];
        x[2 * i + 1] = F[2] * X[2 * i] + F[3] * X[2 * i + 1] + c[1];
    }
    fe_forces(b, NULL, NULL);
    assert_int_equal(fsi_fe_compute_output(b->fe), FSI_OK);
    int nc;
    const struct fsi_fe_cell_field *cf = fsi_fe_cell_fields(b->fe, &nc);
    assert_string_equal(cf[0].name, "stress");
    const fsi_real smax = fmax(fabs(sig[0]), fmax(fabs(sig[1]), fabs(sig[4])));
    fsi_real err_s = 0;
    for (fsi_idx e = 0; e < fsi_fe_n_elems(b->fe); e++) {
        for (int k = 0; k < 9; k++) {
            err_s = fmax(err_s, fabs(cf[0].data[9 * e + k] - sig[k]));
        }
    }
    fsi_real *fb = fsi_malloc("test", 2 * (size_t)n, sizeof(fsi_real));
    uint8_t *onb = fsi_malloc("test", (size_t)n, 1);
    boundary_forces(b, P, fb, onb);
    const fsi_real *fint = fe_fld(b, FSI_FE_F_FINT);
    fsi_real err_f = 0, fscale = 0;
    fsi_idx n_int = 0;
    for (fsi_idx i = 0; i < n; i++) {
        n_int += !onb[i];
        for (int d = 0; d < 2; d++) {
            err_f = fmax(err_f, fabs(fint[2 * i + d] - fb[2 * i + d]));
            fscale = fmax(fscale, fabs(fb[2 * i + d]));
        }
    }
    struct fsi_fe_energy en;
    fsi_fe_compute_energy(b->fe, &en);
    printf("# patch %s: %d elements, %d interior nodes: max |sigma - sigma_exact| / |sigma| = "
           "%.2e, max |f - f_traction| / |f| = %.2e, hourglass energy / strain = %.2e\n",
           what, (int)fsi_fe_n_elems(b->fe), (int)n_int, err_s / smax, err_f / fscale,
           en.hourglass / en.strain);
    assert_true(n_int > 0);
    assert_close(err_s, 0.0, 1e-11 * smax); /* round-off of |F| ~ 1 products */
    assert_close(err_f, 0.0, 1e-11 * fscale);
    assert_close(en.hourglass, 0.0, 1e-20 * en.strain + 1e-300);
    fsi_free(fb);
    fsi_free(onb);
}

/* Uniform stress to round-off on a distorted quadrilateral mesh (interior nodes moved by up to
 * 0.3 cell), on the gmsh trapezoid mesh, and on an unstructured gmsh triangle mesh. */
void test_patch_uniform_stress_distorted_meshes(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    distorted_rectangle(&b.mesh, FSI_FE_QUAD4, 2.0, 1.5, 5, 4);
    fe_body_make(&b, &prm);
    direct_patch(&b, "distorted quadrilaterals");
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    distorted_rectangle(&b.mesh, FSI_FE_TRI3, 2.0, 1.5, 5, 4);
    fe_body_make(&b, &prm);
    direct_patch(&b, "distorted triangles");
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    char path[512];
    snprintf(path, sizeof path, "%s/square_tri.msh", FE_MESH_DIR);
    assert_int_equal(fsi_fe_mesh_read_msh(path, &b.mesh), FSI_OK);
    fe_body_make(&b, &prm);
    direct_patch(&b, "gmsh triangles");
    fe_body_free(&b);
}

static void patch_load(struct fe_body *b, void *ctx)
{
    const fsi_real *fb = ctx;
    fsi_real *f = fe_fld(b, FSI_FE_F_FEXT);
    for (fsi_idx i = 0; i < 2 * b->ps->n_owned; i++) {
        f[i] = fb[i];
    }
}

/* The solution patch test: the boundary tractions of a uniform (diagonal) stress applied as
 * dead loads on a distorted quadrilateral mesh held against rigid motion only (node (0, 0)
 * pinned, node (Lx, 0) on a roller); dynamic relaxation finds the interior: every element's
 * stress is the applied one to the relaxation's tolerance (residual below 1e-12). */
void test_patch_solution_by_relaxation(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    const fsi_real Lx = 2.0, Ly = 1.5;
    /* critical damping of the lowest mode, about pi c / (2 Lx) */
    prm.rayleigh_alpha = 2 * PI / 2 * sqrt(YOUNG / RHO) / Lx;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    distorted_rectangle(&b.mesh, FSI_FE_QUAD4, Lx, Ly, 5, 4);
    fe_body_make(&b, &prm);
    const fsi_idx n = b.ps->n_owned;
    /* P in the reference; diagonal, so that the stretch U with P(U) = s0 keeps node (Lx, 0) on
     * the roller y = 0 (a shear would need a rotation the roller forbids) */
    const fsi_real s0[4] = {2.0e8, 0, 0, -1.0e8};
    fsi_real *fb = fsi_malloc("test", 2 * (size_t)n, sizeof(fsi_real));
    uint8_t *onb = fsi_malloc("test", (size_t)n, 1);
    boundary_forces(&b, s0, fb, onb);
    const fsi_idx n0 = fe_node_at(&b, 0, 0), n1 = fe_node_at(&b, Lx, 0);
    assert_int_equal(fsi_fe_set_bc(b.fe, 1, &n0, FSI_FE_BC_PINNED, NULL), FSI_OK);
    const fsi_real ny[2] = {0, 1};
    assert_int_equal(fsi_fe_set_bc(b.fe, 1, &n1, FSI_FE_BC_ROLLER, ny), FSI_OK);
    /* relaxed in spans of 10 / alpha until the out-of-balance force is 1e-12 of the load (its
     * round-off floor is far lower: the load is large) */
    long steps = 0;
    fsi_real res = 1;
    for (int span = 0; span < 400 && res >= 1e-12; span++) {
        steps += fe_relax(&b, 0.9, patch_load, fb, 10 / prm.rayleigh_alpha);
        res = fe_residual(&b, 1.0);
    }
    assert_true(res < 1e-12);
    /* the elements' P from their F, by hand (SVK), against s0 */
    fsi_real err = 0;
    const fsi_real *x = fe_x(&b);
    int nb;
    const struct fsi_fe_block *blk = fsi_fe_blocks(b.fe, &nb);
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    for (fsi_idx k = 0; k < blk[0].n; k++) {
        const fsi_idx *c = blk[0].conn + 4 * k;
        /* F from the mean gradients of the reference quad (Flanagan-Belytschko) */
        fsi_real A = 0.5 * ((X[2 * c[2]] - X[2 * c[0]]) * (X[2 * c[3] + 1] - X[2 * c[1] + 1]) -
                            (X[2 * c[2] + 1] - X[2 * c[0] + 1]) * (X[2 * c[3]] - X[2 * c[1]]));
        fsi_real F[4] = {0, 0, 0, 0};
        for (int I = 0; I < 4; I++) {
            const fsi_idx nx = c[(I + 1) % 4], pv = c[(I + 3) % 4];
            const fsi_real bx = (X[2 * nx + 1] - X[2 * pv + 1]) / (2 * A);
            const fsi_real by = (X[2 * pv] - X[2 * nx]) / (2 * A);
            for (int r = 0; r < 2; r++) {
                F[r * 2] += x[2 * c[I] + r] * bx;
                F[r * 2 + 1] += x[2 * c[I] + r] * by;
            }
        }
        fsi_real P[4], sig[9];
        svk_by_hand(F, P, sig);
        for (int q = 0; q < 4; q++) {
            err = fmax(err, fabs(P[q] - s0[q]));
        }
    }
    printf("# patch by relaxation: %ld steps, residual %.1e, max |P - P_applied| / |P| = %.2e\n",
           steps, res, err / 2.0e8);
    assert_close(err, 0.0, 1e-9 * 2.0e8);
    fsi_free(fb);
    fsi_free(onb);
    fe_body_free(&b);
}

/* Objectivity: a distorted quadrilateral mesh stretched and given an hourglass pattern, then
 * rotated rigidly by 1.3 rad: the strain and hourglass energies are unchanged and every nodal
 * force is the rotated one (round-off), since the hourglass term lives in the co-rotated frame. */
void test_patch_rotation_objectivity(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    distorted_rectangle(&b.mesh, FSI_FE_QUAD4, 2.0, 1.0, 4, 2);
    fe_body_make(&b, &prm);
    const fsi_idx n = b.ps->n_owned;
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    fsi_real *x = fe_x(&b);
    uint64_t seed = 99;
    for (fsi_idx i = 0; i < n; i++) { /* a stretch plus a random (hourglass-rich) perturbation */
        x[2 * i] = 1.01 * X[2 * i] + 1e-3 * tu_lcg_srand1(&seed);
        x[2 * i + 1] = 0.995 * X[2 * i + 1] + 1e-3 * tu_lcg_srand1(&seed);
    }
    fe_forces(&b, NULL, NULL);
    struct fsi_fe_energy e0, e1;
    fsi_fe_compute_energy(b.fe, &e0);
    fsi_real *f0 = fsi_malloc("test", 2 * (size_t)n, sizeof(fsi_real));
    memcpy(f0, fe_fld(&b, FSI_FE_F_FINT), 2 * sizeof(fsi_real) * (size_t)n);
    const fsi_real th = 1.3, c = cos(th), s = sin(th);
    for (fsi_idx i = 0; i < n; i++) {
        const fsi_real a = x[2 * i], d = x[2 * i + 1];
        x[2 * i] = c * a - s * d + 5.0;
        x[2 * i + 1] = s * a + c * d - 2.0;
    }
    fe_forces(&b, NULL, NULL);
    fsi_fe_compute_energy(b.fe, &e1);
    const fsi_real *f1 = fe_fld(&b, FSI_FE_F_FINT);
    fsi_real err = 0, fmax_ = 0;
    for (fsi_idx i = 0; i < n; i++) {
        const fsi_real r0 = c * f0[2 * i] - s * f0[2 * i + 1],
                       r1 = s * f0[2 * i] + c * f0[2 * i + 1];
        err = fmax(err, fmax(fabs(f1[2 * i] - r0), fabs(f1[2 * i + 1] - r1)));
        fmax_ = fmax(fmax_, fabs(f0[2 * i]) + fabs(f0[2 * i + 1]));
    }
    printf("# rotation by 1.3 rad: strain energy %.6e -> %.6e, hourglass %.6e -> %.6e (%.1f %% "
           "of the strain), max force error / max force %.1e\n",
           e0.strain, e1.strain, e0.hourglass, e1.hourglass, 100 * e0.hourglass / e0.strain,
           err / fmax_);
    assert_true(e0.hourglass > 1e-3 * e0.strain); /* the perturbation did excite hourglass */
    assert_close(e1.strain, e0.strain, 1e-9 * e0.strain);
    assert_close(e1.hourglass, e0.hourglass, 1e-9 * e0.hourglass);
    assert_close(err, 0.0, 1e-9 * fmax_);
    fsi_free(f0);
    fe_body_free(&b);
}
