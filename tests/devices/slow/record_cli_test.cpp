// `uscal record` and `uscal temporal-calibrate` as a user runs them: the built binary, real
// peers on 127.0.0.1, files read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "core/io/sequence_metafile.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/devices/slow/pyigtl_peer.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Frame index of a recorded frame from its timestamp (the servers stamp 1000 + i * interval).
int IndexOf(const TrackedFrame& frame, double interval) {
  return static_cast<int>(std::lround((frame.timestamp - 1000) / interval));
}

TEST(RecordCliTest, RecordsNFramesFromPyigtlWhosePosesMatchWhatWasSent) {
  std::string why;
  const std::string python = testing::PyigtlPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const std::string dir = testing::TempDir("record_cli_pyigtl");
  testing::PyigtlServer server(python, "40 0.03");
  ASSERT_GT(server.port(), 0);
  const std::string out = dir + "/S.igs.mha";
  const testing::CliRun run = testing::RunUscal(dir, "record --igtl 127.0.0.1:" + std::to_string(server.port()) +
                            " --frames 12 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("recorded 12 frames"), std::string::npos) << run.out;
  const TrackedSequence sequence = ReadSequenceMetafile(out);
  ASSERT_EQ(sequence.frames.size(), 12u);
  EXPECT_EQ(sequence.width, 48);
  int previous = -1;
  for (const TrackedFrame& frame : sequence.frames) {
    const int i = IndexOf(frame, 0.03);
    EXPECT_EQ(i, previous < 0 ? i : previous + 1) << "consecutive frames";
    previous = i;
    const auto pose = frame.Pose(kTrackerFromProbe);
    ASSERT_TRUE(pose) << "frame " << i;
    EXPECT_MATRIX_NEAR(*pose, testing::PatternPose(i), 1e-4);
    const GrayImage expected = testing::PatternImage(48, 32, i);
    EXPECT_EQ(std::memcmp(frame.image.data(), expected.data(), expected.size_bytes()), 0) << i;
  }
}

TEST(RecordCliTest, AServerKilledMidRecordingLeavesEveryFrameReceivedAndSaysSo) {
  std::string why;
  const std::string python = testing::PyigtlPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const std::string dir = testing::TempDir("record_cli_killed");
  testing::PyigtlServer server(python, "100 0.03 --kill-after 15");
  ASSERT_GT(server.port(), 0);
  const std::string out = dir + "/S.igs.mha";
  const testing::CliRun run = testing::RunUscal(dir, "record --igtl 127.0.0.1:" + std::to_string(server.port()) +
                            " --frames 100 --reconnect-timeout 1 --out " + out);
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  const TrackedSequence sequence = ReadSequenceMetafile(out);
  ASSERT_GE(sequence.frames.size(), 1u);
  // Every frame the server sent after the recording started, up to its death: a run ending
  // at frame 14.
  EXPECT_EQ(IndexOf(sequence.frames.back(), 0.03), 14);
  EXPECT_EQ(IndexOf(sequence.frames.front(), 0.03), 15 - static_cast<int>(sequence.frames.size()));
  for (const TrackedFrame& frame : sequence.frames) {
    EXPECT_MATRIX_NEAR(*frame.Pose(kTrackerFromProbe), testing::PatternPose(IndexOf(frame, 0.03)), 1e-4);
  }
  // One clear last line: what happened and what the file holds.
  const std::string expected = out + " holds " + std::to_string(sequence.frames.size()) + " frames (100 requested)";
  EXPECT_NE(run.err.find("not restored within 1 s; " + expected), std::string::npos) << run.err;
}

TEST(RecordCliTest, RecordsFromTheLibraryServerToo) {
  const std::string dir = testing::TempDir("record_cli_library");
  testing::IgtlTestServer server;
  std::thread peer([&] {
    if (!server.Accept(10)) return;
    server.Received(0.3);  // the greeting
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    for (int i = 0; i < 30; ++i) {
      const double t = 1000 + 0.03 * i;
      if (!server.Send(testing::PackTransform("ProbeToTracker", testing::PatternPose(i), t)) ||
          !server.Send(testing::PackImage("Image", testing::PatternImage(48, 32, i), t))) {
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
  });
  const std::string out = dir + "/S.igs.mha";
  const testing::CliRun run = testing::RunUscal(dir, "record --igtl 127.0.0.1:" + std::to_string(server.port()) +
                            " --frames 5 --out " + out);
  peer.join();
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TrackedSequence sequence = ReadSequenceMetafile(out);
  ASSERT_EQ(sequence.frames.size(), 5u);
  for (const TrackedFrame& frame : sequence.frames) {
    EXPECT_MATRIX_NEAR(*frame.Pose(kTrackerFromProbe), testing::PatternPose(IndexOf(frame, 0.03)), 1e-4);
  }
}

TEST(RecordCliTest, TheSimulatedPairRecordsAndTemporalCalibrationFindsItsLatency) {
  const std::string dir = testing::TempDir("record_cli_simulated");
  const std::string out = dir + "/S.igs.mha";
  const testing::CliRun record = testing::RunUscal(dir, "record --simulated cambridge --protocol minimal --sim-frames 300 --frame-rate 25 "
                           "--width 320 --height 240 --latency 0.12 --seed 5 --speed 20 --out " + out);
  ASSERT_EQ(record.exit_code, 0) << record.err;
  const TrackedSequence sequence = ReadSequenceMetafile(out);
  EXPECT_GT(sequence.frames.size(), 250u) << "all but the frames before the recording started";
  const testing::CliRun calibrate = testing::RunUscal(dir, "temporal-calibrate " + out);
  ASSERT_EQ(calibrate.exit_code, 0) << calibrate.err;
  double lag = 0;
  ASSERT_EQ(std::sscanf(calibrate.out.c_str(), "tracker lag %lf s", &lag), 1) << calibrate.out;
  EXPECT_LT(std::abs(lag - 0.12), 1.0 / 25) << calibrate.out;
}

// The tracker alone: a simulated stylus pivoting in its divot, recorded pose by pose, then
// pivot-calibrated from the recording (Detmer 1994, App. eq. 1-6): the tip the simulator used.
TEST(RecordCliTest, RecordsTheSimulatedStylusPoseByPoseForAPivotCalibration) {
  const std::string dir = testing::TempDir("record_cli_pivot");
  const std::string out = dir + "/pivot.igs.mha";
  const testing::CliRun record = testing::RunUscal(
      dir, "record --simulated pivot --poses-only StylusToTracker --noise-pos 0 --noise-rot 0 "
           "--speed 10 --out " + out);
  ASSERT_EQ(record.exit_code, 0) << record.err;
  const TrackedSequence sequence = ReadSequenceMetafile(out);
  EXPECT_EQ(sequence.width, 0) << "no images";
  ASSERT_GE(sequence.frames.size(), 35u) << "the 40 poses but those before the recording started";
  for (const TrackedFrame& frame : sequence.frames) {
    EXPECT_TRUE(frame.Pose(kTrackerFromStylus).has_value()) << frame.timestamp;
  }
  const testing::CliRun pivot =
      testing::RunUscal(dir, "pivot --sequence " + out + " --out " + dir + "/tip.json");
  ASSERT_EQ(pivot.exit_code, 0) << pivot.err;
  const std::string tip = pivot.out.substr(pivot.out.find("tip_in_tool:"));
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(tip.c_str(), "tip_in_tool: (%lf, %lf, %lf)", &x, &y, &z), 3) << pivot.out;
  // Noise-free poses: the tip exactly (the simulator's kTipInStylus, 2, -3, -150 mm).
  EXPECT_NEAR(x, 2.0, 1e-3) << pivot.out;
  EXPECT_NEAR(y, -3.0, 1e-3) << pivot.out;
  EXPECT_NEAR(z, -150.0, 1e-3) << pivot.out;
}

TEST(RecordCliTest, BadUsageAndDeadPeersGiveOneLineAndExitCode2) {
  const std::string dir = testing::TempDir("record_cli_bad");
  int closed_port = 0;
  {
    testing::IgtlTestServer closed;
    closed_port = closed.port();
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"record --out " + dir + "/a.igs.mha", "give one source"},
      {"record --igtl nohostport --out " + dir + "/a.igs.mha", "is not HOST:PORT"},
      {"record --simulated cambridge --out " + dir + "/a.txt", "recordings are written as .igs.mha"},
      {"record --simulated tomato --out " + dir + "/a.igs.mha", "--simulated: 'tomato'"},
      {"record --igtl 127.0.0.1:" + std::to_string(closed_port) + " --connect-timeout 0.3 --out " + dir +
           "/a.igs.mha",
       "cannot connect to 127.0.0.1:" + std::to_string(closed_port)},
      {"record --video " + dir + "/none.avi --tracker none --out " + dir + "/a.igs.mha", "no such file"},
      {"record --playback " + dir + "/none.igs.mha --out " + dir + "/a.igs.mha", "none.igs.mha"},
      {"record --simulated cambridge --pedal 05f3:00ff --out " + dir + "/a.igs.mha", "add --on-trigger"},
      {"record --simulated pivot --out " + dir + "/a.igs.mha", "record it with --poses-only StylusToTracker"},
      {"temporal-calibrate " + dir + "/none.igs.mha", "none.igs.mha"},
  };
  for (const auto& [args, message] : cases) {
    const testing::CliRun run = testing::RunUscal(dir, args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << args << "\n" << run.err;
    const std::string last = run.err.substr(run.err.rfind("uscal: ") == std::string::npos ? 0 : run.err.rfind("uscal: "));
    EXPECT_EQ(std::count(last.begin(), last.end(), '\n'), 1) << "one line: " << last;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.igs.mha")) << "no partial output";
}

TEST(RecordCliTest, ListsHidDevices) {
  const std::string dir = testing::TempDir("record_cli_hid");
  const testing::CliRun run = testing::RunUscal(dir, "record --list-hid");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("known pedal layouts"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("vec-infinity"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace uscal
