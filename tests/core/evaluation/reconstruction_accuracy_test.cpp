#include "core/evaluation/reconstruction_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/errors.h"
#include "tests/core/evaluation/evaluation_test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;
using testing::LabelledView;
using testing::View;

TEST(ReconstructionAccuracyTest, HandComputedTwoPinsTwoViewsEach) {
  // Pin a seen at (0, 0, 0) and (0, 1, 0); pin b at (100, 0, 0) and (101, 0, 0); true
  // distance 100. The four estimates' errors: 0, 1, sqrt(100^2 + 1) - 100 = 0.0049999,
  // sqrt(101^2 + 1) - 100 = 1.0049504.
  const TrackedPoints views = {LabelledView(0, 0, "a"), LabelledView(0, 1, "a"), LabelledView(100, 0, "b"),
                               LabelledView(101, 0, "b")};
  const ReconstructionAccuracyReport report =
      EvaluateReconstructionAccuracy(views, {{"a", "b", 100.0, ""}}, AxisAlignedCalibration(1, 1));
  ASSERT_EQ(report.errors_mm.size(), 4u);
  EXPECT_NEAR(report.errors_mm[0], 0, 1e-12);
  EXPECT_NEAR(report.errors_mm[1], 1, 1e-12);
  EXPECT_NEAR(report.errors_mm[2], 0.0049999, 1e-7);
  EXPECT_NEAR(report.errors_mm[3], 1.0049504, 1e-7);
  EXPECT_EQ(report.summary.count, 4);
  EXPECT_NEAR(report.summary.mean, 0.5024876, 1e-7);
  EXPECT_NEAR(report.summary.std_dev, 0.5773431, 1e-7);  // sigma_{n-1}
  EXPECT_NEAR(report.summary.min, 0, 1e-12);
  EXPECT_NEAR(report.summary.max, 1.0049504, 1e-7);
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_EQ(report.pairs[0].views_a, 2);
  EXPECT_EQ(report.pairs[0].views_b, 2);
}

TEST(ReconstructionAccuracyTest, ShortMeasurementsGiveNegativeErrors) {
  const ReconstructionAccuracyReport report = EvaluateReconstructionAccuracy(
      {LabelledView(0, 0, "a"), LabelledView(99, 0, "b")}, {{"a", "b", 100.0, ""}},
      AxisAlignedCalibration(1, 1));
  EXPECT_NEAR(report.summary.mean, -1, 1e-12);
}

TEST(ReconstructionAccuracyTest, EightPinsEightViewsTenDistancesGive640) {
  TrackedPoints views;
  for (int pin = 0; pin < 8; ++pin) {
    for (int view = 0; view < 8; ++view) {
      views.push_back(LabelledView(100.0 * pin, 0.1 * view, "pin" + std::to_string(pin)));
    }
  }
  std::vector<KnownDistance> distances;
  for (int pin = 0; pin < 7; ++pin) {
    distances.push_back({"pin" + std::to_string(pin), "pin" + std::to_string(pin + 1), 100, ""});
  }
  distances.push_back({"pin0", "pin2", 200, ""});
  distances.push_back({"pin1", "pin3", 200, ""});
  distances.push_back({"pin4", "pin6", 200, ""});
  EXPECT_EQ(EvaluateReconstructionAccuracy(views, distances, AxisAlignedCalibration(1, 1))
                .summary.count,
            640);
}

TEST(ReconstructionAccuracyTest, UnknownLabelNamesTheDistanceRow) {
  try {
    EvaluateReconstructionAccuracy({LabelledView(0, 0, "a")}, {{"a", "zz", 100.0, "DIST.csv:3"}},
                                   AxisAlignedCalibration(1, 1));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DIST.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'zz'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uscal
