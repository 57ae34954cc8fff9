# firmware_app/app: the run loop, its renderer adapter and the trace (library pl_app).
# The cmd_*.cpp files are compiled into the panolight executable (firmware_app/CMakeLists.txt).
include(GNUInstallDirs)
add_library(pl_app STATIC run_loop.cpp frame_renderer.cpp trace.cpp)
target_link_libraries(pl_app PUBLIC pl_render pl_display pl_input pl_control pl_config pl_geometry pl_log
  PRIVATE pl_warnings)
# The bundled room: the source tree's copy in a build tree, the installed copy otherwise.
target_compile_definitions(pl_app PRIVATE
  PANOLIGHT_SOURCE_SCENE="${CMAKE_SOURCE_DIR}/content/brick_room/scene.toml"
  PANOLIGHT_INSTALLED_SCENE="${CMAKE_INSTALL_FULL_DATADIR}/panolight/brick_room/scene.toml")
if(SYSTEMD_FOUND)
  target_link_libraries(pl_app PRIVATE PkgConfig::SYSTEMD)
  target_compile_definitions(pl_app PRIVATE PANOLIGHT_HAVE_SYSTEMD=1)
endif()
