// The simulated operator who follows the live calibration's advice (issue 20, item 4): it
// holds back the motions of its poor start until the advice names one, adds that one after
// a person's reaction time, smoothly, and makes the same scan again from its seed and the
// advice it heard.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/geometry/fixed_angles.h"
#include "core/simulation/advice_following_operator.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"

namespace uscal {
namespace {

constexpr double kFrameRate = 30;

SimulationOptions Options(ScanProtocol protocol, std::vector<HeardAdvice> advice) {
  SimulationOptions options;
  options.phantom = Phantom::kCambridge;
  options.frames = 600;
  options.frame_rate_hz = kFrameRate;
  options.protocol = protocol;
  options.operator_advice = std::move(advice);
  options.render_images = false;
  return options;
}

// The probe's turn (degrees) between two true poses.
double TurnDeg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d r = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return Degrees(Eigen::AngleAxisd(r).angle());
}

TEST(AdviceFollowingOperatorTest, AddsTheAdvisedMotionAfterItsReactionTimeSmoothly) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    AdviceFollowingOperator person(seed, {ProbeMotion::kTilt, ProbeMotion::kRock});
    EXPECT_EQ(person.Gain(ProbeMotion::kTilt, 5), 0);
    EXPECT_EQ(person.Gain(ProbeMotion::kTwist, 0), 1) << "never held";
    EXPECT_FALSE(person.Hear({1.0, {ProbeMotion::kTwist}})) << "not held: nothing to add";
    const std::optional<OperatorReaction> reaction = person.Hear({2.0, {ProbeMotion::kTilt}});
    ASSERT_TRUE(reaction);
    EXPECT_EQ(reaction->motion, ProbeMotion::kTilt);
    EXPECT_GE(reaction->start_s - 2.0, OperatorOptions().reaction_min_s);
    EXPECT_LE(reaction->start_s - 2.0, OperatorOptions().reaction_max_s);
    EXPECT_NEAR(reaction->full_s - reaction->start_s, OperatorOptions().ramp_s, 1e-12);
    EXPECT_EQ(person.Gain(ProbeMotion::kTilt, reaction->start_s), 0);
    EXPECT_EQ(person.Gain(ProbeMotion::kTilt, reaction->full_s), 1);
    EXPECT_EQ(person.Gain(ProbeMotion::kRock, 100), 0) << "rock was not advised";
    // Rising, continuous, with no jump in slope at either end (smoothstep).
    double previous = 0;
    const double dt = 1e-3;
    for (double t = reaction->start_s; t <= reaction->full_s; t += dt) {
      const double gain = person.Gain(ProbeMotion::kTilt, t);
      EXPECT_GE(gain, previous);
      EXPECT_LT(gain - previous, 1.6 * dt / OperatorOptions().ramp_s);
      previous = gain;
    }
    EXPECT_LT(person.Gain(ProbeMotion::kTilt, reaction->start_s + dt), 1e-5);
    EXPECT_GT(person.Gain(ProbeMotion::kTilt, reaction->full_s - dt), 1 - 1e-5);
  }
}

TEST(AdviceFollowingOperatorTest, AddsTheFirstHeldMotionOfAdviceNamingSeveral) {
  AdviceFollowingOperator person(1, {ProbeMotion::kTilt, ProbeMotion::kRock, ProbeMotion::kTwist});
  ASSERT_TRUE(person.Hear({1.0, {ProbeMotion::kTilt}}));
  const std::optional<OperatorReaction> second =
      person.Hear({3.0, {ProbeMotion::kTilt, ProbeMotion::kRock}});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->motion, ProbeMotion::kRock);
  EXPECT_FALSE(person.Hear({4.0, {ProbeMotion::kTilt, ProbeMotion::kRock}}));
  EXPECT_FALSE(person.Hear({5.0, {}}));
  EXPECT_EQ(person.heard().size(), 4u);
  EXPECT_EQ(person.reactions().size(), 2u);
  // Advice heard "earlier" than the last is heard at the last's time: no reply in the past.
  const std::optional<OperatorReaction> late = person.Hear({0.5, {ProbeMotion::kTwist}});
  ASSERT_TRUE(late);
  EXPECT_GE(late->advised_s, 5.0);
}

