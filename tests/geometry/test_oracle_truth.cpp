// test_oracle_truth.cpp: the CPU oracle (light_beams + per-texel test) against the nine POV-Ray
// truth masks: it must match exactly (the masks equal an exact analytic model, no ties).
#include <gtest/gtest.h>
#include "geometry/highlight.h"
#include "truth.h"

namespace pl {
namespace {

class OracleTruth : public ::testing::TestWithParam<const char*> {};

TEST_P(OracleTruth, MatchesPovRayMaskExactly) {
    Scene scene;
    test::GrayImage truth;
    std::string err;
    ASSERT_TRUE(test::load_truth_case(GetParam(), &scene, &truth, &err)) << err;
    const std::vector<unsigned char> mask = oracle_mask(scene, scene.light, truth.width, truth.height);
    const test::MaskCompare c = test::compare_masks(mask, truth.pixels);
    EXPECT_GT(c.both, 1000) << GetParam();
    EXPECT_EQ(c.differ(), 0) << GetParam() << ": oracle-only " << c.only_a << ", truth-only " << c.only_b;
}

INSTANTIATE_TEST_SUITE_P(AllCases, OracleTruth, ::testing::ValuesIn(test::kTruthCases));

} // namespace
} // namespace pl
