#include "core/segmentation/line_overlay.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/segmentation/line_detector.h"
#include "core/util/errors.h"
#include "tests/core/segmentation/synthetic_images.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Whether any pixel within `radius` of (u, v) has this BGR colour (anti-aliasing blends the
// edges of what is drawn, so the colour is looked for near the spot).
bool ColourNear(const cv::Mat& picture, int u, int v, int radius, const cv::Vec3b& colour) {
  for (int y = v - radius; y <= v + radius; ++y) {
    for (int x = u - radius; x <= u + radius; ++x) {
      if (picture.at<cv::Vec3b>(y, x) == colour) return true;
    }
  }
  return false;
}

TEST(LineOverlayTest, DrawsRoiEdgePointsAndLine) {
  testing::SyntheticLineImage spec;
  spec.width = 400;
  spec.height = 300;
  spec.edge_from = {0, 150};
  spec.edge_to = {399, 150};
  const GrayImage image = DrawSyntheticLineImage(spec);
  LineDetectorOptions options;
  options.roi = RegionOfInterest::Rectangle(20, 40, 360, 240);
  const LineDetection detection = LineDetector(options, 400, 300).Detect(image);
  ASSERT_TRUE(detection.accepted);
  const cv::Mat picture = DrawLineOverlay(image, options.roi, detection, "frame 7");
  ASSERT_EQ(picture.type(), CV_8UC3);
  ASSERT_EQ(picture.cols, 400);
  // The ROI's left edge (u = 19.5) in amber, away from the line.
  EXPECT_TRUE(ColourNear(picture, 19, 250, 1, cv::Vec3b(0, 220, 255)));
  // An inlier edge point in green on the line, the fitted line in cyan near the right end.
  const ScanLineResult& s = detection.scan_lines[10];
  ASSERT_TRUE(s.inlier);
  EXPECT_TRUE(ColourNear(picture, s.x, static_cast<int>(std::lround(s.edge_y)), 1, cv::Vec3b(60, 220, 60)));
  EXPECT_TRUE(ColourNear(picture, 370, 150, 2, cv::Vec3b(255, 255, 0)));
  // Below the band, away from everything drawn: the grey image.
  const cv::Vec3b grey = picture.at<cv::Vec3b>(250, 100);
  EXPECT_EQ(grey[0], image.at(100, 250));
  EXPECT_EQ(grey[0], grey[2]);
}

TEST(LineOverlayTest, WritePngRoundTripsAndReportsBadPaths) {
  const cv::Mat picture(20, 30, CV_8UC3, cv::Scalar(1, 2, 3));
  const std::string path = testing::TempDir("line_overlay_png") + "/x.png";
  WritePng(picture, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_EQ(back.rows, 20);
  EXPECT_EQ(back.at<cv::Vec3b>(5, 5), cv::Vec3b(1, 2, 3));
  EXPECT_THROW(WritePng(picture, "/nonexistent-folder/x.png"), InputError);
}

}  // namespace
}  // namespace uscal
