#include "core/segmentation/line_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/core/segmentation/synthetic_images.h"

namespace uscal {
namespace {

using testing::DrawSyntheticLineImage;
using testing::SyntheticLineImage;

LineDetectorOptions WaterTankOptions() {
  LineDetectorOptions options;
  options.roi = RegionOfInterest::Rectangle(225, 40, 350, 510);
  return options;
}

// The truth's ends where the true edge line leaves the ROI.
std::pair<Eigen::Vector2d, Eigen::Vector2d> TruthEnds(const RegionOfInterest& roi,
                                                      const SyntheticLineImage& spec) {
  const Eigen::Vector2d direction = (spec.edge_to - spec.edge_from).normalized();
  return *roi.LineEnds(spec.edge_from, direction);
}

double EndError(const LineDetection& detection, const std::pair<Eigen::Vector2d, Eigen::Vector2d>& truth) {
  return std::max((detection.end1 - truth.first).norm(), (detection.end2 - truth.second).norm());
}

TEST(LineDetectorTest, DefaultsArePinned) {
  const LineDetectorOptions options;
  EXPECT_EQ(options.num_scan_lines, 40);
  EXPECT_DOUBLE_EQ(options.sigma, 2.0);
  EXPECT_DOUBLE_EQ(options.threshold, 6.0);
  EXPECT_DOUBLE_EQ(options.distance, 2.0);
  EXPECT_DOUBLE_EQ(options.fraction, 0.6);
  EXPECT_DOUBLE_EQ(options.max_tilt_deg, 90.0);
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));  // no ROI yet
  EXPECT_EQ(why, "roi: the ROI needs at least 3 vertices");
  EXPECT_TRUE(WaterTankOptions().IsValid(&why)) << why;
}

TEST(LineDetectorTest, InvalidOptionsSayWhy) {
  std::string why;
  LineDetectorOptions options = WaterTankOptions();
  options.num_scan_lines = 1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "n (scan lines) must be >= 2");
  options.num_scan_lines = 351;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "n (scan lines) must not exceed the ROI's width in pixels");
  options.num_scan_lines = 350;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  options = WaterTankOptions();
  options.sigma = 0;
  EXPECT_FALSE(options.IsValid(&why));
  options = WaterTankOptions();
  options.distance = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "distance d must be > 0");
  options = WaterTankOptions();
  options.fraction = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "fraction p must be in (0, 1]");
  for (double tilt : {0.0, 91.0, std::nan("")}) {
    options = WaterTankOptions();
    options.max_tilt_deg = tilt;
    EXPECT_FALSE(options.IsValid(&why)) << tilt;
    EXPECT_EQ(why, "max tilt must be in (0, 90] degrees");
  }
  options = WaterTankOptions();
  options.threshold = -2;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_THROW(LineDetector(options, 820, 616), std::invalid_argument);
}

TEST(LineDetectorTest, ScanLinesAreRegularAcrossTheRoi) {
  const LineDetector detector(WaterTankOptions(), 820, 616);
  const LineDetection detection = detector.Detect(GrayImage(820, 616));
  ASSERT_EQ(detection.scan_lines.size(), 40u);
  // Centres of 40 slices of 8.75 px from u = 224.5: 228.875 -> 229, ..., 570.125 -> 570.
  EXPECT_EQ(detection.scan_lines.front().x, 229);
  EXPECT_EQ(detection.scan_lines.back().x, 570);
  for (const ScanLineResult& s : detection.scan_lines) {
    ASSERT_EQ(s.spans.size(), 1u);
    EXPECT_DOUBLE_EQ(s.spans[0].top, 39.5);
    EXPECT_DOUBLE_EQ(s.spans[0].bottom, 549.5);
  }
  // A black frame has no dark-to-light edge anywhere.
  EXPECT_FALSE(detection.accepted);
  EXPECT_EQ(detection.reason, kReasonNoEdges);
  EXPECT_EQ(detection.num_edges, 0);
  EXPECT_FALSE(detection.has_line);
}

TEST(LineDetectorTest, AcceptsNoisyLinesWithinAPixelOverManySeeds) {
  const LineDetectorOptions options = WaterTankOptions();
  const LineDetector detector(options, 820, 616);
  int accepted = 0, within_one_pixel = 0;
  double worst = 0;
  const int trials = 100;
  for (int seed = 1; seed <= trials; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> centre(120, 460), angle(-20, 20), thickness(8, 20),
        brightness(70, 160);
    SyntheticLineImage spec;
    spec.seed = seed;
    const double c = centre(rng), slope = std::tan(angle(rng) * 3.14159265358979 / 180);
    spec.edge_from = {0, c - 400 * slope};
    spec.edge_to = {800, c + 400 * slope};
    spec.band_thickness = thickness(rng);
    spec.band_brightness = brightness(rng);
    const LineDetection detection = detector.Detect(DrawSyntheticLineImage(spec));
    EXPECT_LE(detection.consensus, detection.m);
    if (!detection.accepted) continue;
    ++accepted;
    const double error = EndError(detection, TruthEnds(options.roi, spec));
    worst = std::max(worst, error);
    within_one_pixel += error <= 1.0;
  }
  EXPECT_GE(accepted, 98);
  EXPECT_GE(within_one_pixel, 0.98 * accepted) << "worst end error " << worst << " px";
}

