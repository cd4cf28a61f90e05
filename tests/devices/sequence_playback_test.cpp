#include "devices/sequence_playback.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/io/sequence_metafile.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"
#include "devices/simulated_ultrasound.h"
#include "tests/devices/device_test_sink.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

SimulationOptions SmallScan(double latency_s) {
  SimulationOptions options;
  options.phantom = Phantom::kCambridge;
  options.frames = 16;
  options.width = 160;
  options.height = 120;
  options.frame_rate_hz = 20;
  options.latency_s = latency_s;
  options.seed = 4;
  return options;
}

// Every frame of `expected` arrived as its poses followed by its image, unchanged.
void ExpectDelivered(const TrackedSequence& expected, const testing::CollectingSink& sink) {
  ASSERT_EQ(sink.frames.size(), expected.frames.size());
  size_t pose = 0;
  for (size_t i = 0; i < expected.frames.size(); ++i) {
    const TrackedFrame& frame = expected.frames[i];
    const VideoFrame& delivered = sink.frames[i];
    EXPECT_EQ(delivered.timestamp, frame.timestamp);
    ASSERT_EQ(delivered.image.size_bytes(), frame.image.size_bytes());
    EXPECT_EQ(std::memcmp(delivered.image.data(), frame.image.data(), frame.image.size_bytes()), 0);
    for (const auto& [name, transform] : frame.transforms) {
      ASSERT_LT(pose, sink.poses.size());
      const ToolPose& p = sink.poses[pose++];
      EXPECT_EQ(p.transform, name);
      EXPECT_EQ(p.status, transform.status);
      EXPECT_EQ(p.timestamp, frame.timestamp);
      EXPECT_MATRIX_NEAR(p.matrix, transform.matrix, 0.0);
    }
  }
  EXPECT_EQ(pose, sink.poses.size());
}

TEST(SequencePlaybackTest, ReplaysAFileAtItsRecordedTiming) {
  const SimulatedScan scan = Simulate(SmallScan(0));
  const std::string path = testing::TempDir("playback_file") + "/scan.igs.mha";
  WriteSequenceMetafile(scan.sequence, path);
  const TrackedSequence expected = ReadSequenceMetafile(path);

  testing::CollectingSink sink;
  SequencePlayback playback(path, PlaybackOptions{});
  EXPECT_EQ(playback.ImageOrientation(), "MF");
  const auto start = std::chrono::steady_clock::now();
  playback.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 10));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double span = expected.frames.back().timestamp - expected.frames.front().timestamp;
  EXPECT_GE(elapsed, span * 0.95) << "not faster than recorded";
  EXPECT_LT(elapsed, span + 1.0);
  ExpectDelivered(expected, sink);
  EXPECT_EQ(playback.ToolNames(), expected.TransformNames());
}

TEST(SequencePlaybackTest, SpeedScalesTheTiming) {
  SimulationOptions options = SmallScan(0);
  options.frames = 40;  // 1.95 s recorded
  const SimulatedScan scan = Simulate(options);
  PlaybackOptions fast;
  fast.speed = 10;
  testing::CollectingSink sink;
  SequencePlayback playback("memory", "MF", [&] { return scan.sequence; }, fast);
  const auto start = std::chrono::steady_clock::now();
  playback.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 10));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed, 0.18);
  EXPECT_LT(elapsed, 1.2);
  EXPECT_EQ(sink.frames.size(), 40u);
}

TEST(SequencePlaybackTest, TheSimulatedPairDeliversTheSimulatorsScanWithItsLatency) {
  const SimulationOptions options = SmallScan(0.1);
  PlaybackOptions fast;
  fast.speed = 4;
  const auto device = MakeSimulatedUltrasound(options, fast);
  EXPECT_NE(device->name().find("cambridge"), std::string::npos);
  testing::CollectingSink sink;
  device->Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 30));
  // The simulator is deterministic: the same options give the same scan.
  ExpectDelivered(Simulate(options).sequence, sink);
}

TEST(SequencePlaybackTest, AdviceFollowingSourceHearsTheLinkAndMakesTheScanOfWhatItHeard) {
  SimulationOptions options = SmallScan(0);
  options.frames = 40;  // 2 s at 20 frames/s, played in real time
  options.protocol = ScanProtocol::kOperatorFollowsAdvice;
  const auto link = std::make_shared<SimulatedOperatorLink>();
  const auto device = MakeSimulatedUltrasound(options, PlaybackOptions{}, link);
  testing::CollectingSink sink;
  device->Start(&sink);
  ASSERT_TRUE(sink.WaitFor([&] { return sink.frames.size() >= 10; }, 10));
  link->Advise({ProbeMotion::kTilt});
  link->Advise({ProbeMotion::kTilt});  // the same advice again: not heard twice
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 30));
  const std::vector<HeardAdvice> heard = link->Heard();
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].motions, std::vector<ProbeMotion>{ProbeMotion::kTilt});
  EXPECT_GE(heard[0].time_s, 10 / options.frame_rate_hz) << "heard with a frame not yet made";
  ASSERT_EQ(link->Reactions().size(), 1u);
  // Its seed and what it heard make the same scan, pixels and poses.
  options.operator_advice = heard;
  ExpectDelivered(Simulate(options).sequence, sink);
}

TEST(SequencePlaybackTest, BadInputIsAnErrorAtOnceOrAFailureEvent) {
  const std::string dir = testing::TempDir("playback_bad");
  EXPECT_THROW(SequencePlayback(dir + "/missing.igs.mha", PlaybackOptions{}), InputError);
  PlaybackOptions zero;
  zero.speed = 0;
  std::string why;
  EXPECT_FALSE(zero.IsValid(&why));
  EXPECT_THROW(SequencePlayback("m", "MF", [] { return TrackedSequence{}; }, zero), std::invalid_argument);
  // A make function that fails (as a simulation with bad input would) becomes kFailed.
  SequencePlayback failing("m", "MF", []() -> TrackedSequence { throw InputError("no phantom"); },
                           PlaybackOptions{});
  testing::CollectingSink sink;
  failing.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 5));
  EXPECT_EQ(sink.statuses.back().message, "no phantom");
}

}  // namespace
}  // namespace uscal
