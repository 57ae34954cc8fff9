// test_kms_flip.cpp: the page-flip state machine alone, with fake buffer tokens.
#include <gtest/gtest.h>

#include <cerrno>

#include "kms/kms_flip.h"

using pl::FlipMachine;

namespace {
constexpr pl::FlipBuffer A = 0xA0, B = 0xB0, C = 0xC0;
}

TEST(KmsFlip, ModesetThenFlipsReleaseThePreviousBuffer) {
    FlipMachine m;
    EXPECT_TRUE(pl::flip_ready(m));
    auto out = pl::flip_modeset_done(m, A, 1000);
    EXPECT_EQ(out.release, 0u);
    EXPECT_TRUE(out.error.empty());
    EXPECT_EQ(m.shown, A);
    EXPECT_EQ(m.last_present_ns, 1000);

    out = pl::flip_queued(m, B, 0, 2000);
    EXPECT_TRUE(out.error.empty());
    EXPECT_EQ(out.release, 0u); // A is still on screen until the vblank
    EXPECT_FALSE(pl::flip_ready(m));
    EXPECT_EQ(m.last_present_ns, 1000); // not presented yet

    out = pl::flip_completed(m, 16'000'000);
    EXPECT_EQ(out.release, A);
    EXPECT_EQ(m.shown, B);
    EXPECT_EQ(m.pending, 0u);
    EXPECT_TRUE(pl::flip_ready(m));
    EXPECT_EQ(m.last_present_ns, 16'000'000); // the event's timestamp, not "now"

    out = pl::flip_queued(m, C, 0, 17'000'000);
    out = pl::flip_completed(m, 32'000'000);
    EXPECT_EQ(out.release, B);
    EXPECT_EQ(m.flips, 2u);
}

TEST(KmsFlip, QueueWhilePendingIsRefusedAndKeepsTheQueuedFlip) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    pl::flip_queued(m, B, 0, 1);
    auto out = pl::flip_queued(m, C, 0, 2);
    EXPECT_EQ(out.release, C);
    EXPECT_FALSE(out.error.empty());
    EXPECT_EQ(m.pending, B);
    EXPECT_FALSE(pl::flip_ready(m));
}

TEST(KmsFlip, EbusyDropsTheFrameUntilItPersists) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    auto out = pl::flip_queued(m, B, EBUSY, 1);
    EXPECT_EQ(out.release, B);
    EXPECT_TRUE(out.error.empty());
    EXPECT_TRUE(pl::flip_ready(m));
    EXPECT_EQ(m.shown, A);
    EXPECT_EQ(m.dropped, 1u);
    // A success resets the count.
    pl::flip_queued(m, B, 0, 2);
    pl::flip_completed(m, 3);
    EXPECT_EQ(m.consecutive_busy, 0);
    for (int i = 1; i < pl::kFlipMaxConsecutiveBusy; ++i) {
        out = pl::flip_queued(m, C, EBUSY, 10 + i);
        ASSERT_TRUE(out.error.empty()) << i;
    }
    out = pl::flip_queued(m, C, EBUSY, 1000);
    EXPECT_EQ(out.release, C);
    EXPECT_NE(out.error.find("EBUSY"), std::string::npos) << out.error;
    // Every refusal is counted (the exit log's "EBUSY" figure), the success in between is not.
    EXPECT_EQ(m.busy, 1u + static_cast<uint64_t>(pl::kFlipMaxConsecutiveBusy));
}

TEST(KmsFlip, OtherErrorsAreNamed) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    auto out = pl::flip_queued(m, B, EACCES, 1);
    EXPECT_EQ(out.release, B);
    EXPECT_NE(out.error.find("DRM master"), std::string::npos) << out.error;
    out = pl::flip_queued(m, B, EINVAL, 1);
    EXPECT_NE(out.error.find("page flip failed"), std::string::npos) << out.error;
    EXPECT_TRUE(pl::flip_ready(m));
    EXPECT_EQ(m.shown, A);
}

