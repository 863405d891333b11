/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_j2.c - plasticity in the elements against independent
 * integrations of the laws at a material point, written here in rate form (forward Euler with
 * the continuum elastoplastic tangent, many substeps; the substep count doubled to show the
 * reference converged):
 *   - a bar of quadrilaterals pulled in plane strain (free lateral faces: S_yy = 0, E_zz = 0)
 *     against the J2 law of materials/material.h (additive split of the Green-Lagrange strain,
 *     S = C:(E - Ep), von Mises in S with linear hardening);
 *   - a beam bent to growing curvature: the section moment from the plane-strain fibres
 *     (sigma_yy = 0, eps_zz = 0, small strain) against the same fibres integrated here. */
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

#define SY 2.5e8
#define HARD 2.0e9

/* One forward-Euler substep of J2 in rate form on diagonal tensors (xx yy zz): given the stress
 * s, plastic state alpha and strain increment de (the yy component solved for so that
 * ds_yy = 0), update s, alpha; de_yy returned. Continuum tangent:
 * ds = C de - (2 mu)^2 (3/2) (n . de) n / (3 mu + H) on yielding (n = dev s / |dev s|). */
static fsi_real j2_rate_step(fsi_real s[3], fsi_real *alpha, fsi_real dexx, fsi_real dezz,
                             fsi_real H)
{
    const fsi_real lam = YOUNG * NU / ((1 + NU) * (1 - 2 * NU)), mu = YOUNG / (2 * (1 + NU));
    const fsi_real p = (s[0] + s[1] + s[2]) / 3;
    fsi_real n[3], nn = 0;
    for (int d = 0; d < 3; d++) {
        n[d] = s[d] - p;
        nn += n[d] * n[d];
    }
    nn = sqrt(nn);
    const bool yielding = sqrt(1.5) * nn >= SY + H * *alpha - 1e-9 * SY;
    for (int d = 0; d < 3; d++) {
        n[d] = nn > 0 ? n[d] / nn : 0;
    }
    /* ds = D de with D = C - c n n^T (c = 0 if elastic or unloading) */
    const fsi_real c = 6 * mu * mu / (3 * mu + H);
    fsi_real D[3][3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            D[i][j] = lam + (i == j) * 2 * mu;
        }
    }
    fsi_real de[3] = {dexx, 0, dezz};
    /* unloading check with the elastic trial: n . (C de) < 0 means elastic */
    bool plastic = false;
    for (int pass = 0; pass < 2; pass++) {
        fsi_real Dp[3][3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                Dp[i][j] = D[i][j] - (plastic ? c * n[i] * n[j] : 0);
            }
        }
        de[1] = -(Dp[1][0] * de[0] + Dp[1][2] * de[2]) / Dp[1][1];
        if (pass == 0) {
            fsi_real nde = n[0] * de[0] + n[1] * de[1] + n[2] * de[2];
            plastic = yielding && nde > 0;
            if (!plastic) {
                break;
            }
            continue;
        }
        for (int i = 0; i < 3; i++) {
            fsi_real ds = 0;
            for (int j = 0; j < 3; j++) {
                ds += Dp[i][j] * de[j];
            }
            s[i] += ds;
        }
        const fsi_real nde = n[0] * de[0] + n[1] * de[1] + n[2] * de[2];
        *alpha += sqrt(1.5) * 2 * mu * nde / (3 * mu + H); /* d alpha = d gamma */
        return de[1];
    }
    for (int i = 0; i < 3; i++) {
        fsi_real ds = 0;
        for (int j = 0; j < 3; j++) {
            ds += D[i][j] * de[j];
        }
        s[i] += ds;
    }
    return de[1];
}

/* S_xx at E_xx = e of the plane-strain J2 path (S_yy = 0, E_zz = 0), n substeps from 0. */
static fsi_real j2_reference(fsi_real e, int n)
{
    fsi_real s[3] = {0, 0, 0}, alpha = 0;
    for (int k = 0; k < n; k++) {
        j2_rate_step(s, &alpha, e / n, 0, HARD);
    }
    return s[0];
}

struct pull {
    fsi_idx n, *nodes;
    fsi_real v; /* the right end's velocity now */
};

