/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_model.c - the model's interface: creation (fields, masses,
 * rotational inertias, bad arguments), the hourglass stiffness against its closed form, the
 * stable step against the highest frequency found by power iteration (and the element it
 * names), faces and their normals, face forces and pressure (force and moment sums), section
 * output of a beam in pure bending, the checkpoint state and bytes. */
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
#include "solid_fe/fe_impl.h" /* fe_quad_qm6_hourglass */
#include "testutil.h"

/* Fields, masses and inertias: total mass rho A (continuum) or rho h L (beams), rotational
 * inertia rho h^3/12 L in total; gids are the node tags; the model's blocks and elements. */
void test_model_fields_and_masses(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 3.0, 0.0, 2.0, 3, 2, FSI_FE_QUAD4, &prm);
    const fsi_real *m = fsi_particles_real(b.ps, b.ps->f_m);
    fsi_real mt = 0;
    for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
        mt += m[i];
    }
    assert_close(mt, RHO * 6.0, 1e-12 * RHO * 6);
    assert_close(m[0], RHO / 4, 1e-12 * RHO); /* a corner: a quarter of one 1 x 1 cell */
    assert_false(fsi_fe_has_rotations(b.fe));
    assert_int_equal(fsi_particles_find(b.ps, FSI_FE_F_ROT), -1);
    assert_true(fsi_particles_find(b.ps, FSI_FE_F_FINT) >= 0);
    int nb;
    const struct fsi_fe_block *blk = fsi_fe_blocks(b.fe, &nb);
    assert_int_equal(nb, 1);
    assert_int_equal(blk[0].type, FSI_FE_QUAD4);
    assert_int_equal(blk[0].n, 6);
    assert_int_equal(fsi_fe_elem_tag(b.fe, 5), 6);
    assert_int_equal(fsi_fe_elem_tag(b.fe, 6), -1);
    fe_body_free(&b);

    prm.thickness = 0.02;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 2.0, 8, &prm);
    m = fsi_particles_real(b.ps, b.ps->f_m);
    const fsi_real *J = fe_fld(&b, FSI_FE_F_JROT);
    fsi_real Jt = 0;
    mt = 0;
    for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
        mt += m[i];
        Jt += J[i];
    }
    assert_close(mt, RHO * 0.02 * 2.0, 1e-12 * mt);
    assert_close(Jt, RHO * pow(0.02, 3) / 12 * 2.0, 1e-12 * Jt);
    assert_true(fsi_fe_has_rotations(b.fe));
    blk = fsi_fe_blocks(b.fe, &nb);
    assert_int_equal(nb, 1);
    assert_int_equal(blk[0].type, FSI_FE_BEAM2);
    fe_body_free(&b);
}

/* Bad arguments: NULLs, a non-empty or 3D node set, beams without thickness, bad fibre counts,
 * negative damping, an unknown boundary condition, a zero normal, nodes out of range. */
