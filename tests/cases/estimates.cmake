# `sphfsi check`'s estimates against the runs they estimate (issue: one body interface, item 5):
# run time within 30 % (the coupled gate is sub-stepped: each timed step a fluid step with its
# solid substeps), and the memory's growth per particle within 25 % of the resident set's
# between two resolutions (dam break at a/80 and a/160). RUN_SERIAL: the timing of check and of
# the run must see the same machine.
set(_gate_sets --set bodies.0.spacing=0.0025 --set bodies.1.spacing=0.0025
    "--set" "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
    "--set" "bodies.1.geometry.0.box.max=[0.5075,0.2]" --set solver.end_time=0.05
    --set output.snapshot_interval=0)
add_test(NAME check_estimates_gate
         COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_estimate.py $<TARGET_FILE:sphfsi>
                 ${CMAKE_BINARY_DIR}/tests/cases/check_estimates_gate --
                 ${PROJECT_SOURCE_DIR}/cases/elastic_gate/elastic_gate.yml ${_gate_sets})
add_test(NAME check_estimates_dam_break
         COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_estimate.py $<TARGET_FILE:sphfsi>
                 ${CMAKE_BINARY_DIR}/tests/cases/check_estimates_dam_break --
                 ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/dam_break_2d.yml
                 --set solver.end_time=0.05 --set bodies.0.spacing=0.0125
                 --set bodies.1.spacing=0.0125 --refine bodies.0.spacing=0.00625
                 --refine bodies.1.spacing=0.00625)
set_tests_properties(check_estimates_gate check_estimates_dam_break PROPERTIES
                     LABELS "case;check" TIMEOUT 600 RUN_SERIAL TRUE
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# `sphfsi check` warns of a TLSPH body thinner than the validated 10 particles (issue 22): the
# reduced gate (2 particles through its 5 mm at dp 2.5 mm) warns, the oscillating plate (10
# through H) does not.
add_test(NAME check_warns_thin_gate
         COMMAND $<TARGET_FILE:sphfsi> check ${PROJECT_SOURCE_DIR}/cases/elastic_gate/elastic_gate.yml
                 --set bodies.0.spacing=0.0025 --set bodies.1.spacing=0.0025
                 --set bodies.2.spacing=0.0025
                 "--set" "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
                 "--set" "bodies.1.geometry.0.box.max=[0.5075,0.2]")
set_tests_properties(check_warns_thin_gate PROPERTIES LABELS "check" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "warning: body 'gate' has 2 particles through its smallest extent"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME check_no_warning_plate
         COMMAND $<TARGET_FILE:sphfsi> check
                 ${PROJECT_SOURCE_DIR}/cases/oscillating_plate/oscillating_plate.yml)
set_tests_properties(check_no_warning_plate PROPERTIES LABELS "check" TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "warning: body" PASS_REGULAR_EXPRESSION "run time estimate"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
