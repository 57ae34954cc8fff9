// test_kms_device.cpp: DRM device choice on fake device lists.
#include <gtest/gtest.h>

#include "kms/kms_device.h"

using pl::DrmDeviceInfo;

namespace {
DrmDeviceInfo dev(std::string node, std::string bus, bool kms, int connected, std::vector<std::string> aliases = {}) {
    DrmDeviceInfo d;
    d.node = std::move(node);
    d.bus_path = std::move(bus);
    d.has_kms = kms;
    d.connected_connectors = connected;
    d.aliases = std::move(aliases);
    return d;
}
} // namespace

TEST(KmsDevice, Pi4CardNumbersSwappedStillPicksVc4) {
    // Boot A: v3d is card0, vc4 card1. Boot B: the other way round. Both must pick vc4.
    std::vector<DrmDeviceInfo> boot_a = {dev("/dev/dri/card0", "platform-fec00000.v3d", false, 0),
                                         dev("/dev/dri/card1", "platform-gpu", true, 1)};
    std::vector<DrmDeviceInfo> boot_b = {dev("/dev/dri/card0", "platform-gpu", true, 1),
                                         dev("/dev/dri/card1", "platform-fec00000.v3d", false, 0)};
    DrmDeviceInfo a, b;
    std::string error;
    ASSERT_TRUE(pl::choose_drm_device(boot_a, "", &a, &error)) << error;
    ASSERT_TRUE(pl::choose_drm_device(boot_b, "", &b, &error)) << error;
    EXPECT_EQ(a.bus_path, "platform-gpu");
    EXPECT_EQ(b.bus_path, "platform-gpu");
    EXPECT_EQ(a.node, "/dev/dri/card1");
    EXPECT_EQ(b.node, "/dev/dri/card0");
}

TEST(KmsDevice, OrderIsByBusPathNotListOrderOrCardNumber) {
    std::vector<DrmDeviceInfo> devices = {dev("/dev/dri/card0", "pci-0000:03:00.0", true, 1),
                                          dev("/dev/dri/card1", "pci-0000:01:00.0", true, 1)};
    DrmDeviceInfo chosen;
    ASSERT_TRUE(pl::choose_drm_device(devices, "", &chosen, nullptr));
    EXPECT_EQ(chosen.node, "/dev/dri/card1");
}

TEST(KmsDevice, SkipsDevicesWithoutConnectedMonitor) {
    std::vector<DrmDeviceInfo> devices = {dev("/dev/dri/card0", "pci-0000:00:02.0", true, 0),
                                          dev("/dev/dri/card1", "pci-0000:01:00.0", true, 2)};
    DrmDeviceInfo chosen;
    ASSERT_TRUE(pl::choose_drm_device(devices, "", &chosen, nullptr));
    EXPECT_EQ(chosen.node, "/dev/dri/card1");
}

TEST(KmsDevice, ConfiguredByPathAliasWins) {
    std::vector<DrmDeviceInfo> devices = {
        dev("/dev/dri/card0", "pci-0000:00:02.0", true, 1, {"/dev/dri/by-path/pci-0000:00:02.0-card"}),
        dev("/dev/dri/card1", "pci-0000:01:00.0", true, 1, {"/dev/dri/by-path/pci-0000:01:00.0-card"})};
    DrmDeviceInfo chosen;
    std::string error;
    ASSERT_TRUE(pl::choose_drm_device(devices, "/dev/dri/by-path/pci-0000:01:00.0-card", &chosen, &error)) << error;
    EXPECT_EQ(chosen.node, "/dev/dri/card1");
    ASSERT_TRUE(pl::choose_drm_device(devices, "/dev/dri/card0", &chosen, &error)) << error;
    EXPECT_EQ(chosen.node, "/dev/dri/card0");
}

TEST(KmsDevice, ConfiguredErrorsNameTheDevice) {
    std::vector<DrmDeviceInfo> devices = {dev("/dev/dri/card0", "platform-v3d", false, 0),
                                          dev("/dev/dri/card1", "platform-gpu", true, 0)};
    DrmDeviceInfo chosen;
    std::string error;
    EXPECT_FALSE(pl::choose_drm_device(devices, "/dev/dri/card7", &chosen, &error));
    EXPECT_NE(error.find("/dev/dri/card7 not found"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_drm_device(devices, "/dev/dri/card0", &chosen, &error));
    EXPECT_NE(error.find("no KMS"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_drm_device(devices, "/dev/dri/card1", &chosen, &error));
    EXPECT_NE(error.find("no connected monitor"), std::string::npos) << error;
}

TEST(KmsDevice, NothingUsableListsWhatWasFound) {
    std::string error;
    DrmDeviceInfo chosen;
    EXPECT_FALSE(pl::choose_drm_device({}, "", &chosen, &error));
    EXPECT_NE(error.find("no DRM devices"), std::string::npos) << error;
    EXPECT_FALSE(pl::choose_drm_device({dev("/dev/dri/card0", "platform-gpu", true, 0)}, "", &chosen, &error));
    EXPECT_NE(error.find("/dev/dri/card0 (platform-gpu, 0 connected)"), std::string::npos) << error;
}
