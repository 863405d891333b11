if(FSI_FUZZ)
  add_subdirectory(fuzz) # the fuzz build runs the fuzzer only
  return()
endif()

# Test registration. Unit tests are cmocka programs under tests/unit/<module>/ (label `unit`);
# case tests run `sphfsi` on a reduced-resolution deck and check a number (label `case`).
#
# fsi_add_unit_test(NAME SOURCES... LIBS...) builds tests/unit/<module>/<name>.c into a program,
# linked with the shared helpers of tests/unit/testutil.h (library fsi_testutil). tests/README.md
# says how to add one.
add_library(fsi_testutil STATIC ${CMAKE_CURRENT_SOURCE_DIR}/unit/testutil.c)
target_include_directories(fsi_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_link_libraries(fsi_testutil PUBLIC fsi_core PkgConfig::CMOCKA)
function(fsi_add_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} fsi_testutil PkgConfig::CMOCKA)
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

# The run manifest (tools/compare_runs.sh): every sphfsi run that a case, restart or MPI test
# makes of a shipped deck is also one line of ${FSI_RUN_MANIFEST}, written at configure time from
# the same SET lists the tests use, so that the restructuring guard runs exactly these command
# lines without a copy of them. Tab-separated, one run a line:
#   name  kind  labels  deck  set...
# name: the test's name; kind: case | restart | mpi (the test's one-rank, uninterrupted run) |
# regression (tests/regression) | capped (no test: a deck no default-tier test runs, or a bench
# deck, cut short; capped.cmake);
# labels: the test's LABELS as ctest has them, comma-separated ("-" if none); deck: relative to
# the repository; then each --set value in its own field (values hold no tab).
# fsi_manifest_add(NAME KIND DECK [SET ...]) queues a test of the current directory; its labels
# are read when fsi_manifest_flush() is called at the end of that directory (after every
# set_property appending `long` or `asan`); a test-less row (kind capped) takes LABELS itself.
set(FSI_RUN_MANIFEST ${CMAKE_BINARY_DIR}/tests/case_runs.tsv)
file(WRITE ${FSI_RUN_MANIFEST} "# name\tkind\tlabels\tdeck\tset... (tests/CMakeLists.txt, tools/compare_runs.sh)\n")
function(fsi_manifest_add name kind deck)
  cmake_parse_arguments(M "" "" "SET;LABELS" ${ARGN})
  list(JOIN M_SET "\t" sets)
  if(NOT sets STREQUAL "")
    set(sets "\t${sets}")
  endif()
  if(kind STREQUAL "capped")
    list(JOIN M_LABELS "," labs)
    if(labs STREQUAL "")
      set(labs "-")
    endif()
    file(APPEND ${FSI_RUN_MANIFEST} "${name}\t${kind}\t${labs}\t${deck}${sets}\n")
  else()
    set_property(DIRECTORY APPEND PROPERTY FSI_MANIFEST_QUEUE ${name})
    set_property(DIRECTORY PROPERTY FSI_MANIFEST_KIND_${name} "${kind}")
    set_property(DIRECTORY PROPERTY FSI_MANIFEST_DECK_${name} "${deck}")
    set_property(DIRECTORY PROPERTY FSI_MANIFEST_SETS_${name} "${sets}")
  endif()
endfunction()
function(fsi_manifest_flush)
  get_property(names DIRECTORY PROPERTY FSI_MANIFEST_QUEUE)
  foreach(name ${names})
    get_property(kind DIRECTORY PROPERTY FSI_MANIFEST_KIND_${name})
    get_property(deck DIRECTORY PROPERTY FSI_MANIFEST_DECK_${name})
    get_property(sets DIRECTORY PROPERTY FSI_MANIFEST_SETS_${name})
    get_test_property(${name} LABELS labs)
    list(REMOVE_ITEM labs "")
    list(JOIN labs "," labs)
    if(labs STREQUAL "")
      set(labs "-")
    endif()
    file(APPEND ${FSI_RUN_MANIFEST} "${name}\t${kind}\t${labs}\t${deck}${sets}\n")
  endforeach()
  set_property(DIRECTORY PROPERTY FSI_MANIFEST_QUEUE "")
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
  add_subdirectory(cases)
endif()
add_subdirectory(restart)
add_subdirectory(mpi)
add_subdirectory(regression)

# Malformed decks: exit status 2, a file:line:col message naming the key, no output written.
# 138 sphfsi start-ups (check and run per deck, and two more): ~12 minutes under the sanitizers,
# so it runs in the Release pass only (label slow); the reader itself runs under ASan + UBSan in
# the fuzz pass, every one of these decks among its seeds.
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

# The run folder belongs to one run (app/outdir.h): a finished run's folder refused without
# --overwrite, which keeps a user's files and leaves no stale snapshot; a folder in use refused
# naming its holder, taken once the holder is killed (a few seconds).
add_test(NAME run_folder COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_outdir.py
         $<TARGET_FILE:sphfsi> ${CMAKE_BINARY_DIR}/tests/run_folder)
