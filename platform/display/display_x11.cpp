// display_x11.cpp: the X11 backend, for development and CI under Xvfb. An X window with an EGL
// window surface (EGL_PLATFORM_X11_KHR where offered, else eglGetDisplay), optional
// _NET_WM_STATE_FULLSCREEN, arrow/space/escape keys as KeyEvents, WM_DELETE_WINDOW as a close.
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>
#include <GLES2/gl2.h>
#include <time.h>
#include <cstdlib>
#include "base/log.h"
#include "display/display.h"
#include "display/egl_context.h"

namespace pl {
namespace {

int64_t monotonic_ns() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return int64_t(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

KeyEvent::Key translate_key(KeySym sym) {
    switch (sym) {
    case XK_Left: return KeyEvent::left;
    case XK_Right: return KeyEvent::right;
    case XK_Up: return KeyEvent::up;
    case XK_Down: return KeyEvent::down;
    case XK_space: return KeyEvent::space;
    case XK_Escape: return KeyEvent::escape;
    default: return KeyEvent::other;
    }
}

class X11Display final : public Display {
public:
    ~X11Display() override {
        if (egl_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(egl_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT) eglDestroyContext(egl_, context_);
            if (surface_ != EGL_NO_SURFACE) eglDestroySurface(egl_, surface_);
            eglTerminate(egl_);
        }
        if (x_) {
            if (window_) XDestroyWindow(x_, window_);
            if (colormap_) XFreeColormap(x_, colormap_);
            XCloseDisplay(x_);
        }
    }

    bool open(const DisplayOptions& options, std::string* error) {
        const char* name = std::getenv("DISPLAY");
        x_ = XOpenDisplay(nullptr);
        if (!x_) {
            *error = std::string("x11: cannot open display '") + (name ? name : "") + "'";
            return false;
        }
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        platform_display_ = has_extension(client, "EGL_KHR_platform_x11") || has_extension(client, "EGL_EXT_platform_x11");
        egl_ = platform_display_ ? eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x_, nullptr)
                                 : eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(x_));
        if (!egl_initialize(egl_, error)) {
            *error = "x11: " + *error;
            return false;
        }
        EGLConfig config = nullptr;
        if (!egl_choose_config(egl_, EGL_WINDOW_BIT, -1, &config, error)) return false;
        EGLint visual_id = 0;
        eglGetConfigAttrib(egl_, config, EGL_NATIVE_VISUAL_ID, &visual_id);
        XVisualInfo templ{};
        templ.visualid = static_cast<VisualID>(visual_id);
        int n = 0;
        XVisualInfo* vi = XGetVisualInfo(x_, VisualIDMask, &templ, &n);
        if (!vi || n == 0) {
            *error = "x11: no X visual for the EGL config (visual id " + std::to_string(visual_id) + ")";
            return false;
        }
        const int screen = DefaultScreen(x_);
        const Window root = RootWindow(x_, screen);
        width_ = options.fullscreen ? DisplayWidth(x_, screen) : options.width;
        height_ = options.fullscreen ? DisplayHeight(x_, screen) : options.height;
        colormap_ = XCreateColormap(x_, root, vi->visual, AllocNone);
        XSetWindowAttributes attrs{};
        attrs.colormap = colormap_;
        attrs.background_pixel = 0;
        attrs.border_pixel = 0;
        attrs.event_mask = KeyPressMask | KeyReleaseMask | StructureNotifyMask | ExposureMask;
        window_ = XCreateWindow(x_, root, 0, 0, static_cast<unsigned>(width_), static_cast<unsigned>(height_), 0,
                                vi->depth, InputOutput, vi->visual,
                                CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attrs);
        XFree(vi);
        XStoreName(x_, window_, "panolight");
        wm_delete_ = XInternAtom(x_, "WM_DELETE_WINDOW", False);
        XSetWMProtocols(x_, window_, &wm_delete_, 1);
        if (options.fullscreen) {
            Atom state = XInternAtom(x_, "_NET_WM_STATE", False);
            Atom fullscreen = XInternAtom(x_, "_NET_WM_STATE_FULLSCREEN", False);
            XChangeProperty(x_, window_, state, XA_ATOM, 32, PropModeReplace,
                            reinterpret_cast<unsigned char*>(&fullscreen), 1);
        } else {
            // A fixed size, so the framebuffer is the size asked for (screenshots, tests).
            XSizeHints hints{};
            hints.flags = PMinSize | PMaxSize;
            hints.min_width = hints.max_width = width_;
            hints.min_height = hints.max_height = height_;
            XSetWMNormalHints(x_, window_, &hints);
        }
        XMapWindow(x_, window_);
        for (;;) { // the window must be mapped before its framebuffer holds anything
            XEvent ev;
            XWindowEvent(x_, window_, StructureNotifyMask, &ev);
            if (ev.type == ConfigureNotify) {
                width_ = ev.xconfigure.width;
                height_ = ev.xconfigure.height;
            }
            if (ev.type == MapNotify) break;
        }
        surface_ = platform_display_ ? eglCreatePlatformWindowSurface(egl_, config, &window_, nullptr)
                                     : eglCreateWindowSurface(egl_, config, static_cast<EGLNativeWindowType>(window_), nullptr);
        if (surface_ == EGL_NO_SURFACE) {
            *error = egl_failure("x11: eglCreateWindowSurface");
            return false;
        }
        context_ = egl_create_gles_context(egl_, config, error);
        if (context_ == EGL_NO_CONTEXT) return false;
        if (!eglMakeCurrent(egl_, surface_, surface_, context_)) {
            *error = egl_failure("x11: eglMakeCurrent");
            return false;
        }
        eglSwapInterval(egl_, options.vsync ? 1 : 0);
        glViewport(0, 0, width_, height_);
        log_gl_context("x11");
        return true;
    }

