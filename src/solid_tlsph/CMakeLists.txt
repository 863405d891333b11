file(GLOB FSI_TL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_solid_tlsph STATIC ${FSI_TL_SOURCES})
target_include_directories(fsi_solid_tlsph PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_solid_tlsph PUBLIC fsi_materials fsi_core)