set_tests_properties(run_folder PROPERTIES LABELS "unit;io" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The run summary (OUT/summary.json, app/summary.c) against docs/summary.schema.json (python3-
# jsonschema) and the run: a finished FE run (its mesh's SHA-256, each probe column's extremes
# equal to the CSV's), a blown-up one (not complete, the failure named, non-finite as null), a
# coupled one on 2 ranks (counts summed, invariants). A few seconds; label slow keeps its mpirun
# out of the sanitizer pass (every case run there writes a summary).
add_test(NAME run_summary COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_summary.py
         $<TARGET_FILE:sphfsi> ${CMAKE_BINARY_DIR}/tests/run_summary ${MPIEXEC_EXECUTABLE})
set_tests_properties(run_summary PROPERTIES LABELS "unit;io;mpi;slow" TIMEOUT 300 RUN_SERIAL TRUE
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# The docs give every test they name its true label (tests/docs/check_doc_labels.py: a test
# named in a Markdown file with "label X" beside it carries X). Under a second.
add_test(NAME doc_labels COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_labels.py
         ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} --ctest ${CMAKE_CTEST_COMMAND})
set_tests_properties(doc_labels PROPERTIES LABELS "unit")

# ParaView reads the XDMF index as a time series: pvbatch (Debian's paraview, with
# python3-paraview for paraview.simple; scripts/setup.sh installs both) opens it headless, no
# display needed (--force-offscreen-rendering; tools/pv_open.py renders nothing). Always defined:
# without pvbatch on PATH the test fails, it does not vanish. Label slow: the Release pass runs it
# (7.6 s); under the sanitizers it took 70 s for little (pvbatch is not instrumented; the
# snapshot and XDMF writers run there in test_snapshot and test_snapshot_xdmf).
add_test(NAME xdmf_paraview
         COMMAND sh -c "command -v pvbatch >/dev/null || { echo 'xdmf_paraview: pvbatch not found: \
install Debian paraview and python3-paraview (scripts/setup.sh does)' >&2; exit 1; } && \
rm -rf '${CMAKE_BINARY_DIR}/tests/xdmf_paraview' && \
'$<TARGET_FILE:sphfsi>' run '${PROJECT_SOURCE_DIR}/cases/perturbed_bar/perturbed_bar.yml' \
--out '${CMAKE_BINARY_DIR}/tests/xdmf_paraview' --quiet && \
pvbatch --force-offscreen-rendering '${PROJECT_SOURCE_DIR}/tools/pv_open.py' \
'${CMAKE_BINARY_DIR}/tests/xdmf_paraview/snapshot.xdmf' 1000 11")
set_tests_properties(xdmf_paraview PROPERTIES LABELS "unit;io;slow" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# ParaView draws the cells of meshed sets: test_snapshot's meshed output (tests/snapshot_out/mesh,
# one rank: a set of 2 quadrilaterals, one of a triangle and 2 polylines in a Mixed topology, one
# of 2 polylines, and a particle set of 3) read by Xdmf3ReaderS and Xdmf3ReaderT, each set with
# its number of cells, its VTK cell types and its cell arrays. Label slow, as xdmf_paraview.
add_test(NAME xdmf_paraview_cells
         COMMAND sh -c "command -v pvbatch >/dev/null || { echo 'xdmf_paraview_cells: pvbatch not \
found: install Debian paraview and python3-paraview (scripts/setup.sh does)' >&2; exit 1; } && \
pvbatch --force-offscreen-rendering '${PROJECT_SOURCE_DIR}/tools/pv_open.py' \
'${CMAKE_BINARY_DIR}/tests/snapshot_out/mesh/mesh.xdmf' 16 2 \
shell=2:quad:thickness,stress,normal frame=3:triangle+polyline:stress,axial_force \
beam=2:polyline:bending_moment plate=3:vertex")
set_tests_properties(xdmf_paraview_cells PROPERTIES LABELS "unit;io;slow" TIMEOUT 300
                     DEPENDS test_snapshot FIXTURES_REQUIRED snapshot_out)

# ParaView draws a finite-element body of a run: the demo's FE gate (scripts/demo.sh --fe,
# reduced: fluid dp 2.5 mm, 0.01 s, 3 snapshots), its 80 beams as polylines with their section
# forces, beside the fluid's and the walls' points. Label slow, as xdmf_paraview.
add_test(NAME xdmf_paraview_fe
         COMMAND sh -c "command -v pvbatch >/dev/null || { echo 'xdmf_paraview_fe: pvbatch not \
found: install Debian paraview and python3-paraview (scripts/setup.sh does)' >&2; exit 1; } && \
rm -rf '${CMAKE_BINARY_DIR}/tests/xdmf_paraview_fe' && \
'$<TARGET_FILE:sphfsi>' run '${PROJECT_SOURCE_DIR}/cases/elastic_gate/elastic_gate_fe_beam.yml' \
--out '${CMAKE_BINARY_DIR}/tests/xdmf_paraview_fe' --quiet --set solver.end_time=0.01 \
--set output.snapshot_interval=0.005 --set bodies.0.spacing=0.0025 --set bodies.1.spacing=0.0025 \
--set 'bodies.1.geometry.0.box.min=[-0.0075,-0.0075]' \
--set 'bodies.1.geometry.0.box.max=[0.5075,0.2]' && \
pvbatch --force-offscreen-rendering '${PROJECT_SOURCE_DIR}/tools/pv_open.py' \
'${CMAKE_BINARY_DIR}/tests/xdmf_paraview_fe/snapshot.xdmf' 3911 3 water=2240:vertex \
tank=1590:vertex gate=80:polyline:axial_force,bending_moment,shear_force,stress_top,stress_bottom")
set_tests_properties(xdmf_paraview_fe PROPERTIES LABELS "unit;io;fe;slow" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
