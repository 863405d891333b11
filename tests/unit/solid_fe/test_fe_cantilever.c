/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_cantilever.c - cantilevers under a tip load, solved by dynamic
 * relaxation (fe_relax: leapfrog with critical mass damping of the first mode, 26 / omega_1):
 *   - quadrilaterals, L/H = 10, plane strain, against Timoshenko beam theory
 *     delta = P L^3 / (3 E' I) + P L / (k G A), E' = E/(1 - nu^2), k = 5/6, on 1 x 10 .. 8 x 80
 *     meshes (the convergence order printed);
 *   - beams (Euler-Bernoulli, the theory they implement): delta = P L^3 / (3 E' I), 20 elements;
 *   - beams at large deflection against the elastica, theta'' = k cos(theta) on s in [0, 1]
 *     with theta(0) = 0, theta'(1) = 0, k = P L^2 / (E' I) (with the axial strain of the
 *     element's theory, N / (E'A), which at L/h = 100 moves the tip by 1e-5), integrated here by
 *     RK4 and shooting on theta'(0) (the inextensible one checked against Mattiasson's 1981
 *     table at k = 1 and 2), with the convergence order in the element count printed. */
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

/* ---- quadrilaterals against Timoshenko ------------------------------------------------------- */

/* The tip load: total P [N/m] down (-y) on the nodes of x = L with the parabolic shear profile
 * tau(y) = 3P/(2H) (1 - (2y/H)^2) integrated over each node's half-edges (exact for the
 * piecewise-linear interpolation of tau: Simpson on each edge). */
struct tip_load {
    fsi_idx n, *nodes;
    fsi_real *f; /* per tip node, y component */
};

static void tip_apply(struct fe_body *b, void *ctx)
{
    const struct tip_load *t = ctx;
    fsi_real *f = fe_fld(b, FSI_FE_F_FEXT);
    for (fsi_idx k = 0; k < t->n; k++) {
        f[2 * t->nodes[k] + 1] += t->f[k];
    }
}

static fsi_real quad_cantilever(int ny, fsi_real P, fsi_real L, fsi_real H, long *steps)
{
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    const fsi_real Ep = fe_eprime(YOUNG, NU), I = H * H * H / 12;
    /* critical damping of the first bending mode, omega_1 = 1.8751^2 sqrt(E'I / (rho H L^4)) */
    const fsi_real om1 = 1.8751 * 1.8751 * sqrt(Ep * I / (RHO * H * pow(L, 4)));
    prm.rayleigh_alpha = 2 * om1;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_rect(&b, L, -H / 2, H, 10 * ny, ny, FSI_FE_QUAD4, &prm);
    fsi_idx nl, nr;
    fsi_idx *left = fe_group(&b, "left", &nl);
    assert_int_equal(fsi_fe_set_bc(b.fe, nl, left, FSI_FE_BC_PINNED, NULL), FSI_OK);
    struct tip_load t = {0};
    t.nodes = fe_group(&b, "right", &nr);
    t.n = nr;
    t.f = fsi_malloc("test", (size_t)nr, sizeof(fsi_real));
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    const fsi_real dy = H / ny;
    fsi_real total = 0;
    for (fsi_idx k = 0; k < nr; k++) {
        const fsi_real y = X[2 * t.nodes[k] + 1];
        t.f[k] = 0;
        for (int side = -1; side <= 1; side += 2) { /* the half-edge [y, y + side dy/2] */
            const fsi_real y1 = y + side * dy;
            if (y1 < -H / 2 - 1e-12 || y1 > H / 2 + 1e-12) {
                continue;
            }
            /* int over the edge [y, y1] of tau times the hat function of this node: Simpson */
            const fsi_real ym = 0.5 * (y + y1);
            const fsi_real tau0 = 1 - 4 * y * y / (H * H), taum = 1 - 4 * ym * ym / (H * H);
            const fsi_real tau1 = 1 - 4 * y1 * y1 / (H * H);
            t.f[k] += -1.5 * P / H * dy / 6 * (tau0 * 1 + 4 * taum * 0.5 + tau1 * 0);
        }
        total += t.f[k];
    }
    assert_close(total, -P, 1e-12 * P);
    /* relaxed for 20 / omega_1, then 6 / omega_1 more: the tip moves by less than 1e-6 of its
     * deflection (the first mode decays as e^-20; what is left is round-off noise, whose
     * out-of-balance force is about 1e-7 to 1e-5 of the load, E' eps_mach per element) */
    *steps = fe_relax(&b, 0.9, tip_apply, &t, 20 / om1);
    const fsi_idx tip = fe_node_at(&b, L, 0);
    const fsi_real d0 = -(fe_x(&b)[2 * tip + 1] - X[2 * tip + 1]);
    *steps += fe_relax(&b, 0.9, tip_apply, &t, 6 / om1);
    const fsi_real delta = -(fe_x(&b)[2 * tip + 1] - X[2 * tip + 1]);
    assert_close(delta, d0, 1e-6 * delta);
    /* the supports take the load: reactions sum to +P */
    const fsi_real *re = fe_fld(&b, FSI_FE_F_REACTION);
    fsi_real ry = 0;
    for (fsi_idx k = 0; k < nl; k++) {
        ry += re[2 * left[k] + 1];
    }
    assert_close(ry, P, 1e-6 * P);
    fsi_free(left);
    fsi_free(t.nodes);
    fsi_free(t.f);
    fe_body_free(&b);
    return delta;
}