void test_model_bad_arguments(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fsi_fe_mesh m;
    const fsi_real a[2] = {0, 0}, c[2] = {1, 0};
    assert_int_equal(fsi_fe_mesh_segment(a, c, 4, &m), FSI_OK);
    struct fsi_particles *ps, *ps3;
    assert_int_equal(fsi_particles_create(2, 4, &ps), FSI_OK);
    assert_int_equal(fsi_particles_create(3, 4, &ps3), FSI_OK);
    fsi_fe *fe = NULL;
    fsi_err_clear();
    assert_int_equal(fsi_fe_create(NULL, &m, ps, &fe), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_create(&prm, &m, ps3, &fe), FSI_ERR_CONFIG);
    fsi_err_clear();
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_ERR_CONFIG); /* no thickness */
    assert_non_null(strstr(fsi_err_first(), "thickness"));
    prm.thickness = 0.01;
    prm.n_fibres = 6; /* odd only */
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_ERR_CONFIG);
    prm.n_fibres = 5;
    prm.rayleigh_beta = -1;
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_ERR_CONFIG);
    prm.rayleigh_beta = 0;
    prm.rot_inertia_scale = 0.5;
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_ERR_CONFIG);
    prm.rot_inertia_scale = 0;
    assert_null(fe);
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_OK);
    fsi_fe *fe2 = NULL;
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe2), FSI_ERR_ARG); /* the set is not empty */
    assert_null(fe2);
    const fsi_idx bad = 99, ok = 0;
    const fsi_real zero[2] = {0, 0};
    assert_int_equal(fsi_fe_set_bc(fe, 1, &bad, FSI_FE_BC_CLAMPED, NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_set_bc(fe, 1, &ok, 42, NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_set_bc(fe, 1, &ok, FSI_FE_BC_ROLLER, zero), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_set_bc(fe, 1, &ok, FSI_FE_BC_SYMMETRY, NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_fix_dofs(fe, 1, &ok, 16), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_compute_forces(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_compute_accel(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_state(NULL, "fe", "set", NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_compute_output(NULL), FSI_ERR_ARG);
    fsi_idx *list = NULL, nl = 0;
    assert_int_equal(fsi_fe_group_faces(fe, "no_such_group", &list, &nl), FSI_ERR_CONFIG);
    assert_int_equal(fsi_fe_group_nodes(NULL, "body", &list, &nl), FSI_ERR_ARG);
    struct fsi_fe_quality q;
    assert_int_equal(fsi_fe_mesh_quality(NULL, &q), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_mesh_quality(&m, &q), FSI_ERR_ARG); /* a 1D mesh */
    assert_int_equal(fsi_fe_mesh_check(NULL), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_mesh_read_msh(NULL, &m), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_mesh_segment(a, c, 0, NULL), FSI_ERR_ARG);
    fsi_fe_destroy(&fe);
    fsi_fe_destroy(NULL);
    fsi_particles_destroy(&ps);
    fsi_particles_destroy(&ps3);
    fsi_fe_mesh_free(&m);
    fsi_err_clear();
}

/* The hourglass stiffness of a rectangle a x b against the incompatible-mode closed form:
 * u_x = q xi eta with the modes 1 - xi^2, 1 - eta^2 condensed (the shear cancelled by
 * alpha_3 = q a / (2b), the through-thickness strain by alpha_4 = lambda q b / ((lambda + 2 mu)
 * 2a)) has the energy 1/2 (4/3) E' (b/a) q^2, E' = E/(1 - nu^2): K = 4/3 E' diag(b/a, a/b),
 * whatever the rectangle's position; a rotated rectangle gives the rotated K. */
void test_hourglass_stiffness_closed_form(void **state)
{
    (void)state;
    const fsi_real lam = YOUNG * NU / ((1 + NU) * (1 - 2 * NU)), mu = YOUNG / (2 * (1 + NU));
    const fsi_real Ep = fe_eprime(YOUNG, NU), a = 0.3, bb = 0.1;
    const fsi_real X[8] = {1, 2, 1 + a, 2, 1 + a, 2 + bb, 1, 2 + bb};
    fsi_real k[3];
    fe_quad_qm6_hourglass(X, lam, mu, k);
    printf("# QM6 hourglass stiffness of a %.1f x %.1f rectangle: K11 %.6e (closed form %.6e), "
           "K22 %.6e (%.6e), K12 %.1e\n",
           a, bb, k[0], 4.0 / 3 * Ep * bb / a, k[2], 4.0 / 3 * Ep * a / bb, k[1]);
    assert_close(k[0], 4.0 / 3 * Ep * bb / a, 1e-12 * Ep);
    assert_close(k[2], 4.0 / 3 * Ep * a / bb, 1e-12 * Ep);
    assert_close(k[1], 0.0, 1e-12 * Ep);
    const fsi_real th = 0.4, c = cos(th), s = sin(th);
    fsi_real Xr[8], kr[3];
    for (int I = 0; I < 4; I++) {
        Xr[2 * I] = c * X[2 * I] - s * X[2 * I + 1];
        Xr[2 * I + 1] = s * X[2 * I] + c * X[2 * I + 1];
    }
    fe_quad_qm6_hourglass(Xr, lam, mu, kr);
    /* R diag(k11, k22) R^T */
    assert_close(kr[0], c * c * k[0] + s * s * k[2], 1e-10 * Ep);
    assert_close(kr[1], c * s * (k[0] - k[2]), 1e-10 * Ep);
    assert_close(kr[2], s * s * k[0] + c * c * k[2], 1e-10 * Ep);
}

/* Stiffness times u by central differences of the internal force (linear regime). */
static void k_times(struct fe_body *b, const fsi_real *x0, const fsi_real *th0, const fsi_real *u,
                    fsi_real *ku, fsi_real eps)
{
    const fsi_idx n = b->ps->n_owned;
    const bool rot = fsi_fe_has_rotations(b->fe);
    const int nd = rot ? 3 : 2;
    fsi_real *x = fe_x(b), *th = rot ? fe_fld(b, FSI_FE_F_ROT) : NULL;
    const fsi_real *fi = fe_fld(b, FSI_FE_F_FINT), *mi = rot ? fe_fld(b, FSI_FE_F_MINT) : NULL;
    for (int sgn = 1; sgn >= -1; sgn -= 2) {
        for (fsi_idx i = 0; i < n; i++) {
            x[2 * i] = x0[2 * i] + sgn * eps * u[nd * i];
            x[2 * i + 1] = x0[2 * i + 1] + sgn * eps * u[nd * i + 1];
            if (rot) {
                th[i] = th0[i] + sgn * eps * u[nd * i + 2];
            }
        }
        assert_int_equal(fsi_fe_compute_forces(b->fe), FSI_OK);
        for (fsi_idx i = 0; i < n; i++) {
            for (int d = 0; d < nd; d++) {
                const fsi_real f = d < 2 ? fi[2 * i + d] : mi[i];
                ku[nd * i + d] = (sgn > 0 ? 0 : ku[nd * i + d]) + sgn * f / (2 * eps);
            }
        }
    }
    for (fsi_idx i = 0; i < n; i++) {
        x[2 * i] = x0[2 * i];
        x[2 * i + 1] = x0[2 * i + 1];
        if (rot) {
            th[i] = th0[i];
        }
    }
}

/* The largest eigenvalue of M^-1 K (free-free): power iteration on the symmetric
 * M^-1/2 K M^-1/2, its Rayleigh quotient (a lower bound converging to the largest). */
static fsi_real omega_max(struct fe_body *b)
{
    const fsi_idx n = b->ps->n_owned;
    const bool rot = fsi_fe_has_rotations(b->fe);
    const int nd = rot ? 3 : 2;
    const fsi_idx nt = nd * n;
    const fsi_real *m = fsi_particles_real(b->ps, b->ps->f_m);
    const fsi_real *J = rot ? fe_fld(b, FSI_FE_F_JROT) : NULL;
    fsi_real *x0 = fsi_malloc("test", 2 * (size_t)n, sizeof(fsi_real));
    fsi_real *th0 = fsi_malloc("test", (size_t)n + 1, sizeof(fsi_real));
    fsi_real *w = fsi_malloc("test", (size_t)nt, sizeof(fsi_real));
    fsi_real *u = fsi_malloc("test", (size_t)nt, sizeof(fsi_real));
    fsi_real *ku = fsi_malloc("test", (size_t)nt, sizeof(fsi_real));
    memcpy(x0, fe_x(b), 2 * sizeof(fsi_real) * (size_t)n);
    if (rot) {
        memcpy(th0, fe_fld(b, FSI_FE_F_ROT), sizeof(fsi_real) * (size_t)n);
    }
    uint64_t seed = 7;
    for (fsi_idx k = 0; k < nt; k++) {
        w[k] = tu_lcg_srand1(&seed);
    }
    fsi_real lam = 0;
    for (int it = 0; it < 2000; it++) {
        fsi_real nrm = 0;
        for (fsi_idx k = 0; k < nt; k++) {
            nrm += w[k] * w[k];
        }
        for (fsi_idx k = 0; k < nt; k++) { /* u = M^-1/2 w */
            w[k] /= sqrt(nrm);
            u[k] = w[k] / sqrt(k % nd < 2 ? m[k / nd] : J[k / nd]);
        }
        k_times(b, x0, th0, u, ku, 1e-9);
        lam = 0;
        for (fsi_idx k = 0; k < nt; k++) { /* w <- M^-1/2 K u */
            const fsi_real bw = ku[k] / sqrt(k % nd < 2 ? m[k / nd] : J[k / nd]);
            lam += w[k] * bw;
            w[k] = bw;
        }
    }
    fsi_free(x0);
    fsi_free(th0);
    fsi_free(w);
    fsi_free(u);
    fsi_free(ku);
    assert_int_equal(fsi_fe_compute_forces(b->fe), FSI_OK);
    return sqrt(lam);
}

/* The stable step is safe and not wasteful: below the central-difference limit 2/omega_max of
 * the assembled model (omega_max by power iteration on M^-1 K through the internal forces) and
 * above half of it, for quadrilaterals, triangles and beams; the limit names the element. */
static void check_dt(struct fe_body *b, const char *what)
{
    struct fsi_dt_limit lim;
    const fsi_real dt = fsi_fe_stable_dt_limit(b->fe, 1.0, &lim);
    const fsi_real om = omega_max(b);
    printf("# stable step of %s: %.4e s, 2/omega_max %.4e s (ratio %.3f), element %d (tag "
           "%lld): %s\n",
           what, dt, 2 / om, dt * om / 2, (int)lim.index,
           (long long)fsi_fe_elem_tag(b->fe, lim.index), lim.criterion);
    assert_true(lim.element);
    assert_true(dt <= 2 / om * (1 + 1e-6));
    assert_true(dt >= 0.5 * 2 / om);
}

void test_stable_dt_names_smallest_element(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    const fsi_real x0[2] = {0, 0}, size[2] = {4, 2};
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 4, 2, FSI_FE_QUAD4, &b.mesh), FSI_OK);
    fe_body_make(&b, &prm);
    check_dt(&b, "4 x 2 square quadrangles");
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 4, 2, FSI_FE_QUAD4, &b.mesh), FSI_OK);
    /* node (3, 1) to (3.5, 1.3): element 8 (cell (3, 1)) shrinks most */
    b.mesh.X[2 * 8] = 3.5;
    b.mesh.X[2 * 8 + 1] = 1.3;
    fe_body_make(&b, &prm);
    struct fsi_dt_limit lim;
    fsi_fe_stable_dt_limit(b.fe, 0.5, &lim);
    assert_int_equal(fsi_fe_elem_tag(b.fe, lim.index), 8);
    check_dt(&b, "4 x 2 quadrangles, one shrunk");
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 4, 2, FSI_FE_TRI3, &b.mesh), FSI_OK);
    b.mesh.X[2 * 8] = 3.5;
    b.mesh.X[2 * 8 + 1] = 1.3;
    fe_body_make(&b, &prm);
    check_dt(&b, "16 triangles, one node moved");
    fe_body_free(&b);
    prm.thickness = 0.05;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 10, &prm);
    check_dt(&b, "10 beams, L/h = 20");
    fsi_fe_stable_dt_limit(b.fe, 0.5, &lim);
    assert_non_null(strstr(lim.criterion, "beam"));
    fe_body_free(&b);
    prm.rot_inertia_scale = 4;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 10, &prm);
    check_dt(&b, "10 beams, rotational inertia x 4");
    fe_body_free(&b);
    /* bent and stretched: 5 beams on an arc of curvature 3 (local rotations -+ 0.3 rad), 1e-3
     * longer, so that the shallow-arch coupling and the axial force's geometric stiffness are
     * in the bound */
    prm.rot_inertia_scale = 0;
    prm.thickness = 0.01;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 5, &prm);
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    fsi_real *x = fe_x(&b), *th = fe_fld(&b, FSI_FE_F_ROT);
    for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
        const fsi_real s = 1.001 * X[2 * i], kap = 3.0;
        x[2 * i] = sin(kap * s) / kap;
        x[2 * i + 1] = (1 - cos(kap * s)) / kap;
        th[i] = kap * s;
    }
    fe_forces(&b, NULL, NULL);
    check_dt(&b, "5 beams bent to local rotations 0.3 rad");
    fe_body_free(&b);
}

