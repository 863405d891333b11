/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_dynamics.c - the finite elements in free vibration (leapfrog):
 *   - the first bending mode of a clamped-free plate: beams against Euler-Bernoulli,
 *     omega_1 = 1.87510407^2 sqrt(E'I / (rho A L^4)) (plane strain E' = E/(1 - nu^2); the
 *     element's rotational inertia rho I, the Rayleigh beam's, moves it by 3e-5 at L/h = 50);
 *     quadrilaterals against the Timoshenko beam (shear coefficient 5/6 and rotary inertia),
 *     whose frequency equation is solved here by shooting;
 *   - energy over ten periods: the plain energy E = K + U is bounded, and the leapfrog's shadow
 *     energy E - dt^2/8 a^T M a, which the method keeps exactly for linear forces, is constant
 *     to the nonlinearity of the motion;
 *   - Rayleigh damping: the decay of the first mode against exp(-(alpha + beta omega^2) t / 2). */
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

#define BETA1 1.87510407 /* first root of 1 + cos b cosh b = 0 */

/* The Euler-Bernoulli clamped-free mode shape and its slope, x in [0, L]. */
static void eb_mode(fsi_real x, fsi_real L, fsi_real *phi, fsi_real *dphi)
{
    const fsi_real b = BETA1, z = b * x / L;
    const fsi_real sg = (cosh(b) + cos(b)) / (sinh(b) + sin(b));
    *phi = cosh(z) - cos(z) - sg * (sinh(z) - sin(z));
    *dphi = b / L * (sinh(z) + sin(z) - sg * (cosh(z) - cos(z)));
}

/* Leapfrog from the state in b: times of the upward zero crossings of the tip node's y velocity
 * sign ... here of its displacement, linearly interpolated; stops after n crossings. Also
 * returns the plain and shadow energy excursions. */
struct vib {
    int n;
    fsi_real t[32];
    fsi_real e0, emax, emin; /* plain energy K + U */
    fsi_real s0, smax, smin; /* shadow energy */
    fsi_real peak[32];       /* |y| maxima between crossings */
    long steps;
};

static fsi_real shadow_term(const struct fe_body *b, fsi_real dt)
{
    const fsi_real *a = fe_fld(b, FSI_FE_F_ACC), *m = fsi_particles_real(b->ps, b->ps->f_m);
    fsi_real s = 0;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        s += m[i] * (a[2 * i] * a[2 * i] + a[2 * i + 1] * a[2 * i + 1]);
    }
    if (fsi_fe_has_rotations(b->fe)) {
        const fsi_real *al = fe_fld(b, FSI_FE_F_ALPHA), *J = fe_fld(b, FSI_FE_F_JROT);
        for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
            s += J[i] * al[i] * al[i];
        }
    }
    return dt * dt / 8 * s;
}

static void vibrate(struct fe_body *b, fsi_idx tip, int ncross, fsi_real cfl, struct vib *r)
{
    memset(r, 0, sizeof *r);
    fe_forces(b, NULL, NULL);
    const fsi_real dt = fsi_fe_stable_dt(b->fe, cfl); /* fixed: the shadow energy needs it */
    const fsi_real *X = fe_fld(b, FSI_FE_F_REF), *x = fe_x(b);
    struct fsi_fe_energy en;
    fsi_fe_compute_energy(b->fe, &en);
    r->e0 = r->emax = r->emin = en.kinetic + en.strain;
    r->s0 = r->smax = r->smin = r->e0 - shadow_term(b, dt);
    fsi_real y0 = x[2 * tip + 1] - X[2 * tip + 1], t = 0, pk = 0;
    while (r->n < ncross) {
        fe_step(b, dt, NULL, NULL);
        t += dt;
        r->steps++;
        assert_true(r->steps < 3000000);
        const fsi_real y1 = x[2 * tip + 1] - X[2 * tip + 1];
        pk = fmax(pk, fabs(y1));
        if (y0 < 0 && y1 >= 0) {
            r->peak[r->n] = pk;
            pk = 0;
            r->t[r->n++] = t - dt * y1 / (y1 - y0);
        }
        y0 = y1;
        fsi_fe_compute_energy(b->fe, &en);
        const fsi_real e = en.kinetic + en.strain, s = e - shadow_term(b, dt);
        r->emax = fmax(r->emax, e);
        r->emin = fmin(r->emin, e);
        r->smax = fmax(r->smax, s);
        r->smin = fmin(r->smin, s);
    }
}

/* A clamped-free beam (0, 0)-(L, 0) of n elements, thickness h, started in the Euler-Bernoulli
 * first mode with tip velocity amplitude v0 (displacement zero). */
