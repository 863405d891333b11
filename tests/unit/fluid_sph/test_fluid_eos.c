/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_eos.c - WCSPH, the Tait equation of state: round trip,
 * c^2 = dp/drho, de/drho = p/rho^2, the hydrostatic density, gamma = 1 (program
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

void test_eos(void **state)
{
    (void)state;
    const fsi_real gammas[2] = {7.0, 1.0};
    for (int k = 0; k < 2; k++) {
        struct fsi_wcsph_eos e = fsi_wcsph_eos_make(RHO0, 20.0, gammas[k], 1234.5);
        assert_close(e.B, RHO0 * 400.0 / gammas[k], 1e-9);
        assert_close(fsi_wcsph_eos_pressure(&e, RHO0), 1234.5, 1e-9);
        assert_close(fsi_wcsph_eos_sound_speed(&e, RHO0), 20.0, 1e-12);
        assert_close(fsi_wcsph_eos_energy(&e, RHO0), 0.0, 1e-12);
        for (fsi_real rho = 950; rho <= 1050; rho += 12.5) {
            const fsi_real p = fsi_wcsph_eos_pressure(&e, rho);
            assert_close(fsi_wcsph_eos_density(&e, p), rho, 1e-10 * rho);
            /* c^2 = dp/drho and de/drho = p/rho^2, by central differences */
            const fsi_real eps = 1e-3;
            const fsi_real dpdr =
                (fsi_wcsph_eos_pressure(&e, rho + eps) - fsi_wcsph_eos_pressure(&e, rho - eps)) /
                (2 * eps);
            const fsi_real c = fsi_wcsph_eos_sound_speed(&e, rho);
            assert_close(dpdr, c * c, 1e-6 * c * c);
            const fsi_real dedr =
                (fsi_wcsph_eos_energy(&e, rho + eps) - fsi_wcsph_eos_energy(&e, rho - eps)) /
                (2 * eps);
            assert_close(dedr, p / (rho * rho), 1e-6 * fabs(p / (rho * rho)) + 1e-12);
        }
        /* hydrostatic profile: rho(0) = rho0 and dp/dz = rho g (z = depth) */
        assert_close(fsi_wcsph_eos_hydrostatic_density(&e, GRAV, 0), RHO0, 1e-12);
        for (fsi_real z = 0.1; z < 2.0; z += 0.3) {
            const fsi_real dz = 1e-4;
            const fsi_real pp =
                fsi_wcsph_eos_pressure(&e, fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z + dz));
            const fsi_real pm =
                fsi_wcsph_eos_pressure(&e, fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z - dz));
            const fsi_real rho = fsi_wcsph_eos_hydrostatic_density(&e, GRAV, z);
            assert_close((pp - pm) / (2 * dz), rho * GRAV, 1e-6 * rho * GRAV);
        }
    }
    /* the inverse clamps strong tension to a small positive density */
    struct fsi_wcsph_eos e = fsi_wcsph_eos_make(RHO0, 20.0, 7.0, 0.0);
    const fsi_real rmin = fsi_wcsph_eos_density(&e, -10 * e.B);
    assert_true(rmin > 0 && rmin < 0.2 * RHO0);
    /* the model's c0 is the EOS's: B = rho0 c0^2 / gamma */
    struct fsi_wcsph_params p = params(30.0);
    struct fsi_wcsph_eos e2 = fsi_wcsph_eos_make(p.rho0, p.c0, p.gamma, p.p_b);
    assert_close(e2.B, RHO0 * 900.0 / 7.0, 1e-9);
}