/* Faces: the boundary edges of a 3 x 2 quadrangle mesh (10), outward normals; both sides of
 * a beam along x at y = +-h/2, normals +-y, following a nodal rotation. */
void test_faces_and_normals(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 3.0, 0.0, 2.0, 3, 2, FSI_FE_QUAD4, &prm);
    fsi_idx nf;
    const struct fsi_fe_face *f = fsi_fe_faces(b.fe, &nf);
    assert_int_equal(nf, 10);
    for (fsi_idx k = 0; k < nf; k++) {
        fsi_real x[2], n[2];
        fsi_fe_face_point(b.fe, k, 0.5, x, NULL, n);
        /* outward: away from the centre (1.5, 1), along an axis */
        assert_true((x[0] - 1.5) * n[0] + (x[1] - 1.0) * n[1] > 0.5);
        assert_close(fabs(n[0]) + fabs(n[1]), 1.0, 1e-15);
        assert_true(f[k].elem >= 0 && f[k].elem < 6);
    }
    fe_body_free(&b);
    prm.thickness = 0.1;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 2, &prm);
    f = fsi_fe_faces(b.fe, &nf);
    assert_int_equal(nf, 4);
    for (fsi_idx k = 0; k < nf; k++) {
        fsi_real x[2], n[2], v[2];
        fsi_fe_face_point(b.fe, k, 0.25, x, v, n);
        assert_close(x[1], 0.05 * f[k].side, 1e-15);
        assert_close(n[1], f[k].side, 1e-15);
    }
    /* rotate node 2 (the end) by 0.2 rad with angular velocity 3: the face ends there move to
     * (1 -+ h/2 sin 0.2, +- h/2 cos 0.2) with velocity omega x r */
    fe_fld(&b, FSI_FE_F_ROT)[2] = 0.2;
    fe_fld(&b, FSI_FE_F_OMEGA)[2] = 3.0;
    for (fsi_idx k = 2; k < 4; k++) {
        fsi_real x[2], v[2];
        const fsi_real xi = f[k].node[0] == 2 ? 0.0 : 1.0, s = f[k].side;
        fsi_fe_face_point(b.fe, k, xi, x, v, NULL);
        assert_close(x[0], 1.0 - s * 0.05 * sin(0.2), 1e-15);
        assert_close(x[1], s * 0.05 * cos(0.2), 1e-15);
        assert_close(v[0], -3.0 * s * 0.05 * cos(0.2), 1e-14);
        assert_close(v[1], -3.0 * s * 0.05 * sin(0.2), 1e-14);
    }
    fe_body_free(&b);
}

