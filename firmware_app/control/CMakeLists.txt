# firmware_app/control: the knob-to-sun controller, NOAA solar position, the scene light survey
# and the view that follows the patch (library pl_control).
add_library(pl_control STATIC controller.cpp solar.cpp scene_light.cpp view_follow.cpp)
target_link_libraries(pl_control PUBLIC glm::glm pl_geometry PRIVATE pl_base pl_warnings)
