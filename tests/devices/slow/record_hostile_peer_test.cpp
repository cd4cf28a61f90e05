// `uscal record --igtl` against a faulty peer (tests/devices/slow/igtl_hostile_peer.py: raw
// sockets on 127.0.0.1, messages packed by pyigtl, then damaged): one corrupt message costs
// that message only, a stalled peer cannot hold the recorder past its duration, names with
// escape codes reach neither the terminal nor the file, and the summary says exactly what
// came, what was kept and what was skipped, and why. Every run is bounded in time: the peer
// ends by itself, the recorder by its frames, its duration or its timeouts.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/io/sequence_metafile.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/devices/slow/pyigtl_peer.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

struct PeerRun {
  testing::CliRun run;
  double seconds = 0;
  std::string out;  // the recording
};

// Starts the peer with `peer_arguments`, records from it with `record_arguments`.
PeerRun RecordFromPeer(const std::string& test, const std::string& peer_arguments,
                       const std::string& record_arguments, std::string* skip) {
  PeerRun result;
  const std::string python = testing::PyigtlPython(skip);
  if (python.empty()) return result;
  const std::string dir = testing::TempDir(test);
  testing::PyigtlServer peer(python, peer_arguments, "igtl_hostile_peer.py");
  if (peer.port() == 0) {
    *skip = "the peer did not start";
    return result;
  }
  result.out = dir + "/S.igs.mha";
  const auto start = std::chrono::steady_clock::now();
  result.run = testing::RunUscal(dir, "record --igtl 127.0.0.1:" + std::to_string(peer.port()) +
                                          " " + record_arguments + " --out " + result.out);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Frame indices (the peer stamps frame i 1000 + i * interval) of a recording.
std::vector<int> Indices(const TrackedSequence& sequence, double interval) {
  std::vector<int> indices;
  for (const TrackedFrame& frame : sequence.frames) {
    indices.push_back(static_cast<int>(std::lround((frame.timestamp - 1000) / interval)));
  }
  return indices;
}

std::vector<int> Range(int from, int to, std::initializer_list<int> missing = {}) {
  std::vector<int> indices;
  for (int i = from; i < to; ++i) {
    if (std::find(missing.begin(), missing.end(), i) == missing.end()) indices.push_back(i);
  }
  return indices;
}

std::string HeaderOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.substr(0, text.find("ElementDataFile"));
}

