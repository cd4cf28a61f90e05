#include "core/evaluation/calibration_precision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/errors.h"
#include "tests/core/evaluation/evaluation_test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;

TEST(CalibrationPrecisionTest, HandComputedThreeCalibrations) {
  // Corner (639, 479): A maps it to (63.9, 47.9, 0); B (sx 0.11) to (70.29, 47.9, 0);
  // C (shifted 3 mm in z) to (63.9, 47.9, 3). Pairs AB = 6.39, AC = 3,
  // BC = sqrt(6.39^2 + 3^2) = 7.059186.
  const std::vector<ProbeFromImage> calibrations = {
      AxisAlignedCalibration(0.1, 0.1), AxisAlignedCalibration(0.11, 0.1),
      AxisAlignedCalibration(0.1, 0.1, {0, 0, 3})};
  const CalibrationPrecisionReport report =
      EvaluateCalibrationPrecision(calibrations, CalibrationPrecisionOptions{});
  ASSERT_EQ(report.distances_mm.size(), 3u);
  EXPECT_NEAR(report.distances_mm[0], 6.39, 1e-12);
  EXPECT_NEAR(report.distances_mm[1], 3.0, 1e-12);
  EXPECT_NEAR(report.distances_mm[2], 7.059186, 1e-6);
  EXPECT_EQ(report.summary.count, 3);
  EXPECT_NEAR(report.summary.mean, (6.39 + 3.0 + 7.059186) / 3, 1e-6);
  EXPECT_NEAR(report.summary.max, 7.059186, 1e-6);
}

TEST(CalibrationPrecisionTest, RotationAboutTheBeamAxisMovesTheCorner) {
  // A 90 degree turn about z sends the corner (63.9, 47.9, 0) to (-47.9, 63.9, 0):
  // |(111.8, -16, 0)| = 112.939099.
  Eigen::Matrix3d quarter_turn;
  quarter_turn << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const std::vector<ProbeFromImage> calibrations = {
      AxisAlignedCalibration(0.1, 0.1),
      ProbeFromImage(quarter_turn, Eigen::Vector3d::Zero(), 0.1, 0.1)};
  const CalibrationPrecisionReport report =
      EvaluateCalibrationPrecision(calibrations, CalibrationPrecisionOptions{});
  EXPECT_NEAR(report.summary.mean, 112.939099, 1e-6);
}

TEST(CalibrationPrecisionTest, TheCornerIsAnOption) {
  CalibrationPrecisionOptions options;
  options.corner = {100, 0};  // only u: the sx difference gives 100 * 0.01 = 1 mm
  const CalibrationPrecisionReport report = EvaluateCalibrationPrecision(
      {AxisAlignedCalibration(0.1, 0.1), AxisAlignedCalibration(0.11, 0.2)}, options);
  EXPECT_NEAR(report.summary.mean, 1.0, 1e-12);
}

TEST(CalibrationPrecisionTest, TwentyTrialsGiveTheTable4Count) {
  std::vector<ProbeFromImage> calibrations;
  for (int i = 0; i < 20; ++i) calibrations.push_back(AxisAlignedCalibration(0.1, 0.1, {0, 0, 1.0 * i}));
  EXPECT_EQ(EvaluateCalibrationPrecision(calibrations, {}).summary.count, 190);
}

TEST(CalibrationPrecisionTest, RejectsFewerThanTwoAndBadCorners) {
  EXPECT_THROW(EvaluateCalibrationPrecision({AxisAlignedCalibration(0.1, 0.1)}, {}), InputError);
  CalibrationPrecisionOptions options;
  options.corner = {-1, 5};
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace uscal
