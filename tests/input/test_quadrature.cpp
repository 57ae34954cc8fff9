// test_quadrature.cpp: property tests of QuadratureDecoder (every step mode and rest state,
// random turns with random contact bounce, dropped edges), the button debouncer, long press,
// the encoder core and the libgpiod v1 timestamp merge.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "input/quadrature.h"

namespace pl {
namespace {

constexpr int kCycle[4] = {0b00, 0b10, 0b11, 0b01}; // clockwise: A leads B

int phase_of(int ab) {
    for (int i = 0; i < 4; ++i)
        if (kCycle[i] == ab) return i;
    return -1;
}

struct Truth {
    int64_t cw = 0, ccw = 0;
};

// Drives a decoder like a hand on a bouncing encoder: `detents` detents in random runs of
// either direction; every edge is followed by 0..bounce_width extra back-and-forth toggles of
// the line that just changed. drop_every > 0 loses one edge every drop_every detents.
struct Drive {
    QuadratureDecoder* decoder;
    int ab;
    std::mt19937 rng;
    int64_t decoded_cw = 0, decoded_ccw = 0;
    void feed(int s) {
        const int d = decoder->feed(s);
        if (d > 0) decoded_cw += d;
        if (d < 0) decoded_ccw -= d;
    }
    void edge(int dir, int bounce_width, bool drop) {
        const int next = kCycle[(phase_of(ab) + dir + 4) & 3];
        if (drop) { // this edge is never seen: the next one looks like both lines changed
            ab = next;
            return;
        }
        const int prev = ab;
        feed(next);
        const int extra = std::uniform_int_distribution<int>(0, bounce_width)(rng);
        for (int k = 0; k < extra; ++k) {
            feed(prev);
            feed(next);
        }
        ab = next;
    }
};

// drop_edge: which edge of a detent is lost (-1: a random one).
Truth run(QuadratureDecoder* dec, int start_ab, int64_t detents, int edges_per_detent, int bounce_width,
          int drop_every, Drive* drive, int drop_edge = 0) {
    Truth truth;
    drive->decoder = dec;
    drive->ab = start_ab;
    dec->set_state(start_ab);
    int64_t done = 0;
    while (done < detents) {
        const int dir = std::uniform_int_distribution<int>(0, 1)(drive->rng) ? 1 : -1;
        const int64_t len = std::min<int64_t>(std::uniform_int_distribution<int>(1, 40)(drive->rng), detents - done);
        for (int64_t k = 0; k < len; ++k, ++done) {
            const bool drop_this = drop_every > 0 && done % drop_every == drop_every / 2;
            const int drop_at = drop_edge >= 0 ? drop_edge
                                               : std::uniform_int_distribution<int>(0, edges_per_detent - 1)(drive->rng);
            for (int e = 0; e < edges_per_detent; ++e) drive->edge(dir, bounce_width, drop_this && e == drop_at);
            (dir > 0 ? truth.cw : truth.ccw) += 1;
        }
    }
    return truth;
}

struct Mode {
    int edges;
    int rest;
};

class QuadratureProperty : public ::testing::TestWithParam<Mode> {};

TEST_P(QuadratureProperty, ExactCountWithRandomBounce) {
    const Mode m = GetParam();
    for (int bounce_width : {0, 1, 3}) {
        QuadratureDecoder dec({m.edges, m.rest, false});
        Drive drive{nullptr, 0, std::mt19937(1234u + unsigned(m.edges * 10 + m.rest + bounce_width)), 0, 0};
        const Truth truth = run(&dec, m.rest, 100'000, m.edges, bounce_width, 0, &drive);
        ASSERT_EQ(drive.decoded_cw - drive.decoded_ccw, truth.cw - truth.ccw) << "bounce " << bounce_width;
        if (m.edges > 1) { // with hysteresis, bounce never invents a step in either direction
            EXPECT_EQ(drive.decoded_cw, truth.cw) << "bounce " << bounce_width;
            EXPECT_EQ(drive.decoded_ccw, truth.ccw) << "bounce " << bounce_width;
        }
        EXPECT_EQ(dec.invalid_transitions(), 0u);
        if (bounce_width > 0 && m.edges > 1) { // quarter step: bounce only cancels in the sum
            EXPECT_GT(dec.bounces(), 0u);
        }
    }
}

TEST_P(QuadratureProperty, DroppedEdgesAreCountedNotDecoded) {
    const Mode m = GetParam();
    QuadratureDecoder dec({m.edges, m.rest, false});
    if (m.edges == 1) {
        // Quarter step: every edge is a detent, so a lost edge and the jump it causes cost two
        // detents; bounce is not filtered in this mode (it cancels in the sum), so run without.
        Drive drive{nullptr, 0, std::mt19937(5u), 0, 0};
        const Truth truth = run(&dec, m.rest, 100'000, 1, 0, 7, &drive, 0);
        EXPECT_GT(dec.invalid_transitions(), 100'000u / 7 / 2);
        EXPECT_LE(dec.invalid_transitions(), 100'000u / 7 + 1);
        EXPECT_LE(drive.decoded_cw, truth.cw);
        EXPECT_LE(drive.decoded_ccw, truth.ccw);
        EXPECT_GE(drive.decoded_cw + drive.decoded_ccw, truth.cw + truth.ccw - 2 * int64_t(100'000 / 7 + 1));
        return;
    }
    Drive drive{nullptr, 0, std::mt19937(99u + unsigned(m.edges)), 0, 0};
    const int drop_every = 7;
    const int64_t detents = 100'000;
    const uint64_t drops = uint64_t(detents / drop_every + (detents % drop_every > drop_every / 2 ? 1 : 0));
    {
        // An edge lost inside a detent (the next edge of the same detent reveals the jump):
        // every jump is counted and costs exactly the detent it happened in; nothing is added.
        const int drop_edge = m.edges == 4 ? 1 : 0;
        const Truth truth = run(&dec, m.rest, detents, m.edges, 2, drop_every, &drive, drop_edge);
        EXPECT_EQ(dec.invalid_transitions(), drops);
        EXPECT_LE(drive.decoded_cw, truth.cw);
        EXPECT_LE(drive.decoded_ccw, truth.ccw);
        EXPECT_EQ(drive.decoded_cw + drive.decoded_ccw, truth.cw + truth.ccw - int64_t(drops));
    }
    {
        // An edge lost anywhere, also just before the knob turns back (which can hide the
        // jump): still never a detent added, at most two lost per dropped edge.
        QuadratureDecoder dec2({m.edges, m.rest, false});
        Drive drive2{nullptr, 0, std::mt19937(7u + unsigned(m.edges)), 0, 0};
        const Truth truth = run(&dec2, m.rest, detents, m.edges, 2, drop_every, &drive2, -1);
        EXPECT_LE(dec2.invalid_transitions(), drops);
        EXPECT_GT(dec2.invalid_transitions(), drops / 2);
        EXPECT_LE(drive2.decoded_cw, truth.cw);
        EXPECT_LE(drive2.decoded_ccw, truth.ccw);
        EXPECT_GE(drive2.decoded_cw + drive2.decoded_ccw, truth.cw + truth.ccw - 2 * int64_t(drops));
    }
}

INSTANTIATE_TEST_SUITE_P(AllModes, QuadratureProperty,
                         ::testing::Values(Mode{4, 0}, Mode{4, 3}, Mode{2, 0}, Mode{2, 3}, Mode{1, 0}, Mode{1, 3}),
                         [](const auto& param_info) {
                             return "edges" + std::to_string(param_info.param.edges) + "_rest" +
                                    (param_info.param.rest == 0 ? std::string("00") : std::string("11"));
                         });

TEST(Quadrature, FullStepNeedsTheWholeCycle) {
    QuadratureDecoder dec({4, 3, false});
    dec.set_state(0b11);
    // 11 -> 10 -> 00 -> 01 -> 11 is counter-clockwise (the reverse of 00 -> 10 -> 11 -> 01).
    EXPECT_EQ(dec.feed(0b10), 0);
    EXPECT_EQ(dec.feed(0b00), 0);
    EXPECT_EQ(dec.feed(0b01), 0);
    EXPECT_EQ(dec.feed(0b11), -1);
    // Half way and back: nothing.
    EXPECT_EQ(dec.feed(0b10), 0);
    EXPECT_EQ(dec.feed(0b00), 0);
    EXPECT_EQ(dec.feed(0b10), 0);
    EXPECT_EQ(dec.feed(0b11), 0);
    // Clockwise.
    for (int s : {0b01, 0b00, 0b10}) EXPECT_EQ(dec.feed(s), 0);
    EXPECT_EQ(dec.feed(0b11), 1);
}

TEST(Quadrature, ReverseSwapsDirection) {
    QuadratureDecoder dec({4, 0, true});
    dec.set_state(0b00);
    for (int s : {0b10, 0b11, 0b01}) EXPECT_EQ(dec.feed(s), 0);
    EXPECT_EQ(dec.feed(0b00), -1);
}

TEST(Quadrature, JumpIsCountedAndResyncsAtRest) {
    QuadratureDecoder dec({4, 0, false});
    dec.set_state(0b00);
    EXPECT_EQ(dec.feed(0b11), 0); // both lines at once
    EXPECT_EQ(dec.invalid_transitions(), 1u);
    EXPECT_EQ(dec.feed(0b01), 0);
    EXPECT_EQ(dec.feed(0b00), 0); // arriving at rest only resynchronises
    for (int s : {0b10, 0b11, 0b01}) EXPECT_EQ(dec.feed(s), 0);
    EXPECT_EQ(dec.feed(0b00), 1);
}

TEST(Quadrature, StartingOffRestWaitsForRest) {
    QuadratureDecoder dec({4, 0, false});
    dec.set_state(0b11);
    EXPECT_EQ(dec.feed(0b01), 0);
    EXPECT_EQ(dec.feed(0b00), 0); // a partial detent seen from the middle is not counted
    for (int s : {0b10, 0b11, 0b01}) EXPECT_EQ(dec.feed(s), 0);
    EXPECT_EQ(dec.feed(0b00), 1);
}

TEST(Quadrature, RejectsBadConfig) {
    EXPECT_TRUE(valid_quadrature_config({4, 3, false}));
    EXPECT_FALSE(valid_quadrature_config({3, 3, false}));
    EXPECT_FALSE(valid_quadrature_config({4, 1, false}));
}

TEST(ButtonDebouncer, ChatterGivesOnePressAndOneRelease) {
    ButtonDebouncer deb(5'000'000);
    deb.reset(false);
    bool level = false;
    int changes = 0;
    // press with chatter inside the 5 ms window
    const std::pair<int64_t, bool> chatter[] = {{0, true}, {200'000, false}, {400'000, true}, {600'000, false}, {800'000, true}};
    for (const auto& [t, l] : chatter)
        if (deb.feed(l, t, &level)) ++changes;
    EXPECT_EQ(changes, 1);
    EXPECT_TRUE(level);
    EXPECT_EQ(deb.rejected(), 4u);
    int64_t t_acc = 0;
    EXPECT_FALSE(deb.poll(6'000'000, &level, &t_acc)); // settled pressed: nothing new
    // release with chatter that ends released inside the window: taken at the window's end
    EXPECT_TRUE(deb.feed(false, 10'000'000, &level));
    EXPECT_FALSE(deb.feed(true, 10'100'000, &level));
    EXPECT_FALSE(deb.feed(false, 10'200'000, &level));
    EXPECT_FALSE(deb.poll(15'000'000, &level, &t_acc));
    EXPECT_FALSE(deb.level());
}

TEST(ButtonDebouncer, LevelThatSettlesDuringTheWindowIsTakenAtItsEnd) {
    ButtonDebouncer deb(5'000'000);
    deb.reset(false);
    bool level = false;
    EXPECT_TRUE(deb.feed(true, 0, &level));           // press
    EXPECT_FALSE(deb.feed(false, 1'000'000, &level)); // a short tap: released inside the window
    EXPECT_EQ(deb.next_deadline(), 6'000'000);        // quiet for 5 ms from the last edge
    int64_t t_acc = 0;
    EXPECT_FALSE(deb.poll(5'999'999, &level, &t_acc));
    EXPECT_TRUE(deb.poll(6'000'000, &level, &t_acc));
    EXPECT_FALSE(level);
    EXPECT_EQ(t_acc, 6'000'000);
}

TEST(ButtonDebouncer, BounceLongerThanOneWindowIsOnePress) {
    // Bounce 1 ms apart for 7 ms (what one click's bounce became under QEMU): a fixed 5 ms
    // window would end mid-bounce and take the next opposite edge as a release.
    for (bool reads : {false, true}) {
        ButtonDebouncer deb(5'000'000, reads);
        deb.reset(false);
        bool level = false;
        int changes = 0;
        for (int k = 0; k <= 7; ++k)
            if (deb.feed(k % 2 == 0, int64_t(k) * 1'000'000, &level)) ++changes;
        // ends pressed (k = 7 is a release edge, k = 8's press edge closes the burst)
        if (deb.feed(true, 7'500'000, &level)) ++changes;
        EXPECT_EQ(changes, 1) << "reads " << reads;
        EXPECT_TRUE(deb.level());
        EXPECT_EQ(deb.next_deadline(), 12'500'000);
        int64_t t_acc = 0;
        EXPECT_FALSE(deb.poll(12'500'000, &level, &t_acc));
        if (reads) {
            EXPECT_FALSE(deb.settle(true, 12'600'000, &level));
        }
        EXPECT_TRUE(deb.level());
    }
}

// A bouncing release whose last rising edge was lost below us (gpio-sim's irq_sim while its
// interrupt is masked, v1's kfifo overflow): the last edge seen says "pressed" while the line
// is released. Taking the last edge at the window's end gave release, press (an extra click that
// switches the knob's axis back); with a read of the line at the window's end it is one release.
namespace {
struct LostEdgeRun {
    std::vector<InputEvent> events;
    bool asked_for_read = false;
    uint64_t corrected = 0;
};
LostEdgeRun bouncing_release_with_lost_last_edge(bool read_at_window_end) {
    EncoderConfig c;
    c.quadrature = {4, 3, false};
    c.has_button = true;
    c.button_active_low = true;
    c.debounce_ns = 5'000'000;
    c.button_read_at_window_end = read_at_window_end;
    EncoderCore core(c);
    core.start(1, 1, 1, 0); // released at open
    LostEdgeRun run;
    core.edge(EncoderLine::sw, 0, 1'000'000, &run.events); // a clean press
    core.poll(10'000'000, &run.events);
    if (core.button_needs_read()) core.button_level(0, 10'000'000, &run.events); // still held
    // The release bounces: up, down, up, down, [up: lost]. The line ends released (1).
    const int64_t t0 = 100'000'000;
    const int levels[] = {1, 0, 1, 0};
    for (int k = 0; k < 4; ++k) core.edge(EncoderLine::sw, levels[k], t0 + k * 300'000, &run.events);
    core.poll(t0 + 5'900'000, &run.events); // the window ends: quiet 5 ms after the last edge
    run.asked_for_read = core.button_needs_read();
    if (run.asked_for_read) core.button_level(1, t0 + 5'900'100, &run.events); // the line's real level
    core.poll(t0 + 50'000'000, &run.events);
    if (core.button_needs_read()) core.button_level(1, t0 + 50'000'000, &run.events);
    run.corrected = core.button_reads_corrected();
    return run;
}
} // namespace

TEST(ButtonDebouncer, LostLastEdgeOfABouncingReleaseIsOneReleaseWithAReadAtTheWindowEnd) {
    const LostEdgeRun run = bouncing_release_with_lost_last_edge(true);
    EXPECT_TRUE(run.asked_for_read);
    EXPECT_EQ(run.corrected, 1u); // the read disagreed with the last edge once: the lost one
    ASSERT_EQ(run.events.size(), 2u);
    EXPECT_EQ(run.events[0].type, InputEventType::press);
    EXPECT_EQ(run.events[1].type, InputEventType::release);
    EXPECT_EQ(run.events[1].t_ns, 100'000'000);
}

TEST(ButtonDebouncer, LostLastEdgeWithoutReadsGivesTheExtraPress) {
    // The old behaviour, kept for the mock and the fuzzer (no edge is ever lost there): this is
    // what the read fixes, so the fixture above really loses an edge.
    const LostEdgeRun run = bouncing_release_with_lost_last_edge(false);
    EXPECT_FALSE(run.asked_for_read);
    ASSERT_EQ(run.events.size(), 3u);
    EXPECT_EQ(run.events[2].type, InputEventType::press);
}

TEST(ButtonDebouncer, EdgesStampedBeforeTheReadAreHistory) {
    // v1 merge hold-back: chatter read from the kernel after the settle read, stamped before it.
    ButtonDebouncer deb(5'000'000, true);
    deb.reset(false);
    bool level = false;
    int64_t t_acc = 0;
    EXPECT_TRUE(deb.feed(true, 0, &level));
    EXPECT_FALSE(deb.poll(5'000'000, &level, &t_acc)); // asks for a read instead
    EXPECT_TRUE(deb.needs_read());
    EXPECT_EQ(deb.next_deadline(), -1);
    EXPECT_TRUE(deb.settle(false, 5'200'000, &level)); // released by now
    EXPECT_FALSE(level);
    EXPECT_FALSE(deb.needs_read());
    EXPECT_EQ(deb.next_deadline(), 10'200'000);
    const uint64_t before = deb.rejected();
    EXPECT_FALSE(deb.feed(false, 4'900'000, &level)); // held-back edges of that release
    EXPECT_FALSE(deb.feed(true, 5'100'000, &level));
    EXPECT_EQ(deb.rejected(), before + 2);
    EXPECT_FALSE(deb.poll(10'200'000, &level, &t_acc));
    EXPECT_FALSE(deb.settle(false, 10'300'000, &level)); // no change: no event
    EXPECT_TRUE(deb.feed(true, 20'000'000, &level));   // a new press after the read counts
    EXPECT_TRUE(level);
}

TEST(ButtonDebouncer, WithReadsAnEdgeAfterAnUnpolledWindowIsJudgedByItself) {
    // The loop was late: the window ended unpolled and the next edge is a real new press. The
    // lost edge left raw "pressed" behind; the new edge must still be a press, not nothing.
    ButtonDebouncer deb(5'000'000, true);
    deb.reset(true); // pressed
    bool level = true;
    EXPECT_TRUE(deb.feed(false, 0, &level)); // release; its bounce: down, [up lost]
    EXPECT_FALSE(deb.feed(true, 300'000, &level));
    EXPECT_TRUE(deb.feed(true, 200'000'000, &level)); // pressed again, long after the window
    EXPECT_TRUE(level);
    EXPECT_FALSE(deb.needs_read()); // a new window started: the old read is moot
}

TEST(ButtonTracker, LongPressOnceWhileHeld) {
    ButtonTracker tr(800'000'000);
    std::vector<InputEvent> ev;
    tr.set(true, 1'000'000'000, &ev);
    EXPECT_EQ(tr.next_deadline(), 1'800'000'000);
    tr.poll(1'700'000'000, &ev);
    tr.poll(1'900'000'000, &ev);
    tr.poll(2'900'000'000, &ev);
    tr.set(false, 3'000'000'000, &ev);
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[0].type, InputEventType::press);
    EXPECT_EQ(ev[1].type, InputEventType::long_press);
    EXPECT_EQ(ev[1].t_ns, 1'800'000'000);
    EXPECT_EQ(ev[2].type, InputEventType::release);
}

TEST(EncoderCore, ActiveLowButtonAndRotation) {
    EncoderConfig c;
    c.quadrature = {4, 3, false};
    c.has_button = true;
    c.button_active_low = true;
    c.debounce_ns = 1'000'000;
    EncoderCore core(c);
    core.start(1, 1, 1, 0);
    std::vector<InputEvent> ev;
    // clockwise from 11: 11 -> 01 -> 00 -> 10 -> 11 (A leads)
    core.edge(EncoderLine::a, 0, 10, &ev);
    core.edge(EncoderLine::b, 0, 20, &ev);
    core.edge(EncoderLine::a, 1, 30, &ev);
    core.edge(EncoderLine::b, 1, 40, &ev);
    core.edge(EncoderLine::sw, 0, 50, &ev); // pressed (active low)
    core.edge(EncoderLine::sw, 1, 60, &ev); // chatter
    core.edge(EncoderLine::sw, 0, 70, &ev);
    core.poll(2'000'000, &ev);
    core.edge(EncoderLine::sw, 1, 3'000'000, &ev); // release
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[0].type, InputEventType::rotate);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[0].t_ns, 40);
    EXPECT_EQ(ev[1].type, InputEventType::press);
    EXPECT_EQ(ev[2].type, InputEventType::release);
    EXPECT_EQ(core.bounces_rejected(), 2u);
}

TEST(MergeLineEdges, InterleavedFdsAreOrderedByTime) {
    // A read first (all of its queue), then B: per-line order only.
    std::vector<LineEdge> pending = {
        {EncoderLine::a, 0, 100}, {EncoderLine::a, 1, 300}, {EncoderLine::a, 0, 500},
        {EncoderLine::b, 0, 200}, {EncoderLine::b, 1, 400}, {EncoderLine::b, 0, 600},
    };
    std::vector<LineEdge> ready;
    merge_line_edges(&pending, 450, &ready);
    ASSERT_EQ(ready.size(), 4u);
    for (size_t k = 0; k < ready.size(); ++k) EXPECT_EQ(ready[k].t_ns, int64_t(100 * (k + 1)));
    ASSERT_EQ(pending.size(), 2u);
    EXPECT_EQ(pending[0].t_ns, 500);
    merge_line_edges(&pending, 1000, &ready);
    EXPECT_TRUE(pending.empty());
    EXPECT_EQ(ready.size(), 6u);
    EXPECT_EQ(ready[5].t_ns, 600);
}

TEST(MergeLineEdges, MergedOrderDecodesWhereFdOrderMakesFalseSteps) {
    // Two clockwise detents from 11 (cw: 11 -> 01 -> 00 -> 10 -> 11): A and B alternate.
    std::vector<LineEdge> a_fd, b_fd;
    int64_t t = 0;
    for (int d = 0; d < 2; ++d) {
        a_fd.push_back({EncoderLine::a, 0, t += 100});
        b_fd.push_back({EncoderLine::b, 0, t += 100});
        a_fd.push_back({EncoderLine::a, 1, t += 100});
        b_fd.push_back({EncoderLine::b, 1, t += 100});
    }
    auto decode = [](const std::vector<LineEdge>& edges, uint64_t* invalid) {
        EncoderConfig c;
        c.quadrature = {4, 3, false};
        EncoderCore core(c);
        core.start(1, 1, 1, 0);
        std::vector<InputEvent> ev;
        for (const LineEdge& e : edges) core.edge(e.line, e.level, e.t_ns, &ev);
        *invalid = core.decoder().invalid_transitions();
        int sum = 0;
        for (const auto& x : ev) sum += x.detents;
        return sum;
    };
    std::vector<LineEdge> fd_order = a_fd;
    fd_order.insert(fd_order.end(), b_fd.begin(), b_fd.end());
    uint64_t invalid_fd = 0, invalid_merged = 0;
    const int naive = decode(fd_order, &invalid_fd);
    std::vector<LineEdge> merged, pending = fd_order;
    merge_line_edges(&pending, t, &merged);
    EXPECT_EQ(decode(merged, &invalid_merged), 2);
    EXPECT_EQ(invalid_merged, 0u);
    EXPECT_TRUE(naive != 2 || invalid_fd > 0); // fd-by-fd order is wrong
}

} // namespace
} // namespace pl