/* Sum of forces and of moments about the origin of what the nodes receive. */
static void resultants(const struct fe_body *b, fsi_real out[3])
{
    const fsi_real *f = fe_fld(b, FSI_FE_F_FEXT), *x = fe_x(b);
    const fsi_real *m = fsi_fe_has_rotations(b->fe) ? fe_fld(b, FSI_FE_F_MOMENT) : NULL;
    out[0] = out[1] = out[2] = 0;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        out[0] += f[2 * i];
        out[1] += f[2 * i + 1];
        out[2] += x[2 * i] * f[2 * i + 1] - x[2 * i + 1] * f[2 * i] + (m ? m[i] : 0);
    }
}

/* Forces at face points: the nodes receive the same force and the same moment (beams: the
 * point lies h/2 off the axis, the moment goes to the rotations). */
void test_face_force_sums_exact(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    prm.thickness = 0.1;
    for (int kind = 0; kind < 2; kind++) {
        struct fe_body b;
        memset(&b, 0, sizeof b);
        if (kind == 0) {
            fe_body_rect(&b, 3.0, 0.0, 2.0, 3, 2, FSI_FE_QUAD4, &prm);
        } else {
            fe_body_beam(&b, 1.0, 4, &prm);
            fsi_real *th = fe_fld(&b, FSI_FE_F_ROT);
            for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
                th[i] = 0.1 * i; /* directors not normal to the chords */
            }
        }
        fsi_idx nf;
        fsi_fe_faces(b.fe, &nf);
        uint64_t seed = 3;
        fsi_real want[3] = {0, 0, 0}, got[3];
        for (int k = 0; k < 20; k++) {
            const fsi_idx f = (fsi_idx)((tu_lcg_srand1(&seed) + 1) * 0.5 * nf) % nf;
            const fsi_real xi = 0.5 * (tu_lcg_srand1(&seed) + 1);
            const fsi_real F[2] = {tu_lcg_srand1(&seed), tu_lcg_srand1(&seed)};
            fsi_real x[2];
            fsi_fe_face_point(b.fe, f, xi, x, NULL, NULL);
            fsi_fe_face_add_force(b.fe, f, xi, F);
            want[0] += F[0];
            want[1] += F[1];
            want[2] += x[0] * F[1] - x[1] * F[0];
        }
        resultants(&b, got);
        assert_close_n(got, want, 3, 1e-14);
        fe_body_free(&b);
    }
}

