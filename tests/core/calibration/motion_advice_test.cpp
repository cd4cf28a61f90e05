// The motion advice (core/calibration/identifiability.h) against the simulator sweep of
// docs/calibration.md: the range needed beside the range measured, asked for only when fewer
// than two of the three rotations reached it, on scans whose rotation ranges are set.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "core/calibration/calibrate.h"
#include "core/evaluation/localised_features.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

MotionCoverage Coverage(double lateral, double beam, double elevation, int axes_turned) {
  MotionCoverage c;
  c.rotation_about_lateral_deg = lateral;
  c.rotation_about_beam_deg = beam;
  c.rotation_about_elevation_deg = elevation;
  c.axes_turned = axes_turned;
  c.largest_rotation_deg = std::max({lateral, beam, elevation});
  return c;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(MotionAdviceTest, TwoAxesThatTurnedEnoughNeedNoAdvice) {
  EXPECT_TRUE(MotionAdvice(Coverage(0, 90, 40, 2)).empty());
  EXPECT_TRUE(MotionAdvice(Coverage(25, 5, 30, 2)).empty());
}

TEST(MotionAdviceTest, TheRangeNeededStandsBesideTheRangeMeasured) {
  const std::string advice = Joined(MotionAdvice(Coverage(5.19, 90, 8, 1)));
  EXPECT_NE(advice.find("tilt range was 5.19 degrees; at least 20 are needed about two of the "
                        "three axes"),
            std::string::npos)
      << advice;
  EXPECT_NE(advice.find("rocking range was 8 degrees; at least 20"), std::string::npos) << advice;
  EXPECT_EQ(advice.find("twist range"), std::string::npos) << "the twist was enough: " << advice;
  const std::string unknown_axes = Joined(MotionAdvice([] {
    MotionCoverage c = Coverage(0, 0, 0, 1);
    c.axes_known = false;
    c.largest_rotation_deg = 60;
    return c;
  }()));
  EXPECT_NE(unknown_axes.find("one axis only (range 60 degrees; at least 20"), std::string::npos)
      << unknown_axes;
}

// A simulated scan with some rotation ranges set, calibrated through the front door.
CalibrationReport CalibrateWithRanges(Phantom phantom, double tilt, double rock, double twist,
                                      SimulatedScan* scan) {
  SimulationOptions simulation;
  simulation.phantom = phantom;
  simulation.render_images = false;
  simulation.tilt_range_deg = tilt;
  simulation.rock_range_deg = rock;
  simulation.twist_range_deg = twist;
  *scan = Simulate(simulation);
  std::mt19937_64 rng(7);
  CalibrationData data;
  CalibrationOptions options;
  options.method = MethodOf(phantom);
  options.image_width = simulation.width;
  options.image_height = simulation.height;
  if (options.method == CalibrationMethod::kPlane) {
    data.planes = DetectedLines(*scan, LocalisationNoise(), rng);
  } else {
    data.points = ClickedPoints(*scan, LocalisationNoise(), rng);
  }
  return Calibrate(data, options);
}

double CornerError(const CalibrationReport& report, const SimulatedScan& scan) {
  const double u = scan.truth.width - 1, v = scan.truth.height - 1;
  return (report.probe_from_image.PointInProbe(u, v) -
          scan.truth.probe_from_image.PointInProbe(u, v))
      .norm();
}

TEST(MotionAdviceTest, TheSimulatorsRangesAreTheRangesTheCalibrationMeasures) {
  SimulatedScan scan;
  const CalibrationReport still = CalibrateWithRanges(Phantom::kCrossWire, 0, -1, -1, &scan);
  EXPECT_LT(still.coverage.rotation_about_lateral_deg, 2) << "composed angles gave 48 degrees";
  EXPECT_GT(still.coverage.rotation_about_elevation_deg, 40);
  EXPECT_GT(still.coverage.rotation_about_beam_deg, 40);
  // The turns of the other axes add a little about this one (rotations do not commute).
  const CalibrationReport ten = CalibrateWithRanges(Phantom::kCrossWire, 10, -1, -1, &scan);
  EXPECT_GT(ten.coverage.rotation_about_lateral_deg, 7);
  EXPECT_LT(ten.coverage.rotation_about_lateral_deg, 15);
}

TEST(MotionAdviceTest, OneAxisStillIsEnoughWhileTheOtherTwoTurn) {
  // The single wall's condition number is above the warning threshold under any protocol
  // (250-400), so a twist below the old 10-degree threshold used to refuse it; the sweep
  // finds its calibration about as good as with the full twist.
  SimulatedScan full_scan, scan;
  const CalibrationReport full = CalibrateWithRanges(Phantom::kSingleWall, -1, -1, -1, &full_scan);
  const CalibrationReport report = CalibrateWithRanges(Phantom::kSingleWall, -1, -1, 5, &scan);
  EXPECT_LT(report.coverage.rotation_about_beam_deg, 10);
  EXPECT_LT(CornerError(report, scan), 2 * CornerError(full, full_scan) + 1)
      << "full twist: " << CornerError(full, full_scan) << " mm";
}

TEST(MotionAdviceTest, TurningAboutOneAxisOnlyIsRefusedWithTheRangesNeeded) {
  SimulatedScan scan;
  try {
    CalibrateWithRanges(Phantom::kCrossWire, 2, 2, -1, &scan);
    ADD_FAILURE() << "a scan that turned about one axis only was calibrated";
  } catch (const UnidentifiableError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("tilt the probe"), std::string::npos) << message;
    EXPECT_NE(message.find("rock the probe"), std::string::npos) << message;
    EXPECT_NE(message.find("at least 20 are needed"), std::string::npos) << message;
    EXPECT_EQ(message.find("twist range"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace uscal
