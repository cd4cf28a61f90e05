#include "core/segmentation/scan_line_edge_finder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace uscal {
namespace {

// A column of `count` samples: `low` above `edge`, `high` from there on, blurred by a
// Gaussian of `blur` pixels so the steepest point is exactly at `edge`.
std::vector<uint8_t> StepColumn(int count, double edge, double low, double high, double blur) {
  std::vector<uint8_t> column(count);
  for (int y = 0; y < count; ++y) {
    const double value = low + (high - low) * 0.5 * std::erfc(-(y - edge) / (blur * std::sqrt(2.0)));
    column[y] = static_cast<uint8_t>(std::lround(value));
  }
  return column;
}

TEST(ScanLineEdgeFinderTest, KernelGivesTheSlopeOfARamp) {
  // s' is the smoothed slope in grey levels per pixel: flat, a ramp of 2 per pixel from
  // y = 40 to 80, flat again. Inside the ramp s' is 2.
  std::vector<uint8_t> ramp(120);
  for (int y = 0; y < 120; ++y) ramp[y] = static_cast<uint8_t>(2 * std::clamp(y, 40, 80) - 80);
  const ScanLineEdgeFinder finder(2.0, 1000);
  EXPECT_EQ(finder.radius(), 6);
  std::vector<float> scratch;
  const ScanLineEdge on_ramp = finder.Find(ramp.data(), 1, 120, &scratch);
  ASSERT_TRUE(on_ramp.found);
  EXPECT_NEAR(on_ramp.strength, 2.0, 1e-4);
  // A step of 100 blurred to sigma_total = sqrt(2^2 + 1^2) peaks at 100 / (sqrt(2 pi) sigma_total).
  const std::vector<uint8_t> step = StepColumn(100, 50, 0, 100, 1.0);
  const ScanLineEdge edge = finder.Find(step.data(), 1, 100, &scratch);
  ASSERT_TRUE(edge.found);
  EXPECT_NEAR(edge.strength, 100 / std::sqrt(2 * 3.14159265358979 * 5.0), 0.5);
}

TEST(ScanLineEdgeFinderTest, FindsAStepToAFractionOfAPixel) {
  const ScanLineEdgeFinder finder(2.0, 5);
  std::vector<float> scratch;
  for (double edge = 40; edge < 42; edge += 0.25) {
    const std::vector<uint8_t> column = StepColumn(120, edge, 10, 110, 1.5);
    const ScanLineEdge found = finder.Find(column.data(), 1, 120, &scratch);
    ASSERT_TRUE(found.found);
    EXPECT_TRUE(found.above_threshold);
    EXPECT_NEAR(found.y, edge, 0.15) << "edge at " << edge;
  }
}

TEST(ScanLineEdgeFinderTest, TakesTheFirstEdgeAboveThresholdNotTheStrongest) {
  // A weak step at 30 (above T) and a strong one at 80: the paper wants the top of the first
  // bright bar, so 30 wins.
  std::vector<uint8_t> column = StepColumn(120, 30, 0, 60, 1.0);
  const std::vector<uint8_t> strong = StepColumn(120, 80, 0, 190, 1.0);
  for (int y = 0; y < 120; ++y) column[y] = static_cast<uint8_t>(std::min(255, column[y] + strong[y]));
  std::vector<float> scratch;
  const ScanLineEdge found = ScanLineEdgeFinder(2.0, 5).Find(column.data(), 1, 120, &scratch);
  ASSERT_TRUE(found.found);
  EXPECT_NEAR(found.y, 30, 0.2);
  // With T above the weak edge's strength the strong one is the first above T.
  const ScanLineEdge high_t = ScanLineEdgeFinder(2.0, 15).Find(column.data(), 1, 120, &scratch);
  EXPECT_NEAR(high_t.y, 80, 0.2);
  EXPECT_TRUE(high_t.above_threshold);
}

TEST(ScanLineEdgeFinderTest, FallsBackToTheLargestMaximumWhenNoneExceedsT) {
  std::vector<uint8_t> column = StepColumn(120, 30, 0, 20, 1.0);
  const std::vector<uint8_t> second = StepColumn(120, 80, 0, 40, 1.0);
  for (int y = 0; y < 120; ++y) column[y] = static_cast<uint8_t>(column[y] + second[y]);
  std::vector<float> scratch;
  const ScanLineEdge found = ScanLineEdgeFinder(2.0, 100).Find(column.data(), 1, 120, &scratch);
  ASSERT_TRUE(found.found);
  EXPECT_FALSE(found.above_threshold);
  EXPECT_NEAR(found.y, 80, 0.2);
}

TEST(ScanLineEdgeFinderTest, FlatOrFallingColumnsHaveNoEdge) {
  std::vector<float> scratch;
  const ScanLineEdgeFinder finder(2.0, 5);
  const std::vector<uint8_t> flat(100, 77);
  EXPECT_FALSE(finder.Find(flat.data(), 1, 100, &scratch).found);
  // Light to dark is not an edge of the kind sought.
  const std::vector<uint8_t> falling = StepColumn(100, 50, 200, 10, 1.0);
  EXPECT_FALSE(finder.Find(falling.data(), 1, 100, &scratch).found);
  EXPECT_FALSE(finder.Find(flat.data(), 1, 2, &scratch).found);
}

TEST(ScanLineEdgeFinderTest, RunEndsAddNoEdgeAndStrideWalksAColumn) {
  // A run that starts inside a bright region: pixels above it do not count, and its first
  // sample is continued upwards, so there is no edge at the top.
  const int width = 7;
  std::vector<uint8_t> image(width * 60, 0);
  for (int y = 0; y < 60; ++y) image[y * width + 3] = y < 20 ? 0 : 200;
  std::vector<float> scratch;
  const ScanLineEdgeFinder finder(2.0, 5);
  const ScanLineEdge inside = finder.Find(&image[25 * width + 3], width, 35, &scratch);
  EXPECT_FALSE(inside.found);
  const ScanLineEdge whole = finder.Find(&image[3], width, 60, &scratch);
  ASSERT_TRUE(whole.found);
  EXPECT_NEAR(whole.y, 19.5, 0.2);
}

}  // namespace
}  // namespace uscal
