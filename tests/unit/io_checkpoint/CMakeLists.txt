# SPDX-License-Identifier: MIT
# io/checkpoint: exact-restart files (round trip bit for bit, refusals, atomic writes).
fsi_add_unit_test(test_checkpoint SOURCES test_checkpoint.c LIBS fsi_io MPI::MPI_C)
set(checkpoint_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(FSI_SANITIZE)
  list(APPEND checkpoint_env
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:fast_unwind_on_malloc=0"
    "OMPI_MCA_mca_base_component_disable_dlclose=1")
endif()
set_tests_properties(test_checkpoint PROPERTIES ENVIRONMENT "${checkpoint_env}")
# on 3 ranks: another rank count both ways (one rank's file read on three, three ranks' on one)
add_test(NAME mpi_checkpoint_np3
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:test_checkpoint>)
set_tests_properties(mpi_checkpoint_np3 PROPERTIES LABELS "mpi;unit" TIMEOUT 120
                     ENVIRONMENT "${checkpoint_env}")
