// The closed forms on noise-free simulated scans: each must return the true calibration
// (and the phantom's pose, where the method has one) to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "core/calibration/detmer_solver.h"
#include "core/calibration/pivot_estimator.h"
#include "core/calibration/plane_estimator.h"
#include "core/calibration/point_target_estimator.h"
#include "core/calibration/pointer_estimator.h"
#include "core/calibration/wire_phantom_estimator.h"
#include "tests/core/calibration/simulated_observations.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::PointsFromScan;
using testing::SimulateForCalibration;
using testing::SimulationSettings;

SimulatedScan ExactScan(Phantom phantom, bool moving = false) {
  SimulationSettings settings;
  settings.phantom = phantom;
  settings.seed = 11;
  settings.noise_free = true;
  settings.moving_phantom = moving;
  return SimulateForCalibration(settings);
}

void ExpectTrueCalibration(const ProbeFromImage& estimate, const SimulatedScan& scan) {
  EXPECT_MATRIX_NEAR(estimate.Affine(), scan.truth.probe_from_image.Affine(), 1e-6);
}

TEST(ClosedFormTest, PointTargetStationary) {
  const SimulatedScan scan = ExactScan(Phantom::kCrossWire);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  ASSERT_GE(points.size(), 20u);
  const auto models = PointTargetEstimator().Estimate(points);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0].probe_from_image, scan);
  EXPECT_MATRIX_NEAR(models[0].target_in_reference, Eigen::Vector3d(scan.truth.tracker_from_phantom.topRightCorner<3, 1>()), 1e-6);
  std::vector<double> residuals;
  PointTargetEstimator().Residuals(points, models[0], &residuals);
  for (double r : residuals) EXPECT_LT(r, 1e-6);
}

TEST(ClosedFormTest, PointTargetWithMovingPhantom) {
  const SimulatedScan scan = ExactScan(Phantom::kCrossWire, true);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  ASSERT_TRUE(points.front().tracker_from_phantom.has_value());
  const auto models = PointTargetEstimator().Estimate(points);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0].probe_from_image, scan);
  EXPECT_MATRIX_NEAR(models[0].target_in_reference, Eigen::Vector3d::Zero(), 1e-6);  // the crossing is the origin
}

TEST(ClosedFormTest, MinimalSampleOfFourPoints) {
  const SimulatedScan scan = ExactScan(Phantom::kCrossWire);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  const TrackedPoints four(points.begin(), points.begin() + 4);
  const auto models = PointTargetEstimator().Estimate(four);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0].probe_from_image, scan);
  EXPECT_TRUE(PointTargetEstimator().Estimate(TrackedPoints(points.begin(), points.begin() + 3)).empty());
}

TEST(ClosedFormTest, Pointer) {
  const SimulatedScan scan = ExactScan(Phantom::kPointer);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  ASSERT_GE(points.size(), 10u);
  ASSERT_TRUE(points.front().tip_in_tracker.has_value());
  const auto models = PointerEstimator().Estimate(points);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0], scan);
}

TEST(ClosedFormTest, PlaneYanivA1) {
  const SimulatedScan scan = ExactScan(Phantom::kCambridge);
  const PlaneObservations planes = PlaneObservationsFromPoints(PointsFromScan(scan, 0, 1), "sim");
  ASSERT_GE(planes.size(), 100u);
  const auto models = PlaneEstimator().Estimate(planes);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0].probe_from_image, scan);
  // The plane is z = 0 of the Phantom frame.
  const Eigen::Matrix4d& tracker_from_phantom = scan.truth.tracker_from_phantom;
  const Eigen::Vector3d z = tracker_from_phantom.block<3, 1>(0, 2);
  EXPECT_NEAR(std::abs(models[0].normal_in_reference.dot(z)), 1.0, 1e-9);
  EXPECT_NEAR(models[0].normal_in_reference.dot(tracker_from_phantom.topRightCorner<3, 1>()) + models[0].distance, 0, 1e-6);
  // 15 frames (30 equations for 30 ratios) from across the scan are a minimal sample.
  PlaneObservations fifteen;
  for (size_t i = 0; fifteen.size() < 15; i += planes.size() / 15) fifteen.push_back(planes[i]);
  const auto minimal = PlaneEstimator().Estimate(fifteen);
  ASSERT_EQ(minimal.size(), 1u);
  ExpectTrueCalibration(minimal[0].probe_from_image, scan);
}

// Seven frames are the plane's minimal sample; the pattern search stops at 1e-5 rad, a few
// micrometres at the corner.
TEST(ClosedFormTest, PlaneFromSevenFrames) {
  const SimulatedScan scan = ExactScan(Phantom::kSingleWall);
  const PlaneObservations planes = PlaneObservationsFromPoints(PointsFromScan(scan, 0, 1), "sim");
  PlaneObservations seven;
  for (size_t i = 0; seven.size() < PlaneEstimator::kMinNumSamples; i += planes.size() / 7) seven.push_back(planes[i]);
  const auto models = PlaneEstimator().Estimate(seven);
  ASSERT_EQ(models.size(), 1u);
  EXPECT_LT(testing::CornerError(models[0].probe_from_image, scan), 0.1);
}

