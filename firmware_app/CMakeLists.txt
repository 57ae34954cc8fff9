# The panolight program: main.cpp and every subcommand file, app/cmd_*.cpp, found by a glob
# (CONFIGURE_DEPENDS: a new cmd_*.cpp is picked up at the next build). They are compiled into
# the executable itself, not a library, so that their static registrations are linked in.
add_executable(panolight main.cpp)
target_compile_definitions(panolight PRIVATE PANOLIGHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(panolight PRIVATE pl_warnings CLI11::CLI11 pl_base)
file(GLOB PANOLIGHT_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/cmd_*.cpp)
target_sources(panolight PRIVATE ${PANOLIGHT_COMMAND_SOURCES})
target_link_libraries(panolight PRIVATE pl_geometry pl_control pl_config pl_input pl_display pl_render pl_app)
install(TARGETS panolight RUNTIME DESTINATION bin)
