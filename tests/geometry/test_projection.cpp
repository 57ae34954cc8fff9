// test_projection.cpp: direction <-> uv in both projections, at the seam, the poles and the
// texel centres (the convention every other test relies on).
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include "scene/projection.h"

namespace pl {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Projection, AzimuthConvention) {
    EXPECT_NEAR(azimuth_of({0, 0, -1}), 0.0, 1e-15);
    EXPECT_NEAR(azimuth_of({1, 0, 0}), pi / 2, 1e-15);
    EXPECT_NEAR(azimuth_of({-1, 0, 0}), -pi / 2, 1e-15);
    EXPECT_NEAR(std::fabs(azimuth_of({0, 0, 1})), pi, 1e-15);
}

TEST(Projection, CylindricalRoundTrip) {
    const PanoramaFrame f{Projection::cylindrical, 1.5, -1.5};
    for (double u = 0.01; u < 1.0; u += 0.07) {
        for (double v = 0.0; v <= 1.0; v += 0.1) {
            const glm::dvec2 back = direction_to_uv(f, uv_to_direction(f, {u, v}));
            EXPECT_NEAR(back.x, u, 1e-12);
            EXPECT_NEAR(back.y, v, 1e-12);
        }
    }
    // Rows linear in y / rho: the horizon is in the middle, t = top at v = 0.
    EXPECT_NEAR(direction_to_uv(f, {0, 0, -1}).y, 0.5, 1e-15);
    EXPECT_NEAR(direction_to_uv(f, {0, 1.5, -1}).y, 0.0, 1e-15);
    EXPECT_NEAR(direction_to_uv(f, {0, -0.75, -1}).y, 0.75, 1e-15);
}

TEST(Projection, EquirectangularRoundTripAndPoles) {
    const PanoramaFrame f{Projection::equirectangular, 0, 0};
    for (double u = 0.01; u < 1.0; u += 0.07) {
        for (double v = 0.05; v < 1.0; v += 0.1) {
            const glm::dvec2 back = direction_to_uv(f, uv_to_direction(f, {u, v}));
            EXPECT_NEAR(back.x, u, 1e-12);
            EXPECT_NEAR(back.y, v, 1e-12);
        }
    }
    EXPECT_NEAR(direction_to_uv(f, {0, 1, 0}).y, 0.0, 1e-15);
    EXPECT_NEAR(direction_to_uv(f, {0, -1, 0}).y, 1.0, 1e-15);
    EXPECT_NEAR(direction_to_uv(f, {1, 1, 0}).y, 0.25, 1e-15);
    const glm::dvec3 up = uv_to_direction(f, {0.3, 0.0});
    EXPECT_NEAR(up.y, 1.0, 1e-15);
}

TEST(Projection, CylindricalPolesAreInfiniteNotNaN) {
    const PanoramaFrame f{Projection::cylindrical, 1.5, -1.5};
    const glm::dvec2 up = direction_to_uv(f, {0, 1, 0});
    const glm::dvec2 down = direction_to_uv(f, {0, -1, 0});
    EXPECT_TRUE(std::isinf(up.y) && up.y < 0);
    EXPECT_TRUE(std::isinf(down.y) && down.y > 0);
    EXPECT_FALSE(std::isnan(direction_to_uv(f, {0, 0, 0}).y));
}

TEST(Projection, SeamAndRange) {
    const PanoramaFrame f{Projection::cylindrical, 1.5, -1.5};
    // Straight behind (+z) is the seam: u = 0, never 1.
    EXPECT_EQ(direction_to_uv(f, {0, 0, 1}).x, 0.0);
    EXPECT_EQ(direction_to_uv(f, {-0.0, 0, 1}).x, 0.0);
    const glm::dvec2 left = direction_to_uv(f, {-1e-9, 0, 1});
    const glm::dvec2 right = direction_to_uv(f, {1e-9, 0, 1});
    // -x of the seam is phi near -180 (left edge, u near 0); +x is phi near +180 (u near 1).
    EXPECT_LT(left.x, 0.001);
    EXPECT_LT(right.x, 1.0);
    EXPECT_GT(right.x, 0.999);
    EXPECT_NEAR(direction_to_uv(f, {1, 0, 0}).x, 0.75, 1e-15);
}

TEST(Projection, TexelCentres) {
    const PanoramaFrame f{Projection::cylindrical, 1.5, -1.5};
    const int W = 2048, H = 512;
    // Texel i = W/2 is half a texel right of straight ahead.
    const glm::dvec3 d = texel_direction(f, W / 2, H / 2, W, H);
    EXPECT_NEAR(azimuth_of(d), 0.5 / W * 2 * pi, 1e-12);
    EXPECT_NEAR(d.y / std::hypot(d.x, d.z), -3.0 * 0.5 / H, 1e-12);
    const glm::dvec3 first = texel_direction(f, 0, 0, W, H);
    EXPECT_NEAR(azimuth_of(first), -pi + pi / W, 1e-12);
    EXPECT_NEAR(glm::length(first), 1.0, 1e-12);
    const PanoramaFrame e{Projection::equirectangular, 0, 0};
    const glm::dvec3 top = texel_direction(e, 0, 0, 2048, 1024);
    EXPECT_NEAR(std::asin(top.y), pi / 2 - pi / 1024 / 2, 1e-12);
}

} // namespace
} // namespace pl
