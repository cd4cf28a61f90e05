// The simulated observations of the reproduction: localised_features.h and point_views.h.
#include <gtest/gtest.h>

#include <cmath>

#include "core/evaluation/localised_features.h"
#include "core/evaluation/point_views.h"
#include "core/evaluation/reconstruct_point.h"
#include "core/geometry/fixed_angles.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

LocalisationNoise NoLocalisationError() {
  LocalisationNoise noise;
  noise.point_sigma_px = noise.line_sigma_px = noise.elevation_sigma_mm = 0;
  noise.wall_beam_half_width_mm = 0;
  return noise;
}

SimulatedScan NoiseFreeScan(Phantom phantom, uint64_t seed) {
  SimulationOptions options;
  options.phantom = phantom;
  options.seed = seed;
  options.render_images = false;
  options.noise_position_mm = options.noise_rotation_deg = 0;
  return Simulate(options);
}

TEST(ClickedPointsTest, WithoutErrorsTheCrossReconstructsExactly) {
  const SimulatedScan scan = NoiseFreeScan(Phantom::kCrossWire, 3);
  std::mt19937_64 rng(1);
  const TrackedPoints points = ClickedPoints(scan, NoLocalisationError(), rng);
  ASSERT_GT(points.size(), 40u);
  const Eigen::Vector3d cross = scan.truth.tracker_from_phantom.topRightCorner<3, 1>();
  for (const TrackedPoint& p : points) {
    EXPECT_MATRIX_NEAR(ReconstructInTracker(p, scan.truth.probe_from_image), cross, 1e-9);
  }
}

TEST(ClickedPointsTest, ElevationErrorMovesTheCrossOutOfThePlaneOnly) {
  const SimulatedScan scan = NoiseFreeScan(Phantom::kCrossWire, 4);
  LocalisationNoise noise = NoLocalisationError();
  noise.elevation_sigma_mm = 1.0;
  std::mt19937_64 rng(2);
  const TrackedPoints points = ClickedPoints(scan, noise, rng);
  const Eigen::Vector3d cross = scan.truth.tracker_from_phantom.topRightCorner<3, 1>();
  double sum_squares = 0;
  for (const TrackedPoint& p : points) {
    // The data's image plane passes e beside the cross: the error is along the plane's
    // normal, nothing in the plane.
    const Eigen::Vector3d error = ReconstructInTracker(p, scan.truth.probe_from_image) - cross;
    const Eigen::Matrix3d axes =
        p.tracker_from_probe.topLeftCorner<3, 3>() * scan.truth.probe_from_image.rotation();
    EXPECT_NEAR(error.dot(axes.col(0)), 0, 1e-9);
    EXPECT_NEAR(error.dot(axes.col(1)), 0, 1e-9);
    sum_squares += error.squaredNorm();
  }
  const double rms = std::sqrt(sum_squares / static_cast<double>(points.size()));
  EXPECT_GT(rms, 0.6);  // about 1 mm; 0.6-1.5 for ~50 draws
  EXPECT_LT(rms, 1.5);
}

double PlaneHeight(const SimulatedScan& scan, const PlaneObservation& o, const Eigen::Vector2d& uv) {
  TrackedPoint p;
  p.u = uv.x();
  p.v = uv.y();
  p.tracker_from_probe = scan.truth.true_tracker_from_probe[static_cast<size_t>(o.frame)];
  const Eigen::Matrix4d& tracker_from_phantom =
      scan.truth.true_tracker_from_phantom[static_cast<size_t>(o.frame)];
  const Eigen::Vector3d x = ReconstructInTracker(p, scan.truth.probe_from_image);
  return tracker_from_phantom.topLeftCorner<3, 3>().col(2).dot(
      x - tracker_from_phantom.topRightCorner<3, 1>());
}

TEST(DetectedLinesTest, WithoutErrorsTheEndsLieOnThePlane) {
  const SimulatedScan scan = NoiseFreeScan(Phantom::kCambridge, 5);
  std::mt19937_64 rng(3);
  const PlaneObservations lines = DetectedLines(scan, NoLocalisationError(), rng);
  ASSERT_GT(lines.size(), 500u);
  for (const PlaneObservation& o : lines) {
    ASSERT_EQ(o.points.size(), 2u);
    for (const Eigen::Vector2d& end : o.points) EXPECT_NEAR(PlaneHeight(scan, o, end), 0, 1e-9);
  }
}

