#include "tests/core/calibration/calibration_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uscal::testing {

std::vector<MethodCase> AllMethodCases() {
  using M = CalibrationMethod;
  return {{"cross-wire", Phantom::kCrossWire, false, M::kPointTarget},
          {"cross-wire", Phantom::kCrossWire, true, M::kPointTarget},
          {"pointer", Phantom::kPointer, false, M::kPointer, 15, false, false},
          {"three-wire", Phantom::kThreeWire, false, M::kWirePhantom, 15, true, false},
          {"three-wire", Phantom::kThreeWire, true, M::kWirePhantom, 15, true, false},
          {"single-wall", Phantom::kSingleWall, false, M::kPlane},
          {"cambridge", Phantom::kCambridge, false, M::kPlane},
          {"cambridge", Phantom::kCambridge, true, M::kPlane}};
}

CalibrationReport CalibrateCase(const MethodCase& c, SimulationSettings settings, CalibrationOptions options,
                                SimulatedScan* scan_out) {
  settings.phantom = c.phantom;
  settings.moving_phantom = c.moving_phantom;
  const SimulatedScan scan = SimulateForCalibration(settings);
  const TrackedPoints points = PointsFromScan(scan, kClickNoisePixels, settings.seed + 1000);
  options.phantom_name = c.name;
  options.image_width = scan.truth.width;
  options.image_height = scan.truth.height;
  options.ransac.seed = settings.seed;
  if (scan_out != nullptr) *scan_out = scan;
  switch (c.phantom) {
    case Phantom::kCrossWire: return CalibratePointTarget(points, options);
    case Phantom::kPointer: return CalibratePointer(points, options);
    case Phantom::kThreeWire:
    case Phantom::kWire: return CalibrateWirePhantom(points, scan.truth.options.phantom_definition, options);
    case Phantom::kSingleWall:
    case Phantom::kCambridge: return CalibratePlane(PlaneObservationsFromPoints(points, "simulation"), options);
    case Phantom::kPivot: break;
  }
  throw std::logic_error("no calibration for the pivot phantom");
}

// At least 95% of the seeds within 3 predicted standard deviations. A few seeds cannot show
// a rate: at 95%, all of 3 seeds are within only 86% of the time, so the few-seed checks
// allow one miss and the sweeps (label slow, 20 and 100 seeds) test the rate itself.
int SeedsRequiredWithin(int count) {
  return count >= 20 ? static_cast<int>(std::ceil(0.95 * count)) : count - 1;
}

void ExpectRecoveredWithinPrediction(const MethodCase& c, uint64_t first, int count) {
  int within = 0, quick = 0;
  for (uint64_t seed = first; seed < first + count; ++seed) {
    SimulationSettings settings;
    settings.seed = seed;
    SimulatedScan scan;
    const CalibrationReport report = CalibrateCase(c, settings, CalibrationOptions(), &scan);
    const double error = CornerError(report.probe_from_image, scan);
    within += error < 3 * report.corner_precision_mm ? 1 : 0;
    // The paper's "about 15 iterations" is typical, not a bound: at least 95% of the seeds
    // within it, and none beyond twice it.
    quick += report.iterations <= c.max_iterations ? 1 : 0;
    EXPECT_LE(report.iterations, 2 * c.max_iterations) << c.name << " seed " << seed;
    EXPECT_TRUE(report.converged) << c.name << " seed " << seed;
    EXPECT_GT(report.corner_precision_mm, 0) << c.name << " seed " << seed;
    EXPECT_LT(error, 10.0) << c.name << " seed " << seed << "\n" << report.FullReport();
  }
  EXPECT_GE(within, SeedsRequiredWithin(count))
      << c.name << (c.moving_phantom ? " (moving)" : "") << ": " << within << " of " << count
      << " seeds within 3 predicted standard deviations";
  EXPECT_GE(quick, SeedsRequiredWithin(count))
      << c.name << (c.moving_phantom ? " (moving)" : "") << ": " << quick << " of " << count
      << " seeds converged within " << c.max_iterations << " iterations";
}

void ExpectRansacKeepsTheAnswer(const MethodCase& c, uint64_t first, int count) {
  int within = 0;
  for (uint64_t seed = first; seed < first + count; ++seed) {
    SimulationSettings settings;
    settings.seed = seed;
    settings.outlier_fraction = 0.3;
    CalibrationOptions options;
    options.use_ransac = true;
    options.ransac.max_error = DefaultRansacThreshold(c.method);
    SimulatedScan scan;
    const CalibrationReport report = CalibrateCase(c, settings, options, &scan);
    const double error = CornerError(report.probe_from_image, scan);
    within += error < 3 * report.corner_precision_mm ? 1 : 0;
    // Per seed only a guard against a gross failure (an outlier kept): the 3-sigma rate below
    // is the test, and 1 mm of slack keeps one unlucky seed from failing the guard as well.
    EXPECT_LT(error, 3 * report.corner_precision_mm + 1.0) << c.name << " seed " << seed << "\n" << report.FullReport();
    // Most grossly wrong frames are rejected (a few land near the truth by chance).
    int outliers_kept = 0;
    for (const ObservationResidual& r : report.residuals) {
      if (r.inlier && std::binary_search(scan.truth.outlier_frames.begin(), scan.truth.outlier_frames.end(), r.frame)) {
        ++outliers_kept;
      }
    }
    EXPECT_LE(outliers_kept, static_cast<int>(0.1 * report.residuals.size())) << c.name << " seed " << seed;
  }
  EXPECT_GE(within, SeedsRequiredWithin(count))
      << c.name << ": " << within << " of " << count << " seeds within 3 predicted standard deviations";
}

}  // namespace uscal::testing