/* Pressure: a uniform follower pressure on a closed boundary has no resultant; on the top of a
 * rectangle the resultant is -p Lx; on side +1 of a beam (0, 0)-(L, 0) the force is -p L in y
 * and the moment about the origin the exact -p L^2/2 (the end moments -+ p l^2/12 included);
 * a dead load keeps the reference geometry after a rotation, a follower turns with it. */
void test_pressure_resultants(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 3.0, 0.0, 2.0, 3, 2, FSI_FE_QUAD4, &prm);
    fsi_idx nf, *faces, nt;
    fsi_fe_faces(b.fe, &nf);
    fsi_idx all[10];
    fsi_real p[10];
    for (fsi_idx k = 0; k < nf; k++) {
        all[k] = k;
        p[k] = 1e5;
    }
    fsi_fe_add_pressure(b.fe, nf, all, p, true);
    fsi_real got[3];
    resultants(&b, got);
    assert_close(got[0], 0.0, 1e-9);
    assert_close(got[1], 0.0, 1e-9);
    memset(fe_fld(&b, FSI_FE_F_FEXT), 0, 2 * sizeof(fsi_real) * (size_t)b.ps->n_owned);
    assert_int_equal(fsi_fe_group_faces(b.fe, "top", &faces, &nt), FSI_OK);
    assert_int_equal(nt, 3);
    fsi_fe_add_pressure(b.fe, nt, faces, p, false);
    resultants(&b, got);
    assert_close(got[1], -1e5 * 3.0, 1e-9);
    assert_close(got[2], -1e5 * 3.0 * 1.5, 1e-8); /* about the origin: at x = 1.5 */
    fsi_free(faces);
    fe_body_free(&b);

    prm.thickness = 0.1;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 2.0, 4, &prm);
    fsi_idx top[4], bot[4];
    const struct fsi_fe_face *f = fsi_fe_faces(b.fe, &nf);
    int nt2 = 0, nb2 = 0;
    for (fsi_idx k = 0; k < nf; k++) {
        if (f[k].side > 0) {
            top[nt2++] = k;
        } else {
            bot[nb2++] = k;
        }
    }
    fsi_fe_add_pressure(b.fe, 4, top, p, true);
    resultants(&b, got);
    assert_close(got[0], 0.0, 1e-10);
    assert_close(got[1], -1e5 * 2.0, 1e-9);
    assert_close(got[2], -1e5 * 2.0 * 2.0 / 2, 1e-9);
    fsi_fe_add_pressure(b.fe, 4, bot, p, true); /* both sides: no resultant */
    resultants(&b, got);
    assert_close_n(got, ((fsi_real[3]){0, 0, 0}), 3, 1e-9);
    /* rotate the beam rigidly by 90 degrees about the origin: a follower load on the top turns
     * to -p L in -x (the top's normal is then -x), a dead one stays -p L in y */
    fsi_real *x = fe_x(&b);
    for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
        const fsi_real xx = x[2 * i];
        x[2 * i] = -x[2 * i + 1];
        x[2 * i + 1] = xx;
    }
    for (int follower = 0; follower < 2; follower++) {
        memset(fe_fld(&b, FSI_FE_F_FEXT), 0, 2 * sizeof(fsi_real) * (size_t)b.ps->n_owned);
        memset(fe_fld(&b, FSI_FE_F_MOMENT), 0, sizeof(fsi_real) * (size_t)b.ps->n_owned);
        fsi_fe_add_pressure(b.fe, 4, top, p, follower);
        resultants(&b, got);
        assert_close(got[0], follower ? 1e5 * 2.0 : 0.0, 1e-9);
        assert_close(got[1], follower ? 0.0 : -1e5 * 2.0, 1e-9);
    }
    fe_body_free(&b);
}

