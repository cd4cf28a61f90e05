// The sweep behind the live calibration's needs (core/session/live_needs_sweep.h) on a tiny
// configuration, and the reading of advice into the motions it names (live_coverage.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/session/live_needs_sweep.h"
#include "core/simulation/simulator.h"

namespace uscal {
namespace {

NeedsSweepOptions Tiny() {
  NeedsSweepOptions options;
  options.seeds = 2;
  options.quorum = 2;
  options.frames = 300;
  options.width = 320;
  options.height = 240;
  options.fractions = {1, 0.3, 0};
  options.motions = {ProbeMotion::kTilt};
  return options;
}

TEST(LiveNeedsSweepTest, NarrowsOneMotionUntilTooFewSeedsAreGoodEnough) {
  const NeedsSweepOptions options = Tiny();
  int rows_reported = 0;
  const NeedsSweepReport report =
      SweepNeeds(options, [&rows_reported](const NeedsSweepRow&) { ++rows_reported; });
  ASSERT_FALSE(report.rows.empty());
  EXPECT_EQ(rows_reported, static_cast<int>(report.rows.size()));
  // Cambridge's paper protocol tilts by +-69 degrees: the widest row asks for 138.
  EXPECT_NEAR(report.rows[0].range, 138, 1);
  EXPECT_EQ(report.rows[0].good, 2) << "the full protocol is good enough on both seeds";
  double need = 1e9;
  for (size_t i = 0; i < report.rows.size(); ++i) {
    const NeedsSweepRow& row = report.rows[i];
    EXPECT_EQ(row.seeds, 2);
    EXPECT_DOUBLE_EQ(row.fraction, options.fractions[i]);
    // Only the last row may have failed: the sweep stops there.
    if (i + 1 < report.rows.size()) {
      EXPECT_TRUE(row.passed(options.quorum));
    }
    if (row.passed(options.quorum)) need = std::min(need, std::floor(*row.least_held / 5) * 5);
  }
  EXPECT_DOUBLE_EQ(report.needs.tilt_deg, need);
  EXPECT_GT(report.needs.tilt_deg, 0);
  // The motions not swept keep their needs.
  EXPECT_DOUBLE_EQ(report.needs.twist_deg, CoverageNeedsFor(Phantom::kCambridge).twist_deg);
  EXPECT_NE(report.FullReport().find("| tilt | 138 deg | 100 % | 2 |"), std::string::npos)
      << report.FullReport();
}

TEST(LiveNeedsSweepTest, NoNeedWhenEvenTheFullRangeIsNeverGoodEnough) {
  NeedsSweepOptions options = Tiny();
  options.seeds = 1;
  options.quorum = 1;
  options.target_mm = 0.01;
  const NeedsSweepReport report = SweepNeeds(options);
  ASSERT_EQ(report.rows.size(), 1u);
  EXPECT_EQ(report.rows[0].good, 0);
  EXPECT_FALSE(report.rows[0].least_held);
  EXPECT_EQ(report.needs.tilt_deg, 0);
}

TEST(LiveNeedsSweepTest, FirstGoodEnoughIsTheFirstSolveBelowTheTarget) {
  SimulationOptions simulation;  // the paper protocol: good enough after 600 frames
  simulation.frames = 900;
  simulation.frame_rate_hz = 30;
  simulation.width = 320;
  simulation.height = 240;
  const SimulatedScan scan = Simulate(simulation);
  LiveCalibrationOptions live;
  live.target_mm = 0.5;
  const std::optional<LiveCalibrationStatus> good = FirstGoodEnough(scan.sequence, live);
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->good_enough);
  EXPECT_LT(*good->precision_mm, 0.5);
  for (size_t i = 0; i + 1 < good->history.size(); ++i) {
    const PrecisionSample& s = good->history[i];
    EXPECT_FALSE(s.determined && s.precision_mm < 0.5 && s.condition < live.max_condition)
        << "solve " << i << " was already good enough";
  }
}

TEST(LiveNeedsSweepTest, RefusesWhatItCannotSweep) {
  std::string why;
  NeedsSweepOptions options = Tiny();
  options.phantom = Phantom::kCrossWire;
  EXPECT_FALSE(options.IsValid(&why));
  options = Tiny();
  options.quorum = 3;
  EXPECT_FALSE(options.IsValid(&why));
  options = Tiny();
  options.fractions = {0.5, 1};
  EXPECT_FALSE(options.IsValid(&why));
  options = Tiny();
  options.motions = {ProbeMotion::kLateral};
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("ROI"), std::string::npos) << why;
}

TEST(MotionsNamedByTest, ReadsBackEveryMotionOfCalibratesAdvice) {
  MotionCoverage coverage;
  for (const ProbeMotion motion : {ProbeMotion::kTilt, ProbeMotion::kRock, ProbeMotion::kTwist,
                                   ProbeMotion::kDepth, ProbeMotion::kLateral}) {
    for (const double needed : {0.0, 130.0}) {
      EXPECT_EQ(MotionsNamedBy(MotionAdviceFor(motion, coverage, needed)),
                std::vector<ProbeMotion>{motion})
          << MotionAdviceFor(motion, coverage, needed);
    }
  }
  // With the image axes unknown and one axis turned: tilt, then rock.
  coverage.axes_known = false;
  coverage.axes_turned = 1;
  const std::vector<std::string> one_axis = MotionAdvice(coverage);
  ASSERT_FALSE(one_axis.empty());
  EXPECT_EQ(MotionsNamedBy(one_axis.front()),
            (std::vector<ProbeMotion>{ProbeMotion::kTilt, ProbeMotion::kRock}))
      << one_axis.front();
  EXPECT_TRUE(MotionsNamedBy("good enough: the corner's predicted precision is below the "
                             "target; stop").empty());
  EXPECT_TRUE(MotionsNamedBy("keep scanning with every motion: the precision improves with "
                             "more frames").empty());
}

}  // namespace
}  // namespace uscal
