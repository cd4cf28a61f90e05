// Calibrating while scanning converges to the truth (issue 20, "Must show"): simulated scans
// at 30 frames/s (the simulator's magnetic-tracker noise) are fed frame by frame to the live
// calibration and, at the first "good enough" solve, the image corner mapped by the live
// calibration and by the truth must lie within 3 predicted errors (the status's corner
// precision) of each other, on ten seeds per phantom (docs/live-calibration.md, "Against the
// truth"):
//  - Cambridge, the paper protocol: the engine's frame-clustered covariance;
//  - single wall: its smooth floor echoes only near normal incidence, so the paper protocol
//    stays within 19 degrees of the vertical and never becomes well conditioned; the scan
//    here is the one Prager 1998 suggests, a roughened floor (a specular width of 60
//    degrees) seen from a wider range of angles (60 degrees), and the wall's near-edge echo
//    (Prager 1998, Fig. 5) is estimated with the calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "core/calibration/calibration_data.h"
#include "core/session/live_calibration_component.h"
#include "core/simulation/simulator.h"
#include "tests/core/session/stepped_job_runner.h"

namespace uscal {
namespace {

struct LiveRun {
  std::optional<LiveCalibrationStatus> first_good;  // at the first good enough solve
  LiveCalibrationStatus last;                       // after Stop
  TrackedSequence poses;                            // every frame, without pixels
  LineRecords lines;
  SimulationTruth truth;
};

// The scan of each phantom and the engine's settings for it (see the top of the file).
struct LiveCase {
  SimulationOptions simulation;
  CalibrationOptions calibration;
};

LiveCase CaseFor(Phantom phantom, uint64_t seed) {
  LiveCase c;
  c.simulation.phantom = phantom;
  c.simulation.seed = seed;
  c.simulation.frames = 900;
  c.simulation.frame_rate_hz = 30;
  if (phantom == Phantom::kSingleWall) {
    c.simulation.frames = 2400;
    c.simulation.echo.specular_width_deg = 60;
    c.simulation.max_inclination_deg = 60;
    c.simulation.tilt_range_deg = 120;
    c.simulation.rock_range_deg = 120;
    c.calibration.near_edge_echo = true;
  }
  return c;
}

LiveRun RunLive(Phantom phantom, uint64_t seed) {
  const LiveCase c = CaseFor(phantom, seed);
  const SimulatedScan scan = Simulate(c.simulation);
  LiveRun run;
  run.truth = scan.truth;
  // Every job run to its end after each frame: a solve every 15 frames, as on a machine
  // that keeps up with the video, and the same moments on every run.
  testing::SteppedJobRunner runner;
  LiveCalibrationEvents events;
  events.status_changed = [&](const LiveCalibrationStatus& status) {
    if (status.good_enough && !run.first_good) run.first_good = status;
  };
  LiveCalibrationComponent live(&runner, events);
  LiveCalibrationOptions options;
  options.phantom = phantom;
  options.needs = CoverageNeedsFor(phantom);
  options.calibration = c.calibration;
  EXPECT_TRUE(live.RequestSetOptions(options));
  EXPECT_TRUE(live.RequestStart());
  for (const TrackedFrame& frame : scan.sequence.frames) {
    live.RequestAddFrame(frame);
    while (!runner.idle()) runner.Finish();
  }
  live.RequestStop();
  while (live.state() != LiveState::kStopped) runner.Finish();
  run.last = live.status();
  run.poses = live.poses();
  run.lines = live.lines();
  return run;
}

double CornerError(const CalibrationReport& report, const SimulationTruth& truth) {
  const Eigen::Vector2d c = report.corner;
  return (report.probe_from_image.PointInProbe(c.x(), c.y()) -
          truth.probe_from_image.PointInProbe(c.x(), c.y()))
      .norm();
}

// The engine on the first `frames` frames of the run, as `uscal calibrate` would see them.
CalibrationReport BatchCalibration(const LiveRun& run, Phantom phantom, long long frames) {
  TrackedSequence poses = run.poses;
  poses.frames.resize(static_cast<size_t>(frames));
  const LineRecords lines(run.lines.begin(), run.lines.begin() + frames);
  CalibrationFeatures features;
  features.phantom = phantom;
  features.sequence = &poses;
  features.lines = &lines;
  CalibrationOptions options = CaseFor(phantom, run.truth.seed).calibration;
  options.method = CalibrationMethod::kPlane;
  options.image_width = 640;
  options.image_height = 480;
  return Calibrate(AssembleCalibrationData(features), options);
}

// Ten seeds, each good enough at some solve, and at the first one the live calibration is
// the engine's on the same frames and within 3 predicted errors of the truth.
void ExpectWithinThePredictionAtTheFirstGoodEnoughSolve(Phantom phantom, int required_within) {
  int within = 0;
  for (int seed = 11; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const LiveRun run = RunLive(phantom, static_cast<uint64_t>(seed));
    ASSERT_TRUE(run.first_good.has_value()) << "never good enough";
    const LiveCalibrationStatus& s = *run.first_good;
    ASSERT_TRUE(s.calibration.has_value()) << s.advice;
    EXPECT_LT(s.scaled_condition, 100);
    const double error_mm = CornerError(*s.calibration, run.truth);
    const long long frames = s.history.back().frames;
    const CalibrationReport batch = BatchCalibration(run, phantom, frames);
    // Warm-started, LM stops at a slightly different point of the same minimum.
    EXPECT_LT(std::abs(CornerError(batch, run.truth) - error_mm), 0.1 * *s.precision_mm)
        << "the live calibration is not the engine's on the same frames";
    within += error_mm <= 3 * *s.precision_mm ? 1 : 0;
    std::printf("%s seed %d: good enough after %lld frames (%.1f s): corner error %.3f mm, "
                "predicted %.3f mm (%.2f), condition %.0f\n",
                PhantomName(phantom), seed, frames, s.history.back().time_s, error_mm,
                *s.precision_mm, error_mm / *s.precision_mm, s.scaled_condition);
  }
  EXPECT_GE(within, required_within) << "of 10 seeds within 3 predicted errors of the truth";
}

// Seed 12 stays outside (docs/live-calibration.md: its scales are 2.6 % off at 595 frames
// with the truth's lines and position noise only, 3.3 of their predicted standard
// deviations).
TEST(LiveCalibrationTruthTest, CambridgeAtTheFirstGoodEnoughSolve) {
  ExpectWithinThePredictionAtTheFirstGoodEnoughSolve(Phantom::kCambridge, 9);
}

// All ten within, but the errors are about twice the prediction on several seeds (up to 2.8):
// the near-edge offset h |n . e_elev| leaves 0.13 mm per line that varies with the pose (it
// grows on lines tilted in the image, where the lateral beam width acts), a bias the
// covariance cannot show (docs/live-calibration.md, "Against the truth").
TEST(LiveCalibrationTruthTest, RoughenedSingleWallAtTheFirstGoodEnoughSolve) {
  ExpectWithinThePredictionAtTheFirstGoodEnoughSolve(Phantom::kSingleWall, 10);
}

}  // namespace
}  // namespace uscal
