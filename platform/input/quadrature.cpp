// quadrature.cpp: quadrature decoding, button debounce, long press, the encoder core and the
// v1 edge merge. Pure logic, no I/O: everything here is exercised by tests/input.
#include "input/quadrature.h"

#include <algorithm>

namespace pl {

namespace {

constexpr int kInvalid = 2;
// kStep[prev << 2 | next]: +1 one edge clockwise, -1 one edge counter-clockwise, 0 no change,
// kInvalid both lines changed (an edge was lost or the lines are noisy). AB index: A<<1 | B,
// clockwise cycle 00 -> 10 -> 11 -> 01 -> 00.
constexpr int kStep[16] = {
    //  next: 00        01        10        11
    /*00*/ 0,        -1,       +1,       kInvalid,
    /*01*/ +1,       0,        kInvalid, -1,
    /*10*/ -1,       kInvalid, 0,        +1,
    /*11*/ kInvalid, +1,       -1,       0,
};

unsigned rest_mask_for(const QuadratureConfig& c) {
    switch (c.edges_per_detent) {
    case 4: return 1u << c.rest_state;
    case 2: return (1u << 0) | (1u << 3); // half-step encoders rest at 00 and at 11
    default: return 0xFu;                 // quarter-step: every state is a detent
    }
}

} // namespace

bool valid_quadrature_config(const QuadratureConfig& c) {
    return (c.edges_per_detent == 1 || c.edges_per_detent == 2 || c.edges_per_detent == 4) &&
           (c.rest_state == 0 || c.rest_state == 3);
}

QuadratureDecoder::QuadratureDecoder(const QuadratureConfig& config)
    : config_(config), rest_mask_(rest_mask_for(config)) {}

void QuadratureDecoder::reset() {
    state_ = -1;
    acc_ = 0;
    synced_ = false;
}

void QuadratureDecoder::set_state(int ab) {
    state_ = ab & 3;
    acc_ = 0;
    synced_ = is_rest(state_);
}

int QuadratureDecoder::feed(int ab) {
    ab &= 3;
    if (state_ < 0) {
        set_state(ab);
        return 0;
    }
    const int step = kStep[(state_ << 2) | ab];
    if (step == 0) return 0; // a repeated level (e.g. a missed opposite edge): nothing moved
    state_ = ab;
    if (step == kInvalid) {
        ++invalid_;
        acc_ = 0; // direction unknown: never guess a detent out of a jump
        synced_ = is_rest(ab);
        return 0;
    }
    if (!synced_) {
        if (is_rest(ab)) {
            synced_ = true;
            acc_ = 0;
        }
        return 0;
    }
    if (acc_ != 0 && (step > 0) != (acc_ > 0)) ++bounces_;
    acc_ += step;
    if (!is_rest(ab)) return 0;
    int detent = 0;
    if (acc_ >= config_.edges_per_detent) detent = 1;
    else if (acc_ <= -config_.edges_per_detent) detent = -1;
    acc_ = 0; // back at rest: a partial or cancelled cycle leaves nothing behind
    return config_.reverse ? -detent : detent;
}

void ButtonDebouncer::reset(bool level) {
    accepted_ = raw_ = level;
    locked_ = false;
    needs_read_ = false;
    have_read_ = false;
}

bool ButtonDebouncer::accept(bool level, int64_t t, bool* accepted) {
    accepted_ = level;
    *accepted = level;
    needs_read_ = false; // a new window: the old one's read no longer matters
    if (debounce_ns_ > 0) {
        locked_ = true;
        lock_until_ = t + debounce_ns_;
    }
    return true;
}

bool ButtonDebouncer::feed(bool level, int64_t t, bool* accepted) {
    if (have_read_ && t <= read_at_) {
        ++rejected_; // happened before the read, which already told us where the line went
        return false;
    }
    raw_ = level;
    if (locked_) {
        if (t < lock_until_) {
            // Chatter: the window runs until the line has been quiet for debounce_ns, so a
            // contact that bounces longer than one window (seen under QEMU, where the bounce
            // of one click stretched to 7 ms) still gives one press.
            ++rejected_;
            lock_until_ = std::max(lock_until_, t + debounce_ns_);
            return false;
        }
        // The timer was not polled yet: the window is over anyway. With reads, this edge is
        // newer than the window, so it is judged against the accepted level like any edge.
        locked_ = false;
    }
    if (level == accepted_) return false;
    return accept(level, t, accepted);
}

bool ButtonDebouncer::poll(int64_t now, bool* accepted, int64_t* t_accept) {
    if (!locked_ || now < lock_until_) return false;
    locked_ = false;
    if (read_at_window_end_) {
        needs_read_ = true; // the last edge seen may not be the last edge there was
        return false;
    }
    if (raw_ == accepted_) return false;
    // The line settled on the other level during the window: take it when the window ends,
    // and hold off again in case it is still chattering.
    *t_accept = lock_until_;
    return accept(raw_, lock_until_, accepted);
}

bool ButtonDebouncer::settle(bool level, int64_t t, bool* accepted) {
    if (!needs_read_) return false;
    needs_read_ = false;
    have_read_ = true;
    read_at_ = t;
    if (level != raw_) ++corrected_;
    raw_ = level;
    if (level == accepted_) return false;
    return accept(level, t, accepted);
}

void ButtonTracker::set(bool pressed, int64_t t, std::vector<InputEvent>* out) {
    if (pressed == pressed_) return;
    pressed_ = pressed;
    if (pressed) {
        t_press_ = t;
        long_sent_ = false;
        out->push_back({InputEventType::press, 0, t});
    } else {
        out->push_back({InputEventType::release, 0, t});
    }
}

void ButtonTracker::poll(int64_t now, std::vector<InputEvent>* out) {
    if (pressed_ && !long_sent_ && now >= t_press_ + long_ns_) {
        long_sent_ = true;
        out->push_back({InputEventType::long_press, 0, t_press_ + long_ns_});
    }
}

EncoderCore::EncoderCore(const EncoderConfig& config)
    : config_(config), decoder_(config.quadrature),
      debouncer_(config.debounce_ns, config.button_read_at_window_end),
      tracker_(config.long_press_ns) {}

void EncoderCore::start(int a, int b, int sw, int64_t t) {
    (void)t;
    a_ = a ? 1 : 0;
    b_ = b ? 1 : 0;
    decoder_.set_state((a_ << 1) | b_);
    if (config_.has_button) {
        const bool pressed = config_.button_active_low ? sw == 0 : sw != 0;
        debouncer_.reset(pressed);
        // A button already held at (re)open is not a new press: wait for its release.
        if (!pressed) tracker_ = ButtonTracker(config_.long_press_ns);
    }
}

void EncoderCore::lose(int64_t t, std::vector<InputEvent>* out) {
    tracker_.lose(t, out);
    decoder_.reset();
    debouncer_.reset(false);
}

void EncoderCore::edge(EncoderLine line, int level, int64_t t, std::vector<InputEvent>* out) {
    level = level ? 1 : 0;
    if (line == EncoderLine::sw) {
        if (!config_.has_button) return;
        // A due debounce timer must run before a newer edge is judged.
        poll(t, out);
        const bool pressed = config_.button_active_low ? level == 0 : level != 0;
        bool accepted = false;
        if (debouncer_.feed(pressed, t, &accepted)) tracker_.set(accepted, t, out);
        return;
    }
    if (line == EncoderLine::a) a_ = level;
    else b_ = level;
    const int detent = decoder_.feed((a_ << 1) | b_);
    if (detent != 0) out->push_back({InputEventType::rotate, detent, t});
}

void EncoderCore::poll(int64_t now, std::vector<InputEvent>* out) {
    bool accepted = false;
    int64_t t_accept = 0;
    // The debounce window may end before a long press is due, or the other way round.
    for (int guard = 0; guard < 4; ++guard) {
        const int64_t d_deb = debouncer_.next_deadline();
        const int64_t d_long = tracker_.next_deadline();
        if (d_deb >= 0 && d_deb <= now && (d_long < 0 || d_deb <= d_long)) {
            if (debouncer_.poll(now, &accepted, &t_accept)) tracker_.set(accepted, t_accept, out);
            continue;
        }
        if (d_long >= 0 && d_long <= now) {
            tracker_.poll(now, out);
            continue;
        }
        break;
    }
}

void EncoderCore::button_level(int sw, int64_t t, std::vector<InputEvent>* out) {
    if (!config_.has_button) return;
    const bool pressed = config_.button_active_low ? sw == 0 : sw != 0;
    bool accepted = false;
    if (debouncer_.settle(pressed, t, &accepted)) tracker_.set(accepted, t, out);
}

int64_t EncoderCore::next_deadline() const {
    const int64_t a = debouncer_.next_deadline();
    const int64_t b = tracker_.next_deadline();
    if (a < 0) return b;
    if (b < 0) return a;
    return std::min(a, b);
}

void merge_line_edges(std::vector<LineEdge>* pending, int64_t horizon_ns, std::vector<LineEdge>* ready) {
    std::stable_sort(pending->begin(), pending->end(),
                     [](const LineEdge& x, const LineEdge& y) { return x.t_ns < y.t_ns; });
    auto split = std::find_if(pending->begin(), pending->end(),
                              [&](const LineEdge& e) { return e.t_ns > horizon_ns; });
    ready->insert(ready->end(), pending->begin(), split);
    pending->erase(pending->begin(), split);
}

} // namespace pl