void test_cantilever_quads_timoshenko(void **state)
{
    (void)state;
    const fsi_real L = 1.0, H = 0.1, Ep = fe_eprime(YOUNG, NU), G = fe_shear(YOUNG, NU);
    const fsi_real I = H * H * H / 12, A = H;
    const fsi_real Pw = 3e-4 * Ep * I / (L * L); /* delta / L about 1e-4: linear regime */
    const fsi_real d_eb = Pw * L * L * L / (3 * Ep * I), d_sh = Pw * L / (5.0 / 6 * G * A);
    const fsi_real d_t = d_eb + d_sh;
    printf("# cantilever L/H = 10, plane strain, nu = %.2f: Timoshenko delta = %.6e m "
           "(bending %.6e + shear %.6e, %.2f %%)\n",
           NU, d_t, d_eb, d_sh, 100 * d_sh / d_t);
    const int ny[4] = {1, 2, 4, 8};
    fsi_real d[4];
    for (int k = 0; k < 4; k++) {
        long steps;
        d[k] = quad_cantilever(ny[k], Pw, L, H, &steps);
        printf("# quadrangles %d x %d: delta / delta_Timoshenko = %.5f (%ld relaxation steps)\n",
               ny[k], 10 * ny[k], d[k] / d_t, steps);
    }
    const fsi_real p = log(fabs(d[1] - d[2]) / fabs(d[2] - d[3])) / log(2.0);
    const fsi_real rich = d[3] + (d[3] - d[2]) / (pow(2.0, p) - 1);
    printf("# quadrangles: observed order of the tip deflection %.2f (1 x 10 .. 8 x 80: %.2f, "
           "%.2f), Richardson limit / Timoshenko = %.5f\n",
           p, log(fabs(d[0] - d[1]) / fabs(d[1] - d[2])) / log(2.0), p, rich / d_t);
    assert_close(d[2], d_t, 0.01 * d_t); /* 4 through the thickness, 40 along: within 1 % */
    assert_close(d[3], d_t, 0.01 * d_t);
}

/* ---- beams: linear -----------------------------------------------------------------------------
 */

struct beam_tip {
    fsi_idx node;
    fsi_real P; /* down */
};

static void beam_tip_apply(struct fe_body *b, void *ctx)
{
    const struct beam_tip *t = ctx;
    fe_fld(b, FSI_FE_F_FEXT)[2 * t->node + 1] -= t->P;
}

/* A clamped beam (0, 0)-(L, 0) of n elements under the dead tip load P (down), relaxed;
 * returns the tip node's displacement (u, w) and rotation. */
