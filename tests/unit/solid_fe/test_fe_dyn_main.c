/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_dyn_main.c - the finite elements' dynamic answers (program
 * test_fe_dynamics; the tests are in test_fe_dynamics.c): first-mode periods, energy over ten
 * periods, Rayleigh damping. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "fe_tests.h"
#include "testutil.h"

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_beam_first_mode_period),
        cmocka_unit_test(test_quad_first_mode_period),
        cmocka_unit_test(test_energy_bounded_ten_periods),
        cmocka_unit_test(test_rayleigh_damping_decay),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