/* Section output of a beam bent to constant curvature kappa: nodes on the arc of radius
 * 1/kappa (x = sin(kappa s)/kappa, y = (1 - cos(kappa s))/kappa) with rotations kappa s, so each
 * element has local rotations -+ kappa L/2 (the curvature kappa all along) and the chord
 * l = (2/kappa) sin(kappa L/2): M = E' I kappa, N = E' A eps_a with the shallow-arch strain
 * eps_a = (l - L)/L + (kappa L/2)^2/6 (fourth order in kappa L), V = 0, fibre stresses
 * E' (eps_a -+ kappa h/2) (elastic and J2 below yield alike), plastic strain zero. */
void test_beam_section_output_pure_bending(void **state)
{
    (void)state;
    for (int model = FSI_MAT_SVK; model <= FSI_MAT_J2; model += FSI_MAT_J2 - FSI_MAT_SVK) {
        struct fsi_fe_params prm = fe_params(model);
        prm.thickness = 0.02;
        struct fe_body b;
        memset(&b, 0, sizeof b);
        fe_body_beam(&b, 1.0, 5, &prm);
        const fsi_real kappa = 1e-2, Ep = fe_eprime(YOUNG, NU), h = 0.02, L = 0.2;
        const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
        fsi_real *th = fe_fld(&b, FSI_FE_F_ROT), *x = fe_x(&b);
        for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
            const fsi_real s = X[2 * i];
            x[2 * i] = sin(kappa * s) / kappa;
            x[2 * i + 1] = (1 - cos(kappa * s)) / kappa;
            th[i] = kappa * s;
        }
        fe_forces(&b, NULL, NULL);
        assert_int_equal(fsi_fe_compute_output(b.fe), FSI_OK);
        int nc;
        const struct fsi_fe_cell_field *cf = fsi_fe_cell_fields(b.fe, &nc);
        assert_int_equal(nc, 6);
        const fsi_real M = Ep * h * h * h / 12 * kappa;
        const fsi_real ea = (2 / kappa * sin(kappa * L / 2) - L) / L + pow(kappa * L / 2, 2) / 6;
        const fsi_real st = Ep * (ea - kappa * h / 2), sb = Ep * (ea + kappa * h / 2);
        for (int e = 0; e < 5; e++) {
            assert_close(cf[0].data[e], 0.0, 0); /* plastic_strain */
            /* axial: eps_a is of order (kappa L)^4 / 1920, below the round-off of l - L */
            assert_close(cf[1].data[e], Ep * h * ea, Ep * h * 1e-13);
            assert_close(cf[2].data[e], M, 1e-9 * M);         /* bending_moment */
            assert_close(cf[3].data[e], 0.0, 1e-6 * M);       /* shear_force */
            assert_close(cf[4].data[e], st, 1e-9 * fabs(st)); /* stress_top */
            assert_close(cf[5].data[e], sb, 1e-9 * fabs(sb)); /* stress_bottom */
        }
        assert_string_equal(cf[2].name, "bending_moment");
        struct fsi_fe_energy en;
        fsi_fe_compute_energy(b.fe, &en);
        const fsi_real W = 1.0 * (0.5 * M * kappa + 0.5 * Ep * h * ea * ea);
        assert_close(en.strain, W, 1e-9 * W);
        fe_body_free(&b);
    }
}

