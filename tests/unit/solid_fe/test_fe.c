/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe.c - the finite elements (solid_fe/fe.h), quick tests: meshes and
 * the MSH reader (test_fe_mesh.c), patch tests (test_fe_patch.c), the model's interface
 * (test_fe_model.c), conservation (test_fe_conservation.c). The static answers are in
 * test_fe_statics, the dynamic ones in test_fe_dynamics. An argument runs the tests matching a
 * pattern: build/tests/test_fe 'test_msh*'. */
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
        cmocka_unit_test(test_mesh_rectangle_counts_and_groups),
        cmocka_unit_test(test_msh_ascii_binary_identical),
        cmocka_unit_test(test_msh_physical_groups),
        cmocka_unit_test(test_msh_refusals_name_file_and_line),
        cmocka_unit_test(test_mesh_check_and_quality),
        cmocka_unit_test(test_patch_uniform_stress_distorted_meshes),
        cmocka_unit_test(test_patch_solution_by_relaxation),
        cmocka_unit_test(test_patch_rotation_objectivity),
        cmocka_unit_test(test_model_fields_and_masses),
        cmocka_unit_test(test_model_bad_arguments),
        cmocka_unit_test(test_hourglass_stiffness_closed_form),
        cmocka_unit_test(test_stable_dt_names_smallest_element),
        cmocka_unit_test(test_faces_and_normals),
        cmocka_unit_test(test_face_force_sums_exact),
        cmocka_unit_test(test_pressure_resultants),
        cmocka_unit_test(test_beam_section_output_pure_bending),
        cmocka_unit_test(test_state_and_bytes),
        cmocka_unit_test(test_state_restart_bitwise),
        cmocka_unit_test(test_momentum_free_body_round_off),
    };
    tu_test_filter(argc, argv);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
