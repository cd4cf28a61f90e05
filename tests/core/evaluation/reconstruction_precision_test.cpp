#include "core/evaluation/reconstruction_precision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/evaluation/reconstruct_point.h"
#include "core/util/errors.h"
#include "tests/core/evaluation/evaluation_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;
using testing::Translation;
using testing::LabelledView;
using testing::View;

TEST(ReconstructPointTest, ComposesPoseAndCalibration) {
  // (u, v) = (10, 20) at 0.5 mm/pixel is (5, 10, 0) + t(1, 1, 1) in the probe; the probe
  // sits at (100, 0, 0): (106, 11, 1) in the tracker.
  const TrackedPoint p = View(10, 20, {100, 0, 0});
  EXPECT_MATRIX_NEAR(ReconstructInTracker(p, AxisAlignedCalibration(0.5, 0.5, {1, 1, 1})),
                     Eigen::Vector3d(106, 11, 1), 1e-12);
}

TEST(ReconstructPointTest, MovingPhantomGivesThePhantomFrame) {
  TrackedPoint p = View(10, 20, {100, 0, 0});
  p.tracker_from_phantom = Translation({100, 10, 0});
  EXPECT_MATRIX_NEAR(ReconstructInReference(p, AxisAlignedCalibration(1, 1)),
                     Eigen::Vector3d(10, 10, 0), 1e-12);
}

TEST(ReconstructionPrecisionTest, HandComputedThreeViews) {
  // Views reconstruct to (0, 0, 0), (3, 4, 0) and (0, 0, 12): pair distances 5, 12, 13.
  const TrackedPoints views = {View(0, 0), View(3, 4), View(0, 0, {0, 0, 12})};
  const ReconstructionPrecisionReport report =
      EvaluateReconstructionPrecision(views, AxisAlignedCalibration(1, 1));
  EXPECT_EQ(report.summary.count, 3);
  EXPECT_NEAR(report.summary.min, 5, 1e-12);
  EXPECT_NEAR(report.summary.median, 12, 1e-12);
  EXPECT_NEAR(report.summary.max, 13, 1e-12);
  EXPECT_NEAR(report.summary.mean, 10, 1e-12);
  EXPECT_NEAR(report.summary.std_dev, std::sqrt(19.0), 1e-12);  // (25 + 4 + 9) / 2
  EXPECT_EQ(report.histogram.total(), 3);
  EXPECT_EQ(PairDistances({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 4, 0),
                           Eigen::Vector3d(0, 0, 12)}),
            (std::vector<double>{5, 12, 13}));
  ASSERT_EQ(report.targets.size(), 1u);
  EXPECT_MATRIX_NEAR(report.targets[0].cloud.mean, Eigen::Vector3d(1, 4.0 / 3, 4), 1e-12);
}

TEST(ReconstructionPrecisionTest, PairsAreTakenWithinALabelOnly) {
  const TrackedPoints views = {LabelledView(0, 0, "a"), LabelledView(3, 4, "a"),
                               LabelledView(50, 0, "b"), LabelledView(50, 1, "b")};
  const ReconstructionPrecisionReport report =
      EvaluateReconstructionPrecision(views, AxisAlignedCalibration(1, 1));
  ASSERT_EQ(report.targets.size(), 2u);
  EXPECT_EQ(report.summary.count, 2);
  EXPECT_NEAR(report.summary.mean, 3, 1e-12);  // (5 + 1) / 2
}

TEST(ReconstructionPrecisionTest, FortyNineViewsGiveTheTable5Count) {
  TrackedPoints views;
  for (int i = 0; i < 49; ++i) views.push_back(View(i, 0));
  EXPECT_EQ(EvaluateReconstructionPrecision(views, AxisAlignedCalibration(1, 1)).summary.count,
            1176);
}

TEST(ReconstructionPrecisionTest, OneViewPerTargetIsAnInputError) {
  EXPECT_THROW(EvaluateReconstructionPrecision({LabelledView(0, 0, "a"), LabelledView(0, 0, "b")},
                                               AxisAlignedCalibration(1, 1)),
               InputError);
}

TEST(PointCloudStatisticsTest, HandComputedCross) {
  // (+-1, 0, 0), (0, +-2, 0): sigma_x = sqrt(2/3), sigma_y = sqrt(8/3), sigma_z = 0;
  // RMS location uncertainty sqrt(10/3); ranges 2 and 4; no correlation.
  const PointCloudReport r = AnalysePointCloud({{1, 0, 0}, {-1, 0, 0}, {0, 2, 0}, {0, -2, 0}});
  EXPECT_EQ(r.count, 4);
  EXPECT_MATRIX_NEAR(r.mean, Eigen::Vector3d::Zero(), 1e-15);
  EXPECT_NEAR(r.std_dev.x(), std::sqrt(2.0 / 3), 1e-15);
  EXPECT_NEAR(r.std_dev.y(), std::sqrt(8.0 / 3), 1e-15);
  EXPECT_DOUBLE_EQ(r.std_dev.z(), 0);
  EXPECT_NEAR(r.rms_location_uncertainty, std::sqrt(10.0 / 3), 1e-15);
  EXPECT_MATRIX_NEAR(r.range, Eigen::Vector3d(2, 4, 0), 1e-15);
  EXPECT_NEAR(r.correlation_xy, 0, 1e-15);
  EXPECT_DOUBLE_EQ(r.correlation_xz, 0);
}

TEST(PointCloudStatisticsTest, SeedTwoRmsUncertaintyIsTheVectorSum) {
  // Detmer 1994 Fig. 11: st. devs 1.5, 1.9, 1.7 mm give an RMS uncertainty of "3.0 mm"
  // (sqrt(1.5^2 + 1.9^2 + 1.7^2) = 2.958). A cloud with exactly those standard deviations:
  // the six vertices (+-a_k on axis k) of an octahedron have sigma_k = a_k sqrt(2/5).
  const Eigen::Vector3d s(1.5, 1.9, 1.7);
  const Eigen::Vector3d a = s / std::sqrt(2.0 / 5.0);
  const PointCloudReport r = AnalysePointCloud({{a.x(), 0, 0}, {-a.x(), 0, 0}, {0, a.y(), 0},
                                                {0, -a.y(), 0}, {0, 0, a.z()}, {0, 0, -a.z()}});
  EXPECT_MATRIX_NEAR(r.std_dev, s, 1e-12);
  EXPECT_NEAR(r.rms_location_uncertainty, 2.958, 1e-3);
}

TEST(PointCloudStatisticsTest, HandComputedCorrelations) {
  // x deviations (-1.5, -0.5, 0.5, 1.5), y (1, -1, -1, 1), z (-1.5, 0.5, -0.5, 1.5):
  // x-z 4 / sqrt(5 * 5) = 0.8; y is orthogonal to both.
  const PointCloudReport r = AnalysePointCloud({{1, 1, 1}, {2, -1, 3}, {3, -1, 2}, {4, 1, 4}});
  EXPECT_NEAR(r.correlation_xz, 0.8, 1e-15);
  EXPECT_NEAR(r.correlation_xy, 0, 1e-15);
  EXPECT_NEAR(r.correlation_yz, 0, 1e-15);
}

}  // namespace
}  // namespace uscal
