# SPDX-License-Identifier: MIT
# Explicit total-Lagrangian finite elements (solid_fe/fe.h): continuum quadrilaterals and
# triangles, co-rotational beams, structured meshes and the Gmsh MSH 4.1 reader.
file(GLOB FSI_FE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(fsi_solid_fe STATIC ${FSI_FE_SOURCES})
target_include_directories(fsi_solid_fe PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_solid_fe PUBLIC fsi_materials fsi_core)
