file(GLOB FSI_CP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_coupling STATIC ${FSI_CP_SOURCES})
target_include_directories(fsi_coupling PUBLIC ${PROJECT_SOURCE_DIR}/src)
# PUBLIC: coupling.h includes <mpi.h> and core/ headers; contact/contact.h only coupling.c (the
# header names struct fsi_contact_stats without its definition)
target_link_libraries(fsi_coupling PUBLIC fsi_core MPI::MPI_C PRIVATE fsi_contact)
