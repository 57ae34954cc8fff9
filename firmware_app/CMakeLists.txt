# The panolight program. Command files (app/cmd_*.cpp) are added by each area's CMakeLists
# with target_sources(panolight ...) so that their static registrations are linked in.
add_executable(panolight main.cpp)
target_compile_definitions(panolight PRIVATE PANOLIGHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(panolight PRIVATE pl_warnings CLI11::CLI11 pl_log)
file(GLOB PANOLIGHT_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/cmd_*.cpp)
target_sources(panolight PRIVATE ${PANOLIGHT_COMMAND_SOURCES})
foreach(lib pl_geometry pl_control pl_config pl_input pl_display pl_render pl_app)
  if(TARGET ${lib})
    target_link_libraries(panolight PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS panolight RUNTIME DESTINATION bin)
