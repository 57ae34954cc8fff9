# platform/display: the display seam (display.h) and its backends. headless (EGL surfaceless or
# EGL device + FBO) is always built; X11 when libX11 is found; KMS/GBM (kms.cmake) when libgbm and libdrm are found.
add_library(pl_display STATIC display.cpp egl_context.cpp display_headless.cpp drm_list.cpp)
target_link_libraries(pl_display PUBLIC PkgConfig::EGL PkgConfig::GLESV2 pl_base PRIVATE pl_warnings)
target_include_directories(pl_display PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

include(${CMAKE_CURRENT_SOURCE_DIR}/kms.cmake)

if(X11_FOUND)
  target_sources(pl_display PRIVATE display_x11.cpp)
  target_link_libraries(pl_display PRIVATE PkgConfig::X11)
  target_compile_definitions(pl_display PRIVATE PANOLIGHT_HAVE_X11_BACKEND=1)
endif()
