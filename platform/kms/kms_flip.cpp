// kms_flip.cpp: the pure page-flip state machine (see kms_flip.h).
#include "kms/kms_flip.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace pl {

bool flip_ready(const FlipMachine& m) { return m.state == FlipMachine::State::idle; }

FlipOutcome flip_queued(FlipMachine& m, FlipBuffer buffer, int err, int64_t now_ns) {
    FlipOutcome out;
    if (m.state != FlipMachine::State::idle) {
        // The caller broke the contract (present() while !ready_for_frame()); the kernel would
        // have refused too. Keep the queued flip, drop this frame.
        out.release = buffer;
        out.error = "page flip queued while another one is pending";
        ++m.dropped;
        return out;
    }
    if (err == 0) {
        m.state = FlipMachine::State::pending;
        m.pending = buffer;
        m.queued_ns = now_ns;
        m.consecutive_busy = 0;
        return out;
    }
    out.release = buffer;
    ++m.dropped;
    if (err == EBUSY) {
        ++m.busy;
        // The kernel still has a flip of ours in flight (e.g. right after a modeset): drop
        // this frame and try again with the next one.
        if (++m.consecutive_busy >= kFlipMaxConsecutiveBusy)
            out.error = "page flip refused with EBUSY " + std::to_string(m.consecutive_busy) + " times in a row";
        return out;
    }
    if (err == EACCES || err == EPERM)
        out.error = "page flip failed: lost DRM master (another compositor or a VT switch?)";
    else
        out.error = std::string("page flip failed: ") + std::strerror(err);
    return out;
}

static FlipOutcome complete(FlipMachine& m, int64_t timestamp_ns) {
    FlipOutcome out;
    out.release = m.shown;
    m.shown = m.pending;
    m.pending = 0;
    m.state = FlipMachine::State::idle;
    m.last_present_ns = timestamp_ns;
    ++m.flips;
    return out;
}

FlipOutcome flip_completed(FlipMachine& m, int64_t timestamp_ns) {
    if (m.state != FlipMachine::State::pending) {
        ++m.stray_events; // e.g. the event of a flip already given up by flip_check_timeout
        return {};
    }
    m.consecutive_timeouts = 0;
    return complete(m, timestamp_ns);
}

FlipOutcome flip_modeset_done(FlipMachine& m, FlipBuffer buffer, int64_t now_ns) {
    FlipOutcome out;
    if (m.state != FlipMachine::State::idle) {
        out.release = buffer;
        out.error = "modeset while a page flip is pending";
        return out;
    }
    out.release = m.shown;
    m.shown = buffer;
    m.last_present_ns = now_ns;
    m.consecutive_busy = 0;
    return out;
}

FlipOutcome flip_check_timeout(FlipMachine& m, int64_t now_ns, int64_t timeout_ns) {
    if (m.state != FlipMachine::State::pending || now_ns - m.queued_ns < timeout_ns) return {};
    ++m.timeouts;
    ++m.consecutive_timeouts;
    return complete(m, now_ns);
}

std::string flip_out_of_memory_error(int width, int height, uint64_t flips) {
    const double buffer_mb = double(width) * double(height) * 4.0 / (1024.0 * 1024.0);
    const std::string which = flips == 0 ? "the first page flip" : "a page flip after " + std::to_string(flips) + " flips";
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s failed: out of video memory (ENOMEM) at %dx%d: two buffers of it take 2 x %.1f MiB = %.1f MiB "
                  "besides the console's; set [display] drm_mode to a smaller mode or give the device more video memory",
                  which.c_str(), width, height, buffer_mb, 2.0 * buffer_mb);
    return text;
}

std::string flip_health(const FlipMachine& m) {
    if (m.consecutive_timeouts < kFlipMaxConsecutiveTimeouts) return {};
    return "page flips stopped completing (" + std::to_string(m.consecutive_timeouts) +
           " flip events missing in a row)";
}

} // namespace pl
