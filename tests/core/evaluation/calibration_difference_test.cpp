#include "core/evaluation/calibration_difference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/errors.h"
#include "tests/core/evaluation/evaluation_test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;

CalibrationDifferenceOptions SmallImage(int width, int height) {
  CalibrationDifferenceOptions options;
  options.width = width;
  options.height = height;
  options.map_columns = 2;
  options.map_rows = 2;
  options.histogram_bins = 4;
  return options;
}

TEST(CalibrationDifferenceTest, ShiftedCalibrationsDifferByTheShiftEverywhere) {
  const CalibrationDifferenceReport r = EvaluateCalibrationDifference(
      {AxisAlignedCalibration(0.1, 0.1), AxisAlignedCalibration(0.1, 0.1, {0, 0, 2})},
      SmallImage(4, 3));
  EXPECT_EQ(r.summary.count, 12);
  EXPECT_NEAR(r.summary.mean, 2, 1e-12);
  EXPECT_NEAR(r.summary.median, 2, 1e-12);
  EXPECT_NEAR(r.summary.std_dev, 0, 1e-6);
  EXPECT_NEAR(r.summary.max, 2, 1e-12);
  EXPECT_EQ(r.histogram.counts.back(), 12);
}

TEST(CalibrationDifferenceTest, HandComputedScaleDifference) {
  // sx 1 vs 1.5: the distance is 0.5 u. A 5 x 2 image has u = 0..4 twice: values 0, 0.5, 1,
  // 1.5, 2 each twice; mean 1, median 1, sigma_{n-1} = sqrt(5 / 9), max 2 at u = 4.
  const CalibrationDifferenceReport r = EvaluateCalibrationDifference(
      {AxisAlignedCalibration(1, 1), AxisAlignedCalibration(1.5, 1)}, SmallImage(5, 2));
  EXPECT_EQ(r.summary.count, 10);
  EXPECT_NEAR(r.summary.mean, 1, 1e-12);
  EXPECT_NEAR(r.summary.median, 1, 1e-12);  // ranks 4 and 5 share a bin with only 1.0
  EXPECT_NEAR(r.summary.std_dev, std::sqrt(5.0 / 9.0), 1e-12);
  EXPECT_NEAR(r.summary.min, 0, 1e-12);
  EXPECT_NEAR(r.summary.max, 2, 1e-12);
  // Histogram over [0, 2] in 4 bins: {0, 0} {0.5, 0.5} {1, 1} {1.5, 1.5, 2, 2}.
  ASSERT_EQ(r.histogram.counts.size(), 4u);
  EXPECT_EQ(r.histogram.counts[0], 2);
  EXPECT_EQ(r.histogram.counts[1], 2);
  EXPECT_EQ(r.histogram.counts[2], 2);
  EXPECT_EQ(r.histogram.counts[3], 4);
  // Map nodes at the corners: 0 on the left, 2 mm on the right.
  EXPECT_NEAR(r.mean_map.at(0, 0), 0, 1e-12);
  EXPECT_NEAR(r.mean_map.at(0, 1), 2, 1e-12);
  EXPECT_NEAR(r.mean_map.at(1, 1), 2, 1e-12);
}

TEST(CalibrationDifferenceTest, ThreeCalibrationsPoolTheirThreePairs) {
  const CalibrationDifferenceReport r = EvaluateCalibrationDifference(
      {AxisAlignedCalibration(1, 1), AxisAlignedCalibration(1, 1, {0, 0, 1}),
       AxisAlignedCalibration(1, 1, {0, 0, 3})},
      SmallImage(2, 2));
  EXPECT_EQ(r.pairs, 3);
  EXPECT_EQ(r.summary.count, 12);
  EXPECT_NEAR(r.summary.mean, 2, 1e-12);  // (1 + 3 + 2) / 3
  EXPECT_NEAR(r.summary.max, 3, 1e-12);
  EXPECT_NEAR(r.summary.min, 1, 1e-12);
}

TEST(CalibrationDifferenceTest, MedianOfAFullImageMatchesTheSortedValues) {
  // A rotation about the image's top-left corner: d = 2 sin(theta / 2) |(u, v)| scaled.
  const double theta = 0.01;
  Eigen::Matrix3d r;
  r << std::cos(theta), -std::sin(theta), 0, std::sin(theta), std::cos(theta), 0, 0, 0, 1;
  const ProbeFromImage a = AxisAlignedCalibration(0.1, 0.1);
  const ProbeFromImage b(r, Eigen::Vector3d::Zero(), 0.1, 0.1);
  CalibrationDifferenceOptions options;
  const CalibrationDifferenceReport report = EvaluateCalibrationDifference({a, b}, options);
  std::vector<double> all;
  for (int v = 0; v < options.height; ++v) {
    for (int u = 0; u < options.width; ++u) {
      all.push_back((a.PointInProbe(u, v) - b.PointInProbe(u, v)).norm());
    }
  }
  const SampleSummary exact = Summarize(all);
  EXPECT_EQ(report.summary.count, 640 * 480);
  EXPECT_NEAR(report.summary.median, exact.median, exact.max / 65536);
  EXPECT_NEAR(report.summary.mean, exact.mean, 1e-9);
  EXPECT_NEAR(report.summary.std_dev, exact.std_dev, 1e-9);
  EXPECT_NEAR(report.summary.max, exact.max, 1e-12);
}

TEST(CalibrationDifferenceTest, RejectsBadInput) {
  EXPECT_THROW(EvaluateCalibrationDifference({AxisAlignedCalibration(1, 1)}, {}), InputError);
  CalibrationDifferenceOptions options;
  options.width = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_THROW(EvaluateCalibrationDifference(
                   {AxisAlignedCalibration(1, 1), AxisAlignedCalibration(1, 1)}, options),
               InputError);
}

}  // namespace
}  // namespace uscal
