/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/fe_tests.h - the cmocka tests of the solid_fe programs (one file per
 * topic; the mains test_fe.c, test_fe_statics.c, test_fe_dynamics.c list them). */
#ifndef FE_TESTS_H
#define FE_TESTS_H

/* test_fe_mesh.c */
void test_mesh_rectangle_counts_and_groups(void **state);
void test_msh_ascii_binary_identical(void **state);
void test_msh_physical_groups(void **state);
void test_msh_refusals_name_file_and_line(void **state);
void test_mesh_check_and_quality(void **state);
/* test_fe_patch.c */
void test_patch_uniform_stress_distorted_meshes(void **state);
void test_patch_solution_by_relaxation(void **state);
void test_patch_rotation_objectivity(void **state);
/* test_fe_model.c */
void test_model_fields_and_masses(void **state);
void test_model_bad_arguments(void **state);
void test_hourglass_stiffness_closed_form(void **state);
void test_stable_dt_names_smallest_element(void **state);
void test_faces_and_normals(void **state);
void test_face_force_sums_exact(void **state);
void test_pressure_resultants(void **state);
void test_beam_section_output_pure_bending(void **state);
void test_state_and_bytes(void **state);
void test_state_restart_bitwise(void **state);
/* test_fe_conservation.c */
void test_momentum_free_body_round_off(void **state);
/* test_fe_cantilever.c */
void test_cantilever_quads_timoshenko(void **state);
void test_cantilever_beam_linear(void **state);
void test_cantilever_beam_elastica(void **state);
void test_beam_supports_and_pressure(void **state);
/* test_fe_j2.c */
void test_j2_bar_plane_strain_tension(void **state);
void test_j2_beam_section_moment_curvature(void **state);
/* test_fe_dynamics.c */
void test_beam_first_mode_period(void **state);
void test_quad_first_mode_period(void **state);
void test_energy_bounded_ten_periods(void **state);
void test_rayleigh_damping_decay(void **state);

#endif
