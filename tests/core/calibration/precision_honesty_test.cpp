// The predicted precision must be honest (issue 20: "at that moment the calibration lies
// within 3 predicted standard deviations of the truth"): over many simulated seeds the true
// corner lies within 3 predicted errors of the calibrated one in at least 90 % of them.
// Two causes of an optimistic prediction are tested against the simulated truth:
//  - a frame's tracker error moves all of its points together, so the rows of a frame are
//    not independent: the frame-clustered covariance accounts for it;
//  - an oblique wall echoes first from the beam's edge nearest it (Prager 1998, Fig. 5), a
//    bias no covariance can predict: the near-edge echo term of the plane equations models it.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>

#include "core/util/errors.h"
#include "tests/core/calibration/calibration_cases.h"

namespace uscal {
namespace {

using testing::CalibrateCase;
using testing::CornerError;
using testing::MethodCase;
using testing::SimulationSettings;

constexpr int kSeeds = 40;
constexpr int kRequiredWithin = 36;  // 90 % of 40

struct Coverage {
  int within = 0;
  double mean_predicted_mm = 0;
};

// The three-sigma coverage of the corner over seeds 1..kSeeds for one covariance.
Coverage CoverageOf(const MethodCase& c, bool frame_clustered, int frames) {
  Coverage coverage;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SimulationSettings settings;
    settings.seed = seed;
    settings.frames = frames;
    CalibrationOptions options;
    options.frame_clustered_covariance = frame_clustered;
    SimulatedScan scan;
    const CalibrationReport report = CalibrateCase(c, settings, options, &scan);
    coverage.within += CornerError(report.probe_from_image, scan) <= 3 * report.corner_precision_mm;
    coverage.mean_predicted_mm += report.corner_precision_mm / kSeeds;
  }
  return coverage;
}

// Short scans (100 frames with two points each, or 30 cross-wire points) make the
// correlation of a frame's rows matter most.
TEST(PrecisionHonestyTest, FrameClusteredCovarianceCoversTheTruthOverFortySeeds) {
  const std::vector<std::pair<MethodCase, int>> cases = {
      {{"cambridge", Phantom::kCambridge, false, CalibrationMethod::kPlane}, 100},
      {{"three-wire", Phantom::kThreeWire, false, CalibrationMethod::kWirePhantom}, 60},
      {{"cross-wire", Phantom::kCrossWire, false, CalibrationMethod::kPointTarget}, 30}};
  for (const auto& [c, frames] : cases) {
    const Coverage clustered = CoverageOf(c, true, frames);
    const Coverage independent = CoverageOf(c, false, frames);
    std::printf("%s, %d frames: within 3 predicted errors: frame-clustered %d of %d (mean "
                "predicted %.3f mm), independent rows %d of %d (%.3f mm)\n",
                c.name.c_str(), frames, clustered.within, kSeeds, clustered.mean_predicted_mm,
                independent.within, kSeeds, independent.mean_predicted_mm);
    EXPECT_GE(clustered.within, kRequiredWithin) << c.name;
    EXPECT_GE(clustered.within, independent.within) << c.name;
  }
}

// Moves every clicked point of a wall toward the probe as its echo does (Prager 1998,
// Fig. 5): by h |n . e_elev| along the wall's normal at the frame's true pose, n the wall's
// normal and e_elev the image plane's.
PlaneObservations WithNearEdgeEcho(PlaneObservations observations, const SimulatedScan& scan,
                                   double half_width_mm) {
  const Eigen::Matrix4d phantom_from_tracker = scan.truth.tracker_from_phantom.inverse();
  for (PlaneObservation& o : observations) {
    const Eigen::Matrix4d phantom_from_image = phantom_from_tracker *
                                               scan.truth.true_tracker_from_probe[o.frame] *
                                               scan.truth.probe_from_image.Matrix4();
    const double incidence = std::abs(phantom_from_image.block<3, 1>(0, 2).normalized().z());
    const double z_per_pixel_of_depth = std::abs(phantom_from_image(2, 1));
    for (Eigen::Vector2d& p : o.points) p.y() -= half_width_mm * incidence / z_per_pixel_of_depth;
  }
  return observations;
}

// A long scan: the bias stays while the noise averages out (a live calibration's 30 s at
// 30 frames/s is 900).
constexpr int kWallFrames = 2000;

struct WallRun {
  int within = 0;
  int half_width_within = 0;  // the estimated h within 3 of its standard deviations
  double mean_predicted_mm = 0;
};

// With outliers, RANSAC on 2000 frames takes a second a seed: 20 seeds of 900 frames.
constexpr int kOutlierSeeds = 20;
constexpr int kOutlierFrames = 900;

WallRun CalibrateBiasedWalls(double true_half_width_mm, bool model, std::optional<double> known,
                             double outlier_fraction = 0) {
  WallRun run;
  const int seeds = outlier_fraction > 0 ? kOutlierSeeds : kSeeds;
  for (uint64_t seed = 1; seed <= static_cast<uint64_t>(seeds); ++seed) {
    SimulationSettings settings;
    settings.phantom = Phantom::kSingleWall;
    settings.seed = seed;
    settings.frames = outlier_fraction > 0 ? kOutlierFrames : kWallFrames;
    settings.outlier_fraction = outlier_fraction;
    const SimulatedScan scan = testing::SimulateForCalibration(settings);
    const TrackedPoints points = testing::PointsFromScan(scan, testing::kClickNoisePixels, seed);
    CalibrationOptions options;
    options.image_width = scan.truth.width;
    options.image_height = scan.truth.height;
    options.near_edge_echo = model;
    options.near_edge_half_width_mm = known;
    options.use_ransac = outlier_fraction > 0;
    options.ransac.max_error = DefaultRansacThreshold(CalibrationMethod::kPlane);
    options.ransac.seed = seed;
    CalibrationReport report;
    try {
      report = CalibratePlane(WithNearEdgeEcho(PlaneObservationsFromPoints(points, "simulation"),
                                               scan, true_half_width_mm),
                              options);
    } catch (const UnidentifiableError& e) {
      // Refused (exit code 3), not a precision claimed: counted as not within.
      std::printf("seed %d, outliers %.1f: refused: %s\n", static_cast<int>(seed),
                  outlier_fraction, e.what());
      continue;
    }
    run.within += CornerError(report.probe_from_image, scan) <= 3 * report.corner_precision_mm;
    run.half_width_within += std::abs(report.echo_half_width_mm - true_half_width_mm) <=
                             3 * report.echo_half_width_std_mm;
    run.mean_predicted_mm += report.corner_precision_mm / seeds;
  }
  return run;
}

// The simulator's echo of a 2 mm beam moves the line by 0.6-0.9 mm |n . e_elev|
// (docs/live-calibration.md, "Against the truth"); a 2 mm beam's half-width is 1 mm.
TEST(PrecisionHonestyTest, NearEdgeEchoTakesTheWallsBiasOutOfTheSingleWall) {
  constexpr double kHalfWidth = 1.0;
  const WallRun ignored = CalibrateBiasedWalls(kHalfWidth, false, std::nullopt);
  const WallRun estimated = CalibrateBiasedWalls(kHalfWidth, true, std::nullopt);
  const WallRun known = CalibrateBiasedWalls(kHalfWidth, true, kHalfWidth);
  const WallRun unbiased = CalibrateBiasedWalls(0, true, std::nullopt);
  const WallRun outliers = CalibrateBiasedWalls(kHalfWidth, true, std::nullopt, 0.3);
  std::printf("single wall, h = %.1f mm: within 3 predicted errors: bias ignored %d of %d (mean "
              "predicted %.3f mm), h estimated %d (%.3f mm; h within 3 sd on %d), h known %d "
              "(%.3f mm); no bias, h estimated %d (%.3f mm); 30 %% gross outliers, RANSAC, h "
              "estimated %d of %d (%.3f mm)\n",
              kHalfWidth, ignored.within, kSeeds, ignored.mean_predicted_mm, estimated.within,
              estimated.mean_predicted_mm, estimated.half_width_within, known.within,
              known.mean_predicted_mm, unbiased.within, unbiased.mean_predicted_mm,
              outliers.within, kOutlierSeeds, outliers.mean_predicted_mm);
  EXPECT_LT(ignored.within, kRequiredWithin) << "the bias should show without its model";
  EXPECT_GE(estimated.within, kRequiredWithin);
  EXPECT_GE(estimated.half_width_within, kRequiredWithin);
  EXPECT_GE(known.within, kRequiredWithin);
  EXPECT_LT(known.mean_predicted_mm, estimated.mean_predicted_mm);
  EXPECT_GE(unbiased.within, kRequiredWithin);
  EXPECT_GE(outliers.within, kOutlierSeeds * 9 / 10);
}

}  // namespace
}  // namespace uscal
