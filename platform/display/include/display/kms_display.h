// kms_display.h: entry point of the KMS/GBM fullscreen backend (display_kms.cpp), for the kiosk.
// open_display() in display.cpp calls it when the backend is "kms" (or "auto" and a DRM device
// with a connected monitor exists). Built only when PANOLIGHT_HAVE_KMS_BACKEND is defined.
#pragma once
#include <memory>
#include <string>

#include "display/display.h"

namespace pl {

// Opens the DRM device chosen by options.drm_device (or the first usable one), becomes DRM
// master, sets the mode and returns a display whose present() flips at vsync. On failure returns
// nullptr and a one-line reason in *error.
std::unique_ptr<Display> open_kms_display(const DisplayOptions& options, std::string* error);

} // namespace pl
