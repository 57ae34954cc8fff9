// backend_mock.cpp: the mock backend. Replays a script (mock_script.h) on the run loop's clock:
// the step at script time s is handled once now_ns >= time_origin_ns + s and its events carry
// t_ns = time_origin_ns + s. Raw `gpio`, `hid` and `evdev` lines go through the same
// EncoderCore, HidKnobDecoder and EvdevTranslator as the real backends.
#include <algorithm>

#include "input/backend_config.h"
#include "input/evdev_translate.h"
#include "input/mock_script.h"
#include "input/reopener.h"

namespace pl {

namespace {

int64_t earliest(int64_t a, int64_t b) {
    if (a < 0) return b;
    if (b < 0) return a;
    return std::min(a, b);
}

class MockInput final : public InputBackend {
public:
    MockInput(MockScript script, const HidKnobDecoder& hid, int64_t origin, int64_t long_ns)
        : script_(std::move(script)), origin_(origin), encoder_(script_.encoder), hid_(hid),
          hid_buttons_(long_ns), shorthand_(long_ns),
          evdev_(long_ns, EvdevAxisRange{script_.has_evdev_abs_x, script_.abs_min, script_.abs_max}) {
        start_lines();
    }
    const char* name() const override { return "mock"; }
    int64_t next_deadline_ns() const override {
        int64_t d = next_ < script_.steps.size() ? origin_ + script_.steps[next_].t_ns : -1;
        return earliest(d, timers_deadline());
    }
    void dispatch(int64_t now_ns, std::vector<InputEvent>* out) override {
        for (;;) {
            const int64_t step_t = next_ < script_.steps.size() ? origin_ + script_.steps[next_].t_ns : -1;
            const int64_t timer_t = timers_deadline();
            // Timers that fall due before (or with) the next step run first, in time order.
            if (timer_t >= 0 && timer_t <= now_ns && (step_t < 0 || timer_t <= step_t)) {
                run_timers(timer_t, out);
                continue;
            }
            if (step_t < 0 || step_t > now_ns) break;
            run_step(script_.steps[next_], step_t, out);
            ++next_;
        }
    }
    InputHealth health() const override {
        InputHealth h;
        h.invalid_transitions = encoder_.decoder().invalid_transitions();
        h.bounces_rejected = encoder_.bounces_rejected();
        h.lost_events = evdev_.lost_events();
        h.reconnects = plug_.reconnects;
        h.reports_rejected = hid_.counters().reports_rejected;
        return h;
    }
    bool connected() const override { return plug_.open; }
    bool finished() const override { return next_ >= script_.steps.size(); }

private:
    int64_t timers_deadline() const {
        return earliest(earliest(encoder_.next_deadline(), hid_buttons_.next_deadline()),
                        earliest(shorthand_.next_deadline(), evdev_.next_deadline()));
    }
    void run_timers(int64_t t, std::vector<InputEvent>* out) {
        encoder_.poll(t, out);
        hid_buttons_.poll(t, out);
        shorthand_.poll(t, out);
        evdev_.poll(t, out);
    }
    void start_lines() {
        // The knob sits at a detent with the button up when the script starts or is plugged in.
        const int rest = script_.encoder.quadrature.rest_state;
        if (!have_levels_) {
            a_ = (rest >> 1) & 1;
            b_ = rest & 1;
            sw_ = script_.encoder.button_active_low ? 1 : 0;
            have_levels_ = true;
        }
        encoder_.start(a_, b_, sw_, 0);
    }
    void run_step(const MockStep& s, int64_t t, std::vector<InputEvent>* out) {
        switch (s.kind) {
        case MockStep::unplug:
            encoder_.lose(t, out);
            hid_buttons_.lose(t, out);
            shorthand_.lose(t, out);
            evdev_.lose(t, out);
            hid_.reset();
            reopen_lost(plug_, t, out);
            return;
        case MockStep::plug:
            // The script says when the device is back; the retry timer plays no part here.
            reopen_result(plug_, true, t, out);
            start_lines(); // the decoder re-reads the levels, as the gpio backend does on reopen
            return;
        case MockStep::gpio:
            // The lines move whether or not anything listens; a device that is away sees nothing.
            if (s.line == EncoderLine::a) a_ = s.value;
            else if (s.line == EncoderLine::b) b_ = s.value;
            else sw_ = s.value;
            if (plug_.open) encoder_.edge(s.line, s.value, t, out);
            return;
        default: break;
        }
        if (!plug_.open) return;
        switch (s.kind) {
        case MockStep::turn: out->push_back({InputEventType::rotate, s.value, t}); break;
        case MockStep::press: shorthand_.set(true, t, out); break;
        case MockStep::release: shorthand_.set(false, t, out); break;
        case MockStep::hid:
            if (hid_.decode(s.bytes.data(), s.bytes.size(), t, out)) hid_buttons_.set(hid_.pressed(), t, out);
            break;
        case MockStep::evdev: evdev_.feed(s.ev_type, s.ev_code, s.value, t, out); break;
        default: break;
        }
    }

    MockScript script_;
    int64_t origin_;
    size_t next_ = 0;
    EncoderCore encoder_;
    HidKnobDecoder hid_;
    ButtonTracker hid_buttons_;
    ButtonTracker shorthand_;
    EvdevTranslator evdev_;
    Reopener plug_; // the same lost/connected events and counter as a real backend's
    bool have_levels_ = false;
    int a_ = 0, b_ = 0, sw_ = 0;
};

} // namespace

std::unique_ptr<InputBackend> open_mock_input(const std::string& file, const InputOptions& options, std::string* error) {
    MockScript script;
    if (!load_mock_script(file, &script, error)) return nullptr;
    const int64_t long_ns = int64_t(options.long_press_ms) * 1'000'000;
    script.encoder.long_press_ns = long_ns;
    HidKnobDecoder hid;
    if (script.has_hid) {
        HidReportLayout layout;
        std::string e;
        if (!parse_hid_descriptor(script.hid_descriptor.data(), script.hid_descriptor.size(), &layout, &e) ||
            !hid.configure(layout, script.hid_kind, script.hid_per_detent, &e)) {
            *error = file + ": " + e;
            return nullptr;
        }
    }
    const int64_t origin = options.time_origin_ns >= 0 ? options.time_origin_ns : monotonic_now_ns();
    return std::make_unique<MockInput>(std::move(script), hid, origin, long_ns);
}

} // namespace pl
