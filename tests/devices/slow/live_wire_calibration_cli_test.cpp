// `uscal record --live-calibrate` of the point phantoms as a user runs it (issue 20, item 1):
// the simulated cross-wire with every suggestion confirmed (--confirm-all) checked against
// the simulator's truth, and the shared fCal 2.0 N-wire recording played back as a live
// source with PLUS's config, checked against `uscal calibrate --plus-config` on the same
// recording; after kill -9 the points kept are calibrated by `uscal calibrate`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/truth_json.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

testing::CliRun UscalIn(const std::string& dir, const std::string& arguments) {
  return testing::RunShell(dir, "cd " + dir + " && " + std::string(USCAL_BINARY_DIR) +
                                    "/app/uscal " + arguments);
}

// A calibration report's (formats.md 2.5) image corner mapped into the Probe frame.
Eigen::Vector3d CornerInProbe(const nlohmann::json& report) {
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = report.at("probe_from_image")[i].get<double>();
  const Eigen::Vector4d corner(report.at("corner")[0].get<double>(),
                               report.at("corner")[1].get<double>(), 0, 1);
  return (m * corner).head<3>();
}

TEST(LiveWireCalibrationCliTest, ConfirmedCrossWireSuggestionsReachGoodEnoughNearTheTruth) {
  const std::string dir = testing::TempDir("live_cross_wire_cli");
  const testing::CliRun run = UscalIn(
      dir, "record --simulated cross-wire --seed 2 --sim-frames 900 --frame-rate 30 "
           "--live-calibrate cross-wire --confirm-all --stop-when-good --out S.igs.mha "
           "--report R.json --calibration-out C.xml < /dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("live: frames"), std::string::npos) << "one status line per solve";
  EXPECT_NE(run.err.find("with confirmed"), std::string::npos) << run.err;
  const nlohmann::json report = ReadJson(dir + "/R.json");
  const nlohmann::json& live = report.at("live");
  ASSERT_TRUE(live.at("good_enough").get<bool>()) << live.at("advice");
  const double predicted = report.at("corner_precision_mm").get<double>();
  EXPECT_LT(predicted, 0.5);
  // The truth the simulated source wrote beside the recording.
  const SimulationTruth truth = ReadSimulationTruth(dir + "/S.truth.json");
  const Eigen::Vector2d corner(report.at("corner")[0].get<double>(),
                               report.at("corner")[1].get<double>());
  const Eigen::Vector3d true_corner = truth.probe_from_image.PointInProbe(corner.x(), corner.y());
  const double error_mm = (CornerInProbe(report) - true_corner).norm();
  std::printf("cross-wire seed 2: good enough after %lld frames: corner error %.3f mm, "
              "predicted %.3f mm\n",
              live.at("frames_received").get<long long>(), error_mm, predicted);
  EXPECT_LT(error_mm, 3 * predicted);
  // The observations are the confirmed points, read as `uscal calibrate --points` reads them.
  const TrackedPoints kept = ReadPointsCsv(dir + "/S.points.csv");
  EXPECT_EQ(static_cast<long long>(kept.size()),
            live.at("frames_with_confirmed").get<long long>());
  const testing::CliRun calibrate = UscalIn(
      dir, "calibrate --phantom cross-wire --points S.points.csv --ransac --out B.xml");
  EXPECT_EQ(calibrate.exit_code, 0) << calibrate.err;
}

// The shipped narrow N-wire definition on the simulator, the phantom carrying its own sensor
// (PhantomToTracker in every frame): the N-wire engine, with the phantom's pose known.
TEST(LiveWireCalibrationCliTest, SimulatedNWireDotsReachGoodEnoughNearTheTruth) {
  const std::string dir = testing::TempDir("live_n_wire_simulated");
  const testing::CliRun run = UscalIn(
      dir, "record --simulated wire --phantom-def n-wire-narrow --moving-phantom --seed 1 "
           "--sim-frames 1800 --frame-rate 30 --speed 2 --width 820 --height 616 "
           "--live-calibrate wire --stop-when-good --out S.igs.mha "
           "--report R.json --calibration-out C.xml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = ReadJson(dir + "/R.json");
  const nlohmann::json& live = report.at("live");
  ASSERT_TRUE(live.at("good_enough").get<bool>()) << live.at("advice");
  EXPECT_EQ(live.at("engine").get<std::string>(), "N-wire, point-to-wire");
  const double predicted = report.at("corner_precision_mm").get<double>();
  const SimulationTruth truth = ReadSimulationTruth(dir + "/S.truth.json");
  const Eigen::Vector3d true_corner = truth.probe_from_image.PointInProbe(
      report.at("corner")[0].get<double>(), report.at("corner")[1].get<double>());
  const double error_mm = (CornerInProbe(report) - true_corner).norm();
  std::printf("simulated N-wire: good enough after %lld frames (%lld with dots): corner error "
              "%.3f mm, predicted %.3f mm\n",
              live.at("frames_received").get<long long>(),
              live.at("frames_with_dots").get<long long>(), error_mm, predicted);
  EXPECT_LT(error_mm, 3 * predicted);
  EXPECT_EQ(static_cast<long long>(ReadPointsCsv(dir + "/S.points.csv").size()),
            6 * live.at("frames_with_dots").get<long long>());
}

TEST(LiveWireCalibrationCliTest, TheFCalRecordingPlayedLiveGivesTheCalibrationOfCalibrate) {
  USCAL_REQUIRE_SHARED_DATA(recording, "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha");
  USCAL_REQUIRE_SHARED_DATA(config, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const std::string dir = testing::TempDir("live_n_wire_cli");
  const testing::CliRun run = UscalIn(
      dir, "record --playback " + recording + " --speed 2 --live-calibrate wire --config " +
               config + " --out S.igs.mha --report R.json --calibration-out C.xml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json live_report = ReadJson(dir + "/R.json");
  const nlohmann::json& live = live_report.at("live");
  EXPECT_EQ(live.at("engine").get<std::string>(), "N-wire, point-to-wire");
  EXPECT_GE(live.at("frames_with_dots").get<long long>(), 184) << "PLUS segmented 184 of 190";
  const TrackedPoints kept = ReadPointsCsv(dir + "/S.points.csv");
  EXPECT_EQ(static_cast<long long>(kept.size()), 9 * live.at("frames_with_dots").get<long long>());
  // The same recording calibrated after the scan, by the same engine and cost.
  const testing::CliRun batch = UscalIn(
      dir, "calibrate --plus-config " + config +
               " --sequence S.igs.mha --cost point-to-wire --out B.xml --report B.json");
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  const nlohmann::json batch_report = ReadJson(dir + "/B.json");
  const double apart_mm = (CornerInProbe(live_report) - CornerInProbe(batch_report)).norm();
  EXPECT_LT(apart_mm, 0.1 * batch_report.at("corner_precision_mm").get<double>());
}

TEST(LiveWireCalibrationCliTest, KillNineKeepsTheDotsAndCalibrateCalibratesThem) {
  USCAL_REQUIRE_SHARED_DATA(recording, "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha");
  USCAL_REQUIRE_SHARED_DATA(config, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const std::string dir = testing::TempDir("live_n_wire_kill9");
  const testing::CliRun run = testing::RunShell(
      dir, "cd " + dir + " && (" + std::string(USCAL_BINARY_DIR) + "/app/uscal record --playback " +
               recording + " --live-calibrate wire --config " + config +
               " --out S.igs.mha > live.out 2> live.err & pid=$!; sleep 5; kill -9 $pid; "
               "wait $pid; echo status $?)");
  EXPECT_NE(run.out.find("status 137"), std::string::npos) << run.out << run.err;
  const TrackedSequence recorded = ReadSequenceMetafileWithoutPixels(dir + "/S.igs.mha");
  const TrackedPoints kept = ReadPointsCsv(dir + "/S.points.csv");
  std::printf("after kill -9: %zu frames recorded, %zu dots kept\n", recorded.frames.size(),
              kept.size());
  ASSERT_GT(kept.size(), 0u);
  EXPECT_LT(recorded.frames.size(), 190u) << "killed before the end";
  // Whole frames only (one write per frame), of recorded frames.
  EXPECT_EQ(kept.size() % 9, 0u);
  for (const TrackedPoint& dot : kept) {
    EXPECT_LT(dot.frame, static_cast<int>(recorded.frames.size()));
  }
  const testing::CliRun calibrate =
      UscalIn(dir, "calibrate --plus-config " + config + " --points S.points.csv --out C.xml");
  EXPECT_EQ(calibrate.exit_code, 0) << calibrate.err;
}

TEST(LiveWireCalibrationCliTest, BadWireArgumentsGiveOneLineAndExitCode2) {
  const std::string dir = testing::TempDir("live_wire_bad");
  const std::string record = "record --simulated cross-wire --sim-frames 10 --out S.igs.mha ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {record + "--live-calibrate wire", "give the phantom's definition with N patterns"},
      {record + "--live-calibrate wire --phantom-def n-wire", "has no N patterns"},
      {record + "--live-calibrate cambridge --confirm-all", "--confirm-all goes with"},
      {record + "--live-calibrate cross-wire --config C.xml", "go with --live-calibrate wire"},
      {record + "--live-calibrate pointer", "'pointer' is not one of"},
      {record + "--live-calibrate wire --phantom-def n-wire --config C.xml", "not both"},
  };
  for (const auto& [args, message] : cases) {
    const testing::CliRun run = UscalIn(dir, args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << args << "\n" << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
  }
  EXPECT_FALSE(std::ifstream(dir + "/S.igs.mha").good()) << "nothing recorded";
}

}  // namespace
}  // namespace uscal
