#include "devices/temporal_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// A plane scanned with one motion at a time (Prager 1998, Fig. 6's minimal sequence), which
// includes moving the probe up and down: the recording temporal calibration asks for.
SimulationOptions PlaneScan(Phantom phantom, double latency_s, uint64_t seed) {
  SimulationOptions options;
  options.phantom = phantom;
  options.protocol = ScanProtocol::kMinimal;
  options.frames = 300;
  options.frame_rate_hz = 25;
  options.width = 320;
  options.height = 240;
  options.latency_s = latency_s;
  options.seed = seed;
  return options;
}

struct Case {
  Phantom phantom;
  double latency_s;
  uint64_t seed;
};

// The criterion: the simulated latency recovered to within one frame period, on
// scans with the simulator's default tracker noise, over several seeds and both plane
// phantoms.
TEST(TemporalCalibrationTest, RecoversASimulatedLatencyWithinOneFramePeriod) {
  const std::vector<Case> cases = {
      {Phantom::kCambridge, 0.0, 1},    {Phantom::kCambridge, 0.08, 2},
      {Phantom::kCambridge, -0.05, 3},  {Phantom::kCambridge, 0.2, 4},
      {Phantom::kSingleWall, 0.12, 5},  {Phantom::kSingleWall, -0.1, 6},
  };
  for (const Case& c : cases) {
    const SimulatedScan scan = Simulate(PlaneScan(c.phantom, c.latency_s, c.seed));
    const TemporalCalibrationReport report = CalibrateVideoLatency(scan.sequence, TemporalCalibrationOptions{});
    const double period = 1.0 / 25;
    EXPECT_NEAR(report.frame_period_s, period, 1e-9);
    EXPECT_LT(std::abs(report.tracker_lag_s - c.latency_s), period)
        << PhantomName(c.phantom) << " latency " << c.latency_s << " seed " << c.seed << ": "
        << report.FullReport();
    std::printf("%s latency %+.3f s seed %llu: estimated %+.4f s (error %.4f s), R^2 %.3f, %d frames\n",
                PhantomName(c.phantom), c.latency_s, static_cast<unsigned long long>(c.seed),
                report.tracker_lag_s, report.tracker_lag_s - c.latency_s, report.fit, report.frames_used);
  }
}

TEST(TemporalCalibrationTest, AStillProbeCannotDetermineTheLag) {
  SimulatedScan scan = Simulate(PlaneScan(Phantom::kCambridge, 0, 7));
  // Freeze the scene: every frame shows the first image.
  for (TrackedFrame& frame : scan.sequence.frames) frame.image = scan.sequence.frames.front().image;
  EXPECT_THROW(CalibrateVideoLatency(scan.sequence, TemporalCalibrationOptions{}), UnidentifiableError);
}

// Before: a paper-protocol scan (every degree of freedom at once) gave a lag of 0.451 s, R^2
// 0.991, on a 0.05 s latency. Its fit hardly depends on the lag (1 - R^2 within 10 % over
// +-0.3 s, with a ripple at the frame rate), so the latency is refused as undetermined.
TEST(TemporalCalibrationTest, AScanThatDoesNotDetermineTheLagIsRefusedNotGuessed) {
  SimulationOptions options = PlaneScan(Phantom::kSingleWall, 0.05, 1);
  options.protocol = ScanProtocol::kPaper;
  options.frames = 200;
  options.frame_rate_hz = 10;
  try {
    const TemporalCalibrationReport report =
        CalibrateVideoLatency(Simulate(options).sequence, TemporalCalibrationOptions{});
    ADD_FAILURE() << "a lag was given: " << report.BriefReport();
  } catch (const UnidentifiableError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("the fit barely depends on the lag"), std::string::npos) << message;
    EXPECT_NE(message.find("mostly up and down"), std::string::npos) << message;
  }
}

TEST(TemporalCalibrationTest, BadOptionsAndTrackerOnlyInputAreInputErrors) {
  TemporalCalibrationOptions options;
  options.max_lag_s = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  const SimulatedScan scan = Simulate(PlaneScan(Phantom::kCambridge, 0, 8));
  EXPECT_THROW(CalibrateVideoLatency(scan.sequence, options), InputError);
  TrackedSequence tracker_only;
  EXPECT_THROW(CalibrateVideoLatency(tracker_only, TemporalCalibrationOptions{}), InputError);
  options = TemporalCalibrationOptions{};
  options.probe_transform = "Probe";
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
