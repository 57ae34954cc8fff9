# base: what every layer uses and nothing else provides: logging (log.h), pi and degree
# conversions (units.h), the light and its direction (light.h), a window's key event
# (key_event.h). Depends on glm only.
add_library(pl_base STATIC log.cpp light.cpp)
target_include_directories(pl_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_base PUBLIC glm::glm PRIVATE pl_warnings)
