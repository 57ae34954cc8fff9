# firmware_app/control: the knob-to-sun controller and NOAA solar position (pl_control), and the
# config file loader (pl_config, sources in ../app because the config belongs to the program).
add_library(pl_control STATIC controller.cpp solar.cpp)
target_link_libraries(pl_control PUBLIC glm::glm PRIVATE pl_log pl_warnings)

add_library(pl_config STATIC ${CMAKE_CURRENT_SOURCE_DIR}/../app/config.cpp)
target_link_libraries(pl_config PUBLIC pl_control PRIVATE tomlplusplus::tomlplusplus pl_log pl_warnings)

# `panolight check-config` (app/cmd_check_config.cpp, globbed into the executable) needs
# pl_config; the executable is defined later, so link it once the whole tree is read.
function(pl_config_link_into_panolight)
  if(TARGET panolight)
    target_link_libraries(panolight PRIVATE pl_config)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL pl_config_link_into_panolight)

# The default config. With the usual prefix /usr, GNUInstallDirs maps sysconfdir to /etc.
include(GNUInstallDirs)
install(FILES ${CMAKE_SOURCE_DIR}/content/panolight.toml
        DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/panolight)