/* The checkpoint state: items and lengths (J2 beams: 2 Gauss points x fibres x 7 per element;
 * elastic quadrilaterals: no history), bytes that grow with the mesh. */
void test_state_and_bytes(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_J2);
    prm.thickness = 0.01;
    prm.n_fibres = 7;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 6, &prm);
    struct fsi_state s = {0};
    assert_int_equal(fsi_fe_state(b.fe, "fe", "plate", &s), FSI_OK);
    assert_int_equal(s.n, 9);
    assert_string_equal(s.items[2].name, "fe/beam_history");
    assert_int_equal(s.items[2].count, 6 * 2 * 7 * FSI_MAT_NHIST);
    assert_int_equal(s.items[3].count, 6);
    const size_t b6 = fsi_fe_bytes(b.fe);
    fsi_state_free(&s);
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 12, &prm);
    assert_true(fsi_fe_bytes(b.fe) > b6);
    fe_body_free(&b);
    prm = fe_params(FSI_MAT_SVK);
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 1.0, 0.0, 1.0, 2, 2, FSI_FE_QUAD4, &prm);
    assert_int_equal(fsi_fe_state(b.fe, "fe", "plate", &s), FSI_OK);
    assert_int_equal(s.items[0].count, 0);
    assert_int_equal(s.items[3].count, 4);
    fsi_state_free(&s);
    fe_body_free(&b);
}

/* ---- restart: the registered restart fields and the state list are all a step reads ---------- */

struct saved {
    int n;
    void *data[FSI_MAX_FIELDS + 16];
    size_t bytes[FSI_MAX_FIELDS + 16];
};

static void save_or_restore(struct fe_body *b, struct saved *sv, bool save)
{
    struct fsi_state st = {0};
    assert_int_equal(fsi_fe_state(b->fe, "fe", "body", &st), FSI_OK);
    int k = 0;
    for (int f = 0; f < b->ps->n_fields; f++) {
        const struct fsi_field *fd = &b->ps->fields[f];
        if (!(fd->flags & FSI_F_RESTART)) {
            continue;
        }
        const size_t n = fsi_field_bytes(fd) * (size_t)b->ps->n_owned;
        if (save) {
            sv->data[k] = fsi_malloc("test", n, 1);
            memcpy(sv->data[k], fd->data, n);
            sv->bytes[k] = n;
        } else {
            assert_int_equal(sv->bytes[k], n);
            memcpy(fd->data, sv->data[k], n);
        }
        k++;
    }
    for (int q = 0; q < st.n; q++) {
        const size_t n = st.items[q].count * fsi_state_type_size(st.items[q].type);
        if (save) {
            sv->data[k] = fsi_malloc("test", n + 1, 1);
            memcpy(sv->data[k], st.items[q].data, n);
            sv->bytes[k] = n;
        } else {
            assert_int_equal(sv->bytes[k], n);
            memcpy(st.items[q].data, sv->data[k], n);
        }
        k++;
    }
    sv->n = k;
    fsi_state_free(&st);
}

