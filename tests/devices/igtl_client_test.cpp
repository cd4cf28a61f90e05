#include "devices/igtl_client.h"

#include <gtest/gtest.h>

#include "devices/igtl_messages.h"
#include "tests/devices/device_test_sink.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::CollectingSink;
using testing::IgtlTestServer;

IgtlClientOptions LoopbackOptions(int port) {
  IgtlClientOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.connect_timeout_s = 2;
  options.reconnect_timeout_s = 2;
  options.retry_interval_s = 0.05;
  return options;
}

TEST(IgtlClientTest, ReceivesImagesAndTransformsByDeviceName) {
  IgtlTestServer server;
  IgtlClientOptions options = LoopbackOptions(server.port());
  options.image_device = "Image_Reference";
  options.probe_device = "Probe";
  CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kConnected, 5));

  const int kFrames = 10;
  for (int i = 0; i < kFrames; ++i) {
    const double t = 100 + 0.05 * i;
    ASSERT_TRUE(server.Send(testing::PackTransform("Probe", testing::PatternPose(i), t)));
    ASSERT_TRUE(server.Send(testing::PackTransform("StylusToTracker", testing::PatternPose(-i), t)));
    ASSERT_TRUE(server.Send(testing::PackImage("Image_Reference", testing::PatternImage(32, 24, i), t)));
    ASSERT_TRUE(server.Send(testing::PackImage("OtherImage", testing::PatternImage(8, 8, i), t)));
  }
  ASSERT_TRUE(sink.WaitFor([&] { return sink.frames.size() == kFrames && sink.poses.size() == 2 * kFrames; }, 5));
  client.Stop();
  for (int i = 0; i < kFrames; ++i) {
    const VideoFrame& frame = sink.frames[i];
    EXPECT_EQ(frame.frame_number, i);
    EXPECT_NEAR(frame.timestamp, 100 + 0.05 * i, 1e-6);
    const GrayImage expected = testing::PatternImage(32, 24, i);
    ASSERT_EQ(frame.image.size_bytes(), expected.size_bytes());
    EXPECT_EQ(std::memcmp(frame.image.data(), expected.data(), expected.size_bytes()), 0);
    const ToolPose& probe = sink.poses[2 * i];
    EXPECT_EQ(probe.transform, "ProbeToTracker");
    EXPECT_MATRIX_NEAR(probe.matrix, testing::PatternPose(i), 1e-4);
    EXPECT_EQ(sink.poses[2 * i + 1].transform, "StylusToTracker");
  }
  EXPECT_EQ(client.ToolNames(), (std::vector<std::string>{"ProbeToTracker", "StylusToTracker"}));
}

TEST(IgtlClientTest, GreetsInHeaderVersion1AndSendsNothingElse) {
  IgtlTestServer server;
  CollectingSink sink;
  IgtlClient client(LoopbackOptions(server.port()));
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  const testing::Bytes received = server.Received(0.5);
  ASSERT_EQ(received.size(), EncodeIgtlHello().size()) << "one greeting, nothing more";
  const IgtlHeader header = ParseIgtlHeader(received.data());
  EXPECT_EQ(header.version, 1);
  EXPECT_EQ(header.type, "STATUS");
  EXPECT_EQ(header.body_size, received.size() - kIgtlHeaderSize);
}

TEST(IgtlClientTest, ReconnectsAfterADropAndGivesUpWhenThePeerStaysAway) {
  IgtlTestServer server;
  CollectingSink sink;
  IgtlClient client(LoopbackOptions(server.port()));
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  ASSERT_TRUE(server.Send(testing::PackTransform("ProbeToTracker", testing::PatternPose(1), 1.0)));
  ASSERT_TRUE(sink.WaitFor([&] { return sink.poses.size() == 1; }, 5));
  server.CloseClient();  // the drop
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kConnectionLost, 5));
  ASSERT_TRUE(server.Accept(5)) << "the client should come back";
  // Back only once a message arrives: a server that accepts and dies is not back.
  EXPECT_FALSE(sink.WaitForStatus(DeviceStatus::kReconnected, 0.3));
  ASSERT_TRUE(server.Send(testing::PackTransform("ProbeToTracker", testing::PatternPose(2), 2.0)));
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kReconnected, 5));
  ASSERT_TRUE(sink.WaitFor([&] { return sink.poses.size() == 2; }, 5));

  server.CloseClient();
  server.CloseListener();  // gone for good: refused from now on
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 10));
  std::lock_guard<std::mutex> lock(sink.mutex);
  EXPECT_NE(sink.statuses.back().message.find("not restored within 2 s"), std::string::npos)
      << sink.statuses.back().message;
}

TEST(IgtlClientTest, AHeaderOverTheLimitIsSkippedAndTheStreamResynchronised) {
  IgtlTestServer server;
  IgtlClientOptions options = LoopbackOptions(server.port());
  options.max_message_bytes = 1 << 20;
  CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  // A header claiming an exabyte body, then a good message.
  testing::Bytes lie = testing::PackTransform("ProbeToTracker", Eigen::Matrix4d::Identity(), 0);
  lie.resize(kIgtlHeaderSize);
  for (int i = 42; i < 50; ++i) lie[i] = 0x0f;  // body_size, big-endian, bytes 42-49
  ASSERT_TRUE(server.Send(lie));
  ASSERT_TRUE(server.Send(testing::PackTransform("ProbeToTracker", testing::PatternPose(3), 1.0)));
  ASSERT_TRUE(sink.WaitFor([&] { return sink.poses.size() == 1; }, 5));
  std::lock_guard<std::mutex> lock(sink.mutex);
  EXPECT_MATRIX_NEAR(sink.poses[0].matrix, testing::PatternPose(3), 1e-4);
  ASSERT_EQ(sink.skips.size(), 1u);
  EXPECT_EQ(sink.skips[0].reason, "bad header");
  EXPECT_FALSE(sink.HasStatus(DeviceStatus::kConnectionLost));
}

