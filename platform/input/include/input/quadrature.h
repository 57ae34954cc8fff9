// quadrature.h: the pure logic under the GPIO encoder (and the mock's raw `gpio` lines):
// a table-driven quadrature decoder, a time-based button debouncer, press/long-press
// tracking, the encoder core that combines them, and the v1 timestamp merge. No I/O.
#pragma once
#include <cstdint>
#include <vector>

#include "input/input_event.h"

namespace pl {

// Line levels are packed as AB = (A << 1) | B. Clockwise is "A leads B":
//   AB 00 -> 10 -> 11 -> 01 -> 00 is one full cycle clockwise.
struct QuadratureConfig {
    int edges_per_detent = 4; // 4: full cycle per detent, 2: half, 1: quarter (every edge)
    int rest_state = 3;       // AB at a detent: 0 (00) or 3 (11); half-step rests on both
    bool reverse = false;     // swap the direction (A and B wired the other way round)
    bool operator==(const QuadratureConfig&) const = default;
};
bool valid_quadrature_config(const QuadratureConfig& config);

class QuadratureDecoder {
public:
    explicit QuadratureDecoder(const QuadratureConfig& config = {});
    // Forget the state (device lost): the next feed() only sets it.
    void reset();
    // Known levels (read at open): in sync only if they are a rest state.
    void set_state(int ab);
    // New line state; returns the detents completed by this transition: -1, 0 or +1.
    // A detent counts only on arriving at a rest state after a whole cycle in one direction, so
    // bounce (back-and-forth toggles) cancels; a jump where both lines changed is counted as an
    // invalid transition, never decoded, and the decoder resynchronises at the next rest state.
    int feed(int ab);
    int state() const { return state_; }
    uint64_t invalid_transitions() const { return invalid_; }
    uint64_t bounces() const { return bounces_; }
    const QuadratureConfig& config() const { return config_; }

private:
    bool is_rest(int ab) const { return (rest_mask_ >> ab) & 1u; }
    QuadratureConfig config_;
    unsigned rest_mask_ = 0; // bit s set: state s is a rest state
    int state_ = -1;         // -1: unknown
    int acc_ = 0;            // signed edges since the last rest state
    bool synced_ = false;
    uint64_t invalid_ = 0;
    uint64_t bounces_ = 0;
};

// Time-based debounce: the first edge is taken at once (lowest latency), then the line is
// ignored until it has been quiet for `debounce_ns` (each edge inside the window is counted as
// a rejected bounce and restarts it). When the window ends, a level that differs from the
// accepted one is taken at that moment.
//
// Which level is "the level at the window's end" depends on who feeds us. Without reads (the
// mock, the fuzzer: every edge arrives) it is the last edge seen. With `read_at_window_end` (the
// gpio backend) it is the line's real value, read by the backend: edges get lost below us
// (gpio-sim's irq_sim drops an edge while its interrupt is masked, libgpiod v1's 16-event kfifo
// overflows during a slow frame), and a bouncing release whose last rising edge was lost would
// otherwise come out as release, press, release. The window's end then only asks for a read
// (needs_read); settle() takes it. Edges stamped at or before the read are already summed up by
// it (the v1 merge holds edges back ~2 ms) and are rejected as bounce, not judged again.
class ButtonDebouncer {
public:
    explicit ButtonDebouncer(int64_t debounce_ns = 0, bool read_at_window_end = false)
        : debounce_ns_(debounce_ns), read_at_window_end_(read_at_window_end) {}
    void reset(bool level);
    // Returns true (and sets *accepted) when the accepted level changes at time t.
    bool feed(bool level, int64_t t, bool* accepted);
    // Due timer: may accept the raw level at lock end (sets *t_accept). With reads it accepts
    // nothing and sets needs_read() instead.
    bool poll(int64_t now, bool* accepted, int64_t* t_accept);
    // The window ended and nothing newer was accepted: the caller should read the line and
    // call settle() (read mode only).
    bool needs_read() const { return needs_read_; }
    // The line's real level read at t (CLOCK_MONOTONIC, stamped before the read). Returns true
    // (and sets *accepted) when that changes the accepted level; it is taken at t.
    bool settle(bool level, int64_t t, bool* accepted);
    int64_t next_deadline() const { return locked_ ? lock_until_ : -1; }
    bool level() const { return accepted_; }
    uint64_t rejected() const { return rejected_; }
    // Reads that disagreed with the last edge seen: each means an edge was lost below us.
    uint64_t corrected_by_read() const { return corrected_; }

private:
    bool accept(bool level, int64_t t, bool* accepted);
    int64_t debounce_ns_;
    bool read_at_window_end_;
    bool accepted_ = false;
    bool raw_ = false;
    bool locked_ = false;
    bool needs_read_ = false;
    bool have_read_ = false;
    int64_t lock_until_ = 0;
    int64_t read_at_ = 0; // the last settle()'s time: older edges are history
    uint64_t rejected_ = 0;
    uint64_t corrected_ = 0;
};

// press / release / long_press from a clean (debounced) button level.
class ButtonTracker {
public:
    explicit ButtonTracker(int64_t long_press_ns = 800'000'000) : long_ns_(long_press_ns) {}
    void set(bool pressed, int64_t t, std::vector<InputEvent>* out);
    void poll(int64_t now, std::vector<InputEvent>* out);
    int64_t next_deadline() const { return pressed_ && !long_sent_ ? t_press_ + long_ns_ : -1; }
    bool pressed() const { return pressed_; }
    // Device lost: a held button is released (so presses and releases stay paired).
    void lose(int64_t t, std::vector<InputEvent>* out) { set(false, t, out); }

private:
    int64_t long_ns_;
    bool pressed_ = false;
    bool long_sent_ = false;
    int64_t t_press_ = 0;
};

enum class EncoderLine { a = 0, b = 1, sw = 2 };

struct EncoderConfig {
    QuadratureConfig quadrature;
    bool has_button = false;
    bool button_active_low = true; // switch to ground with a pull-up: pressed reads 0
    int64_t debounce_ns = 5'000'000;
    int64_t long_press_ns = 800'000'000;
    // The caller reads the button line when a debounce window ends (button_needs_read /
    // button_level); without it the last edge seen is taken as the level (ButtonDebouncer).
    bool button_read_at_window_end = false;
    bool operator==(const EncoderConfig&) const = default;
};

// A, B and SW line edges -> InputEvents. Shared by the gpio backend and the mock's `gpio` lines.
class EncoderCore {
public:
    explicit EncoderCore(const EncoderConfig& config);
    // (Re)opened with these physical levels at time t.
    void start(int a, int b, int sw, int64_t t);
    // Device lost at t: a held button is released, the decoder forgets its state.
    void lose(int64_t t, std::vector<InputEvent>* out);
    void edge(EncoderLine line, int level, int64_t t, std::vector<InputEvent>* out);
    void poll(int64_t now, std::vector<InputEvent>* out);
    int64_t next_deadline() const;
    // Read mode: the button's debounce window ended; read the SW line and pass its physical
    // level (0/1, before active-low) to button_level, stamped just before the read.
    bool button_needs_read() const { return config_.has_button && debouncer_.needs_read(); }
    void button_level(int sw, int64_t t, std::vector<InputEvent>* out);
    uint64_t button_reads_corrected() const { return debouncer_.corrected_by_read(); }
    const QuadratureDecoder& decoder() const { return decoder_; }
    uint64_t bounces_rejected() const { return decoder_.bounces() + debouncer_.rejected(); }

private:
    EncoderConfig config_;
    QuadratureDecoder decoder_;
    ButtonDebouncer debouncer_;
    ButtonTracker tracker_;
    int a_ = 0, b_ = 0;
};

// One edge read from a libgpiod v1 line fd.
struct LineEdge {
    EncoderLine line = EncoderLine::a;
    int level = 0;
    int64_t t_ns = 0;
};
// libgpiod v1 gives each line its own fd, so a batch read fd by fd is ordered per line but not
// across lines. Moves every edge of `pending` with t_ns <= horizon_ns into `ready` in timestamp
// order (stable: equal stamps keep their read order) and keeps the later ones in `pending`,
// because an earlier edge of another line may still be on its way into that line's queue.
void merge_line_edges(std::vector<LineEdge>* pending, int64_t horizon_ns, std::vector<LineEdge>* ready);

} // namespace pl
