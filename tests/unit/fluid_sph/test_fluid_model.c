/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_model.c - WCSPH, the model's interface: the stable time step,
 * bad arguments, the diagnostics (mass, energies, surge front, pressure probe) (program
 * test_fluid_sph). */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/geometry.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "fluid_sph/wcsph.h"
#include "fluid_sph/wcsph_eos.h"
#include "fluid_sph/wcsph_impl.h" /* the stages' kernel factors */
#include "fluid_test.h"
#include "testutil.h"

void test_stable_dt(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 6, 6, 1, false, false, 0);
    struct fsi_wcsph_params p = params(20.0);
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    const fsi_real h = p.h;
    /* at rest, no gravity: acoustic criterion only */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * h / 20.0, 1e-15);
    fsi_real *v = vel(t.fl), *a = tu_field(t.fl, FSI_WCSPH_F_ACC);
    v[8] = 3.0;
    v[9] = -4.0; /* |v|max = 5 */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * h / 25.0, 1e-15);
    a[3] = 1.0e5; /* force criterion 0.25 sqrt(h/a) = 9.0e-5 < 1.3e-4 */
    assert_close(fsi_wcsph_stable_dt(t.w), 0.25 * sqrt(h / 1.0e5), 1e-15);
    fsi_wcsph_destroy(&t.w);
    /* viscous criterion 0.125 h^2 / nu */
    p.nu = 0.5;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    assert_close(fsi_wcsph_stable_dt(t.w), 0.125 * h * h / 0.5, 1e-15);
    /* the cfl number scales the acoustic criterion */
    fsi_wcsph_destroy(&t.w);
    p.nu = 0;
    p.cfl = 0.1;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, NULL, &t.w), FSI_OK);
    a[3] = 0;
    assert_close(fsi_wcsph_stable_dt(t.w), 0.1 * h / 25.0, 1e-15);
    tank_free(&t);
}

static void expect_arg(const struct fsi_wcsph_params *p, struct fsi_particles *fl,
                       struct fsi_particles *wl)
{
    static int dummy;
    fsi_wcsph *w = (fsi_wcsph *)(void *)&dummy; /* create must reset it to NULL */
    assert_int_equal(fsi_wcsph_create(p, fl, wl, &w), FSI_ERR_ARG);
    assert_null(w);
    assert_true(strlen(fsi_err_message()) > 0);
    fsi_err_clear();
}

void test_bad_arguments(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 4, 4, 1, true, true, 0);
    const struct fsi_wcsph_params good = params(20.0);
    struct fsi_wcsph_params p;
#define BAD(field, value)                                                                          \
    do {                                                                                           \
        p = good;                                                                                  \
        p.field = (value);                                                                         \
        expect_arg(&p, t.fl, t.wl);                                                                \
    } while (0)
    BAD(c0, 0.0);
    BAD(c0, -1.0);
    BAD(c0, NAN);
    BAD(rho0, 0.0);
    BAD(rho0, -1000.0);
    BAD(gamma, 0.99);
    BAD(gamma, 0.0);
    BAD(h, 0.49 * DP);
    BAD(h, NAN);
    BAD(dp, 0.0);
    BAD(p_b, -1.0);
    BAD(alpha, -0.1);
    BAD(nu, -1e-6);
    BAD(delta, -0.1);
    BAD(delta_form, 5);
    BAD(kernel, 9);
    BAD(cfl, 0.0);
    BAD(cfl, 1.5);
    BAD(resort_every, -1);
    BAD(skin, -0.1);
    BAD(skin, 11.0);
    BAD(skin, NAN);
    BAD(gravity[1], INFINITY);
#undef BAD
    /* zero-initialised parameters are rejected (dp, h, rho0, c0, gamma unset) */
    memset(&p, 0, sizeof p);
    expect_arg(&p, t.fl, t.wl);
    /* NULL arguments, mismatched sets, bad masses */
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(NULL, t.fl, t.wl, &w), FSI_ERR_ARG);
    assert_int_equal(fsi_wcsph_create(&good, NULL, t.wl, &w), FSI_ERR_ARG);
    assert_int_equal(fsi_wcsph_create(&good, t.fl, t.wl, NULL), FSI_ERR_ARG);
    expect_arg(&good, t.fl, t.fl);
    struct fsi_particles *w3 = NULL;
    assert_int_equal(fsi_particles_create(3, 4, &w3), FSI_OK);
    expect_arg(&good, t.fl, w3);
    fsi_particles_destroy(&w3);
    mass(t.fl)[2] = 0;
    expect_arg(&good, t.fl, t.wl);
    mass(t.fl)[2] = RHO0 * DP * DP;
    mass(t.wl)[0] = -1;
    expect_arg(&good, t.fl, t.wl);
    mass(t.wl)[0] = RHO0 * DP * DP;
    /* an existing field of the wrong shape */
    assert_int_equal(
        fsi_particles_register(t.wl, FSI_WCSPH_F_WALL_ACC, FSI_T_REAL, 1, "m/s^2", 0, NULL),
        FSI_OK);
    expect_arg(&good, t.fl, t.wl);
    assert_int_equal(fsi_wcsph_compute_rates(NULL), FSI_ERR_ARG);
    fsi_err_clear();
    /* a caller-filled density field is kept; a non-positive density is a numerical failure */
    assert_int_equal(fsi_wcsph_create(&good, t.fl, NULL, &t.w), FSI_OK);
    tu_field(t.fl, FSI_WCSPH_F_RHO)[5] = -1.0;
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_ERR_NUMERIC);
    assert_int_equal(fsi_wcsph_get_stats(t.w)->first_bad, 5);
    fsi_err_clear();
    tu_field(t.fl, FSI_WCSPH_F_RHO)[5] = 1010.0;
    fsi_wcsph_destroy(&t.w);
    assert_int_equal(fsi_wcsph_create(&good, t.fl, NULL, &t.w), FSI_OK);
    assert_true(tu_field(t.fl, FSI_WCSPH_F_RHO)[5] == 1010.0);
    assert_true(tu_field(t.fl, FSI_WCSPH_F_RHO)[4] == RHO0);
    /* a NaN velocity gives a non-finite rate */
    vel(t.fl)[2 * 6] = NAN;
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_ERR_NUMERIC);
    assert_true(fsi_wcsph_get_stats(t.w)->n_bad > 0);
    fsi_err_clear();
    assert_true(fsi_wcsph_get_params(t.w)->c0 == 20.0);
    tank_free(&t);
}

