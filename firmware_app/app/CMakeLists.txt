# firmware_app/app: the run loop, its renderer adapter and the trace (library pl_app).
# The cmd_*.cpp files are compiled into the panolight executable (firmware_app/CMakeLists.txt).
add_library(pl_app STATIC run_loop.cpp player.cpp run_view.cpp frame_renderer.cpp trace.cpp install_paths.cpp)
target_link_libraries(pl_app PUBLIC pl_render pl_display pl_input pl_control pl_config pl_geometry pl_base
  PRIVATE pl_warnings)
target_include_directories(pl_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The bundled room: the installed copy beside the executable, else the source tree's
# (install_paths.cpp; no install prefix is compiled in: the .deb is /usr whatever the prefix).
# On that file alone: a source path on every compile line of pl_app would make each clone in a
# new folder miss the compiler cache for all of it (docs/ci.md).
set_source_files_properties(install_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "PANOLIGHT_SOURCE_SCENE=\"${CMAKE_SOURCE_DIR}/content/brick_room/scene.toml\"")
if(SYSTEMD_FOUND)
  target_link_libraries(pl_app PRIVATE PkgConfig::SYSTEMD)
  target_compile_definitions(pl_app PRIVATE PANOLIGHT_HAVE_SYSTEMD=1)
endif()
