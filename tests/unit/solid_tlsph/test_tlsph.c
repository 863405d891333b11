/* SPDX-License-Identifier: MIT
 * tests/unit/solid_tlsph/test_tlsph.c - the total-Lagrangian SPH solid (solid_tlsph/tlsph.h):
 * the program test_tlsph. Its tests live in one file per topic (tests/README.md maps them):
 *
 *   test_tlsph_gradient.c       the deformation gradient (affine, quadratic, rigid rotation)
 *   test_tlsph_stress.c         uniform stress, inverted particles, plane-strain output,
 *                               initial stress
 *   test_tlsph_forces.c         conservation, hourglass control, artificial viscosity
 *   test_tlsph_fracture.c       bond breaking, separation, detached and failed particles
 *   test_tlsph_stress_points.c  stress points
 *   test_tlsph_model.c          bonds, time step, bytes, bad arguments
 *   tlsph_test.h, tlsph_test.c  the bodies and checking helpers they share
 *
 * A new test: a function in the file of its topic (or a new test_tlsph_<topic>.c, added to
 * CMakeLists.txt), its prototype in tlsph_test.h, a line below. An argument runs the tests
 * matching a pattern: build/tests/test_tlsph 'test_fracture*'. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "testutil.h"
#include "tlsph_test.h"

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_affine),
        cmocka_unit_test(test_quadratic_gradient),
        cmocka_unit_test(test_stress_points),
        cmocka_unit_test(test_interior_equilibrium),
        cmocka_unit_test(test_rigid_rotation),
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_hourglass_viscosity),
        cmocka_unit_test(test_hourglass_energy_form),
        cmocka_unit_test(test_fracture_partial),
        cmocka_unit_test(test_fracture_separation),
        cmocka_unit_test(test_bonds_and_dt),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_inverted),
        cmocka_unit_test(test_plane_strain_output),
        cmocka_unit_test(test_prestress),
        cmocka_unit_test(test_detached_particle),
        cmocka_unit_test_teardown(test_detached_particle_zero_strain_energy, body_teardown),
        cmocka_unit_test_teardown(test_failed_particle_no_hourglass_force, body_teardown),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