static void beam_cantilever(int n, fsi_real L, fsi_real h, fsi_real P, fsi_real out[3],
                            fsi_real reac[3], long *steps)
{
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    prm.thickness = h;
    prm.rot_inertia_scale = 3; /* a statics: the inertia only sets the relaxation's speed */
    const fsi_real Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real om1 = 1.8751 * 1.8751 * sqrt(Ep * I / (RHO * h * pow(L, 4)));
    prm.rayleigh_alpha = 2 * om1;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, L, n, &prm);
    fsi_idx ns;
    fsi_idx *start = fe_group(&b, "start", &ns);
    assert_int_equal(fsi_fe_set_bc(b.fe, ns, start, FSI_FE_BC_CLAMPED, NULL), FSI_OK);
    struct beam_tip t = {.node = fe_node_at(&b, L, 0), .P = P};
    /* relaxed for 20 / omega_1, then 6 / omega_1 more: the tip moves by less than 1e-6 of its
     * deflection (what is left is round-off noise: the out-of-balance force then is that of the
     * axial forces' round-off, E'A eps_mach L / (L_e P) and more, relative to the load) */
    *steps = fe_relax(&b, 0.9, beam_tip_apply, &t, 20 / om1);
    const fsi_real w0 = fe_x(&b)[2 * t.node + 1];
    *steps += fe_relax(&b, 0.9, beam_tip_apply, &t, 6 / om1);
    assert_close(fe_x(&b)[2 * t.node + 1], w0, 1e-6 * fabs(w0));
    const fsi_real *x = fe_x(&b);
    out[0] = x[2 * t.node] - L;
    out[1] = x[2 * t.node + 1];
    out[2] = fe_fld(&b, FSI_FE_F_ROT)[t.node];
    reac[0] = fe_fld(&b, FSI_FE_F_REACTION)[2 * start[0]];
    reac[1] = fe_fld(&b, FSI_FE_F_REACTION)[2 * start[0] + 1];
    reac[2] = fe_fld(&b, FSI_FE_F_REACTION_M)[start[0]];
    fsi_free(start);
    fe_body_free(&b);
}

void test_cantilever_beam_linear(void **state)
{
    (void)state;
    const fsi_real L = 1.0, h = 0.01, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real P = 3e-4 * Ep * I / (L * L);
    const fsi_real d_eb = P * L * L * L / (3 * Ep * I), th_eb = P * L * L / (2 * Ep * I);
    fsi_real out[3], reac[3];
    long steps;
    beam_cantilever(20, L, h, P, out, reac, &steps);
    printf("# beam, 20 elements, small load: delta / (P L^3 / 3 E'I) = %.7f, tip rotation / "
           "(P L^2 / 2 E'I) = %.7f; clamp reaction %.6e (P %.6e), moment %.6e (P L %.6e); %ld "
           "steps\n",
           -out[1] / d_eb, -out[2] / th_eb, reac[1], P, reac[2], P * L, steps);
    /* Hermite cubics are exact at the nodes for end loads: the 1 % of the brief is far */
    assert_close(-out[1], d_eb, 0.01 * d_eb);
    assert_close(-out[1], d_eb, 1e-4 * d_eb); /* what is left: (delta/L)^2 geometric effects */
    assert_close(-out[2], th_eb, 1e-4 * th_eb);
    assert_close(reac[1], P, 1e-6 * P);
    assert_close(reac[2], P * L, 1e-4 * P * L);
}

/* ---- beams: the elastica -----------------------------------------------------------------------
 */

/* The extensible elastica of a cantilever with the dead tip load P down, on the reference arc
 * length s in [0, 1]: theta' = M / (E'I), M(s) = -P (x(1) - x(s)), so theta'' = k (1 + eps)
 * cos theta, with the axial strain eps = N / (E'A) = -k (h/L)^2 / 12 sin theta (N the load's
 * component along the axis) and x' = (1 + eps) cos theta, y' = (1 + eps) sin theta; eta =
 * (h/L)^2 / 12 (0: the inextensible elastica). RK4 on n steps from theta(0) = 0,
 * theta'(0) = c; returns theta'(1), the tip's theta, x and y in *tip. */
static fsi_real elastica_shoot(fsi_real k, fsi_real eta, fsi_real c, int n, fsi_real tip[3])
{
    fsi_real y[4] = {0, c, 0, 0}; /* theta, theta', x, y */
    const fsi_real h = 1.0 / n;
    for (int i = 0; i < n; i++) {
        fsi_real k1[4], k2[4], k3[4], k4[4], t[4];
#define RHS(Y, K)                                                                                  \
    do {                                                                                           \
        const fsi_real st = 1 - k * eta * sin(Y[0]);                                               \
        K[0] = Y[1], K[1] = k * st * cos(Y[0]), K[2] = st * cos(Y[0]), K[3] = st * sin(Y[0]);      \
    } while (0)
        RHS(y, k1);
        for (int q = 0; q < 4; q++) {
            t[q] = y[q] + 0.5 * h * k1[q];
        }
        RHS(t, k2);
        for (int q = 0; q < 4; q++) {
            t[q] = y[q] + 0.5 * h * k2[q];
        }
        RHS(t, k3);
        for (int q = 0; q < 4; q++) {
            t[q] = y[q] + h * k3[q];
        }
        RHS(t, k4);
#undef RHS
        for (int q = 0; q < 4; q++) {
            y[q] += h / 6 * (k1[q] + 2 * k2[q] + 2 * k3[q] + k4[q]);
        }
    }
    tip[0] = y[0];
    tip[1] = y[2];
    tip[2] = y[3];
    return y[1];
}