static void top_pressure(struct fe_body *b, void *ctx)
{
    (void)ctx;
    fsi_idx nf;
    const struct fsi_fe_face *f = fsi_fe_faces(b->fe, &nf);
    for (fsi_idx k = 0; k < nf; k++) {
        const fsi_real p = 2e6;
        /* beams: side +1; quadrangles of the rectangle: local edge 2, the cells' top */
        if (fsi_fe_has_rotations(b->fe) ? f[k].side > 0 : f[k].side == 2) {
            fsi_fe_add_pressure(b->fe, 1, &k, &p, true);
        }
    }
}

static void restart_body(struct fe_body *b, int kind)
{
    struct fsi_fe_params prm = fe_params(FSI_MAT_J2);
    prm.mat = fe_material(FSI_MAT_J2, YOUNG, NU, RHO, 2e7, 1e9); /* yields under the load */
    prm.rayleigh_alpha = 5;
    prm.rayleigh_beta = 1e-7;
    prm.thickness = 0.02;
    memset(b, 0, sizeof *b);
    if (kind == 0) {
        fe_body_beam(b, 1.0, 10, &prm);
    } else {
        fe_body_rect(b, 1.0, 0.0, 0.1, 10, 2, FSI_FE_QUAD4, &prm);
    }
    fsi_idx n;
    fsi_idx *nodes = fe_group(b, kind == 0 ? "start" : "left", &n);
    assert_int_equal(fsi_fe_set_bc(b->fe, n, nodes, FSI_FE_BC_CLAMPED, NULL), FSI_OK);
    fsi_free(nodes);
}

/* A loaded, damped, yielding beam and quadrilateral mesh: 300 steps, a checkpoint (the restart
 * fields and fsi_fe_state's items), 300 more; a new model of the same mesh restored from the
 * checkpoint runs the same 300 steps to the same bits. */
void test_state_restart_bitwise(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        struct fe_body a, b;
        restart_body(&a, kind);
        fe_forces(&a, top_pressure, NULL);
        const fsi_real dt = fsi_fe_stable_dt(a.fe, 0.8);
        for (int k = 0; k < 300; k++) {
            fe_step(&a, fsi_fe_stable_dt(a.fe, 0.8), top_pressure, NULL);
        }
        struct saved sv;
        save_or_restore(&a, &sv, true);
        for (int k = 0; k < 300; k++) {
            fe_step(&a, fsi_fe_stable_dt(a.fe, 0.8), top_pressure, NULL);
        }
        restart_body(&b, kind);
        save_or_restore(&b, &sv, false);
        for (int k = 0; k < 300; k++) {
            fe_step(&b, fsi_fe_stable_dt(b.fe, 0.8), top_pressure, NULL);
        }
        const size_t nb = 2 * sizeof(fsi_real) * (size_t)a.ps->n_owned;
        assert_memory_equal(fe_x(&a), fe_x(&b), nb);
        assert_memory_equal(fe_v(&a), fe_v(&b), nb);
        struct fsi_fe_energy ea, eb;
        fsi_fe_compute_energy(a.fe, &ea);
        fsi_fe_compute_energy(b.fe, &eb);
        assert_memory_equal(&ea, &eb, sizeof ea);
        assert_true(ea.plastic > 0 && ea.damping > 0);
        printf("# restart (%s): 300 steps after the checkpoint bitwise equal; plastic %.3e J/m, "
               "damping %.3e J/m, dt %.3e s\n",
               kind == 0 ? "J2 beam" : "J2 quadrangles", ea.plastic, ea.damping, dt);
        for (int k = 0; k < sv.n; k++) {
            fsi_free(sv.data[k]);
        }
        fe_body_free(&a);
        fe_body_free(&b);
    }
}
