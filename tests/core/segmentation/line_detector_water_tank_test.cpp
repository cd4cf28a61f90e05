// The line detector on a real recording: PLUS's water-tank floor sequence (../shared/data),
// with the ROI PLUS's own line segmentation used. No ground truth, so the test asks for
// what must hold of a real floor: a line on the large majority of frames, each running along
// the floor's echo.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/io/sequence_metafile.h"
#include "core/segmentation/line_detection_job.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(LineDetectorWaterTankTest, AcceptsALineOnTheLargeMajorityOfFrames) {
  USCAL_REQUIRE_SHARED_DATA(path, "WaterTankBottomTranslationCombined.igs.mha");
  SequenceMetafileReader reader(path);
  ASSERT_EQ(reader.info().width, 820);
  ASSERT_EQ(reader.info().height, 616);
  LineDetectionJobOptions options;
  options.detector.roi = RegionOfInterest::Rectangle(225, 40, 350, 510);
  LineDetectionJob job(options, 820, 616, [&](TrackedFrame* frame) { return reader.ReadNextFrame(frame); },
                       reader.info().frames);
  const LineDetectionJobReport report = job.Run(nullptr);
  ASSERT_EQ(report.detections.size(), 201u);
  EXPECT_GE(report.accepted, 0.95 * 201) << report.FullReport();

  // Every accepted line runs along the floor's echo across the whole ROI, not only at the 40
  // scan lines: in each pixel column the brightest pixel near the line (4 rows above to 6
  // below: the echo starts at the line) outshines, by 5 grey levels, everything 10 to 40
  // rows above it (water).
  SequenceMetafileReader again(path);
  TrackedFrame frame;
  int on_floor_frames = 0;
  for (const LineDetection& detection : report.detections) {
    ASSERT_TRUE(again.ReadNextFrame(&frame));
    if (!detection.accepted) continue;
    int columns = 0, on_echo = 0;
    for (int u = 225; u <= 574; ++u) {
      const int v = static_cast<int>(std::lround(detection.line.VAt(u)));
      if (v - 40 < 40 || v + 6 > 549) continue;
      int near = 0, water = 0;
      for (int k = -4; k <= 6; ++k) near = std::max<int>(near, frame.image.at(u, v + k));
      for (int k = 10; k <= 40; ++k) water = std::max<int>(water, frame.image.at(u, v - k));
      ++columns;
      on_echo += near >= water + 5;
    }
    on_floor_frames += on_echo >= 0.9 * columns;
  }
  EXPECT_GE(on_floor_frames, 0.95 * report.accepted);
}

}  // namespace
}  // namespace uscal
