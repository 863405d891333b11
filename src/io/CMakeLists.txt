file(GLOB FSI_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_io STATIC ${FSI_IO_SOURCES})
target_include_directories(fsi_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fsi_io PRIVATE ${HDF5_INCLUDE_DIRS})
# PUBLIC: checkpoint.h and snapshot.h include <mpi.h> and core/ headers; <yaml.h> (params_impl.h)
# and <hdf5.h> (h5util.h) are included inside io/ only
target_link_libraries(fsi_io PUBLIC fsi_core MPI::MPI_C PRIVATE PkgConfig::YAML ${HDF5_C_LIBRARIES})
target_compile_definitions(fsi_io PRIVATE ${HDF5_DEFINITIONS})