TEST(DetectedLinesTest, SingleWallEchoComesEarlyByTheBeamThicknessBias) {
  // Fig. 5: the line moves towards the probe (above the wall: height > 0) by w |tan| of the
  // wall's tilt out of the scan plane; never below the wall.
  const SimulatedScan wall = NoiseFreeScan(Phantom::kSingleWall, 6);
  LocalisationNoise noise = NoLocalisationError();
  noise.wall_beam_half_width_mm = 0.8;
  std::mt19937_64 rng(4);
  const PlaneObservations lines = DetectedLines(wall, noise, rng);
  double largest = 0;
  for (const PlaneObservation& o : lines) {
    const Eigen::Matrix3d axes = wall.truth.true_tracker_from_probe[static_cast<size_t>(o.frame)]
                                     .topLeftCorner<3, 3>() *
                                 wall.truth.probe_from_image.rotation();
    const Eigen::Vector3d normal =
        wall.truth.true_tracker_from_phantom[static_cast<size_t>(o.frame)].topLeftCorner<3, 3>().col(2);
    const double n_beam = normal.dot(axes.col(1)), n_elevation = normal.dot(axes.col(2));
    for (const Eigen::Vector2d& end : o.points) {
      // Moving up the image by b pixels raises the point by sy b |N_b| over the wall.
      const double expected = 0.8 * std::abs(n_elevation / n_beam) * std::abs(n_beam);
      const double height = PlaneHeight(wall, o, end);
      EXPECT_NEAR(height, expected, 1e-9);
      largest = std::max(largest, height);
    }
  }
  EXPECT_GT(largest, 0.1);  // the protocol tilts the probe (Table 2: up to 19 degrees)
  // The Cambridge phantom's virtual plane has no such bias.
  const SimulatedScan bar = NoiseFreeScan(Phantom::kCambridge, 6);
  for (const PlaneObservation& o : DetectedLines(bar, noise, rng)) {
    EXPECT_NEAR(PlaneHeight(bar, o, o.points[0]), 0, 1e-9);
  }
}

TEST(PointViewsTest, ViewsSeeThePointAtTheClickedPixelWithinTheMotionLimits) {
  const ProbeFromImage truth = NoiseFreeScan(Phantom::kCrossWire, 1).truth.probe_from_image;
  PointViewOptions options;
  options.noise_position_mm = options.noise_rotation_deg = 0;
  options.localisation = NoLocalisationError();
  options.views_per_point = 49;
  options.max_inclination_deg = 67;
  std::mt19937_64 rng(5);
  const Eigen::Vector3d cross(10, -20, 30);
  const TrackedPoints views = SimulatePointViews({{"cross", cross}}, truth, options, rng);
  ASSERT_EQ(views.size(), 49u);
  double largest_inclination = 0;
  for (const TrackedPoint& v : views) {
    EXPECT_MATRIX_NEAR(ReconstructInTracker(v, truth), cross, 1e-9);
    EXPECT_GE(v.u, 0.05 * 639 - 1e-9);
    EXPECT_LE(v.v, 0.95 * 479 + 1e-9);
    const Eigen::Vector3d beam = v.tracker_from_probe.topLeftCorner<3, 3>() * truth.rotation().col(1);
    const double inclination = Degrees(std::acos(-beam.z()));
    EXPECT_LE(inclination, 67 + 1e-9);
    largest_inclination = std::max(largest_inclination, inclination);
  }
  EXPECT_GT(largest_inclination, 45);  // the cone is used, not just its axis
}

TEST(PointViewsTest, EightPinPhantomHasTenDistancesOfOneHundredMillimetres) {
  const std::vector<LabelledPoint> pins = EightPinPhantom(Eigen::Vector3d(0, 0, -20));
  ASSERT_EQ(pins.size(), 8u);
  const std::vector<LabelPair> pairs = EightPinDistances();
  ASSERT_EQ(pairs.size(), 10u);
  for (const LabelPair& pair : pairs) {
    const auto find = [&pins](const std::string& label) {
      return std::find_if(pins.begin(), pins.end(),
                          [&label](const LabelledPoint& p) { return p.label == label; })
          ->point_in_tracker;
    };
    EXPECT_NEAR((find(pair.a) - find(pair.b)).norm(), 100, 1e-12) << pair.a << "-" << pair.b;
  }
}

}  // namespace
}  // namespace uscal
