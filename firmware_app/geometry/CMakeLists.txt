# pl_geometry: the scene loader and the highlight geometry (no GL). Also compiles firmware_app/scene.
file(GLOB PL_GEOMETRY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/../scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pl_geometry STATIC ${PL_GEOMETRY_SOURCES})
target_link_libraries(pl_geometry PUBLIC glm::glm PRIVATE tomlplusplus::tomlplusplus pl_log pl_warnings)
