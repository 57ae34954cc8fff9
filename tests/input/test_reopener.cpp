// test_reopener.cpp: the reconnect state machine alone (input/reopener.h), on a made-up clock:
// which events it sends, when the next try is due, and what it counts.
#include <gtest/gtest.h>

#include "input/reopener.h"

namespace pl {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(Reopener, StartsOpenWithNoDeadline) {
    const Reopener r = make_reopener(250);
    EXPECT_TRUE(r.open);
    EXPECT_EQ(r.interval_ns, 250 * kMs);
    EXPECT_EQ(reopen_deadline(r), -1);
    EXPECT_FALSE(reopen_due(r, 0));
    EXPECT_FALSE(reopen_due(r, 1'000'000 * kMs));
}

TEST(Reopener, LostSendsOneLostAndTriesOneIntervalLater) {
    Reopener r = make_reopener(250);
    std::vector<InputEvent> out;
    reopen_lost(r, 1000 * kMs, &out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].type, InputEventType::lost);
    EXPECT_EQ(out[0].t_ns, 1000 * kMs);
    EXPECT_FALSE(r.open);
    EXPECT_EQ(reopen_deadline(r), 1250 * kMs);
    EXPECT_FALSE(reopen_due(r, 1249 * kMs));
    EXPECT_TRUE(reopen_due(r, 1250 * kMs));
    // A second failure seen while closed (a read error after the hang-up) sends nothing more.
    reopen_lost(r, 1100 * kMs, &out);
    EXPECT_EQ(out.size(), 1u);
    EXPECT_EQ(reopen_deadline(r), 1250 * kMs);
}

TEST(Reopener, FailedTriesStepTheDeadlineFromTheTry) {
    Reopener r = make_reopener(100);
    std::vector<InputEvent> out;
    reopen_lost(r, 0, &out);
    out.clear();
    // The loop may call late: the next try counts from when this one happened.
    EXPECT_FALSE(reopen_result(r, false, 130 * kMs, &out));
    EXPECT_TRUE(out.empty());
    EXPECT_EQ(reopen_deadline(r), 230 * kMs);
    EXPECT_FALSE(reopen_due(r, 229 * kMs));
    EXPECT_FALSE(reopen_result(r, false, 230 * kMs, &out));
    EXPECT_EQ(r.failed_tries, 2u);
    EXPECT_EQ(r.reconnects, 0u);
    EXPECT_FALSE(r.open);
}

TEST(Reopener, BackSendsConnectedAndCounts) {
    Reopener r = make_reopener(250);
    std::vector<InputEvent> out;
    for (int k = 1; k <= 3; ++k) {
        const int64_t t = k * 10'000 * kMs;
        reopen_lost(r, t, &out);
        EXPECT_FALSE(reopen_result(r, false, t + 250 * kMs, &out));
        EXPECT_TRUE(reopen_result(r, true, t + 500 * kMs, &out));
        EXPECT_TRUE(r.open);
        EXPECT_EQ(reopen_deadline(r), -1);
        EXPECT_EQ(r.reconnects, uint64_t(k));
    }
    ASSERT_EQ(out.size(), 6u);
    for (size_t i = 0; i < out.size(); ++i) {
        EXPECT_EQ(out[i].type, i % 2 == 0 ? InputEventType::lost : InputEventType::connected) << i;
        EXPECT_EQ(out[i].detents, 0);
    }
    EXPECT_EQ(out[1].t_ns, 10'500 * kMs);
    EXPECT_EQ(r.failed_tries, 3u);
}

TEST(Reopener, AResultWhileOpenChangesNothing) {
    Reopener r = make_reopener(250);
    std::vector<InputEvent> out;
    EXPECT_TRUE(reopen_result(r, true, 5, &out));
    EXPECT_TRUE(reopen_result(r, false, 6, &out));
    EXPECT_TRUE(out.empty());
    EXPECT_TRUE(r.open);
    EXPECT_EQ(r.reconnects, 0u);
    EXPECT_EQ(r.failed_tries, 0u);
}

} // namespace
} // namespace pl