void test_probes(void **state)
{
    (void)state;
    struct fsi_wcsph_params p = params(20.0);
    p.gravity[0] = 1.0;
    p.gravity[1] = -GRAV;
    p.p_b = 10.0;
    const fsi_real x[6] = {0.0, 0.0, 0.5 * DP, 0.2 * DP, 3.0, 1.0};
    struct fsi_particles *fl = tu_particle_set(2, 3, x, 0.1, 0);
    fsi_real *m = mass(fl), *v = vel(fl);
    m[1] = 0.2;
    m[2] = 0.3;
    v[0] = 1.0;
    v[3] = -2.0;
    v[4] = 0.5;
    fsi_wcsph *w = NULL;
    assert_int_equal(fsi_wcsph_create(&p, fl, NULL, &w), FSI_OK);
    fsi_real *rho = tu_field(fl, FSI_WCSPH_F_RHO);
    rho[0] = 1001;
    rho[1] = 1003;
    rho[2] = 999;
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    assert_close(fsi_wcsph_total_mass(w), 0.6, 1e-15);
    struct fsi_wcsph_energy e;
    fsi_wcsph_compute_energy(w, &e);
    assert_close(e.kinetic, 0.5 * 0.1 * 1.0 + 0.5 * 0.2 * 4.0 + 0.5 * 0.3 * 0.25, 1e-15);
    const fsi_real ep = -(0.2 * (1.0 * 0.5 * DP - GRAV * 0.2 * DP) + 0.3 * (3.0 - GRAV * 1.0));
    assert_close(e.potential, ep, 1e-14);
    const fsi_real ei = 0.1 * fsi_wcsph_eos_energy(&eos, 1001) +
                        0.2 * fsi_wcsph_eos_energy(&eos, 1003) +
                        0.3 * fsi_wcsph_eos_energy(&eos, 999);
    assert_close_rel(e.internal, ei, 1e-12);
    /* surge front */
    assert_close(fsi_wcsph_front(w, NULL), 3.0, 0);
    const fsi_real dy[2] = {0, 2.0}, dd[2] = {1, 1}, dz[2] = {0, 0};
    assert_close(fsi_wcsph_front(w, dy), 1.0, 0);
    assert_close(fsi_wcsph_front(w, dd), 4.0 / sqrt(2.0), 1e-15);
    assert_true(fsi_wcsph_front(w, dz) == -HUGE_VAL);
    /* pressure probe: the lone particle 2 gives its own pressure anywhere in its support; a
     * point between 0 and 1 gives the Shepard average; far away 0 */
    const fsi_real q2[2] = {3.0 + 0.5 * p.h, 1.0};
    assert_close(fsi_wcsph_probe_pressure(w, q2), fsi_wcsph_eos_pressure(&eos, 999), 1e-10);
    struct fsi_kernel ker = fsi_kernel_make(p.kernel, 2, p.h);
    const fsi_real q[2] = {0.3 * DP, 0.0};
    const fsi_real w0 = 0.1 / 1001 * fsi_kernel_w(&ker, 0.3 * DP);
    const fsi_real w1 = 0.2 / 1003 * fsi_kernel_w(&ker, hypot(0.2 * DP, 0.2 * DP));
    const fsi_real pq =
        (w0 * fsi_wcsph_eos_pressure(&eos, 1001) + w1 * fsi_wcsph_eos_pressure(&eos, 1003)) /
        (w0 + w1);
    assert_close(fsi_wcsph_probe_pressure(w, q), pq, 1e-10 * pq);
    const fsi_real qf[2] = {1.5, 0.5};
    assert_true(fsi_wcsph_probe_pressure(w, qf) == 0.0);
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&fl);
    /* an empty fluid set */
    struct fsi_particles *empty = NULL;
    assert_int_equal(fsi_particles_create(2, 0, &empty), FSI_OK);
    assert_int_equal(fsi_wcsph_create(&p, empty, NULL, &w), FSI_OK);
    assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    assert_true(fsi_wcsph_front(w, NULL) == -HUGE_VAL);
    assert_true(fsi_wcsph_total_mass(w) == 0);
    assert_true(fsi_wcsph_probe_pressure(w, qf) == 0.0);
    fsi_wcsph_destroy(&w);
    fsi_particles_destroy(&empty);
}