static void beam_in_mode(struct fe_body *b, int n, fsi_real L, fsi_real h, fsi_real v0,
                         const struct fsi_fe_params *prm0)
{
    struct fsi_fe_params prm = *prm0;
    prm.thickness = h;
    memset(b, 0, sizeof *b);
    fe_body_beam(b, L, n, &prm);
    fsi_idx ns;
    fsi_idx *start = fe_group(b, "start", &ns);
    assert_int_equal(fsi_fe_set_bc(b->fe, ns, start, FSI_FE_BC_CLAMPED, NULL), FSI_OK);
    fsi_free(start);
    const fsi_real *X = fe_fld(b, FSI_FE_F_REF);
    fsi_real *v = fe_v(b), *om = fe_fld(b, FSI_FE_F_OMEGA), phiL, d;
    eb_mode(L, L, &phiL, &d);
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        fsi_real phi, dphi;
        eb_mode(X[2 * i], L, &phi, &dphi);
        v[2 * i + 1] = v0 * phi / phiL;
        om[i] = v0 * dphi / phiL;
    }
}

static fsi_real mean_period(const struct vib *r)
{
    return (r->t[r->n - 1] - r->t[0]) / (r->n - 1);
}

void test_beam_first_mode_period(void **state)
{
    (void)state;
    const fsi_real L = 1.0, h = 0.02, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real om1 = BETA1 * BETA1 * sqrt(Ep * I / (RHO * h * pow(L, 4)));
    const fsi_real T1 = 2 * PI / om1;
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    const int ns[3] = {5, 10, 20};
    fsi_real err[3];
    for (int q = 0; q < 3; q++) {
        struct fe_body b;
        beam_in_mode(&b, ns[q], L, h, 1e-4 * L * om1 / 2, &prm);
        struct vib r;
        vibrate(&b, fe_node_at(&b, L, 0), 4, 0.9, &r);
        const fsi_real T = mean_period(&r);
        err[q] = T / T1 - 1;
        printf("# first mode, %2d beams (L/h = 50): period %.6e s, Euler-Bernoulli %.6e s, "
               "ratio %.5f; %ld steps\n",
               ns[q], T, T1, T / T1, r.steps);
        fe_body_free(&b);
    }
    printf("# first mode, beams: observed order %.2f (10 -> 20)\n",
           log(fabs(err[1] / err[2])) / log(2.0));
    assert_close(err[2], 0.0, 0.01); /* 20 elements: within 1 % */
}

/* ---- Timoshenko's frequency by shooting -------------------------------------------------------
 */

struct timo {
    fsi_real EI, kGA, rA, rI; /* E'I, k G A, rho A, rho I */
    fsi_real L;
};

/* Integrate y = (w, w', psi, psi') over [0, L] by RK4 (n steps) from y0, at omega:
 * w'' = psi' - rho A omega^2 w / (k G A), psi'' = -(k G A (w' - psi) + rho I omega^2 psi) / E'I.
 * @p path (n + 1 states, may be NULL) records the solution. */
static void timo_integrate(const struct timo *p, fsi_real om, const fsi_real y0[4], int n,
                           fsi_real y[4], fsi_real *path)
{
    const fsi_real dx = p->L / n, o2 = om * om;
    memcpy(y, y0, 4 * sizeof(fsi_real));
    if (path) {
        memcpy(path, y, 4 * sizeof(fsi_real));
    }
    for (int i = 0; i < n; i++) {
        fsi_real k[4][4], t[4];
        for (int s = 0; s < 4; s++) {
            const fsi_real c = s == 0 ? 0 : s == 3 ? 1 : 0.5;
            for (int q = 0; q < 4; q++) {
                t[q] = y[q] + (s == 0 ? 0 : c * dx * k[s - 1][q]);
            }
            k[s][0] = t[1];
            k[s][1] = t[3] - p->rA * o2 * t[0] / p->kGA;
            k[s][2] = t[3];
            k[s][3] = -(p->kGA * (t[1] - t[2]) + p->rI * o2 * t[2]) / p->EI;
        }
        for (int q = 0; q < 4; q++) {
            y[q] += dx / 6 * (k[0][q] + 2 * k[1][q] + 2 * k[2][q] + k[3][q]);
        }
        if (path) {
            memcpy(path + 4 * (i + 1), y, 4 * sizeof(fsi_real));
        }
    }
}

/* det of the free-end conditions (psi'(L), w'(L) - psi(L)) for the two clamped starts. */
static fsi_real timo_det(const struct timo *p, fsi_real om)
{
    const fsi_real a0[4] = {0, 1, 0, 0}, b0[4] = {0, 0, 0, 1};
    fsi_real a[4], b[4];
    timo_integrate(p, om, a0, 2000, a, NULL);
    timo_integrate(p, om, b0, 2000, b, NULL);
    return a[3] * (b[1] - b[2]) - b[3] * (a[1] - a[2]);
}

