# Case regression tests (label `case`): run `sphfsi` on a deck from cases/ at reduced resolution
# (the --set overrides below), then a check script in this folder reads the probes and the
# resolved deck and asserts a physical number against its reference. The full-resolution runs
# and their plots are recorded in cases/README.md.
#
# fsi_add_case_test(NAME DECK cases/x/x.yml CHECK check_x.py [SET k=v ...] [ARGS ...]
#                   [TIMEOUT s] [LABELS ...])
function(fsi_add_case_test name)
  cmake_parse_arguments(C "" "DECK;CHECK;TIMEOUT" "SET;ARGS;LABELS" ${ARGN})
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
  set_tests_properties(${name} PROPERTIES LABELS "case;${C_LABELS}" TIMEOUT ${C_TIMEOUT}
                       ENVIRONMENT "FSI_PYTHON=${FSI_PYTHON}")
endfunction()

file(GLOB FSI_CASE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${FSI_CASE_LISTS})
  include(${f})
endforeach()
