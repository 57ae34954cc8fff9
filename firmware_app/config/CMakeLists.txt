# firmware_app/config: the config file loader (library pl_config): config.toml into the typed
# settings of each layer; the command-line overrides put over it, and the pure plan of what a
# reload (SIGHUP) changes from the running config and the fresh one (reload_plan.cpp), tested
# with no GL, display or input.
add_library(pl_config STATIC config.cpp reload_plan.cpp)
target_include_directories(pl_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_config PUBLIC pl_control pl_input PRIVATE tomlplusplus::tomlplusplus pl_base pl_warnings)