/* The first root of the frequency determinant above omega_lo (scan, then bisection), and the
 * mode (w, psi) at n + 1 points in *path (4 per point). */
static fsi_real timo_first(const struct timo *p, fsi_real om_lo, fsi_real *path, int n)
{
    fsi_real lo = om_lo, dlo = timo_det(p, lo), hi = lo;
    for (;;) {
        hi = lo * 1.01;
        const fsi_real dhi = timo_det(p, hi);
        if ((dlo < 0) != (dhi < 0)) {
            break;
        }
        lo = hi;
        dlo = dhi;
    }
    for (int it = 0; it < 80; it++) {
        const fsi_real mid = 0.5 * (lo + hi), dm = timo_det(p, mid);
        if ((dm < 0) == (dlo < 0)) {
            lo = mid;
            dlo = dm;
        } else {
            hi = mid;
        }
    }
    const fsi_real om = 0.5 * (lo + hi);
    /* the mode: the combination of the two starts with psi'(L) = 0 */
    const fsi_real a0[4] = {0, 1, 0, 0}, b0[4] = {0, 0, 0, 1};
    fsi_real a[4], b[4];
    timo_integrate(p, om, a0, 2000, a, NULL);
    timo_integrate(p, om, b0, 2000, b, NULL);
    const fsi_real y0[4] = {0, b[3], 0, -a[3]};
    fsi_real y[4];
    timo_integrate(p, om, y0, n, y, path);
    return om;
}

void test_quad_first_mode_period(void **state)
{
    (void)state;
    const fsi_real L = 1.0, H = 0.1, Ep = fe_eprime(YOUNG, NU), G = fe_shear(YOUNG, NU);
    const struct timo tp = {.EI = Ep * H * H * H / 12,
                            .kGA = 5.0 / 6 * G * H,
                            .rA = RHO * H,
                            .rI = RHO * H * H * H / 12,
                            .L = L};
    const fsi_real om_eb = BETA1 * BETA1 * sqrt(tp.EI / (tp.rA * pow(L, 4)));
    enum { NP = 4000 };
    fsi_real *path = fsi_malloc("test", 4 * (NP + 1), sizeof(fsi_real));
    const fsi_real om_t = timo_first(&tp, 0.5 * om_eb, path, NP);
    printf("# first mode, L/H = 10: Timoshenko omega %.6e (Euler-Bernoulli %.6e, ratio %.5f)\n",
           om_t, om_eb, om_t / om_eb);
    assert_true(om_t < om_eb && om_t > 0.9 * om_eb);
    const int nys[2] = {2, 4};
    for (int q = 0; q < 2; q++) {
        const int ny = nys[q];
        struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
        struct fe_body b;
        memset(&b, 0, sizeof b);
        fe_body_rect(&b, L, -H / 2, H, 10 * ny, ny, FSI_FE_QUAD4, &prm);
        fsi_idx nl;
        fsi_idx *left = fe_group(&b, "left", &nl);
        assert_int_equal(fsi_fe_set_bc(b.fe, nl, left, FSI_FE_BC_PINNED, NULL), FSI_OK);
        fsi_free(left);
        /* initial velocity: the Timoshenko mode, v_y = w(x), v_x = -y psi(x), small */
        const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
        fsi_real *v = fe_v(&b), wmax = fabs(path[4 * NP]);
        const fsi_real v0 = 1e-4 * L * om_t;
        for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
            const int k = (int)lround(X[2 * i] / L * NP);
            v[2 * i + 1] = v0 * path[4 * k] / wmax;
            v[2 * i] = -v0 * X[2 * i + 1] * path[4 * k + 2] / wmax;
        }
        struct vib r;
        vibrate(&b, fe_node_at(&b, L, 0), 4, 0.9, &r);
        const fsi_real T = mean_period(&r), Tt = 2 * PI / om_t;
        printf("# first mode, quadrangles %d x %d: period %.6e s, Timoshenko %.6e s, ratio "
               "%.5f; %ld steps\n",
               ny, 10 * ny, T, Tt, T / Tt, r.steps);
        if (ny == 4) {
            assert_close(T, Tt, 0.01 * Tt);
        }
        fe_body_free(&b);
    }
    fsi_free(path);
}

/* Ten periods of the first mode: beams and quadrilaterals. The plain energy stays in a band
 * (dt^2/8 a^T M a wide), and the shadow energy is constant to 1e-6 (its conservation is exact
 * for linear forces; the motion's nonlinearity, amplitude / length 1e-3, enters squared). */
