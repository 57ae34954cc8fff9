# firmware_app/config: the config file loader (library pl_config): config.toml into the typed
# settings of each layer.
add_library(pl_config STATIC config.cpp)
target_include_directories(pl_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_config PUBLIC pl_control pl_input PRIVATE tomlplusplus::tomlplusplus pl_base pl_warnings)
