// test_kms_modeset.cpp: connector / mode / CRTC / plane choice and config string parsing.
#include <gtest/gtest.h>

#include "kms/kms_modeset.h"

using pl::ConnectorInfo;
using pl::ModeInfo;
using pl::ModeRequest;

namespace {
// Real CEA timings so the refresh is computed, not stored.
ModeInfo m1080p60(uint32_t type = 0) { return {1920, 1080, 148500, 2200, 1125, 0, 0, type}; }
ModeInfo m1080p5994() { return {1920, 1080, 148352, 2200, 1125, 0, 0, 0}; }
ModeInfo m1080p50() { return {1920, 1080, 148500, 2640, 1125, 0, 0, 0}; }
ModeInfo m1080i60() { return {1920, 1080, 74250, 2200, 1125, 0, pl::kDrmModeFlagInterlace, 0}; }
ModeInfo m720p60(uint32_t type = 0) { return {1280, 720, 74250, 1650, 750, 0, 0, type}; }
ModeInfo m4k30() { return {3840, 2160, 297000, 4400, 2250, 0, 0, 0}; }
ModeInfo m4k60() { return {3840, 2160, 594000, 4400, 2250, 0, 0, 0}; }

ConnectorInfo conn(uint32_t id, uint32_t type, uint32_t type_id, bool connected, std::vector<ModeInfo> modes) {
    ConnectorInfo c;
    c.id = id;
    c.type = type;
    c.type_id = type_id;
    c.connected = connected;
    c.modes = std::move(modes);
    return c;
}
constexpr uint32_t kHdmiA = 11, kDsi = 16, kComposite = 5;
} // namespace

TEST(KmsMode, RefreshComputedLikeTheKernel) {
    EXPECT_NEAR(pl::mode_refresh_hz(m1080p60()), 60.0, 1e-9);
    EXPECT_NEAR(pl::mode_refresh_hz(m1080p5994()), 59.94, 0.01);
    EXPECT_NEAR(pl::mode_refresh_hz(m1080p50()), 50.0, 1e-9);
    EXPECT_NEAR(pl::mode_refresh_hz(m1080i60()), 60.0, 1e-9); // fields per second
    EXPECT_EQ(pl::mode_refresh_hz(ModeInfo{}), 0.0);
    EXPECT_EQ(pl::describe_mode(m1080p60()), "1920x1080@60.00");
}

TEST(KmsMode, ParseRequest) {
    ModeRequest r;
    std::string error;
    ASSERT_TRUE(pl::parse_mode_request("1920x1080", &r, &error)) << error;
    EXPECT_EQ(r.width, 1920);
    EXPECT_EQ(r.height, 1080);
    EXPECT_EQ(r.refresh_hz, 0.0);
    ASSERT_TRUE(pl::parse_mode_request("1280x720@59.94", &r, &error)) << error;
    EXPECT_EQ(r.width, 1280);
    EXPECT_NEAR(r.refresh_hz, 59.94, 1e-12);
    ASSERT_TRUE(pl::parse_mode_request("", &r, &error));
    EXPECT_TRUE(r.empty());
    for (const char* bad : {"1920", "1920x", "x1080", "1920x1080@", "1920x1080@abc", "-5x10", "1920X1080",
                            "1920x1080x3", "0x0", "99999x10", "1920x1080@0", "19 20x1080"}) {
        error.clear();
        EXPECT_FALSE(pl::parse_mode_request(bad, &r, &error)) << bad;
        EXPECT_NE(error.find(bad), std::string::npos) << error;
    }
}

TEST(KmsMode, PreferredWinsWhenNothingConfigured) {
    std::vector<ModeInfo> modes = {m4k60(), m720p60(pl::kDrmModeTypePreferred), m1080p60()};
    size_t i = 99;
    ASSERT_TRUE(pl::choose_mode(modes, {}, &i, nullptr));
    EXPECT_EQ(i, 1u);
}

