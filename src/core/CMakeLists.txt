file(GLOB FSI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_core STATIC ${FSI_CORE_SOURCES})
target_include_directories(fsi_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# PUBLIC: its headers include <mpi.h> (comm.h, decomp.h, halo.h) and call libm inline (kernel.h,
# tensor.h); only expr.c includes muparser's <muParserDLL.h>
target_link_libraries(fsi_core PUBLIC ${MATH_LIB} MPI::MPI_C PRIVATE PkgConfig::MUPARSER)