TEST(IgtlClientTest, APeerStalledInsideAMessageIsLostAfterTheReadTimeoutNotWaitedForForever) {
  IgtlTestServer server;
  IgtlClientOptions options = LoopbackOptions(server.port());
  options.read_timeout_s = 0.4;
  options.reconnect_timeout_s = 1;
  CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  const testing::Bytes image = testing::PackImage("Image", testing::PatternImage(32, 32, 1), 1.0);
  ASSERT_TRUE(server.Send(testing::Bytes(image.begin(), image.begin() + 500)));
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kConnectionLost, 3));
  {
    std::lock_guard<std::mutex> lock(sink.mutex);
    const std::string message = sink.MessageOf(DeviceStatus::kConnectionLost);
    EXPECT_NE(message.find("no message for 0.4 s (stalled with 500 bytes"), std::string::npos)
        << message;
  }
  // The client reconnects; a server that accepts and stays silent is not "reconnected".
  ASSERT_TRUE(server.Accept(3));
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 5));
  std::lock_guard<std::mutex> lock(sink.mutex);
  EXPECT_FALSE(sink.HasStatus(DeviceStatus::kReconnected));
  EXPECT_NE(sink.statuses.back().message.find("not restored within 1 s"), std::string::npos)
      << sink.statuses.back().message;
}

TEST(IgtlClientTest, TrackingDataKeepsTheSendersNamesAndMarksMissingToolsInvalid) {
  IgtlTestServer server;
  IgtlClientOptions options = LoopbackOptions(server.port());
  options.probe_device = "ProbeToReference";
  CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  const Eigen::Matrix4d probe = testing::PatternPose(1), stylus = testing::PatternPose(2);
  ASSERT_TRUE(server.Send(testing::PackTrackingData(
      "TrackerDevice", {{"ProbeToReference", probe}, {"StylusToReference", stylus}}, 1.0)));
  ASSERT_TRUE(
      server.Send(testing::PackTrackingData("TrackerDevice", {{"ProbeToReference", probe}}, 2.0)));
  ASSERT_TRUE(sink.WaitFor([&] { return sink.poses.size() == 4; }, 5));
  std::lock_guard<std::mutex> lock(sink.mutex);
  EXPECT_EQ(sink.poses[0].transform, "ProbeToReference");
  EXPECT_MATRIX_NEAR(sink.poses[0].matrix, probe, 1e-4);
  EXPECT_EQ(sink.poses[1].transform, "StylusToReference");
  EXPECT_EQ(sink.poses[2].transform, "ProbeToReference");
  EXPECT_EQ(sink.poses[3].transform, "StylusToReference");  // out of view in the second
  EXPECT_EQ(sink.poses[3].status, TransformStatus::kInvalid);
  EXPECT_NEAR(sink.poses[3].timestamp, 2.0, 1e-6);
}

TEST(IgtlClientTest, NoServerIsAFailureWithAMessageNotAHang) {
  int port = 0;
  {
    IgtlTestServer closed;  // a port that was just free
    port = closed.port();
  }
  IgtlClientOptions options = LoopbackOptions(port);
  options.connect_timeout_s = 0.3;
  CollectingSink sink;
  IgtlClient client(options);
  client.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 5));
  std::lock_guard<std::mutex> lock(sink.mutex);
  EXPECT_NE(sink.statuses.back().message.find("cannot connect to 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << sink.statuses.back().message;
}

TEST(IgtlClientTest, StopEndsAWaitingClientAtOnce) {
  IgtlTestServer server;
  CollectingSink sink;
  IgtlClient client(LoopbackOptions(server.port()));
  client.Start(&sink);
  ASSERT_TRUE(server.Accept(5));
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kConnected, 5));
  const auto start = std::chrono::steady_clock::now();
  client.Stop();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(IgtlClientTest, OptionsAndAddresses) {
  IgtlClientOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  EXPECT_TRUE(options.SetAddress("localhost:18945", &why));
  EXPECT_EQ(options.host, "localhost");
  EXPECT_EQ(options.port, 18945);
  for (const std::string bad : {"localhost", ":1", "h:", "h:0", "h:70000", "h:12a"}) {
    EXPECT_FALSE(options.SetAddress(bad, &why)) << bad;
    EXPECT_NE(why.find("HOST:PORT"), std::string::npos);
  }
  options.probe_device = "";
  EXPECT_FALSE(options.IsValid(&why));
  const IgtlClient client(IgtlClientOptions{});
  EXPECT_EQ(client.TransformNameFor("ProbeToTracker"), "ProbeToTracker");
  EXPECT_EQ(client.TransformNameFor("ReferenceToTracker"), "ReferenceToTracker");
  EXPECT_EQ(client.TransformNameFor("Needle"), "NeedleToTracker");
  EXPECT_EQ(client.TransformNameFor("ProbeToReference"), "ProbeToReference");
  // Bytes that could break the recorded file or a terminal never reach a name.
  EXPECT_EQ(client.TransformNameFor("Pro\x1b]0;x\x07"), "Pro__0_x_ToTracker");
  EXPECT_EQ(IgtlTransformName("Probe", "Probe"), "ProbeToTracker");
  EXPECT_EQ(IgtlTransformName("ProbeToReference", "ProbeToReference"), "ProbeToReference");
  options = IgtlClientOptions{};
  options.read_timeout_s = 0;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