/* The elastica's tip (theta, x, y) for k: bisection on theta'(0) in [-1.01 k (1 + eta k), 0]
 * (theta'(1) is positive at c = 0 and negative there). */
static void elastica(fsi_real k, fsi_real eta, fsi_real tip[3])
{
    fsi_real lo = -1.01 * k * (1 + eta * k), hi = 0;
    for (int it = 0; it < 200; it++) {
        const fsi_real mid = 0.5 * (lo + hi);
        if (elastica_shoot(k, eta, mid, 4000, tip) < 0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    elastica_shoot(k, eta, 0.5 * (lo + hi), 4000, tip);
}

void test_cantilever_beam_elastica(void **state)
{
    (void)state;
    /* the ODE solution against Mattiasson (1981), tip load: k = 1: u/L = 0.05643,
     * w/L = 0.30172, theta = 0.46135; k = 2: 0.16064, 0.49346, 0.78175 */
    fsi_real tip[3];
    elastica(1.0, 0, tip);
    printf("# elastica ODE, k = 1: u/L %.5f, w/L %.5f, theta %.5f (Mattiasson 0.05643 0.30172 "
           "0.46135)\n",
           1 - tip[1], -tip[2], -tip[0]);
    assert_close(1 - tip[1], 0.05643, 1e-5);
    assert_close(-tip[2], 0.30172, 1e-5);
    assert_close(-tip[0], 0.46135, 1e-5);
    elastica(2.0, 0, tip);
    assert_close(1 - tip[1], 0.16064, 1e-5);
    assert_close(-tip[2], 0.49346, 1e-5);
    assert_close(-tip[0], 0.78175, 1e-5);

    const fsi_real L = 1.0, h = 0.01, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real ks[4] = {1, 2, 5, 10}, eta = h * h / (12 * L * L);
    for (int q = 0; q < 4; q++) {
        elastica(ks[q], eta, tip); /* the extensible elastica: the element's theory */
        fsi_real out[3], reac[3];
        long steps;
        beam_cantilever(20, L, h, ks[q] * Ep * I / (L * L), out, reac, &steps);
        const fsi_real u = -out[0], w = -out[1], th = -out[2];
        printf("# elastica k = %2.0f, 20 beams: u/L %.5f (ODE %.5f), w/L %.5f (%.5f), theta "
               "%.5f (%.5f): ratios %.5f %.5f %.5f; %ld steps\n",
               ks[q], u, 1 - tip[1], w, -tip[2], th, -tip[0], u / (1 - tip[1]), w / -tip[2],
               th / -tip[0], steps);
        assert_close(u, 1 - tip[1], 0.01 * (1 - tip[1]));
        assert_close(w, -tip[2], 0.01 * -tip[2]);
        assert_close(th, -tip[0], 0.01 * -tip[0]);
    }
    /* convergence in the element count at k = 2 */
    elastica(2.0, eta, tip);
    const int ns[4] = {5, 10, 20, 40};
    fsi_real err[4];
    for (int q = 0; q < 4; q++) {
        fsi_real out[3], reac[3];
        long steps;
        beam_cantilever(ns[q], L, h, 2.0 * Ep * I / (L * L), out, reac, &steps);
        err[q] = fabs(-out[1] - -tip[2]) / -tip[2];
        printf("# elastica k = 2, %2d beams: |w - w_ODE| / w_ODE = %.3e\n", ns[q], err[q]);
    }
    const fsi_real p = log(err[1] / err[2]) / log(2.0), p2 = log(err[2] / err[3]) / log(2.0);
    printf("# elastica k = 2: observed order %.2f (10 -> 20), %.2f (20 -> 40)\n", p, p2);
    assert_true(err[2] < err[1] && err[3] < err[2]);
}

/* ---- beams: boundary conditions and pressure ----------------------------------------------------
 */

struct uniform_p {
    fsi_idx n, *faces;
    fsi_real p;
};

static void pressure_apply(struct fe_body *b, void *ctx)
{
    const struct uniform_p *u = ctx;
    for (fsi_idx k = 0; k < u->n; k++) {
        fsi_fe_add_pressure(b->fe, 1, &u->faces[k], &u->p, false);
    }
}

/* A beam of length Lb under a uniform dead pressure p on its top, with the ends held by bc0 and
 * bc1 (FSI_FE_BC_*; symmetry with the normal x); relaxed with critical damping of omega_1;
 * returns the deflection at x = at (down positive). */
static fsi_real beam_pressure(fsi_real Lb, int n, int bc0, int bc1, fsi_real om1, fsi_real p,
                              fsi_real at)
{
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    prm.thickness = 0.01;
    prm.rot_inertia_scale = 3;
    prm.rayleigh_alpha = 2 * om1;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    fe_body_beam(&b, Lb, n, &prm);
    const fsi_real nx[2] = {1, 0};
    const fsi_idx n0 = fe_node_at(&b, 0, 0), n1 = fe_node_at(&b, Lb, 0);
    assert_int_equal(fsi_fe_set_bc(b.fe, 1, &n0, bc0, nx), FSI_OK);
    assert_int_equal(fsi_fe_set_bc(b.fe, 1, &n1, bc1, nx), FSI_OK);
    struct uniform_p u = {.p = p};
    fsi_idx nf;
    const struct fsi_fe_face *f = fsi_fe_faces(b.fe, &nf);
    u.faces = fsi_malloc("test", (size_t)nf, sizeof(fsi_idx));
    for (fsi_idx k = 0; k < nf; k++) {
        if (f[k].side > 0) {
            u.faces[u.n++] = k;
        }
    }
    fe_relax(&b, 0.9, pressure_apply, &u, 20 / om1);
    const fsi_idx mid = fe_node_at(&b, at, 0);
    const fsi_real w0 = fe_x(&b)[2 * mid + 1];
    fe_relax(&b, 0.9, pressure_apply, &u, 6 / om1);
    const fsi_real w = fe_x(&b)[2 * mid + 1];
    assert_close(w, w0, 1e-6 * fabs(w));
    fsi_free(u.faces);
    fe_body_free(&b);
    return -w;
}

/* Pinned-pinned, clamped-clamped, and the clamped half with a symmetry condition at midspan,
 * under a uniform pressure (the Hermite end moments -+ p l^2/12 included): midspan deflections
 * 5 p L^4 / (384 E'I) and p L^4 / (384 E'I), the Hermite element's nodal values being exact for
 * a uniform load (small load: the pinned beam's membrane action enters as (w/h)^2). */
void test_beam_supports_and_pressure(void **state)
{
    (void)state;
    const fsi_real L = 1.0, h = 0.01, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real c = sqrt(Ep * I / (RHO * h * pow(L, 4)));
    const fsi_real p = 1e-4 * Ep * I / pow(L, 4) * 384 / 5; /* w about 1e-4 L = 1e-2 h */
    const fsi_real wp =
        beam_pressure(L, 20, FSI_FE_BC_PINNED, FSI_FE_BC_PINNED, PI * PI * c, p, L / 2);
    const fsi_real wc =
        beam_pressure(L, 20, FSI_FE_BC_CLAMPED, FSI_FE_BC_CLAMPED, 22.373 * c, p, L / 2);
    const fsi_real ws =
        beam_pressure(L / 2, 10, FSI_FE_BC_CLAMPED, FSI_FE_BC_SYMMETRY, 22.373 * c, p, L / 2);
    const fsi_real wpt = 5 * p * pow(L, 4) / (384 * Ep * I), wct = p * pow(L, 4) / (384 * Ep * I);
    printf("# beams under pressure, 20 elements: pinned-pinned w / (5 p L^4/384 E'I) = %.6f, "
           "clamped-clamped w / (p L^4/384 E'I) = %.6f, clamped half + symmetry %.6f\n",
           wp / wpt, wc / wct, ws / wct);
    assert_close(wp, wpt, 1e-3 * wpt); /* (w/h)^2 = 1e-4 of membrane stiffening, and less */
    assert_close(wc, wct, 1e-3 * wct);
    assert_close(ws, wc, 1e-4 * wc); /* the half model is the same beam */
}
