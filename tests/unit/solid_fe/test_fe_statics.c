/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_statics.c - the finite elements' static answers, by dynamic
 * relaxation: cantilevers (test_fe_cantilever.c: quadrilaterals against Timoshenko, beams
 * against Euler-Bernoulli and the elastica) and plasticity (test_fe_j2.c). */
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
        cmocka_unit_test(test_cantilever_quads_timoshenko),
        cmocka_unit_test(test_cantilever_beam_linear),
        cmocka_unit_test(test_cantilever_beam_elastica),
        cmocka_unit_test(test_beam_supports_and_pressure),
        cmocka_unit_test(test_j2_bar_plane_strain_tension),
        cmocka_unit_test(test_j2_beam_section_moment_curvature),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
