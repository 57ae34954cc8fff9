# firmware_app/geometry: the highlight geometry (library pl_geometry, no GL): beams through the
# windows, clipping, tessellation, the paper's method, the overlay and the fit of a room to a photo.
add_library(pl_geometry STATIC beam.cpp clip.cpp fit.cpp fit_points.cpp highlight.cpp overlay.cpp
  paper.cpp raster.cpp tessellate.cpp)
target_include_directories(pl_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_geometry PUBLIC pl_scene glm::glm PRIVATE pl_base pl_warnings)
