# SPDX-License-Identifier: MIT
# core/rcb + core/halo on 1, 2 and 4 ranks (label `mpi`; mpirun --oversubscribe on 2 cores).
fsi_add_unit_test(test_halo SOURCES test_halo.c LIBS fsi_core MPI::MPI_C)
set(halo_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(FSI_SANITIZE)
  list(APPEND halo_env
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:fast_unwind_on_malloc=0"
    "OMPI_MCA_mca_base_component_disable_dlclose=1")
endif()
set_tests_properties(test_halo PROPERTIES ENVIRONMENT "${halo_env}")
foreach(np 2 4)
  add_test(NAME mpi_halo_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:test_halo>)
  set_tests_properties(mpi_halo_np${np} PROPERTIES LABELS "mpi;unit" TIMEOUT 120
                       ENVIRONMENT "${halo_env}")
endforeach()
# core/decomp (the fluid's dynamic decomposition): tree, migration, ghosts on 1, 2, 3 and 4 ranks
fsi_add_unit_test(test_decomp SOURCES test_decomp.c LIBS fsi_core MPI::MPI_C)
set_tests_properties(test_decomp PROPERTIES ENVIRONMENT "${halo_env}")
foreach(np 2 3 4)
  add_test(NAME mpi_decomp_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:test_decomp>)
  set_tests_properties(mpi_decomp_np${np} PROPERTIES LABELS "mpi;unit" TIMEOUT 120
                       ENVIRONMENT "${halo_env}")
endforeach()

# the checked MPI wrappers (core/comm.h): results and the error path on 1, 2 and 3 ranks
fsi_add_unit_test(test_comm SOURCES test_comm.c LIBS fsi_core MPI::MPI_C)
set_tests_properties(test_comm PROPERTIES ENVIRONMENT "${halo_env}")
foreach(np 2 3)
  add_test(NAME mpi_comm_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:test_comm>)
  set_tests_properties(mpi_comm_np${np} PROPERTIES LABELS "mpi;unit" TIMEOUT 120
                       ENVIRONMENT "${halo_env}")
endforeach()