TEST(RecordHostilePeerTest, AnImageDeclaringTenBytesTooFewCostsThatFrameOnly) {
  std::string skip;
  const PeerRun r =
      RecordFromPeer("record_short_body", "100 0.01 --fault short-body:10", "--frames 99", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(Indices(ReadSequenceMetafile(r.out), 0.01), Range(0, 100, {10}));
  EXPECT_NE(r.run.out.find("99 received, 99 recorded"), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find("1 message skipped (1 bad header)"), std::string::npos) << r.run.out;
}

TEST(RecordHostilePeerTest, AStalledPeerEndsTheRecordingWithinItsDurationPlusTheTimeout) {
  std::string skip;
  const PeerRun r =
      RecordFromPeer("record_stalled", "100 0.01 --stall-after 20", "--duration 3", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  // --duration 3 plus the 3 s read timeout, plus 2 s for starting the process and connecting
  // on a loaded machine (the recording itself stops 4 s after its start).
  EXPECT_LT(r.seconds, 3.0 + 3.0 + 2.0) << r.run.err;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(Indices(ReadSequenceMetafile(r.out), 0.01), Range(0, 20));
  EXPECT_NE(r.run.out.find("recorded 20 frames"), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.err.find("stopping whatever the devices deliver"), std::string::npos)
      << r.run.err;
}

TEST(RecordHostilePeerTest, AStalledPeerIsReportedAfterTheReadTimeoutAndGivenUpOn) {
  std::string skip;
  const PeerRun r = RecordFromPeer("record_stalled_timeout", "100 0.01 --stall-after 20",
                                   "--frames 80 --read-timeout 1 --reconnect-timeout 0.5", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  EXPECT_LT(r.seconds, 5.0) << r.run.err;
  EXPECT_EQ(r.run.exit_code, 2) << r.run.err;
  EXPECT_NE(r.run.err.find("no message for 1 s (stalled with 100 bytes of a message received)"),
            std::string::npos)
      << r.run.err;
  EXPECT_EQ(r.run.err.find("reconnected"), std::string::npos) << "the peer never came back";
  EXPECT_NE(r.run.err.find(r.out + " holds 20 frames (80 requested)"), std::string::npos)
      << r.run.err;
}

TEST(RecordHostilePeerTest, ABodyDeclaredAs60MiBCostsThatFrameOnly) {
  std::string skip;
  const PeerRun r =
      RecordFromPeer("record_huge_body", "100 0.01 --fault huge-body:30", "--frames 99", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  EXPECT_LT(r.seconds, 10.0);
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(Indices(ReadSequenceMetafile(r.out), 0.01), Range(0, 100, {30}));
  EXPECT_NE(r.run.err.find("IMAGE declares 62914560 bytes of content, its image header needs 1608"),
            std::string::npos)
      << r.run.err;
}

TEST(RecordHostilePeerTest, EscapeCodesInNamesReachNeitherTheTerminalNorTheFile) {
  std::string skip;
  const PeerRun r = RecordFromPeer("record_escapes",
                                   "30 0.01 --fault uint16:3 --probe-name 'Pro\\x1b]0;pwned\\x07' "
                                   "--image-name 'Img\\x1b[2J'",
                                   "--frames 29", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  for (const std::string* text : {&r.run.out, &r.run.err}) {
    EXPECT_EQ(text->find('\x1b'), std::string::npos) << *text;
    EXPECT_EQ(text->find('\x07'), std::string::npos) << *text;
  }
  EXPECT_NE(r.run.err.find("Img\\x1b[2J"), std::string::npos) << r.run.err;
  const std::string header = HeaderOf(r.out);
  EXPECT_EQ(header.find('\x1b'), std::string::npos);
  EXPECT_NE(header.find("Pro__0_pwned_ToTrackerTransform ="), std::string::npos);
}

TEST(RecordHostilePeerTest, FramesReceivedRecordedAndSkippedAreReportedExactly) {
  // Frames 10, 20, 40 and 50 are lost (CRC, short body, 16-bit pixels, header version);
  // the garbage before frame 30 costs nothing but a skip.
  std::string skip;
  const PeerRun r = RecordFromPeer("record_counts",
                                   "60 0.01 --fault bad-crc:10 --fault short-body:20 "
                                   "--fault garbage:30 --fault uint16:40 --fault bad-version:50",
                                   "--frames 56", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(Indices(ReadSequenceMetafile(r.out), 0.01), Range(0, 60, {10, 20, 40, 50}));
  EXPECT_NE(r.run.out.find("56 received, 56 recorded, 0 dropped, 0 without pose, 0 triggers, "
                           "5 messages skipped (1 CRC failure, 3 bad header, 1 unusable IMAGE)"),
            std::string::npos)
      << r.run.out;
}

TEST(RecordHostilePeerTest, OneBadHeaderIn1500FramesCostsOneFrame) {
  std::string skip;
  const PeerRun r =
      RecordFromPeer("record_1500", "1500 0.002 --fault short-body:700", "--frames 1499", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_EQ(Indices(ReadSequenceMetafile(r.out), 0.002), Range(0, 1500, {700}));
}

TEST(RecordHostilePeerTest, PlusStyleLongNamesMetadataAndToolListsKeepTheSendersFrameNames) {
  std::string skip;
  const PeerRun r = RecordFromPeer(
      "record_plus_names", "40 0.02 --plus --image-name Image_Reference",
      "--probe-device ProbeToReference --image-device Image_Reference --frames 10", &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  const TrackedSequence sequence = ReadSequenceMetafile(r.out);
  ASSERT_EQ(sequence.frames.size(), 10u);
  const std::vector<int> indices = Indices(sequence, 0.02);
  for (size_t k = 0; k < sequence.frames.size(); ++k) {
    const auto& transforms = sequence.frames[k].transforms;
    const int i = indices[k];
    EXPECT_EQ(transforms.count("ProbeToTracker"), 0u) << "the sender's names, not ours";
    ASSERT_EQ(transforms.count("ProbeToReference"), 1u);
    ASSERT_EQ(transforms.count("StylusToReference"), 1u);
    ASSERT_EQ(transforms.count("NeedleTipCalibratedToReference"), 1u) << "the whole name";
    EXPECT_TRUE(transforms.at("ProbeToReference").ok()) << i;
    EXPECT_MATRIX_NEAR(transforms.at("ProbeToReference").matrix, testing::PatternPose(i), 1e-4);
    EXPECT_MATRIX_NEAR(transforms.at("StylusToReference").matrix, testing::PatternPose(-i), 1e-4);
    EXPECT_MATRIX_NEAR(transforms.at("NeedleTipCalibratedToReference").matrix,
                       testing::PatternPose(2 * i), 1e-4);
    const GrayImage expected = testing::PatternImage(48, 32, i);
    EXPECT_EQ(std::memcmp(sequence.frames[k].image.data(), expected.data(), expected.size_bytes()),
              0);
  }
}

}  // namespace
}  // namespace uscal
