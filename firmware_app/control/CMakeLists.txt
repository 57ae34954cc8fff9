# firmware_app/control: the knob-to-sun controller, NOAA solar position, the scene light survey
# and the view that follows the patch (library pl_control).
add_library(pl_control STATIC controller.cpp solar.cpp scene_light.cpp view_follow.cpp)
target_include_directories(pl_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_control PUBLIC glm::glm pl_geometry pl_input PRIVATE pl_base pl_warnings)
