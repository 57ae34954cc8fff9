# kms.cmake: the KMS/GBM fullscreen backend. Included by platform/display/CMakeLists.txt after it
# defines pl_display; tests/kms includes it too when pl_display does not exist (yet), for the
# pure library alone.
#
# pl_kms_logic: device / connector / mode / CRTC / plane choice, the flip state machine and the
# hotplug decisions, all pure C++ (no libdrm), and the hotplug watcher (epoll + timerfd + libudev,
# no DRM device needed either), so it builds and is tested on any machine.
if(NOT TARGET pl_kms_logic)
  add_library(pl_kms_logic STATIC
    ${CMAKE_CURRENT_LIST_DIR}/kms_device.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_modeset.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_flip.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_hotplug.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_hotplug_watch.cpp)
  target_include_directories(pl_kms_logic PUBLIC ${CMAKE_SOURCE_DIR}/platform ${CMAKE_SOURCE_DIR}/firmware_app)
  target_link_libraries(pl_kms_logic PRIVATE pl_warnings pl_base)
  if(UDEV_FOUND)
    target_link_libraries(pl_kms_logic PRIVATE PkgConfig::UDEV)
    target_compile_definitions(pl_kms_logic PRIVATE PANOLIGHT_HAVE_UDEV=1)
  endif()
endif()

if(PANOLIGHT_HAVE_KMS AND TARGET pl_display)
  target_sources(pl_display PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/display_kms.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_device_drm.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_modeset_drm.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_gbm_egl.cpp)
  target_link_libraries(pl_display PRIVATE pl_kms_logic PkgConfig::GBM PkgConfig::DRM PkgConfig::EGL
    PkgConfig::GLESV2 pl_base)
  target_compile_definitions(pl_display PUBLIC PANOLIGHT_HAVE_KMS_BACKEND=1)
endif()
