// backend_keyboard.cpp: the development window's keys as a knob. Right/Up = +1 detent,
// Left/Down = -1 detent (each key press, including autorepeat), Space = press/release.
// Keys arrive through feed_keys() from Display::take_key_events(); there is no fd.
#include "input/backend_config.h"

namespace pl {

namespace {

class KeyboardInput final : public InputBackend {
public:
    explicit KeyboardInput(int64_t long_ns) : button_(long_ns) {}
    const char* name() const override { return "keyboard"; }
    int64_t next_deadline_ns() const override { return button_.next_deadline(); }
    void feed_keys(const std::vector<KeyEvent>& keys) override { pending_.insert(pending_.end(), keys.begin(), keys.end()); }
    void dispatch(int64_t now_ns, std::vector<InputEvent>* out) override {
        for (const KeyEvent& k : pending_) {
            button_.poll(k.t_ns, out);
            switch (k.key) {
            case KeyEvent::right:
            case KeyEvent::up:
                if (k.pressed) out->push_back({InputEventType::rotate, 1, k.t_ns});
                break;
            case KeyEvent::left:
            case KeyEvent::down:
                if (k.pressed) out->push_back({InputEventType::rotate, -1, k.t_ns});
                break;
            case KeyEvent::space: button_.set(k.pressed, k.t_ns, out); break; // repeats are no new press
            default: break;
            }
        }
        pending_.clear();
        button_.poll(now_ns, out);
    }
    InputHealth health() const override { return {}; }

private:
    std::vector<KeyEvent> pending_;
    ButtonTracker button_;
};

} // namespace

std::unique_ptr<InputBackend> open_keyboard_input(const InputOptions& options) {
    return std::make_unique<KeyboardInput>(int64_t(options.long_press_ms) * 1'000'000);
}

} // namespace pl
