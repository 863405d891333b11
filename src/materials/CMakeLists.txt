file(GLOB FSI_MAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_materials STATIC ${FSI_MAT_SOURCES})
target_include_directories(fsi_materials PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_materials PUBLIC fsi_core)