TEST(AdviceFollowingOperatorTest, ScanStaysTranslationOnlyUntilTheReactionThenTurnsContinuously) {
  const double advised_s = 4.0;
  const SimulationOptions options =
      Options(ScanProtocol::kOperatorFollowsAdvice, {{advised_s, {ProbeMotion::kTilt}}});
  const SimulationTruth truth = Simulate(options).truth;
  const SimulationTruth poor = Simulate(Options(ScanProtocol::kTranslationOnly, {})).truth;
  const std::optional<AdviceFollowingOperator> person =
      OperatorFor(options.protocol, options.seed, options.operator_advice);
  ASSERT_EQ(person->reactions().size(), 1u);
  const OperatorReaction reaction = person->reactions()[0];
  const int start_frame = static_cast<int>(reaction.start_s * kFrameRate);
  // Until the reaction: the translation-only scan itself (same seed, same signals).
  for (int f = 0; f <= start_frame; ++f) {
    EXPECT_LT((truth.true_tracker_from_probe[f] - poor.true_tracker_from_probe[f]).norm(), 1e-9)
        << "frame " << f;
  }
  // Then it tilts: tens of degrees over the rest of the scan.
  double largest = 0;
  for (int f = start_frame; f < 600; ++f) {
    largest = std::max(largest, TurnDeg(truth.true_tracker_from_probe[start_frame],
                                        truth.true_tracker_from_probe[f]));
  }
  EXPECT_GT(largest, 30);
  // Continuous in pose and velocity: the turn per frame never jumps, before, during and after
  // the ramp. The scale: tilting by +-69 degrees at full gain from one frame to the next
  // would turn tens of degrees in a frame; a linear ramp over 1.5 s would change the speed
  // by about 69 / 1.5 / 30 = 1.5 degrees per frame at once; the smoothstep changes it by
  // about 6 / 1.5^2 * 69 / 30^2 = 0.2 at most.
  double largest_speed_change = 0, largest_step = 0;
  for (int f = 2; f < 600; ++f) {
    const double step = TurnDeg(truth.true_tracker_from_probe[f - 1], truth.true_tracker_from_probe[f]);
    const double before = TurnDeg(truth.true_tracker_from_probe[f - 2],
                                  truth.true_tracker_from_probe[f - 1]);
    largest_step = std::max(largest_step, step);
    largest_speed_change = std::max(largest_speed_change, std::abs(step - before));
  }
  EXPECT_LT(largest_step, 3) << "degrees per frame at 30 frames/s";
  EXPECT_LT(largest_speed_change, 0.4) << "degrees per frame, per frame";
}

TEST(AdviceFollowingOperatorTest, SameSeedAndAdviceGiveTheSameScanOtherAdviceAnother) {
  const std::vector<HeardAdvice> advice = {{1.0, {ProbeMotion::kTilt}},
                                           {3.0, {ProbeMotion::kRock}}};
  const SimulatedScan a = Simulate(Options(ScanProtocol::kOperatorFollowsAdvice, advice));
  const SimulatedScan b = Simulate(Options(ScanProtocol::kOperatorFollowsAdvice, advice));
  EXPECT_EQ(SimulationTruthJson(a.truth), SimulationTruthJson(b.truth));
  const SimulatedScan later = Simulate(
      Options(ScanProtocol::kOperatorFollowsAdvice, {{2.0, {ProbeMotion::kTilt}},
                                                     {3.0, {ProbeMotion::kRock}}}));
  EXPECT_NE(SimulationTruthJson(a.truth), SimulationTruthJson(later.truth));
}

TEST(AdviceFollowingOperatorTest, TruthKeepsWhatWasHeardAndReadsItBack) {
  const SimulationOptions options = Options(
      ScanProtocol::kOperatorNoTiltFollowsAdvice,
      {{0.5, {}}, {1.0, {ProbeMotion::kTilt, ProbeMotion::kRock}}, {2.5, {ProbeMotion::kRock}}});
  const SimulationTruth truth = Simulate(options).truth;
  const std::string path = ::testing::TempDir() + "/operator.truth.json";
  WriteSimulationTruth(truth, path);
  const SimulationTruth read = ReadSimulationTruth(path);
  ASSERT_EQ(read.options.operator_advice.size(), 3u);
  EXPECT_TRUE(read.options.operator_advice[0].motions.empty());
  EXPECT_EQ(read.options.operator_advice[1].motions,
            (std::vector<ProbeMotion>{ProbeMotion::kTilt, ProbeMotion::kRock}));
  EXPECT_DOUBLE_EQ(read.options.operator_advice[2].time_s, 2.5);
  // The log explains the scan: two reactions (tilt at 1.0, rock at 2.5).
  const std::string text = SimulationTruthJson(truth);
  EXPECT_NE(text.find("\"reactions\""), std::string::npos);
  EXPECT_EQ(OperatorFor(options.protocol, options.seed, options.operator_advice)
                ->reactions()
                .size(),
            2u);
}

TEST(AdviceFollowingOperatorTest, OptionsRefuseAdviceItCannotFollow) {
  std::string why;
  SimulationOptions paper = Options(ScanProtocol::kPaper, {{1.0, {ProbeMotion::kTilt}}});
  EXPECT_FALSE(paper.IsValid(&why));
  EXPECT_NE(why.find("does not follow"), std::string::npos) << why;
  SimulationOptions backwards = Options(ScanProtocol::kOperatorFollowsAdvice,
                                        {{2.0, {}}, {1.0, {ProbeMotion::kTilt}}});
  EXPECT_FALSE(backwards.IsValid(&why));
  SimulationOptions wire = Options(ScanProtocol::kOperatorFollowsAdvice, {});
  wire.phantom = Phantom::kCrossWire;
  EXPECT_FALSE(wire.IsValid(&why));
  EXPECT_NE(why.find("single-wall or cambridge"), std::string::npos) << why;
  EXPECT_FALSE(OperatorFor(ScanProtocol::kPaper, 1, {}));
  OperatorOptions slower_first;
  slower_first.reaction_min_s = 1.0;
  slower_first.reaction_max_s = 0.5;
  EXPECT_FALSE(slower_first.IsValid(&why));
}

}  // namespace
}  // namespace uscal
