if(FSI_FUZZ)
  add_subdirectory(fuzz) # the fuzz build runs the fuzzer only
  return()
endif()

# Test registration. Unit tests are cmocka programs under tests/unit/<module>/ (label `unit`);
# case tests run `sphfsi` on a reduced-resolution deck and check a number (label `case`).
#
# fsi_add_unit_test(NAME SOURCES... LIBS...) builds tests/unit/<module>/<name>.c into a program.
function(fsi_add_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} PkgConfig::CMOCKA)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 120)
endfunction()

file(GLOB FSI_UNIT_DIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/CMakeLists.txt)
foreach(f ${FSI_UNIT_DIRS})
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(n ${d} NAME)
  add_subdirectory(${d} ${CMAKE_BINARY_DIR}/tests/unit/${n})
endforeach()

# The sources are standard C17 (issue 16): no GNU vector types or statement expressions in src/;
# the self-test writes each construct to a scratch directory and demands that it is found.
add_test(NAME standard_c COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_standard_c.cmake)
add_test(NAME standard_c_selftest COMMAND ${CMAKE_COMMAND}
         -DSELFTEST=${CMAKE_BINARY_DIR}/tests/standard_c_selftest
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_standard_c.cmake)
set_tests_properties(standard_c standard_c_selftest PROPERTIES LABELS unit TIMEOUT 60)

# The seed study's plate (cases/seed_study/plate_ul.yml): its first-mode velocity at the
# paper's large amplitude V_f = 0.05 (tests/cases/seed_study.cmake, tests/mpi)
set(_plate_vf005 "0.05 * 57.0266 * ((sin(1.875) + sinh(1.875)) * (cos(9.375 * x) - cosh(9.375 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.375 * x) - sinh(9.375 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
  add_subdirectory(cases)
endif()
add_subdirectory(restart)
add_subdirectory(mpi)

# Malformed decks: exit status 2, a file:line:col message naming the key, no output written.
# 84 sphfsi start-ups (check and run per deck): ~10 minutes under the sanitizers, so it runs in
# the Release pass only (label slow); the reader itself runs under ASan + UBSan in the fuzz pass,
# every one of these decks among its seeds.
add_test(NAME deck_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/run_bad_decks.sh
         $<TARGET_FILE:sphfsi> ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks ${CMAKE_BINARY_DIR}/tests/bad_decks)
set_tests_properties(deck_errors PROPERTIES LABELS "unit;deck;slow" TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# A full disk during output (a 1.5 MB tmpfs; needs root to mount, skipped otherwise): exit status
# 1 naming the file, every listed snapshot and the latest checkpoint readable, no temporary file.
add_test(NAME full_disk COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_full_disk.py
         $<TARGET_FILE:sphfsi> ${CMAKE_BINARY_DIR}/tests/full_disk
         ${PROJECT_SOURCE_DIR}/cases/perturbed_bar/perturbed_bar.yml 1500
         --set output.checkpoint_steps=500)
set_tests_properties(full_disk PROPERTIES LABELS "unit;io" TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# ParaView reads the XDMF index as a time series (only where pvbatch is installed: Debian's
# paraview + python3-paraview packages; scripts/setup.sh does not install them).
find_program(FSI_PVBATCH pvbatch)
if(FSI_PVBATCH)
  add_test(NAME xdmf_paraview
           COMMAND sh -c "rm -rf '${CMAKE_BINARY_DIR}/tests/xdmf_paraview' && \
'$<TARGET_FILE:sphfsi>' run '${PROJECT_SOURCE_DIR}/cases/perturbed_bar/perturbed_bar.yml' \
--out '${CMAKE_BINARY_DIR}/tests/xdmf_paraview' --quiet && \
'${FSI_PVBATCH}' --force-offscreen-rendering '${PROJECT_SOURCE_DIR}/tools/pv_open.py' \
'${CMAKE_BINARY_DIR}/tests/xdmf_paraview/snapshot.xdmf' 1000 11")
  set_tests_properties(xdmf_paraview PROPERTIES LABELS "unit;io" TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
