file(GLOB FSI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_core STATIC ${FSI_CORE_SOURCES})
target_include_directories(fsi_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_core PUBLIC PkgConfig::MUPARSER ${MATH_LIB} MPI::MPI_C)
