// test_kms_hotplug.cpp: the hotplug decisions (monitor power-cycled, swapped, gone).
#include <gtest/gtest.h>

#include "kms/kms_hotplug.h"

using pl::HotplugAction;
using pl::ModeInfo;

namespace {
ModeInfo m1080p60(uint32_t type = 0) { return {1920, 1080, 148500, 2200, 1125, 0, 0, type}; }
ModeInfo m1080p50() { return {1920, 1080, 148500, 2640, 1125, 0, 0, 0}; }
ModeInfo m4k30(uint32_t type = 0) { return {3840, 2160, 297000, 4400, 2250, 0, 0, type}; }
} // namespace

TEST(KmsHotplug, Transitions) {
    EXPECT_EQ(pl::hotplug_action(false, true, false), HotplugAction::modeset); // monitor came back
    EXPECT_EQ(pl::hotplug_action(false, true, true), HotplugAction::modeset);
    EXPECT_EQ(pl::hotplug_action(true, false, false), HotplugAction::lost);
    EXPECT_EQ(pl::hotplug_action(false, false, false), HotplugAction::none);
    EXPECT_EQ(pl::hotplug_action(true, true, true), HotplugAction::none);     // unrelated event
    EXPECT_EQ(pl::hotplug_action(true, true, false), HotplugAction::modeset); // swapped monitor
}

TEST(KmsHotplug, ModeOfferedComparesTimings) {
    std::vector<ModeInfo> modes = {m1080p50(), m4k30()};
    EXPECT_FALSE(pl::mode_offered(modes, m1080p60()));
    modes.push_back(m1080p60(pl::kDrmModeTypePreferred)); // type bits do not matter
    EXPECT_TRUE(pl::mode_offered(modes, m1080p60()));
}

TEST(KmsHotplug, ReturningMonitorKeepsTheSurfaceSize) {
    size_t i = 99;
    std::string error;
    // Same monitor back: its preferred mode has the surface size.
    ASSERT_TRUE(pl::choose_mode_after_hotplug({m1080p50(), m1080p60(pl::kDrmModeTypePreferred)}, {}, 1920, 1080, &i, &error)) << error;
    EXPECT_EQ(i, 1u);
    // A 4K monitor that also offers 1080p: 1080p, the fastest one.
    ASSERT_TRUE(pl::choose_mode_after_hotplug({m4k30(pl::kDrmModeTypePreferred), m1080p50(), m1080p60()}, {}, 1920, 1080, &i, &error)) << error;
    EXPECT_EQ(i, 2u);
    // A configured mode is kept.
    ASSERT_TRUE(pl::choose_mode_after_hotplug({m1080p60(pl::kDrmModeTypePreferred), m1080p50()}, {1920, 1080, 50}, 1920, 1080, &i, &error)) << error;
    EXPECT_EQ(i, 1u);
    // No mode of that size: an error that says a restart picks the new one.
    EXPECT_FALSE(pl::choose_mode_after_hotplug({m4k30(pl::kDrmModeTypePreferred)}, {}, 1920, 1080, &i, &error));
    EXPECT_NE(error.find("without a 1920x1080 mode"), std::string::npos) << error;
}
