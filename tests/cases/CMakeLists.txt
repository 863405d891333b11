# Case regression tests (label `case`): run `sphfsi` on a deck from cases/ at reduced resolution
# (the --set overrides below), then a check script in this folder reads the probes and the
# resolved deck and asserts a physical number against its reference. The full-resolution runs
# and their plots are recorded in cases/README.md.
#
# fsi_add_case_test(NAME DECK cases/x/x.yml CHECK check_x.py [SET k=v ...] [ARGS ...]
#                   [TIMEOUT s] [LABELS ...] [NP ranks])
function(fsi_add_case_test name)
  cmake_parse_arguments(C "" "DECK;CHECK;TIMEOUT;NP" "SET;ARGS;LABELS" ${ARGN})
  if(NOT C_TIMEOUT)
    set(C_TIMEOUT 600)
  endif()
  set(sets)
  foreach(s ${C_SET})
    list(APPEND sets --set ${s})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:sphfsi>
                   ${CMAKE_BINARY_DIR}/tests/cases/${name} ${PROJECT_SOURCE_DIR}/${C_DECK}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${C_CHECK} ${sets} -- ${C_ARGS})
  set(env "FSI_PYTHON=${FSI_PYTHON}")
  if(C_NP) # on C_NP ranks (label mpi: the Release pass)
    list(APPEND env "FSI_NP=${C_NP}" "FSI_MPIRUN=${MPIEXEC_EXECUTABLE}" "OMPI_ALLOW_RUN_AS_ROOT=1"
         "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_mpi_yield_when_idle=1")
    list(APPEND C_LABELS mpi)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "case;${C_LABELS}" TIMEOUT ${C_TIMEOUT}
                       ENVIRONMENT "${env}")
  if(C_NP)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
  fsi_manifest_add(${name} case ${C_DECK} SET ${C_SET}) # the run manifest (tests/CMakeLists.txt)
endfunction()

# fsi_add_capped_run(NAME DECK d.yml SET k=v ...): no test; a run for tools/compare_runs.sh only
# (the run manifest, kind capped), for a deck that no test of the default tier runs and for the
# bench decks, cut short with solver.end_time (capped.cmake).
function(fsi_add_capped_run name)
  cmake_parse_arguments(C "" "DECK" "SET" ${ARGN})
  fsi_manifest_add(${name} capped ${C_DECK} SET ${C_SET} LABELS capped)
endfunction()

# caselib's signal operations (centred_average, impulse), which the checks apply alike to the
# probes and to reference series: their self-test
add_test(NAME caselib_selftest COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_caselib.py)
set_tests_properties(caselib_selftest PROPERTIES LABELS unit TIMEOUT 60)

file(GLOB FSI_CASE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${FSI_CASE_LISTS})
  include(${f})
endforeach()

# Test tiers (scripts/test.sh). Label `long`: case tests whose run is long (55-200 s each in
# Release on this 2-core machine); scripts/test.sh leaves them out of its CI tier (which must fit
# 30 minutes on a slow day) and runs them with --full. A shorter test of the same case runs in the
# CI tier for most: elastic_gate_2d for elastic_gate_2d_full, hydrostatic_plate_2d_pinball_short
# for its full twin, elastic_gate_2d_mri_short for the MRIStep run, mpi_column_plate_3d for the 3D
# column's run, seed_fig3_bar_traction_ul for plain UL's departure, hydrostatic_plate_2d_dry_reduced
# (8 particles through the plate) for the 16-particle hydrostatic_plate_2d_dry, csm3 (to 0.8 s)
# for csm3_full, elastica (a/H = 10) for elastica_20, plate_period_10_030_3d_h6 for the 3D plate at
# 10 particles through, column_plate_3d_pinball_short for column_plate_3d_pinball; the 3D gate's
# two methods (elastic_gate_3d_methods, 10 minutes) has no shorter twin, the 2D gate's rank and
# restart tests with pinball standing for the method. Asserted in --full only: the
# strip's 10x at the end (seed_fig3_bar_traction_ul_strip), corrected-gradient UL within 2 % on the
# 3D bar (seed_fig3_bar_traction_ul_corrected), the 3D cantilever's large deflection
# (cantilever_3d), the pinball plate's compliance and the 3D column's invariants over its whole run.
# Label `asan`: the short case tests, one or more per module, that the sanitizer pass runs with
# the unit tests in the CI tier.
set_property(TEST cantilever_3d seed_fig3_bar_traction_ul_strip column_plate_3d
             elastic_gate_2d_full hydrostatic_plate_2d_pinball elastic_gate_2d_mri
             seed_fig3_bar_traction_ul_corrected APPEND PROPERTY LABELS long)
# (30-50 s each under the sanitizers here; --full runs every test but `slow` there)
set_property(TEST contact_bar_wall free_body hydrostatic_tank_2d hydrostatic_plate_2d_short
             hydrostatic_plate_2d_pinball_short seed_fig10_plate_large_ul
             APPEND PROPERTY LABELS asan)

fsi_manifest_flush() # the run manifest's lines of these tests, with their labels as set above