void test_j2_bar_plane_strain_tension(void **state)
{
    (void)state;
    const fsi_real L = 1.0, H = 0.2;
    struct fsi_fe_params prm = fe_params(FSI_MAT_J2);
    prm.mat = fe_material(FSI_MAT_J2, YOUNG, NU, RHO, SY, HARD);
    const fsi_real c = prm.mat.c0, transit = L / c;
    prm.rayleigh_beta = 0.05 * (H / c); /* damps the elements' ringing, not the loading */
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, L, 0, H, 5, 1, FSI_FE_QUAD4, &prm);
    fsi_idx nl, nr;
    fsi_idx *left = fe_group(&b, "left", &nl), *right = fe_group(&b, "right", &nr);
    assert_int_equal(fsi_fe_fix_dofs(b.fe, nl, left, FSI_FE_DOF_X), FSI_OK);
    const fsi_idx corner = fe_node_at(&b, 0, 0);
    assert_int_equal(fsi_fe_fix_dofs(b.fe, 1, &corner, FSI_FE_DOF_Y), FSI_OK);
    assert_int_equal(fsi_fe_fix_dofs(b.fe, nr, right, FSI_FE_DOF_X), FSI_OK);
    /* pull velocity ramped smoothly over 50 transits, to E_xx = 0.02 after 400 transits */
    const fsi_real tr = 50 * transit, T = 400 * transit, V = 0.02 * L / (T - tr / 2);
    const fsi_real rec[5] = {5e-4, 2e-3, 5e-3, 1e-2, 1.9e-2};
    int next = 0;
    fe_forces(&b, NULL, NULL);
    fsi_real t = 0, worst = 0;
    fsi_real *v = fe_v(&b);
    const fsi_real *x = fe_x(&b), *X = fe_fld(&b, FSI_FE_F_REF);
    long steps = 0;
    while (next < 5) {
        const fsi_real dt = fsi_fe_stable_dt(b.fe, 0.8);
        fsi_fe_kick(b.fe, 0.5 * dt);
        const fsi_real th = t + 0.5 * dt; /* the velocity of the half step */
        const fsi_real vr = th < tr ? V * 0.5 * (1 - cos(PI * th / tr)) : V;
        for (fsi_idx k = 0; k < nr; k++) {
            v[2 * right[k]] = vr;
        }
        fsi_fe_drift(b.fe, dt);
        fe_forces(&b, NULL, NULL);
        fsi_fe_kick(b.fe, 0.5 * dt);
        t += dt;
        steps++;
        /* every element is uniform: F from the bar's ends, S from the output Cauchy stress */
        const fsi_real stretch = (x[2 * right[0]] - x[2 * left[0]]) / L;
        const fsi_real Exx = 0.5 * (stretch * stretch - 1);
        if (Exx >= rec[next]) {
            assert_int_equal(fsi_fe_compute_output(b.fe), FSI_OK);
            int nc;
            const struct fsi_fe_cell_field *cf = fsi_fe_cell_fields(b.fe, &nc);
            /* S_xx = J F^-1 sigma F^-T with F = diag(F11, F22, 1) of element 0, mean over the
             * elements */
            fsi_real s = 0;
            int nb;
            const struct fsi_fe_block *blk = fsi_fe_blocks(b.fe, &nb);
            for (fsi_idx e = 0; e < blk[0].n; e++) {
                const fsi_idx *cn = blk[0].conn + 4 * e;
                const fsi_real F11 = (x[2 * cn[1]] - x[2 * cn[0]]) / (X[2 * cn[1]] - X[2 * cn[0]]);
                const fsi_real F22 =
                    (x[2 * cn[3] + 1] - x[2 * cn[0] + 1]) / (X[2 * cn[3] + 1] - X[2 * cn[0] + 1]);
                s += F11 * F22 / (F11 * F11) * cf[0].data[9 * e] / blk[0].n;
            }
            const fsi_real ref = j2_reference(Exx, 20000), ref2 = j2_reference(Exx, 40000);
            printf("# J2 bar, plane strain: E_xx = %.4f: S_xx = %.5e Pa, independent %.5e "
                   "(ratio %.5f; reference converged to %.1e)\n",
                   Exx, s, ref2, s / ref2, fabs(ref - ref2) / ref2);
            worst = fmax(worst, fabs(s / ref2 - 1));
            assert_true(fabs(ref - ref2) < 1e-3 * fabs(ref2));
            assert_close(s, ref2, 0.01 * fabs(ref2));
            next++;
        }
        assert_true(steps < 200000);
    }
    struct fsi_fe_energy en;
    fsi_fe_compute_energy(b.fe, &en);
    printf("# J2 bar: %ld steps, worst |S/S_ref - 1| = %.2e; plastic dissipation %.4e J/m, "
           "stored %.4e J/m\n",
           steps, worst, en.plastic, en.strain);
    assert_true(en.plastic > 0);
    fsi_free(left);
    fsi_free(right);
    fe_body_free(&b);
}

/* The fibre law by rate-form substeps, perfectly plastic (the section test's material). */
static fsi_real fibre_reference(fsi_real eps, int n)
{
    fsi_real s[3] = {0, 0, 0}, alpha = 0;
    for (int k = 0; k < n; k++) {
        j2_rate_step(s, &alpha, eps / n, 0, 0.0); /* perfect plasticity */
    }
    return s[0];
}

/* A 5-element J2 beam bent along arcs of growing curvature kappa (nodes on the arc, rotations
 * kappa s, as in test_beam_section_output_pure_bending), up to 20 times the first-yield
 * curvature: the section moment against the fibres at the same points integrated here, and
 * against a fine section (101 fibres: the quadrature error of the element's rule, which is exact
 * for the elastic and the fully plastic stress), approaching the plane-strain plastic moment
 * (2/sqrt 3) sigma_y h^2/4. */