TEST(LineDetectorTest, OutliersAboveTheLineDoNotMoveIt) {
  // Bright clutter above the wall in a quarter of the scan columns (the paper: "some of the
  // points will be located some distance from the plane's actual position").
  const LineDetectorOptions options = WaterTankOptions();
  const LineDetector detector(options, 820, 616);
  for (int seed = 1; seed <= 30; ++seed) {
    SyntheticLineImage spec;
    spec.seed = seed;
    spec.edge_from = {0, 380};
    spec.edge_to = {819, 300};
    GrayImage image = DrawSyntheticLineImage(spec);
    const LineDetection clean = detector.Detect(image);
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> row(60, 250);
    for (size_t i = 0; i < clean.scan_lines.size(); i += 4) {
      const int x = clean.scan_lines[i].x, y = row(rng);
      for (int v = y; v < y + 6; ++v) {
        for (int u = x - 3; u <= x + 3; ++u) image.mutable_data()[v * 820 + u] = 200;
      }
    }
    const LineDetection detection = detector.Detect(image);
    ASSERT_TRUE(detection.accepted) << "seed " << seed << ": " << detection.BriefReport();
    EXPECT_LE(detection.consensus, 30);  // the 10 clutter columns are outliers
    EXPECT_EQ(detection.m, 40);
    EXPECT_LE(EndError(detection, TruthEnds(options.roi, spec)), 1.0) << "seed " << seed;
    for (size_t i = 0; i < detection.scan_lines.size(); i += 4) EXPECT_FALSE(detection.scan_lines[i].inlier);
  }
}

TEST(LineDetectorTest, FramesWithoutALineAreRejectedOverManySeeds) {
  const LineDetector detector(WaterTankOptions(), 820, 616);
  for (int seed = 1; seed <= 200; ++seed) {
    SyntheticLineImage spec;
    spec.seed = seed;
    spec.draw_band = false;
    const LineDetection detection = detector.Detect(DrawSyntheticLineImage(spec));
    EXPECT_FALSE(detection.accepted) << "seed " << seed << ": " << detection.BriefReport();
    EXPECT_EQ(detection.reason, kReasonLowConsensus);
    // The best RANSAC line is still reported, for the overlay.
    EXPECT_TRUE(detection.has_line);
    EXPECT_LT(detection.consensus, 0.6 * detection.m);
  }
}

TEST(LineDetectorTest, WrongSizeOrEmptyImageIsNoImage) {
  const LineDetector detector(WaterTankOptions(), 820, 616);
  EXPECT_EQ(detector.Detect(GrayImage()).reason, kReasonNoImage);
  EXPECT_EQ(detector.Detect(GrayImage(640, 480)).reason, kReasonNoImage);
}

TEST(LineDetectorTest, SteepLineCrossesFewerScanLinesSoMIsSmallerThanN) {
  // m counts the scan lines whose span the line crosses; a line leaving through the top and
  // bottom of the rectangle misses the outer columns.
  const LineDetector detector(WaterTankOptions(), 820, 616);
  ImageLine line;
  line.origin = {400, 300};
  line.direction = Eigen::Vector2d(1, 4).normalized();  // crosses v 39.5..549.5 over u 335..463
  // Scan columns 343 (v = 72) to 456 (v = 524), i = 13..26; 334 (v = 36) and 465 (v = 560)
  // are outside the ROI.
  EXPECT_EQ(detector.MaximumConsensus(line), 14);
  line.direction = Eigen::Vector2d(1, 0);
  EXPECT_EQ(detector.MaximumConsensus(line), 40);
}

