file(GLOB FSI_CT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_contact STATIC ${FSI_CT_SOURCES})
target_include_directories(fsi_contact PUBLIC ${PROJECT_SOURCE_DIR}/src)
# PUBLIC: contact.h includes <mpi.h> and core/ headers; the SUNDIALS headers only contact_impl.h
# and the .c files
target_link_libraries(fsi_contact PUBLIC fsi_core MPI::MPI_C
                      PRIVATE SUNDIALS::sunlinsolpcg_shared SUNDIALS::nvecserial_shared
                              SUNDIALS::nvecparallel_shared)
