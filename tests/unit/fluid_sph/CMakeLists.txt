# SPDX-License-Identifier: MIT
# fluid_sph: WCSPH fluid with Adami walls. Until the top-level CMakeLists adds src/fluid_sph,
# the library is built from here (the guard skips this once it is added there).
if(NOT TARGET fsi_fluid_sph)
  add_subdirectory(${PROJECT_SOURCE_DIR}/src/fluid_sph ${CMAKE_BINARY_DIR}/src/fluid_sph)
endif()
fsi_add_unit_test(test_fluid_sph SOURCES test_fluid_sph.c LIBS fsi_fluid_sph)
target_compile_options(test_fluid_sph PRIVATE -fopenmp-simd) # wcsph_pair.h's omp simd loops
