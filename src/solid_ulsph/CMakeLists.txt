file(GLOB FSI_UL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_solid_ulsph STATIC ${FSI_UL_SOURCES})
target_include_directories(fsi_solid_ulsph PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_solid_ulsph PUBLIC fsi_materials fsi_core MPI::MPI_C) # ulsph.h: <mpi.h>
