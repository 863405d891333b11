/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_conservation.c - conservation of a free body under the leapfrog:
 * linear momentum (every element's forces sum to zero) and angular momentum (every element's
 * forces have zero total moment: P = F S with S symmetric, the hourglass force being the exact
 * gradient of a rotation-invariant energy, and the co-rotational beam's forces balancing its end
 * moments), to round-off, from a large random motion (spin included). With leapfrog,
 * L = sum m x(n) x v(n) + J omega is kept exactly when the forces at x(n) have zero moment
 * (x(n+1) x v(n+1/2) = x(n) x v(n+1/2)), so any drift is round-off. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fe_test.h"
#include "fe_tests.h"
#include "testutil.h"

/* Linear and angular momentum about the origin, and the scales they are compared with:
 * sum m |v| and sum m |x| |v| (+ J |omega|). */
static void momentum(const struct fe_body *b, fsi_real p[3], fsi_real scale[2])
{
    const fsi_real *x = fe_x(b), *v = fe_v(b), *m = fsi_particles_real(b->ps, b->ps->f_m);
    const bool rot = fsi_fe_has_rotations(b->fe);
    const fsi_real *J = rot ? fe_fld(b, FSI_FE_F_JROT) : NULL;
    const fsi_real *om = rot ? fe_fld(b, FSI_FE_F_OMEGA) : NULL;
    p[0] = p[1] = p[2] = scale[0] = scale[1] = 0;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        const fsi_real vx = v[2 * i], vy = v[2 * i + 1], sp = hypot(vx, vy);
        p[0] += m[i] * vx;
        p[1] += m[i] * vy;
        p[2] += m[i] * (x[2 * i] * vy - x[2 * i + 1] * vx) + (rot ? J[i] * om[i] : 0);
        scale[0] += m[i] * sp;
        scale[1] += m[i] * hypot(x[2 * i], x[2 * i + 1]) * sp + (rot ? J[i] * fabs(om[i]) : 0);
    }
}

static void run_free(struct fe_body *b, const char *what, fsi_real vscale, int steps)
{
    const fsi_idx n = b->ps->n_owned;
    fsi_real *v = fe_v(b), *x = fe_x(b);
    uint64_t seed = 2024;
    /* a spin about (0.5, 0.5) plus random nodal velocities (large strains follow) and a random
     * initial distortion */
    for (fsi_idx i = 0; i < n; i++) {
        x[2 * i] += 0.01 * tu_lcg_srand1(&seed);
        x[2 * i + 1] += 0.01 * tu_lcg_srand1(&seed);
        v[2 * i] = -3.0 * (x[2 * i + 1] - 0.5) + vscale * tu_lcg_srand1(&seed);
        v[2 * i + 1] = 3.0 * (x[2 * i] - 0.5) + vscale * tu_lcg_srand1(&seed);
    }
    if (fsi_fe_has_rotations(b->fe)) {
        fsi_real *om = fe_fld(b, FSI_FE_F_OMEGA);
        for (fsi_idx i = 0; i < n; i++) {
            om[i] = 3.0 + vscale * 10 * tu_lcg_srand1(&seed);
        }
    }
    fe_forces(b, NULL, NULL);
    fsi_real p0[3], s0[2], p1[3], s1[2];
    momentum(b, p0, s0);
    fsi_real dt = fsi_fe_stable_dt(b->fe, 0.5);
    fsi_real dmax[3] = {0, 0, 0};
    for (int k = 0; k < steps; k++) {
        fe_step(b, dt, NULL, NULL);
        momentum(b, p1, s1);
        for (int c = 0; c < 3; c++) {
            dmax[c] = fmax(dmax[c], fabs(p1[c] - p0[c]));
        }
    }
    struct fsi_fe_energy en;
    fsi_fe_compute_energy(b->fe, &en);
    printf("# %s, %d steps: drift of linear momentum / sum m|v| = %.1e, %.1e; of angular "
           "momentum / sum m|x||v| = %.1e (strain energy / kinetic %.2f)\n",
           what, steps, dmax[0] / s0[0], dmax[1] / s0[0], dmax[2] / s0[1], en.strain / en.kinetic);
    assert_true(en.strain > 1e-3 * en.kinetic); /* the body deforms, the forces are not small */
    /* round-off: a few ulps per step and per node, accumulated */
    const fsi_real tol = 1e-16 * steps * sqrt((fsi_real)n) * 10;
    assert_true(dmax[0] <= tol * s0[0] && dmax[1] <= tol * s0[0]);
    assert_true(dmax[2] <= tol * s0[1]);
}

/* A free 4 x 3 quadrilateral mesh (hourglass modes excited), a triangle mesh and a beam. */
void test_momentum_free_body_round_off(void **state)
{
    (void)state;
    struct fsi_fe_params prm = fe_params(FSI_MAT_NEOHOOKE);
    prm.mat = fe_material(FSI_MAT_NEOHOOKE, 1e6, 0.3, 1000, 0, 0);
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 1.0, 0.0, 1.0, 4, 3, FSI_FE_QUAD4, &prm);
    run_free(&b, "free quadrangles (Neo-Hookean)", 0.5, 2000);
    fe_body_free(&b);
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 1.0, 0.0, 1.0, 4, 3, FSI_FE_TRI3, &prm);
    run_free(&b, "free triangles (Neo-Hookean)", 0.5, 2000);
    fe_body_free(&b);
    prm = fe_params(FSI_MAT_SVK);
    prm.mat = fe_material(FSI_MAT_J2, 1e6, 0.3, 1000, 1e4, 1e4);
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, 1.0, 0.0, 1.0, 4, 3, FSI_FE_QUAD4, &prm);
    run_free(&b, "free quadrangles (J2, yielding)", 0.5, 2000);
    fe_body_free(&b);
    prm.mat = fe_material(FSI_MAT_SVK, 1e6, 0.3, 1000, 0, 0);
    prm.thickness = 0.05;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, 1.0, 10, &prm);
    run_free(&b, "free beam (10 elements)", 0.1, 4000);
    fe_body_free(&b);
}
