# firmware_app/control: the knob-to-sun controller and NOAA solar position (pl_control), and the
# config file loader (pl_config, sources in ../app because the config belongs to the program).
add_library(pl_control STATIC controller.cpp solar.cpp scene_light.cpp view_follow.cpp)
target_link_libraries(pl_control PUBLIC glm::glm pl_geometry PRIVATE pl_log pl_warnings)

add_library(pl_config STATIC ${CMAKE_CURRENT_SOURCE_DIR}/../app/config.cpp)
target_link_libraries(pl_config PUBLIC pl_control PRIVATE pl_input tomlplusplus::tomlplusplus pl_log pl_warnings)

# The panolight executable (firmware_app/CMakeLists.txt) links pl_config for check-config and run.

# The default config is installed by platform/deploy (its path follows the install's prefix).
