// The OpenIGTLink client against an independent implementation of the protocol: pyigtl
// (PyPI), on 127.0.0.1.
#include <gtest/gtest.h>

#include <cstring>

#include "devices/igtl_client.h"
#include "tests/devices/device_test_sink.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/devices/slow/pyigtl_peer.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

void ExpectPyigtlFrames(int header_version) {
  std::string why;
  const std::string python = testing::PyigtlPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const int kFrames = 8;
  testing::PyigtlServer server(python, std::to_string(kFrames) + " 0.02 --header-version " +
                                           std::to_string(header_version));
  ASSERT_GT(server.port(), 0) << "pyigtl server did not start";
  IgtlClientOptions options;
  options.port = server.port();
  testing::CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(sink.WaitFor([&] { return sink.frames.size() == kFrames && sink.poses.size() == kFrames; }, 20))
      << sink.frames.size() << " frames, " << sink.poses.size() << " poses";
  client.Stop();
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_NEAR(sink.frames[i].timestamp, 1000 + 0.02 * i, 1e-5);
    const GrayImage expected = testing::PatternImage(48, 32, i);
    ASSERT_EQ(sink.frames[i].image.width(), 48);
    ASSERT_EQ(sink.frames[i].image.height(), 32);
    EXPECT_EQ(std::memcmp(sink.frames[i].image.data(), expected.data(), expected.size_bytes()), 0) << i;
    EXPECT_EQ(sink.poses[i].transform, "ProbeToTracker");
    EXPECT_EQ(sink.poses[i].status, TransformStatus::kOk);
    EXPECT_MATRIX_NEAR(sink.poses[i].matrix, testing::PatternPose(i), 1e-4);
  }
}

TEST(PyigtlClientTest, ReceivesImagesAndTransformsInHeaderVersion1) { ExpectPyigtlFrames(1); }

TEST(PyigtlClientTest, ReceivesImagesAndTransformsInHeaderVersion2) { ExpectPyigtlFrames(2); }

}  // namespace
}  // namespace uscal
