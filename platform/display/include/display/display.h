// display.h: the display seam. One interface, one implementation per backend
// (display_headless.cpp, display_x11.cpp, display_kms.cpp). A Display owns the EGL display,
// context and surface; the renderer only ever sees a current GLES context and a framebuffer.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include "base/key_event.h"

namespace pl {

struct DisplayOptions {
    std::string backend = "auto"; // auto | kms | x11 | headless (auto: kms, then x11, then headless)
    int width = 1280;             // headless framebuffer and window size; KMS uses the mode
    int height = 720;
    bool fullscreen = false;      // x11: fullscreen window
    std::string drm_device;       // kms: "/dev/dri/by-path/..." or "/dev/dri/cardN"; empty = first usable
    std::string drm_connector;    // kms: "HDMI-A-1"; empty = first connected
    std::string mode;             // kms: "1920x1080" or "1920x1080@60"; empty = preferred
    bool vsync = true;
};

class Display {
public:
    virtual ~Display() = default;
    virtual const char* name() const = 0;          // "headless", "x11", "kms"
    virtual int width() const = 0;
    virtual int height() const = 0;
    virtual unsigned framebuffer() const = 0;      // GL framebuffer to draw the frame into (0 = window)
    // Shows the frame drawn into framebuffer(). On KMS this queues a page flip; the next frame
    // may be drawn once ready_for_frame() is true again.
    virtual bool present(std::string* error) = 0;
    virtual bool ready_for_frame() const { return true; }
    virtual int64_t last_present_ns() const = 0;   // CLOCK_MONOTONIC of the last completed present
    // The refresh of the mode being driven (KMS), 0 when unknown: the run loop's frame clock.
    virtual double refresh_hz() const { return 0.0; }
    virtual int fd() const { return -1; }          // poll for POLLIN, then call dispatch()
    virtual void dispatch() {}                     // page-flip, hotplug and window events
    virtual bool close_requested() const { return false; }
    virtual std::vector<KeyEvent> take_key_events() { return {}; }
};

// Opens options.backend ("auto": kms when compiled in and a DRM device opens, then x11 when
// DISPLAY is set and it opens, then headless). The display's GLES context is current on return.
// On failure returns null and sets `error` to one line naming the backend.
std::unique_ptr<Display> open_display(const DisplayOptions& options, std::string* error);

// Reads back what was drawn into display.framebuffer() (call before present(): a window's back
// buffer is undefined after the swap) as RGBA8, width * height * 4 bytes, row 0 at the top.
bool read_framebuffer_rgba(const Display& display, std::vector<unsigned char>* rgba, std::string* error);

} // namespace pl
