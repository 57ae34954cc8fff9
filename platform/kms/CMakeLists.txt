# platform/kms: the KMS backend's decisions (library pl_kms_logic): device / connector / mode /
# CRTC / plane choice, the flip state machine and the hotplug decisions, all pure C++ (no libdrm),
# and the hotplug watcher (epoll + timerfd + libudev, no DRM device needed either), so that it
# builds and is tested on any machine. The libdrm/GBM adapters that act on these choices are
# platform/display's (kms.cmake).
add_library(pl_kms_logic STATIC kms_device.cpp kms_modeset.cpp kms_flip.cpp kms_hotplug.cpp
  kms_hotplug_watch.cpp)
target_include_directories(pl_kms_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_kms_logic PRIVATE pl_warnings pl_base)
if(UDEV_FOUND)
  target_link_libraries(pl_kms_logic PRIVATE PkgConfig::UDEV)
  target_compile_definitions(pl_kms_logic PRIVATE PANOLIGHT_HAVE_UDEV=1)
endif()