TEST(KmsFlip, StrayEventIsIgnored) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 5);
    auto out = pl::flip_completed(m, 99);
    EXPECT_EQ(out.release, 0u);
    EXPECT_EQ(m.stray_events, 1u);
    EXPECT_EQ(m.shown, A);
    EXPECT_EQ(m.last_present_ns, 5);
}

TEST(KmsFlip, LostEventTimesOut) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    pl::flip_queued(m, B, 0, 1'000);
    auto out = pl::flip_check_timeout(m, 400'000'000, 500'000'000);
    EXPECT_EQ(out.release, 0u);
    EXPECT_FALSE(pl::flip_ready(m));
    out = pl::flip_check_timeout(m, 600'000'000, 500'000'000);
    EXPECT_EQ(out.release, A);
    EXPECT_TRUE(pl::flip_ready(m));
    EXPECT_EQ(m.shown, B);
    EXPECT_EQ(m.timeouts, 1u);
    // The late event then counts as stray and releases nothing twice.
    out = pl::flip_completed(m, 700'000'000);
    EXPECT_EQ(out.release, 0u);
    EXPECT_EQ(m.stray_events, 1u);
}

TEST(KmsFlip, ModesetWhilePendingIsRefused) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    pl::flip_queued(m, B, 0, 1);
    auto out = pl::flip_modeset_done(m, C, 2);
    EXPECT_EQ(out.release, C);
    EXPECT_FALSE(out.error.empty());
    EXPECT_EQ(m.pending, B);
}

TEST(KmsFlip, RepeatedTimeoutsAreUnhealthyOneIsNot) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    int64_t t = 0;
    pl::FlipBuffer next = B;
    for (int i = 0; i < pl::kFlipMaxConsecutiveTimeouts; ++i) {
        EXPECT_TRUE(pl::flip_health(m).empty()) << i;
        pl::flip_queued(m, next, 0, t);
        t += 600'000'000;
        pl::flip_check_timeout(m, t, 500'000'000);
        next = next == B ? C : B;
    }
    EXPECT_NE(pl::flip_health(m).find("stopped completing"), std::string::npos);
    // A real event in between resets the count.
    FlipMachine ok;
    pl::flip_modeset_done(ok, A, 0);
    pl::flip_queued(ok, B, 0, 0);
    pl::flip_check_timeout(ok, 600'000'000, 500'000'000);
    pl::flip_queued(ok, C, 0, 700'000'000);
    pl::flip_completed(ok, 710'000'000);
    EXPECT_EQ(ok.consecutive_timeouts, 0);
    EXPECT_TRUE(pl::flip_health(ok).empty());
}

TEST(KmsFlip, OutOfMemoryNamesTheModeAndTheMemory) {
    FlipMachine m;
    pl::flip_modeset_done(m, A, 0);
    auto out = pl::flip_queued(m, B, ENOMEM, 1);
    EXPECT_EQ(out.release, B); // the frame is given back, nothing is left pending
    EXPECT_FALSE(out.error.empty());
    EXPECT_TRUE(pl::flip_ready(m));
    // What the display reports instead of "Cannot allocate memory" (bochs' 16 MB at 1080p).
    const std::string first = pl::flip_out_of_memory_error(1920, 1080, m.flips);
    EXPECT_NE(first.find("the first page flip failed"), std::string::npos) << first;
    EXPECT_NE(first.find("ENOMEM"), std::string::npos) << first;
    EXPECT_NE(first.find("1920x1080"), std::string::npos) << first;
    EXPECT_NE(first.find("2 x 7.9 MiB = 15.8 MiB"), std::string::npos) << first;
    EXPECT_NE(first.find("drm_mode"), std::string::npos) << first;
    EXPECT_EQ(first.find('\n'), std::string::npos);
    const std::string later = pl::flip_out_of_memory_error(640, 480, 7);
    EXPECT_NE(later.find("after 7 flips"), std::string::npos) << later;
    EXPECT_NE(later.find("2 x 1.2 MiB = 2.3 MiB"), std::string::npos) << later;
}
