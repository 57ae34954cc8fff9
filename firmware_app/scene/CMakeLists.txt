# firmware_app/scene: the room as plain data (library pl_scene): the scene file loader, the
# panorama's projection and frame, the box's faces, and the TOML checking kit the loaders share.
# No GL, no geometry beyond the box itself.
add_library(pl_scene STATIC scene.cpp projection.cpp toml_kit.cpp)
target_include_directories(pl_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_scene PUBLIC pl_base glm::glm tomlplusplus::tomlplusplus PRIVATE pl_warnings)
