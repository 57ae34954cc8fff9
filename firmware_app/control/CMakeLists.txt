# firmware_app/control: the knob-to-sun controller and NOAA solar position (pl_control), and the
# config file loader (pl_config, sources in ../app because the config belongs to the program).
add_library(pl_control STATIC controller.cpp solar.cpp scene_light.cpp view_follow.cpp)
target_link_libraries(pl_control PUBLIC glm::glm pl_geometry PRIVATE pl_log pl_warnings)

add_library(pl_config STATIC ${CMAKE_CURRENT_SOURCE_DIR}/../app/config.cpp)
target_link_libraries(pl_config PUBLIC pl_control PRIVATE tomlplusplus::tomlplusplus pl_log pl_warnings)

# The panolight executable (firmware_app/CMakeLists.txt) links pl_config for check-config and run.

# The default config. With the usual prefix /usr, GNUInstallDirs maps sysconfdir to /etc.
include(GNUInstallDirs)
install(FILES ${CMAKE_SOURCE_DIR}/content/panolight.toml
        DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/panolight)
