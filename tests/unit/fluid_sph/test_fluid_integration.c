/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_integration.c - WCSPH, time integration: the 20 x 40
 * hydrostatic tank over 2000 steps of the symplectic predictor-corrector (program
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

/* Symplectic predictor-corrector of DualSPHysics (explicit midpoint on x, v, rho), two rate
 * evaluations per step:
 *   predictor  x' = x + dt/2 v,  v' = v + dt/2 a,  rho' = rho + dt/2 drho      (rates at n)
 *   corrector  v1 = v + dt a',   x1 = x' + dt/2 v1,  rho1 = rho + dt drho'   (rates at n+1/2)
 * The step-start copies (x0, v0, rho0) are registered fields, so the re-sorts inside
 * compute_rates move them with their particles. (Kick-drift-kick with rho kicked together with
 * v is unstable: the rho-v acoustic pair then sees two forward-Euler half steps, a growth of
 * 1 + (omega dt)^2/4 per step.) */
struct stepper {
    int f_x0, f_v0, f_r0;
};

static void stepper_init(struct stepper *s, struct fsi_particles *fl)
{
    const int dim = fl->dim;
    assert_int_equal(fsi_particles_register(fl, "x0", FSI_T_REAL, dim, "m", 0, &s->f_x0), FSI_OK);
    assert_int_equal(fsi_particles_register(fl, "v0", FSI_T_REAL, dim, "m/s", 0, &s->f_v0), FSI_OK);
    assert_int_equal(fsi_particles_register(fl, "rho_n", FSI_T_REAL, 1, "kg/m^3", 0, &s->f_r0),
                     FSI_OK);
}

/* One step of dt; the rates of the step start must be current (they are on return). */
static void stepper_step(const struct stepper *s, fsi_wcsph *w, struct fsi_particles *fl,
                         fsi_real dt)
{
    const int dim = fl->dim;
    for (int stage = 0; stage < 2; stage++) {
        const fsi_idx n = fl->n_owned;
        fsi_real *x = pos(fl), *v = vel(fl), *rho = tu_field(fl, FSI_WCSPH_F_RHO);
        fsi_real *x0 = fsi_particles_real(fl, s->f_x0), *v0 = fsi_particles_real(fl, s->f_v0);
        fsi_real *r0 = fsi_particles_real(fl, s->f_r0);
        const fsi_real *a = tu_field(fl, FSI_WCSPH_F_ACC), *dr = tu_field(fl, FSI_WCSPH_F_DRHO);
        for (fsi_idx i = 0; i < n; i++) {
            for (int d = 0; d < dim; d++) {
                const size_t k = (size_t)i * dim + d;
                if (stage == 0) {
                    x0[k] = x[k];
                    v0[k] = v[k];
                    x[k] += 0.5 * dt * v[k];
                    v[k] += 0.5 * dt * a[k];
                } else {
                    v[k] = v0[k] + dt * a[k];
                    x[k] += 0.5 * dt * v[k];
                }
            }
            if (stage == 0) {
                r0[i] = rho[i];
                rho[i] += 0.5 * dt * dr[i];
            } else {
                rho[i] = r0[i] + dt * dr[i];
            }
        }
        assert_int_equal(fsi_wcsph_compute_rates(w), FSI_OK);
    }
}

/* The 20 x 40 hydrostatic tank (walls on three sides), 2000 steps. */
void test_tank_smoke(void **state)
{
    (void)state;
    struct tank t;
    tank_fill(&t, 2, 20, 40, 1, true, false, 50 * DP);
    const fsi_real H = t.H, W = t.W;
    struct fsi_wcsph_params p = params(10.0 * sqrt(GRAV * H));
    p.gravity[1] = -GRAV;
    assert_int_equal(fsi_wcsph_create(&p, t.fl, t.wl, &t.w), FSI_OK);
    set_hydrostatic(&t, &p);
    struct stepper sp;
    stepper_init(&sp, t.fl);
    const fsi_idx n0 = t.fl->n_owned;
    const fsi_real mass0 = fsi_wcsph_total_mass(t.w);
    fsi_real *m_by_gid = malloc(sizeof(fsi_real) * (size_t)n0); /* fluid gids are 0 .. n0-1 */
    assert_non_null(m_by_gid);
    for (fsi_idx i = 0; i < n0; i++) {
        m_by_gid[fsi_particles_gid(t.fl, t.fl->f_gid)[i]] = mass(t.fl)[i];
    }
    const fsi_real pref = RHO0 * GRAV * H, probe[2] = {0.5 * W, 0.0};
    assert_int_equal(fsi_wcsph_compute_rates(t.w), FSI_OK);
    struct fsi_wcsph_energy e0, e1;
    fsi_wcsph_compute_energy(t.w, &e0);
    const int nsteps = 2000, navg = 400;
    fsi_real time = 0, pavg = 0, ymin = HUGE_VAL, xmin = HUGE_VAL, xmax = -HUGE_VAL, dtmin = 1;
    fsi_real pmin = HUGE_VAL, pmax = -HUGE_VAL, vmax = 0;
    for (int step = 0; step < nsteps; step++) {
        const fsi_real dt = fsi_wcsph_stable_dt(t.w);
        dtmin = fmin(dtmin, dt);
        stepper_step(&sp, t.w, t.fl, dt);
        time += dt;
        const fsi_real *x = pos(t.fl), *v = vel(t.fl);
        for (fsi_idx i = 0; i < t.fl->n_owned; i++) {
            xmin = fmin(xmin, x[2 * i]);
            xmax = fmax(xmax, x[2 * i]);
            ymin = fmin(ymin, x[2 * i + 1]);
            vmax = fmax(vmax, tu_norm(2, v + 2 * i));
        }
        if (step >= nsteps - navg) {
            const fsi_real pp = fsi_wcsph_probe_pressure(t.w, probe);
            pavg += pp / navg;
            pmin = fmin(pmin, pp);
            pmax = fmax(pmax, pp);
        }
    }
    fsi_wcsph_compute_energy(t.w, &e1);
    const fsi_real pend = fsi_wcsph_probe_pressure(t.w, probe);
    const fsi_real etot0 = e0.kinetic + e0.potential + e0.internal;
    const fsi_real etot1 = e1.kinetic + e1.potential + e1.internal;
    printf("tank: %d steps, t = %.4f s, dt min %.3e s; bottom probe p/(rho g H): end %.4f, mean "
           "of last %d steps %.4f (range %.4f .. %.4f)\n",
           nsteps, time, dtmin, pend / pref, navg, pavg / pref, pmin / pref, pmax / pref);
    printf("tank: min y = %.3e m (wall top 0), x in [%.4f, %.4f] (walls at 0, %.2f); max |v| "
           "%.3e m/s; end E_k = %.3e J/m, E_k+E_p+E_int change %.3e J/m (m g H = %.3e); "
           "sorts %lld\n",
           ymin, xmin, xmax, W, vmax, e1.kinetic, etot1 - etot0, mass0 * GRAV * H,
           (long long)fsi_wcsph_get_stats(t.w)->n_sorts);
    /* mass: every particle keeps its mass exactly (compared by gid; the re-sorts change the
     * summation order of the total, hence the round-off tolerance there) */
    assert_int_equal(t.fl->n_owned, n0);
    char *seen = calloc((size_t)n0, 1);
    assert_non_null(seen);
    for (fsi_idx i = 0; i < n0; i++) {
        const fsi_gid g = fsi_particles_gid(t.fl, t.fl->f_gid)[i];
        assert_true(g >= 0 && g < n0 && !seen[g]);
        seen[g] = 1;
        assert_true(mass(t.fl)[i] == m_by_gid[g]);
    }
    free(seen);
    free(m_by_gid);
    assert_close(fsi_wcsph_total_mass(t.w), mass0, 1e-14 * mass0);
    assert_true(ymin > -0.5 * DP);
    assert_true(xmin > -0.5 * DP && xmax < W + 0.5 * DP);
    assert_true(fabs(pavg / pref - 1) < 0.05);
    assert_true(fabs(pend / pref - 1) < 0.05);
    tank_free(&t);
}