// Prager 1998, Fig. 14: a curvilinear probe's sector ROI, n = 11 scan lines, a line high in the
// image that only the middle scan lines' spans reach. Their points are the consensus but
// for one outlier above the line (the paper's point 2); the outer scan lines (points 1, 10,
// 11) could not lie on the line, so m < n and the acceptance test uses m.
TEST(LineDetectorTest, SectorRoiAcceptanceUsesMNotNAsInFigure14) {
  LineDetectorOptions options;
  options.roi = RegionOfInterest::Sector({250, -100}, 150, 380, -40, 40);
  options.num_scan_lines = 11;
  const LineDetector detector(options, 500, 300);
  const LineDetection blank = detector.Detect(GrayImage(500, 300));
  ASSERT_EQ(blank.scan_lines.size(), 11u);

  SyntheticLineImage spec;
  spec.width = 500;
  spec.height = 300;
  spec.edge_from = {0, 80};
  spec.edge_to = {499, 80};
  spec.noise_sigma = 4;
  GrayImage image = DrawSyntheticLineImage(spec);
  // The outlier: a bright patch above the line in scan line 4 (inside its span).
  const int outlier_x = blank.scan_lines[4].x;
  for (int v = 56; v < 62; ++v) {
    for (int u = outlier_x - 2; u <= outlier_x + 2; ++u) image.mutable_data()[v * 500 + u] = 220;
  }

  options.fraction = 0.8;
  const LineDetection detection = LineDetector(options, 500, 300).Detect(image);
  // The line at v = 80 is 180 px below the apex: inside the 40-degree sides only where
  // |u - 250| <= 180 tan 40 = 151, i.e. scan lines 2..8.
  EXPECT_EQ(detection.m, 7) << detection.FullReport();
  EXPECT_EQ(detection.consensus, 6) << detection.FullReport();
  for (int i : {0, 1, 4, 9, 10}) EXPECT_FALSE(detection.scan_lines[i].inlier) << i;
  // 6 >= 0.8 * 7 but 6 < 0.8 * 11: accepted because m, not n, is the maximum consensus.
  EXPECT_TRUE(detection.accepted) << detection.BriefReport();
  EXPECT_LT(detection.consensus, options.fraction * options.num_scan_lines);
  EXPECT_NEAR(detection.line.VAt(250), 80, 0.5);
  // The ends are where the line leaves the sector: on its two sides.
  EXPECT_NEAR(detection.end1.x(), 250 - 180 * std::tan(40 * 3.14159265358979 / 180), 1.0);
  EXPECT_NEAR(detection.end2.x(), 250 + 180 * std::tan(40 * 3.14159265358979 / 180), 1.0);

  // With p above 6/7 the same frame is rejected.
  options.fraction = 0.9;
  const LineDetection strict = LineDetector(options, 500, 300).Detect(image);
  EXPECT_FALSE(strict.accepted);
  EXPECT_EQ(strict.reason, kReasonLowConsensus);
}

TEST(LineDetectorTest, LinesSteeperThanTheLimitAreRejectedButStillDrawn) {
  // A clean wall 35 degrees from the horizontal: found, but steeper than a 30 degree limit.
  SyntheticLineImage spec;
  spec.seed = 5;
  spec.edge_from = {220, 120};
  spec.edge_to = {580, 120 + 360 * std::tan(35 * 3.14159265358979 / 180)};
  const GrayImage image = DrawSyntheticLineImage(spec);
  LineDetectorOptions options = WaterTankOptions();
  options.max_tilt_deg = 30;
  const LineDetection steep = LineDetector(options, 820, 616).Detect(image);
  EXPECT_FALSE(steep.accepted);
  EXPECT_EQ(steep.reason, kReasonTooSteep);
  EXPECT_TRUE(steep.has_line);  // with its ends, for the overlay
  EXPECT_NEAR(steep.tilt_deg, 35, 0.5);
  EXPECT_GE(steep.consensus, 0.6 * steep.m);
  EXPECT_NE(steep.BriefReport().find("rejected (too_steep)"), std::string::npos) << steep.BriefReport();
  options.max_tilt_deg = 36;
  const LineDetection allowed = LineDetector(options, 820, 616).Detect(image);
  EXPECT_TRUE(allowed.accepted) << allowed.BriefReport();
  EXPECT_LE(EndError(allowed, TruthEnds(options.roi, spec)), 1.0);
}

TEST(LineDetectorTest, ReportsAndLineRecord) {
  const LineDetectorOptions options = WaterTankOptions();
  SyntheticLineImage spec;
  spec.edge_from = {0, 300};
  spec.edge_to = {819, 250};
  const LineDetection detection = LineDetector(options, 820, 616).Detect(DrawSyntheticLineImage(spec));
  ASSERT_TRUE(detection.accepted);
  EXPECT_EQ(detection.BriefReport().rfind("accepted: 40 edge points, consensus ", 0), 0u)
      << detection.BriefReport();
  EXPECT_NE(detection.FullReport().find("x 229: span [39.5, 549.5], edge at "), std::string::npos);
  const LineRecord record = detection.ToLineRecord(17);
  EXPECT_EQ(record.frame, 17);
  EXPECT_TRUE(record.accepted);
  EXPECT_TRUE(record.has_line);
  EXPECT_DOUBLE_EQ(record.x1, detection.end1.x());
  EXPECT_DOUBLE_EQ(record.y2, detection.end2.y());
  EXPECT_EQ(record.consensus, detection.consensus);
  EXPECT_EQ(record.m, 40);
  EXPECT_EQ(record.reason, "");
  const LineRecord rejected = LineDetector(options, 820, 616).Detect(GrayImage(820, 616)).ToLineRecord(3);
  EXPECT_FALSE(rejected.accepted);
  EXPECT_FALSE(rejected.has_line);
  EXPECT_EQ(rejected.reason, "no_edges");
}

}  // namespace
}  // namespace uscal
