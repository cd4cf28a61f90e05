// Calibrating while scanning converges to the truth (issue 20, "Must show"): simulated scans
// at 30 frames/s (the paper protocol, the simulator's magnetic-tracker noise) are fed frame by
// frame to the live calibration. On the Cambridge phantom, at the first "good enough" solve,
// the image corner mapped by the live calibration and by the truth lie within 3 predicted
// errors (the status's corner precision) of each other. The engine's predicted precision is
// optimistic on a minority of seeds (docs/live-calibration.md, "Precision against truth"),
// by as much for `uscal calibrate` on the same frames, so the test asks it of 8 seeds in 10
// and requires the live result to be the engine's. The single wall never becomes good
// enough: its scaled condition number stays at a few hundred.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "core/calibration/calibration_data.h"
#include "core/session/live_calibration_component.h"
#include "core/session/thread_job_runner.h"
#include "core/simulation/simulator.h"

namespace uscal {
namespace {

struct LiveRun {
  std::optional<LiveCalibrationStatus> first_good;  // at the first good enough solve
  LiveCalibrationStatus last;                       // after Stop
  TrackedSequence poses;                            // every frame, without pixels
  LineRecords lines;
  SimulationTruth truth;
};

LiveRun RunLive(Phantom phantom, uint64_t seed) {
  SimulationOptions simulation;
  simulation.phantom = phantom;
  simulation.seed = seed;
  simulation.frames = 900;
  simulation.frame_rate_hz = 30;
  const SimulatedScan scan = Simulate(simulation);
  LiveRun run;
  run.truth = scan.truth;
  ThreadJobRunner runner(2);
  LiveCalibrationEvents events;
  events.status_changed = [&](const LiveCalibrationStatus& status) {
    if (status.good_enough && !run.first_good) run.first_good = status;
  };
  LiveCalibrationComponent live(&runner, events);
  LiveCalibrationOptions options;
  options.phantom = phantom;
  options.needs = CoverageNeedsFor(phantom);
  EXPECT_TRUE(live.RequestSetOptions(options));
  EXPECT_TRUE(live.RequestStart());
  for (const TrackedFrame& frame : scan.sequence.frames) {
    live.RequestAddFrame(frame);
    runner.RunPosted(0);
  }
  live.RequestStop();
  while (live.state() != LiveState::kStopped) runner.RunPosted(0.1);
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
  CalibrationOptions options;
  options.method = CalibrationMethod::kPlane;
  options.image_width = 640;
  options.image_height = 480;
  return Calibrate(AssembleCalibrationData(features), options);
}

TEST(LiveCalibrationTruthTest, CambridgeAtTheFirstGoodEnoughSolve) {
  const Phantom phantom = Phantom::kCambridge;
  int within = 0;
  for (int seed = 11; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const LiveRun run = RunLive(phantom, static_cast<uint64_t>(seed));
    ASSERT_TRUE(run.first_good.has_value()) << "never good enough";
    const LiveCalibrationStatus& s = *run.first_good;
    ASSERT_TRUE(s.calibration.has_value()) << s.advice;
    const double error_mm = CornerError(*s.calibration, run.truth);
    const long long frames = s.history.back().frames;
    const CalibrationReport batch = BatchCalibration(run, phantom, frames);
    // Warm-started, LM stops at a slightly different point of the same minimum.
    EXPECT_LT(std::abs(CornerError(batch, run.truth) - error_mm), 0.1 * *s.precision_mm)
        << "the live calibration is not the engine's on the same frames";
    within += error_mm <= 3 * *s.precision_mm ? 1 : 0;
    std::printf("cambridge seed %d: good enough after %lld frames (%.1f s): corner error %.3f "
                "mm, predicted %.3f mm, condition %.0f\n",
                seed, frames, s.history.back().time_s, error_mm, *s.precision_mm,
                s.scaled_condition);
  }
  EXPECT_GE(within, 8) << "of 10 seeds within 3 predicted errors of the truth";
}

// The single wall stays ill-conditioned (Prager 1998: "slightly ill-conditioned", a scaled
// condition number of a few hundred), so it is never good enough by the limit of 100, and
// the status must not say it is, however small the predicted precision gets.
TEST(LiveCalibrationTruthTest, SingleWallIsNeverClaimedGoodEnoughAboveTheConditionLimit) {
  for (int seed = 11; seed <= 13; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const LiveRun run = RunLive(Phantom::kSingleWall, static_cast<uint64_t>(seed));
    ASSERT_TRUE(run.last.calibration.has_value()) << run.last.advice;
    std::printf("single-wall seed %d: after %lld frames: corner error %.3f mm, predicted %.3f "
                "mm, condition %.0f\n",
                seed, run.last.history.back().frames, CornerError(*run.last.calibration, run.truth),
                *run.last.precision_mm, run.last.scaled_condition);
    for (const PrecisionSample& sample : run.last.history) {
      if (sample.condition > 100) {
        EXPECT_EQ(sample.advice.find("good enough"), std::string::npos) << sample.advice;
      }
    }
    if (run.first_good) {
      EXPECT_LT(run.first_good->scaled_condition, 100);
    }
  }
}

}  // namespace
}  // namespace uscal