static void section_run(int nf, fsi_real *fine_err)
{
    struct fsi_fe_params prm = fe_params(FSI_MAT_J2);
    prm.mat = fe_material(FSI_MAT_J2, YOUNG, NU, RHO, SY, 0.0); /* perfect plasticity */
    prm.thickness = 0.02;
    prm.n_fibres = nf;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 5, &prm);
    const fsi_real h = 0.02, Ep = fe_eprime(YOUNG, NU);
    /* first yield of the surface fibre in plane strain: sigma_zz = nu sigma_xx, so
     * q = sigma sqrt(1 - nu + nu^2) = sigma_y */
    const fsi_real sig_y1 = SY / sqrt(1 - NU + NU * NU), kap_y = sig_y1 / Ep / (h / 2);
    const fsi_real Mp = 2 / sqrt(3.0) * SY * h * h / 4;
    /* the element's rule, by hand: 4-point Gauss-Lobatto (+-1, +-1/sqrt 5; weights 1/6, 5/6)
     * on each half of the section, the axis fibre shared */
    const fsi_real g5 = 0.5 * (1 - 1 / sqrt(5.0)), g5b = 0.5 * (1 + 1 / sqrt(5.0));
    const fsi_real eta[7] = {-1, -g5b, -g5, 0, g5, g5b, 1};
    const fsi_real wq[7] = {1.0 / 12, 5.0 / 12, 5.0 / 12, 1.0 / 6, 5.0 / 12, 5.0 / 12, 1.0 / 12};
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    fsi_real *th = fe_fld(&b, FSI_FE_F_ROT), *x = fe_x(&b);
    const int nsteps = 200;
    fsi_real worst = 0, worst_fine = 0;
    for (int k = 1; k <= nsteps; k++) {
        const fsi_real kappa = 20 * kap_y * k / nsteps;
        for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
            const fsi_real s = X[2 * i];
            x[2 * i] = sin(kappa * s) / kappa;
            x[2 * i + 1] = (1 - cos(kappa * s)) / kappa;
            th[i] = kappa * s;
        }
        fe_forces(&b, NULL, NULL);
        if (k % 20 != 0) {
            continue;
        }
        assert_int_equal(fsi_fe_compute_output(b.fe), FSI_OK);
        int nc;
        const struct fsi_fe_cell_field *cf = fsi_fe_cell_fields(b.fe, &nc);
        const fsi_real M = cf[2].data[2];
        /* the element's axial strain on the arc: chord and shallow-arch terms, L = 0.2 */
        const fsi_real ea = (2 / kappa * sin(kappa * 0.1) - 0.2) / 0.2 + pow(kappa * 0.1, 2) / 6;
        fsi_real Mref = 0, Mref2 = nf == 7 ? 0 : NAN; /* by hand for 7 fibres only */
        for (int f = 0; f < 7 && nf == 7; f++) {
            const fsi_real y = 0.5 * h * eta[f];
            Mref -= 0.5 * h * wq[f] * y * fibre_reference(ea - y * kappa, 200 * k);
            Mref2 -= 0.5 * h * wq[f] * y * fibre_reference(ea - y * kappa, 400 * k);
        }
        /* and the section itself: 101 fibres, Simpson (the axis a node), 40000 substeps each */
        fsi_real Mfine = 0;
        for (int f = 0; f <= 100; f++) {
            const fsi_real y = 0.5 * h * (-1 + f / 50.0);
            const fsi_real wf = (f == 0 || f == 100 ? 1 : f % 2 ? 4 : 2) / 3.0 * (h / 100);
            Mfine -= wf * y * fibre_reference(ea - y * kappa, 40000);
        }
        printf("# J2 section, %2d fibres, kappa = %4.1f kappa_y: M = %.5e N, the element's fibres "
               "integrated here %.5e (ratio %.5f, reference converged to %.1e); 101 fibres %.5e "
               "(ratio %.5f); M / M_p = %.4f\n",
               nf, kappa / kap_y, M, Mref2, M / Mref2, fabs(Mref - Mref2) / fabs(Mref2), Mfine,
               M / Mfine, M / Mp);
        worst_fine = fmax(worst_fine, fabs(M / Mfine - 1));
        worst = nf == 7 ? fmax(worst, fabs(M / Mref2 - 1)) : worst;
        if (nf == 7) { /* the implementation against the rule by hand */
            assert_true(fabs(Mref - Mref2) < 1e-3 * fabs(Mref2));
            assert_close(M, Mref2, 0.01 * fabs(Mref2));
        }
        assert_true(M < Mp * (1 + 1e-9)); /* below the plastic moment, approaching it */
    }
    printf("# J2 section, %d fibres: worst |M/M_ref - 1| = %.2e, worst |M/M_101 - 1| = %.2e\n", nf,
           worst, worst_fine);
    *fine_err = worst_fine;
    fe_body_free(&b);
}

void test_j2_beam_section_moment_curvature(void **state)
{
    (void)state;
    fsi_real e7, e11, e15;
    section_run(7, &e7);
    section_run(11, &e11); /* the default */
    section_run(15, &e15);
    /* the elastic-plastic transition's kinks inside the halves: the rule converges */
    assert_true(e11 < 0.01);
    assert_true(e15 < e11 && e11 < e7);
}
