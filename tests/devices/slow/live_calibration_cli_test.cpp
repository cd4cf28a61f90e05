// `uscal record --live-calibrate` as a user runs it (issue 20, "Must show"): the built binary
// on simulated and played-back sources in real time, its status lines, report and files read
// back, and `uscal calibrate` run on the same recording.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "core/io/lines_csv.h"
#include "core/io/sequence_metafile.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The live report's history: the time of the first solve whose data were enough for the
// engine to try (at least 7 frames with lines, the plane's minimum) and of the first whose
// advice contains `words`; -1 when there is none.
struct AdviceTiming {
  double enough_s = -1;
  double named_s = -1;
};

AdviceTiming TimingOf(const nlohmann::json& live, const std::string& words) {
  AdviceTiming timing;
  for (const nlohmann::json& sample : live.at("history")) {
    const double t = sample.at("time_s").get<double>();
    if (timing.enough_s < 0 && sample.at("frames_used").get<long long>() >= 7) timing.enough_s = t;
    if (timing.named_s < 0 && timing.enough_s >= 0 &&
        sample.at("advice").get<std::string>().find(words) != std::string::npos) {
      timing.named_s = t;
    }
  }
  return timing;
}

// `uscal ARGUMENTS` run in `dir`, so the files it names are there.
testing::CliRun UscalIn(const std::string& dir, const std::string& arguments) {
  return testing::RunShell(dir, "cd " + dir + " && " + std::string(USCAL_BINARY_DIR) +
                                    "/app/uscal " + arguments);
}

std::string SmallLiveRecording(const std::string& protocol, int frames) {
  return "record --simulated cambridge --protocol " + protocol + " --sim-frames " +
         std::to_string(frames) +
         " --frame-rate 30 --width 320 --height 240 --live-calibrate cambridge";
}

class PoorMotionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PoorMotionTest, StatusNamesTheMissingTiltWithin2sInTheWordsOfCalibrate) {
  const std::string protocol = GetParam();
  const std::string dir = testing::TempDir("live_poor_" + protocol);
  const testing::CliRun run = UscalIn(
      dir, SmallLiveRecording(protocol, 150) + " --out S.igs.mha --report R.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("live: frames"), std::string::npos) << "one status line per solve";
  const nlohmann::json live = ReadJson(dir + "/R.json").at("live");
  const AdviceTiming timing = TimingOf(live, "tilt the probe");
  ASSERT_GE(timing.enough_s, 0) << live.dump(1);
  ASSERT_GE(timing.named_s, 0) << "tilt never named: " << live.at("advice");
  EXPECT_LE(timing.named_s - timing.enough_s, 2.0);
  EXPECT_FALSE(live.at("good_enough").get<bool>());
  // `uscal calibrate` on the same recording and the observations kept beside it.
  const testing::CliRun calibrate = UscalIn(
      dir, "calibrate --phantom cambridge --sequence S.igs.mha --lines S.lines.csv --out C.xml");
  EXPECT_EQ(calibrate.exit_code, 3) << calibrate.out << calibrate.err;
  const std::string advice = live.at("advice").get<std::string>();
  EXPECT_NE((calibrate.out + calibrate.err).find(advice), std::string::npos)
      << "live: " << advice << "\ncalibrate: " << calibrate.err;
}

INSTANTIATE_TEST_SUITE_P(Protocols, PoorMotionTest,
                         ::testing::Values("translation-only", "no-tilt"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param == "no-tilt" ? std::string("NoTilt")
                                                                : std::string("TranslationOnly");
                         });

TEST(LiveCalibrationCliTest, AnOperatorWhoFollowsTheAdviceGetsAGoodCalibration) {
  const std::string dir = testing::TempDir("live_operator");
  const testing::CliRun run = UscalIn(
      dir, SmallLiveRecording("operator-translation-first", 600) +
               " --out S.igs.mha --report R.json --calibration-out C.xml --stop-when-good");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json live = ReadJson(dir + "/R.json").at("live");
  // Translation only for the first third (200 frames, 6.7 s): tilt is asked for.
  const AdviceTiming timing = TimingOf(live, "tilt the probe");
  ASSERT_GE(timing.named_s, 0);
  EXPECT_LT(timing.named_s, 6.7);
  EXPECT_TRUE(live.at("good_enough").get<bool>()) << live.at("advice");
  EXPECT_LT(live.at("precision_mm").get<double>(), 0.5);
  EXPECT_TRUE(std::ifstream(dir + "/C.xml").good());
  EXPECT_TRUE(std::ifstream(dir + "/S.truth.json").good()) << "the simulated source's truth";
  EXPECT_NE(run.err.find("good enough; stopping"), std::string::npos) << run.err;
}

TEST(LiveCalibrationCliTest, TheWaterTankRecordingSaysTiltIsMissingAndClaimsNoCalibration) {
  USCAL_REQUIRE_SHARED_DATA(tank, "WaterTankBottomTranslationCombined.igs.mha");
  const std::string dir = testing::TempDir("live_water_tank");
  const testing::CliRun run = UscalIn(
      dir, "record --playback " + tank +
               " --speed 2 --live-calibrate single-wall --roi 225,40,350,510 --out S.igs.mha "
               "--report R.json --calibration-out C.xml");
  // The recording is kept; the calibration cannot be determined: exit 3, no C.xml.
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_FALSE(std::ifstream(dir + "/C.xml").good());
  const nlohmann::json live = ReadJson(dir + "/R.json").at("live");
  EXPECT_NE(live.at("advice").get<std::string>().find("tilt the probe"), std::string::npos)
      << live.at("advice");
  EXPECT_FALSE(live.at("good_enough").get<bool>());
  EXPECT_TRUE(live.at("precision_mm").is_null()) << "a precision claimed for undetermined data";
  for (const nlohmann::json& sample : live.at("history")) {
    EXPECT_FALSE(sample.at("determined").get<bool>()) << sample.dump();
  }
  EXPECT_EQ(ReadLinesCsv(dir + "/S.lines.csv").size(),
            ReadSequenceMetafileWithoutPixels(dir + "/S.igs.mha").frames.size());
}

TEST(LiveCalibrationCliTest, KillNineKeepsTheRecordingAndTheObservationsUpToTheKill) {
  const std::string dir = testing::TempDir("live_kill9");
  const testing::CliRun run = testing::RunShell(
      dir, "cd " + dir + " && (" + std::string(USCAL_BINARY_DIR) + "/app/uscal " +
               SmallLiveRecording("paper", 300) +
               " --out S.igs.mha > live.out 2> live.err & pid=$!; sleep 8; kill -9 $pid; "
               "wait $pid; echo status $?)");
  EXPECT_NE(run.out.find("status 137"), std::string::npos) << run.out << run.err;
  const TrackedSequence recorded = ReadSequenceMetafileWithoutPixels(dir + "/S.igs.mha");
  const LineRecords lines = ReadLinesCsv(dir + "/S.lines.csv");
  std::printf("after kill -9: %zu frames recorded, %zu observations kept\n",
              recorded.frames.size(), lines.size());
  ASSERT_GT(recorded.frames.size(), 150u) << "about 7 s of 30 frames/s (of a 10 s scan)";
  // Every observation is of a recorded frame, in order; at most the frames still queued
  // behind the segmentation (a fraction of a second) are missing.
  ASSERT_GT(lines.size(), 0u);
  EXPECT_LE(lines.size(), recorded.frames.size());
  EXPECT_GE(lines.size() + 15, recorded.frames.size());
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i].frame, static_cast<int>(i));
  // What was kept calibrates as any recording does.
  const testing::CliRun calibrate = UscalIn(
      dir, "calibrate --phantom cambridge --sequence S.igs.mha --lines S.lines.csv --out C.xml");
  EXPECT_EQ(calibrate.exit_code, 0) << calibrate.err;
}

}  // namespace
}  // namespace uscal
