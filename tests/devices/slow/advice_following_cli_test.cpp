// `uscal record --simulated cambridge --protocol operator-follows-advice --live-calibrate`
// (issue 20, item 4): the simulated operator starts with translation only, replies to the
// live calibration's advice while the scan is played in real time, and the scan becomes
// good enough after it did; the truth beside the recording holds what it heard, from which
// the simulator makes the same scan again.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "core/io/sequence_metafile.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(AdviceFollowingCliTest, TranslationFirstCambridgeBecomesGoodEnoughAfterTheOperatorReplies) {
  const std::string dir = testing::TempDir("live_follows_advice");
  const testing::CliRun run = testing::RunShell(
      dir, "cd " + dir + " && " + std::string(USCAL_BINARY_DIR) +
               "/app/uscal record --simulated cambridge --protocol operator-follows-advice "
               "--sim-frames 900 --frame-rate 30 --width 320 --height 240 --live-calibrate "
               "cambridge --stop-when-good --out S.igs.mha --report R.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("operator: tilt advised at"), std::string::npos) << run.out;
  std::ifstream in(dir + "/R.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const nlohmann::json& live = report.at("live");
  ASSERT_TRUE(live.at("good_enough").get<bool>()) << live.at("advice");
  const nlohmann::json& reactions = report.at("operator").at("reactions");
  ASSERT_GE(reactions.size(), 2u) << "a second rotation is needed to determine the calibration";
  EXPECT_EQ(reactions[0].at("motion"), "tilt");
  for (const nlohmann::json& reaction : reactions) {
    const double delay = reaction.at("start_s").get<double>() - reaction.at("advised_s").get<double>();
    EXPECT_GE(delay, 0.5);
    EXPECT_LE(delay, 1.0);
  }
  // Not good enough before the operator turned the probe about two axes.
  double good_s = -1;
  for (const nlohmann::json& sample : live.at("history")) {
    if (sample.at("determined").get<bool>() && good_s < 0 &&
        sample.at("precision_mm").get<double>() < 0.5 && sample.at("condition").get<double>() < 100) {
      good_s = sample.at("time_s").get<double>();
    }
  }
  ASSERT_GT(good_s, 0);
  EXPECT_GT(good_s, reactions[1].at("start_s").get<double>());

  // The truth holds what the operator heard: the same scan again from it.
  const SimulationTruth truth = ReadSimulationTruth(dir + "/S.truth.json");
  EXPECT_EQ(truth.options.protocol, ScanProtocol::kOperatorFollowsAdvice);
  ASSERT_FALSE(truth.options.operator_advice.empty());
  SimulationOptions again = truth.options;
  again.render_images = false;
  const SimulatedScan remade = Simulate(again);
  const TrackedSequence recorded = ReadSequenceMetafileWithoutPixels(dir + "/S.igs.mha");
  ASSERT_GT(recorded.frames.size(), 100u);
  ASSERT_LE(recorded.frames.size(), remade.sequence.frames.size());
  // The recording starts with the first frame after the source connected: find it.
  const auto pose_of = [](const TrackedFrame& frame) { return *frame.Pose(kTrackerFromProbe); };
  size_t first = 0;
  while (first < 60 && testing::MaxAbsDiff(pose_of(recorded.frames[0]),
                                           pose_of(remade.sequence.frames[first])) > 1e-3) {
    ++first;
  }
  ASSERT_LT(first, 60u) << "the recording's first frame is not in the remade scan";
  for (size_t f = 0; f < recorded.frames.size() && first + f < remade.sequence.frames.size(); ++f) {
    EXPECT_LT(testing::MaxAbsDiff(pose_of(recorded.frames[f]),
                                  pose_of(remade.sequence.frames[first + f])),
              1e-3)
        << "frame " << f;
  }
}

}  // namespace
}  // namespace uscal
