#include "devices/opencv_frame_grabber.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tests/devices/device_test_sink.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// A colour video with a bright bar whose row is the frame index: MJPG in .avi, which
// Debian's OpenCV writes without extra codecs.
std::string WriteTestVideo(const std::string& dir, int frames, double fps) {
  const std::string path = dir + "/probe.avi";
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(160, 120));
  if (!writer.isOpened()) return "";
  for (int i = 0; i < frames; ++i) {
    cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(20, 20, 20));
    cv::rectangle(frame, cv::Rect(0, 20 + 4 * i, 160, 6), cv::Scalar(230, 230, 230), cv::FILLED);
    writer.write(frame);
  }
  return path;
}

// The mean row of the bright band (rows averaging above mid-grey) in a grey image.
double BrightBandRow(const GrayImage& image) {
  double rows = 0, count = 0;
  for (int y = 0; y < image.height(); ++y) {
    long sum = 0;
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y);
    if (sum > 128L * image.width()) {
      rows += y;
      ++count;
    }
  }
  return count > 0 ? rows / count : -1;
}

TEST(OpenCvFrameGrabberTest, GrabsAGeneratedVideoCroppedGreyAndTimestamped) {
  const std::string path = WriteTestVideo(testing::TempDir("grabber_video"), 12, 25);
  ASSERT_FALSE(path.empty()) << "OpenCV cannot write MJPG .avi here";
  FrameGrabberOptions options;
  options.source = path;
  options.crop_x = 10;
  options.crop_y = 5;
  options.crop_width = 100;
  options.crop_height = 110;
  options.pace_files = false;  // media time stamps, exact
  testing::CollectingSink sink;
  OpenCvFrameGrabber grabber(options);
  grabber.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 10));
  grabber.Stop();
  ASSERT_TRUE(sink.HasStatus(DeviceStatus::kConnected));
  ASSERT_EQ(sink.frames.size(), 12u);
  for (size_t i = 0; i < sink.frames.size(); ++i) {
    const VideoFrame& frame = sink.frames[i];
    EXPECT_EQ(frame.image.width(), 100);
    EXPECT_EQ(frame.image.height(), 110);
    EXPECT_EQ(frame.frame_number, static_cast<long long>(i));
    EXPECT_NEAR(frame.timestamp, i / 25.0, 1e-9);
    // The bar covers rows 20 + 4i .. 25 + 4i of the full frame, 5 rows higher after the
    // crop (JPEG may blur its edges by a row).
    EXPECT_NEAR(BrightBandRow(frame.image), 17.5 + 4 * static_cast<int>(i), 1) << i;
  }
}

TEST(OpenCvFrameGrabberTest, APacedFileArrivesAtItsFrameRate) {
  const std::string path = WriteTestVideo(testing::TempDir("grabber_paced"), 10, 50);
  ASSERT_FALSE(path.empty());
  FrameGrabberOptions options;
  options.source = path;
  testing::CollectingSink sink;
  OpenCvFrameGrabber grabber(options);
  grabber.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kEnded, 10));
  ASSERT_EQ(sink.frames.size(), 10u);
  const double span = sink.frames.back().timestamp - sink.frames.front().timestamp;
  EXPECT_GT(span, 0.9 * 9 / 50.0);  // no faster than 50 frames/s
  EXPECT_LT(span, 9 / 50.0 + 0.5);
}

TEST(OpenCvFrameGrabberTest, FailuresAreStatusEventsWithReasons) {
  {
    FrameGrabberOptions options;
    options.source = testing::TempDir("grabber_missing") + "/missing.avi";
    testing::CollectingSink sink;
    OpenCvFrameGrabber grabber(options);
    grabber.Start(&sink);
    ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 10));
    EXPECT_NE(sink.statuses.back().message.find("cannot open"), std::string::npos);
  }
  {
    const std::string path = WriteTestVideo(testing::TempDir("grabber_crop"), 2, 25);
    ASSERT_FALSE(path.empty());
    FrameGrabberOptions options;
    options.source = path;
    options.crop_width = 500;
    options.crop_height = 10;
    testing::CollectingSink sink;
    OpenCvFrameGrabber grabber(options);
    grabber.Start(&sink);
    ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 10));
    EXPECT_NE(sink.statuses.back().message.find("outside the 160 x 120 frame"), std::string::npos)
        << sink.statuses.back().message;
    EXPECT_TRUE(sink.frames.empty());
  }
  FrameGrabberOptions bad;
  bad.crop_width = 10;  // no height
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_THROW(OpenCvFrameGrabber{bad}, std::invalid_argument);
  FrameGrabberOptions index;
  index.source = "2";
  EXPECT_TRUE(index.is_device_index());
  index.source = "clip.avi";
  EXPECT_FALSE(index.is_device_index());
}

}  // namespace
}  // namespace uscal
