/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/test_fluid_sph.c - the WCSPH fluid with Adami walls (fluid_sph/wcsph.h):
 * the program test_fluid_sph. Its tests live in one file per topic (tests/README.md maps them):
 *
 *   test_fluid_eos.c           the equation of state
 *   test_fluid_rates.c         hand-computed pairs, the stages' kernel factors
 *   test_fluid_equilibrium.c   fluid at rest, the hydrostatic column
 *   test_fluid_conservation.c  momentum, angular momentum, delta-SPH invariant
 *   test_fluid_neighbours.c    neighbour lists, Verlet lists, re-sorting
 *   test_fluid_model.c         stable time step, bad arguments, diagnostics and probes
 *   test_fluid_integration.c   the hydrostatic tank over 2000 steps
 *   test_fluid_sensor.c        the pressure sensor: samples, by hand, the tank at rest
 *   fluid_test.h, fluid_test.c the parameters and tanks they share
 *
 * The tests draw from the program's one random stream (testutil.h) in the order below, so a
 * test added in the middle changes the numbers of the ones after it: add new tests at the end,
 * or give them a local state (tu_urand_r). A new test: a function in the file of its topic (or a
 * new test_fluid_<topic>.c, added to CMakeLists.txt), its prototype in fluid_test.h, a line
 * below. An argument runs the tests matching a pattern: build/tests/test_fluid_sph 'test_eos'
 * (a filtered run draws other random numbers than the full one). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "fluid_test.h"
#include "testutil.h"

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eos),
        cmocka_unit_test(test_pairs),
        cmocka_unit_test(test_kernel_factors),
        cmocka_unit_test(test_pair_helpers),
        cmocka_unit_test(test_rest),
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_hydrostatic),
        cmocka_unit_test(test_nlist),
        cmocka_unit_test(test_verlet),
        cmocka_unit_test(test_stable_dt),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_resort),
        cmocka_unit_test(test_probes),
        cmocka_unit_test(test_tank_smoke),
        cmocka_unit_test(test_sensor),
        cmocka_unit_test(test_wall_av),
        cmocka_unit_test(test_solid_av),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
