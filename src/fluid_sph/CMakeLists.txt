file(GLOB FSI_FL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_fluid_sph STATIC ${FSI_FL_SOURCES})
target_include_directories(fsi_fluid_sph PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_fluid_sph PUBLIC fsi_core MPI::MPI_C) # wcsph.h includes <mpi.h>
# the component loops of the pair terms are `omp simd` loops (wcsph_pair.h): vectorised by the
# compiler, no OpenMP runtime
target_compile_options(fsi_fluid_sph PRIVATE -fopenmp-simd)
# a hint the optimiser cannot follow (clang at -O1 under the sanitizers of the fuzz build) is
# not an error: the loops stay correct scalar loops
if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  target_compile_options(fsi_fluid_sph PRIVATE -Wno-pass-failed)
endif()