    const char* name() const override { return "x11"; }
    int width() const override { return width_; }
    int height() const override { return height_; }
    unsigned framebuffer() const override { return 0; }
    bool present(std::string* error) override {
        if (!eglSwapBuffers(egl_, surface_)) {
            *error = egl_failure("x11: eglSwapBuffers");
            return false;
        }
        last_present_ns_ = monotonic_ns();
        return true;
    }
    int64_t last_present_ns() const override { return last_present_ns_; }
    int fd() const override { return ConnectionNumber(x_); }
    void dispatch() override {
        while (XPending(x_) > 0) {
            XEvent ev;
            XNextEvent(x_, &ev);
            switch (ev.type) {
            case KeyPress:
            case KeyRelease: {
                KeyEvent k;
                k.key = translate_key(XLookupKeysym(&ev.xkey, 0));
                k.pressed = ev.type == KeyPress;
                k.t_ns = monotonic_ns();
                keys_.push_back(k);
                break;
            }
            case ConfigureNotify:
                width_ = ev.xconfigure.width;
                height_ = ev.xconfigure.height;
                break;
            case ClientMessage:
                if (static_cast<Atom>(ev.xclient.data.l[0]) == wm_delete_) close_requested_ = true;
                break;
            default: break;
            }
        }
    }
    bool close_requested() const override { return close_requested_; }
    std::vector<KeyEvent> take_key_events() override {
        std::vector<KeyEvent> out;
        out.swap(keys_);
        return out;
    }

private:
    ::Display* x_ = nullptr;
    Window window_ = 0;
    Colormap colormap_ = 0;
    Atom wm_delete_ = 0;
    bool platform_display_ = false;
    EGLDisplay egl_ = EGL_NO_DISPLAY;
    EGLSurface surface_ = EGL_NO_SURFACE;
    EGLContext context_ = EGL_NO_CONTEXT;
    int width_ = 0;
    int height_ = 0;
    int64_t last_present_ns_ = 0;
    bool close_requested_ = false;
    std::vector<KeyEvent> keys_;
};

} // namespace

std::unique_ptr<Display> open_x11_display(const DisplayOptions& options, std::string* error) {
    auto d = std::make_unique<X11Display>();
    if (!d->open(options, error)) return nullptr;
    return d;
}

} // namespace pl