// On the single wall's narrow motion (19 degrees of tilt, Prager 1998 Table 2) the lift alone
// put the normal 3 to 71 degrees and the corner 37 mm to 13 m off on these seeds; the minimum
// over the normal finds the plane (measured: within 0.11 degrees, the corner within 6.3 mm).
TEST(ClosedFormTest, PlaneOnTheSingleWallsNarrowMotion) {
  for (uint64_t seed = 100; seed < 110; ++seed) {
    SimulationSettings settings;
    settings.phantom = Phantom::kSingleWall;
    settings.seed = seed;
    const SimulatedScan scan = SimulateForCalibration(settings);
    const PlaneObservations planes =
        PlaneObservationsFromPoints(PointsFromScan(scan, testing::kClickNoisePixels, seed + 1000), "sim");
    const auto models = PlaneEstimator().Estimate(planes);
    ASSERT_EQ(models.size(), 1u);
    const Eigen::Vector3d z = scan.truth.tracker_from_phantom.block<3, 1>(0, 2);
    EXPECT_GT(std::abs(models[0].normal_in_reference.dot(z)), std::cos(0.5 * M_PI / 180)) << "seed " << seed;
    EXPECT_LT(testing::CornerError(models[0].probe_from_image, scan), 20.0) << "seed " << seed;
  }
}

TEST(ClosedFormTest, WirePhantomWithGivenPose) {
  const SimulatedScan scan = ExactScan(Phantom::kThreeWire, true);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  const auto models = WirePhantomEstimator(BuiltInThreeWirePhantom()).Estimate(points);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0], scan);
}

TEST(ClosedFormTest, OneWireDeterminesTheCalibration) {
  const SimulatedScan scan = ExactScan(Phantom::kThreeWire);
  TrackedPoints wire_x;
  for (const TrackedPoint& p : PointsFromScan(scan, 0, 1)) {
    if (p.label == "x") wire_x.push_back(p);
  }
  ASSERT_GE(wire_x.size(), 11u);
  const auto models = WireLineEstimator().Estimate(wire_x);
  ASSERT_EQ(models.size(), 1u);
  ExpectTrueCalibration(models[0].probe_from_image, scan);
  const Eigen::Vector3d x_axis = scan.truth.tracker_from_phantom.block<3, 1>(0, 0);
  EXPECT_NEAR(std::abs(models[0].line_in_reference.direction.dot(x_axis)), 1.0, 1e-9);
}

TEST(ClosedFormTest, WirePhantomWithEstimatedPose) {
  const SimulatedScan scan = ExactScan(Phantom::kThreeWire);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  const WirePhantomStart start = EstimateWirePhantom(points, BuiltInThreeWirePhantom(), nullptr);
  ExpectTrueCalibration(start.probe_from_image, scan);
  for (double d : WireDistances(points, BuiltInThreeWirePhantom(), start.probe_from_image, start.phantom_from_reference)) {
    EXPECT_LT(d, 1e-6);
  }
}

TEST(ClosedFormTest, PivotAlgebraicAndIterative) {
  const SimulatedScan scan = ExactScan(Phantom::kPivot);
  const std::vector<Eigen::Matrix4d> poses = testing::StylusPoses(scan);
  ASSERT_GE(poses.size(), 10u);
  const auto models = PivotEstimator().Estimate(poses);
  ASSERT_EQ(models.size(), 1u);
  EXPECT_MATRIX_NEAR(models[0].tip_in_tool, scan.truth.tip_in_stylus, 1e-8);
  EXPECT_MATRIX_NEAR(models[0].pivot_in_tracker, scan.truth.pivot_in_tracker, 1e-8);
  const PivotIterationResult iterative = SolvePivotIteratively(poses, Eigen::Vector3d::Zero(), 100000, 1e-10);
  EXPECT_TRUE(iterative.converged);
  EXPECT_MATRIX_NEAR(iterative.model.tip_in_tool, scan.truth.tip_in_stylus, 1e-6);
  EXPECT_MATRIX_NEAR(iterative.model.pivot_in_tracker, scan.truth.pivot_in_tracker, 1e-6);
}

TEST(ClosedFormTest, DetmerKeepsAnExactSolution) {
  const SimulatedScan scan = ExactScan(Phantom::kCrossWire);
  const TrackedPoints points = PointsFromScan(scan, 0, 1);
  PointTargetModel start;
  start.probe_from_image = scan.truth.probe_from_image;
  start.target_in_reference = scan.truth.tracker_from_phantom.topRightCorner<3, 1>();
  const DetmerResult result = SolvePointTargetDetmer(points, start, 100);
  EXPECT_TRUE(result.converged);
  ExpectTrueCalibration(result.model.probe_from_image, scan);
}

}  // namespace
}  // namespace uscal
