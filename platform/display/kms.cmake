# kms.cmake: the KMS/GBM fullscreen backend's libdrm, GBM and EGL adapters, added to pl_display
# when libgbm and libdrm are found. The choices they act on are pl_kms_logic's (platform/kms).
if(PANOLIGHT_HAVE_KMS)
  target_sources(pl_display PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/display_kms.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_device_drm.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_modeset_drm.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kms_gbm_egl.cpp)
  target_link_libraries(pl_display PRIVATE pl_kms_logic PkgConfig::GBM PkgConfig::DRM PkgConfig::EGL
    PkgConfig::GLESV2 pl_base)
  target_compile_definitions(pl_display PUBLIC PANOLIGHT_HAVE_KMS_BACKEND=1)
endif()
