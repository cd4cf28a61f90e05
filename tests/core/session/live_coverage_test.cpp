// The coverage bars' needs (core/session/live_coverage.h): each motion's own minimum, and on
// top calibrate's rule of 20 degrees about two of the three axes.
#include <gtest/gtest.h>

#include "core/session/live_coverage.h"

namespace uscal {
namespace {

MotionCoverage Turned(double tilt, double rock, double twist, int axes_turned) {
  MotionCoverage coverage;
  coverage.rotation_about_lateral_deg = tilt;
  coverage.rotation_about_elevation_deg = rock;
  coverage.rotation_about_beam_deg = twist;
  coverage.axes_turned = axes_turned;
  return coverage;
}

TEST(LiveCoverageTest, WhileFewerThanTwoAxesTurnedEveryRotationShortOfTheRuleNeedsIt) {
  const CoverageNeeds cambridge = CoverageNeedsFor(Phantom::kCambridge);
  const std::vector<MotionCoverageItem> items =
      CompareCoverage(Turned(0.3, 0.2, 30, 1), cambridge);
  EXPECT_EQ(items[0].needed, kNeededRotationDeg);
  EXPECT_EQ(items[1].needed, kNeededRotationDeg);
  EXPECT_EQ(items[2].needed, kNeededRotationDeg);
  EXPECT_FALSE(items[0].met());
  EXPECT_FALSE(items[1].met());
  EXPECT_TRUE(items[2].met());
}

TEST(LiveCoverageTest, OnceTwoAxesTurnedTheThirdNeedsOnlyItsOwnMinimum) {
  CoverageNeeds needs = CoverageNeedsFor(Phantom::kCambridge);
  needs.tilt_deg = 7;
  const std::vector<MotionCoverageItem> items = CompareCoverage(Turned(1, 40, 60, 2), needs);
  EXPECT_EQ(items[0].needed, 7);
  EXPECT_FALSE(items[0].met());
  EXPECT_EQ(items[1].needed, needs.rock_deg);
  EXPECT_EQ(items[2].needed, needs.twist_deg);
}

TEST(LiveCoverageTest, AMethodThatNeedsNoRotationAsksForNone) {
  CoverageNeeds needs;
  needs.two_axes_rule = false;
  for (const MotionCoverageItem& item : CompareCoverage(Turned(0, 0, 0, 0), needs)) {
    EXPECT_EQ(item.needed, 0) << item.name;
    EXPECT_TRUE(item.met()) << item.name;
  }
}

}  // namespace
}  // namespace uscal
