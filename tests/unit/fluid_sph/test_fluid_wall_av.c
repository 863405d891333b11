/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_wall_av.c - the artificial viscosity at fixed walls in its two
 * forms (fsi_wcsph_params.wall_av): a uniform flow along the floor is braked by the no-slip form
 * and not at all by the slip form; a uniform approach normal to the floor is braked alike by
 * both; the same for a floor of coupled solids' mirrors (solid_av) (program test_fluid_sph). */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "core/fields.h"
#include "core/particles.h"
#include "fluid_sph/wcsph.h"
#include "fluid_test.h"
#include "testutil.h"

/* A 2D block of 24 x 8 particles on a three-layer floor with side walls, rho = rho0 (p = 0), no
 * gravity, every fluid particle moving with @p u: the accelerations of the bottom row away from
 * the side walls (more than 2h from them, where the floor's support is full and symmetric) for
 * the form @p form, into @p ax and @p ay (8 values each). */
static void floor_row_of(int form, bool mirrors, const fsi_real *u, fsi_real *ax, fsi_real *ay)
{
    struct tank t;
    tank_fill(&t, 2, 24, 8, 1, true, false, 12 * DP);
    struct fsi_wcsph_params p = params(20.0);
    if (mirrors) { /* every wall particle a mirror of coupled solid 0: solid_av applies */
        int f;
        assert_int_equal(fsi_particles_register(t.wl, FSI_FLD_WALL_SOLID, FSI_T_INT, 1, "1", 0,
                                                &f),
                         FSI_OK);
        int32_t *ws = fsi_particles_int(t.wl, f);
        for (fsi_idx j = 0; j < t.wl->n_owned; j++) {
            ws[j] = 1;
        }
        p.wall_av = FSI_WCSPH_WALL_AV_SLIP - form; /* the fixed walls' form must not matter */
        p.solid_av = form;
    } else {
        p.wall_av = form;
    }
    fsi_real *v = vel(t.fl);
    const fsi_real *x = pos(t.fl);
    for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
        v[2 * i] = u[0];
        v[2 * i + 1] = u[1];
    }
    assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    const fsi_real *a = tu_field(t.fl, FSI_WCSPH_F_ACC);
    int n = 0;
    for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
        const fsi_real xi = x[2 * i], yi = x[2 * i + 1];
        if (yi < DP && xi > 8 * DP && xi < 16 * DP) {
            assert_true(n < 8);
            ax[n] = a[2 * i];
            ay[n] = a[2 * i + 1];
            n++;
        }
    }
    assert_int_equal(n, 8);
    tank_free(&t);
}

static void floor_row(int form, const fsi_real *u, fsi_real *ax, fsi_real *ay)
{
    floor_row_of(form, false, u, ax, ay);
}

/* The same floor as mirrors of a coupled solid (solid_av, coupling.tangential): slip leaves the
 * flow along it unbraked, no slip brakes it exactly as a fixed floor does; the normal approach
 * is braked alike. */
void test_solid_av(void **state)
{
    (void)state;
    const fsi_real U = 1.0, along[2] = {U, 0}, down[2] = {0, -U};
    fsi_real ax_f[8], ay_f[8], ax_ns[8], ay_ns[8], ax_s[8], ay_s[8];
    floor_row(FSI_WCSPH_WALL_AV_NO_SLIP, along, ax_f, ay_f);
    floor_row_of(FSI_WCSPH_WALL_AV_NO_SLIP, true, along, ax_ns, ay_ns);
    floor_row_of(FSI_WCSPH_WALL_AV_SLIP, true, along, ax_s, ay_s);
    for (int k = 0; k < 8; k++) {
        assert_true(ax_ns[k] < -1e-3 * U * U / DP);
        assert_close(ax_ns[k], ax_f[k], 1e-12 * fabs(ax_f[0]));
        assert_close(ax_s[k], 0, 1e-12 * fabs(ax_ns[0]));
        assert_close(ay_s[k], 0, 1e-12 * fabs(ax_ns[0]));
    }
    printf("solid av, flow along the mirrors: a_x no-slip %.4g m/s^2, slip %.3g\n", ax_ns[0],
           ax_s[0]);
    floor_row_of(FSI_WCSPH_WALL_AV_NO_SLIP, true, down, ax_ns, ay_ns);
    floor_row_of(FSI_WCSPH_WALL_AV_SLIP, true, down, ax_s, ay_s);
    for (int k = 0; k < 8; k++) {
        assert_true(ay_ns[k] > 1e-3 * U * U / DP);
        assert_close(ay_s[k], ay_ns[k], 1e-9 * ay_ns[k]);
        assert_close(ax_s[k], ax_ns[k], 1e-9 * ay_ns[k]);
    }
}

void test_wall_av(void **state)
{
    (void)state;
    const fsi_real U = 1.0, along[2] = {U, 0}, down[2] = {0, -U};
    fsi_real ax_ns[8], ay_ns[8], ax_s[8], ay_s[8];
    /* along the floor: no-slip brakes (a_x < 0, the same on every particle of the row), slip
     * leaves the row unbraked (the fluid pairs move together: no other term) */
    floor_row(FSI_WCSPH_WALL_AV_NO_SLIP, along, ax_ns, ay_ns);
    floor_row(FSI_WCSPH_WALL_AV_SLIP, along, ax_s, ay_s);
    for (int k = 0; k < 8; k++) {
        assert_true(ax_ns[k] < -1e-3 * U * U / DP);
        assert_close(ax_ns[k], ax_ns[0], 1e-9 * fabs(ax_ns[0]));
        assert_close(ax_s[k], 0, 1e-12 * fabs(ax_ns[0]));
        assert_close(ay_s[k], 0, 1e-12 * fabs(ax_ns[0]));
    }
    printf("wall av, flow along the floor: a_x no-slip %.4g m/s^2, slip %.3g\n", ax_ns[0],
           ax_s[0]);
    /* toward the floor: the same normal braking in both forms (the normal is the floor's) */
    floor_row(FSI_WCSPH_WALL_AV_NO_SLIP, down, ax_ns, ay_ns);
    floor_row(FSI_WCSPH_WALL_AV_SLIP, down, ax_s, ay_s);
    for (int k = 0; k < 8; k++) {
        assert_true(ay_ns[k] > 1e-3 * U * U / DP);
        assert_close(ay_s[k], ay_ns[k], 1e-9 * ay_ns[k]);
        assert_close(ax_s[k], ax_ns[k], 1e-9 * ay_ns[k]);
    }
    printf("wall av, approach to the floor: a_y no-slip %.4g m/s^2, slip %.4g\n", ay_ns[0],
           ay_s[0]);
}