TEST(KmsMode, LargestThenFastestWithoutPreferred) {
    std::vector<ModeInfo> modes = {m1080p60(), m4k30(), m720p60(), m4k60(), m1080i60()};
    size_t i = 99;
    ASSERT_TRUE(pl::choose_mode(modes, {}, &i, nullptr));
    EXPECT_EQ(i, 3u);
    // Progressive beats interlaced of the same size.
    std::vector<ModeInfo> same = {m1080i60(), m1080p50()};
    ASSERT_TRUE(pl::choose_mode(same, {}, &i, nullptr));
    EXPECT_EQ(i, 1u);
}

TEST(KmsMode, ConfiguredSizeAndRefresh) {
    std::vector<ModeInfo> modes = {m1080p50(), m1080p5994(), m720p60(pl::kDrmModeTypePreferred), m1080i60()};
    size_t i = 99;
    std::string error;
    ASSERT_TRUE(pl::choose_mode(modes, {1920, 1080, 60}, &i, &error)) << error;
    EXPECT_EQ(i, 1u); // 59.94 is within 1 Hz of 60, the progressive one wins over 1080i60
    ASSERT_TRUE(pl::choose_mode(modes, {1920, 1080, 50}, &i, &error)) << error;
    EXPECT_EQ(i, 0u);
    ASSERT_TRUE(pl::choose_mode(modes, {1920, 1080, 0}, &i, &error)) << error;
    EXPECT_EQ(i, 1u); // no refresh asked: fastest progressive
    EXPECT_FALSE(pl::choose_mode(modes, {1920, 1080, 75}, &i, &error));
    EXPECT_NE(error.find("1920x1080@75 is not offered"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_mode(modes, {3840, 2160, 0}, &i, &error));
    EXPECT_NE(error.find("1280x720@60.00"), std::string::npos) << error; // lists what there is
    EXPECT_FALSE(pl::choose_mode({}, {}, &i, &error));
}

TEST(KmsMode, ConfiguredSizePrefersPreferredAmongThatSize) {
    std::vector<ModeInfo> modes = {m1080p60(), m1080p50()};
    modes[1].type = pl::kDrmModeTypePreferred;
    size_t i = 99;
    ASSERT_TRUE(pl::choose_mode(modes, {1920, 1080, 0}, &i, nullptr));
    EXPECT_EQ(i, 1u);
}

TEST(KmsConnector, NamesRoundTrip) {
    EXPECT_EQ(pl::connector_name(kHdmiA, 1), "HDMI-A-1");
    EXPECT_EQ(pl::connector_name(kDsi, 1), "DSI-1");
    EXPECT_EQ(pl::connector_name(kComposite, 1), "Composite-1");
    EXPECT_EQ(pl::connector_name(999, 2), "Unknown-2");
    uint32_t type = 0, id = 0;
    std::string error;
    ASSERT_TRUE(pl::parse_connector_name("HDMI-A-2", &type, &id, &error)) << error;
    EXPECT_EQ(type, kHdmiA);
    EXPECT_EQ(id, 2u);
    ASSERT_TRUE(pl::parse_connector_name("DVI-I-1", &type, &id, &error)) << error;
    EXPECT_EQ(type, 2u);
    for (const char* bad : {"HDMI", "HDMI-A-", "HDMI-A-0", "HDMI-C-1", "hdmi-a-1", "", "-1", "HDMI-A-x"}) {
        EXPECT_FALSE(pl::parse_connector_name(bad, &type, &id, &error)) << bad;
    }
    EXPECT_FALSE(pl::parse_connector_name("HDMI-C-1", &type, &id, &error));
    EXPECT_NE(error.find("unknown type \"HDMI-C\""), std::string::npos) << error;
}

TEST(KmsConnector, FirstConnectedOrConfigured) {
    std::vector<ConnectorInfo> cs = {conn(31, kHdmiA, 1, false, {}), conn(41, kHdmiA, 2, true, {m1080p60()}),
                                     conn(51, kDsi, 1, true, {m720p60()})};
    size_t i = 99;
    std::string error;
    ASSERT_TRUE(pl::choose_connector(cs, "", &i, &error)) << error;
    EXPECT_EQ(i, 1u);
    ASSERT_TRUE(pl::choose_connector(cs, "DSI-1", &i, &error)) << error;
    EXPECT_EQ(i, 2u);
    EXPECT_FALSE(pl::choose_connector(cs, "HDMI-A-1", &i, &error));
    EXPECT_NE(error.find("HDMI-A-1 has no monitor connected"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_connector(cs, "DP-1", &i, &error));
    EXPECT_NE(error.find("DP-1 does not exist"), std::string::npos) << error;
    EXPECT_NE(error.find("HDMI-A-2 (connected)"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_connector(cs, "bogus", &i, &error));
}

TEST(KmsConnector, ConnectedWithoutModesIsSkippedOrNamed) {
    std::vector<ConnectorInfo> cs = {conn(31, kHdmiA, 1, true, {}), conn(41, kHdmiA, 2, true, {m720p60()})};
    size_t i = 99;
    std::string error;
    ASSERT_TRUE(pl::choose_connector(cs, "", &i, &error));
    EXPECT_EQ(i, 1u);
    EXPECT_FALSE(pl::choose_connector(cs, "HDMI-A-1", &i, &error));
    EXPECT_NE(error.find("offers no modes"), std::string::npos) << error;
    cs[1].connected = false;
    EXPECT_FALSE(pl::choose_connector(cs, "", &i, &error));
    EXPECT_NE(error.find("no connected connector"), std::string::npos) << error;
}

TEST(KmsCrtc, KeepsTheCurrentCrtcElseFirstPossible) {
    std::vector<uint32_t> crtcs = {70, 80, 90};
    std::vector<pl::EncoderInfo> encoders = {{100, 0, 0b110}, {101, 90, 0b100}};
    ConnectorInfo c = conn(41, kHdmiA, 1, true, {m1080p60()});
    c.encoder_ids = {100, 101};
    uint32_t crtc = 0;
    int index = -1;
    std::string error;
    ASSERT_TRUE(pl::choose_crtc(c, encoders, crtcs, &crtc, &index, &error)) << error;
    EXPECT_EQ(crtc, 80u); // encoder 100's first possible CRTC (bit 1)
    EXPECT_EQ(index, 1);
    c.encoder_id = 101; // already driven through encoder 101 on CRTC 90
    ASSERT_TRUE(pl::choose_crtc(c, encoders, crtcs, &crtc, &index, &error)) << error;
    EXPECT_EQ(crtc, 90u);
    EXPECT_EQ(index, 2);
    c.encoder_id = 0;
    c.encoder_ids = {555};
    EXPECT_FALSE(pl::choose_crtc(c, encoders, crtcs, &crtc, &index, &error));
    EXPECT_NE(error.find("HDMI-A-1"), std::string::npos) << error;
}

TEST(KmsPlane, PrimaryForCrtcWithFormat) {
    constexpr uint32_t xrgb = 0x34325258, rgb565 = 0x36314752;
    std::vector<pl::PlaneInfo> planes = {{10, pl::kDrmPlaneTypeOverlay, 0b11, {xrgb}},
                                         {20, pl::kDrmPlaneTypePrimary, 0b01, {xrgb}},
                                         {30, pl::kDrmPlaneTypePrimary, 0b10, {rgb565}},
                                         {40, pl::kDrmPlaneTypePrimary, 0b10, {rgb565, xrgb}}};
    uint32_t plane = 0;
    std::string error;
    ASSERT_TRUE(pl::choose_primary_plane(planes, 0, xrgb, &plane, &error)) << error;
    EXPECT_EQ(plane, 20u);
    ASSERT_TRUE(pl::choose_primary_plane(planes, 1, xrgb, &plane, &error)) << error;
    EXPECT_EQ(plane, 40u);
    EXPECT_FALSE(pl::choose_primary_plane(planes, 2, xrgb, &plane, &error));
    EXPECT_FALSE(pl::choose_primary_plane(planes, -1, xrgb, &plane, &error));
}

TEST(KmsProperty, FoundByName) {
    std::vector<pl::NamedProperty> props = {{"FB_ID", 17}, {"CRTC_ID", 18}, {"SRC_X", 19}};
    EXPECT_EQ(pl::find_property_id(props, "CRTC_ID"), 18u);
    EXPECT_EQ(pl::find_property_id(props, "MODE_ID"), 0u);
}
