#include "core/evaluation/calibration_residual_map.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/evaluation/localised_features.h"

namespace uscal {
namespace {

SimulatedScan Scan(Phantom phantom, uint64_t seed) {
  SimulationOptions options;
  options.phantom = phantom;
  options.seed = seed;
  options.render_images = false;
  return Simulate(options);
}

// The map must put each observation where the calibration's own equations do: for a point
// target the 3-D error is the residual |q - c| of calibration_model.h, observation by
// observation.
TEST(CalibrationResidualMapTest, PointTargetErrorsAreTheCalibrationResiduals) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const SimulatedScan scan = Scan(Phantom::kCrossWire, seed);
    std::mt19937_64 rng(seed);
    CalibrationData data;
    data.points = ClickedPoints(scan, LocalisationNoise{}, rng);
    CalibrationOptions options;
    options.method = CalibrationMethod::kPointTarget;
    const CalibrationReport report = Calibrate(data, options);
    const ValidationReport map = ResidualsInImage(report, data);
    ASSERT_EQ(map.points.size(), report.residuals.size());
    for (size_t i = 0; i < map.points.size(); ++i) {
      EXPECT_NEAR(map.points[i].error_3d_mm, report.residuals[i].residual_mm, 1e-6) << i;
      EXPECT_EQ(map.points[i].frame, report.residuals[i].frame);
    }
  }
}

// For a plane the report keeps the larger of a frame's two point residuals.
TEST(CalibrationResidualMapTest, PlaneErrorsAreTheCalibrationResiduals) {
  const SimulatedScan scan = Scan(Phantom::kCambridge, 4);
  std::mt19937_64 rng(4);
  CalibrationData data;
  data.planes = DetectedLines(scan, LocalisationNoise{}, rng);
  CalibrationOptions options;
  options.method = CalibrationMethod::kPlane;
  const CalibrationReport report = Calibrate(data, options);
  const ValidationReport map = ResidualsInImage(report, data);
  ASSERT_EQ(map.points.size(), 2 * report.residuals.size());
  for (size_t i = 0; i < report.residuals.size(); ++i) {
    const double larger = std::max(map.points[2 * i].error_3d_mm, map.points[2 * i + 1].error_3d_mm);
    EXPECT_NEAR(larger, report.residuals[i].residual_mm, 1e-6) << i;
  }
}

TEST(CalibrationResidualMapTest, WirePhantomUsesTheEstimatedPose) {
  const SimulatedScan scan = Scan(Phantom::kThreeWire, 5);
  std::mt19937_64 rng(5);
  CalibrationData data;
  data.points = ClickedPoints(scan, LocalisationNoise{}, rng);
  data.phantom = BuiltInThreeWirePhantom();
  CalibrationOptions options;
  options.method = CalibrationMethod::kWirePhantom;
  const CalibrationReport report = Calibrate(data, options);
  const ValidationReport map = ResidualsInImage(report, data);
  ASSERT_EQ(map.points.size(), report.residuals.size());
  for (size_t i = 0; i < map.points.size(); ++i) {
    EXPECT_NEAR(map.points[i].error_3d_mm, report.residuals[i].residual_mm, 1e-6) << i;
  }
}

}  // namespace
}  // namespace uscal