void test_energy_bounded_ten_periods(void **state)
{
    (void)state;
    const fsi_real L = 1.0, h = 0.02, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real om1 = BETA1 * BETA1 * sqrt(Ep * I / (RHO * h * pow(L, 4)));
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    for (int kind = 0; kind < 2; kind++) {
        struct fe_body b;
        fsi_idx tip;
        if (kind == 0) {
            beam_in_mode(&b, 20, L, h, 1e-3 * L * om1 / 2, &prm);
            tip = fe_node_at(&b, L, 0);
        } else {
            memset(&b, 0, sizeof b);
            fe_body_rect(&b, L, -0.05, 0.1, 40, 4, FSI_FE_QUAD4, &prm);
            fsi_idx nl;
            fsi_idx *left = fe_group(&b, "left", &nl);
            assert_int_equal(fsi_fe_set_bc(b.fe, nl, left, FSI_FE_BC_PINNED, NULL), FSI_OK);
            fsi_free(left);
            const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
            const fsi_real om = BETA1 * BETA1 * sqrt(Ep * 1e-3 / 12 / (RHO * 0.1 * pow(L, 4)));
            fsi_real *v = fe_v(&b);
            for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
                fsi_real phi, dphi, phiL, d;
                eb_mode(X[2 * i], L, &phi, &dphi);
                eb_mode(L, L, &phiL, &d);
                v[2 * i + 1] = 1e-3 * L * om * phi / phiL;
                v[2 * i] = -1e-3 * L * om * X[2 * i + 1] * dphi / phiL;
            }
            tip = fe_node_at(&b, L, 0);
        }
        struct vib r;
        vibrate(&b, tip, 11, 0.9, &r);
        const fsi_real band = (r.emax - r.emin) / r.e0, sh = (r.smax - r.smin) / r.s0;
        printf("# energy over 10 periods, %s: plain energy within %.2e of E0, shadow energy "
               "within %.2e; %ld steps\n",
               kind == 0 ? "20 beams" : "4 x 40 quadrangles", band, sh, r.steps);
        assert_true(sh < 1e-6);
        assert_true(band < 1e-2); /* bounded: the band does not grow (it is the shadow's) */
        fe_body_free(&b);
    }
}

/* Rayleigh damping of the first beam mode: the ratio of successive maxima of the tip over a
 * period is exp(-zeta omega T_d), zeta omega = (alpha + beta omega^2) / 2, against the
 * measured one (mass-proportional, then stiffness-proportional). */
void test_rayleigh_damping_decay(void **state)
{
    (void)state;
    const fsi_real L = 1.0, h = 0.02, Ep = fe_eprime(YOUNG, NU), I = h * h * h / 12;
    const fsi_real om1 = BETA1 * BETA1 * sqrt(Ep * I / (RHO * h * pow(L, 4)));
    for (int kind = 0; kind < 2; kind++) {
        struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
        if (kind == 0) {
            prm.rayleigh_alpha = 0.02 * om1; /* zeta = 1 % */
        } else {
            /* zeta = 0.2 % at omega_1; the highest modes get beta omega / 2 > 1 and cut the
             * stable step (2/omega (sqrt(1 + xi^2) - xi)): the known price of stiffness damping
             * in explicit time stepping */
            prm.rayleigh_beta = 0.004 / om1;
        }
        struct fe_body b;
        beam_in_mode(&b, kind == 0 ? 20 : 10, L, h, 1e-4 * L * om1 / 2, &prm);
        struct vib r;
        vibrate(&b, fe_node_at(&b, L, 0), 5, 0.9, &r);
        const fsi_real Td = mean_period(&r), om = 2 * PI / Td;
        const fsi_real rate = log(r.peak[1] / r.peak[4]) / (r.t[4] - r.t[1]);
        /* the undamped discrete frequency, from the damped one: omega^2 = omega_d^2 + rate^2 */
        const fsi_real om0 = sqrt(om * om + rate * rate);
        const fsi_real want = 0.5 * (prm.rayleigh_alpha + prm.rayleigh_beta * om0 * om0);
        struct fsi_fe_energy en;
        fsi_fe_compute_energy(b.fe, &en);
        printf("# Rayleigh %s damping: decay rate %.5e 1/s, theory (alpha + beta omega^2)/2 = "
               "%.5e (ratio %.4f); dissipated %.3e J/m; %ld steps\n",
               kind == 0 ? "mass" : "stiffness", rate, want, rate / want, en.damping, r.steps);
        assert_close(rate, want, 0.01 * want);
        assert_true(en.damping > 0);
        fe_body_free(&b);
    }
}
