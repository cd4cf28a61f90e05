#include "core/segmentation/scan_line_edge_finder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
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

// The detector as the appendix states it, in the plainest form: s' of the whole run at once
// (the run continued with its end values, the terms of each sample added in the order
// k = 1..r as the finder does), then a walk down from the top. Find computes s' block by
// block and tests four samples at a time; it must give exactly this.
ScanLineEdge PlainTopDownSearch(const ScanLineEdgeFinder& finder, const uint8_t* first, std::ptrdiff_t stride,
                                int count) {
  ScanLineEdge edge;
  if (count < 3) return edge;
  const std::vector<float>& w = finder.weights();
  const int r = finder.radius();
  auto sample = [&](int y) { return static_cast<float>(first[std::clamp(y, 0, count - 1) * stride]); };
  std::vector<float> slope(count);
  for (int y = 0; y < count; ++y) {
    float sum = 0;
    for (int k = 1; k <= r; ++k) sum += w[k - 1] * (sample(y + k) - sample(y - k));
    slope[y] = sum;
  }
  int best = -1;
  for (int y = 1; y + 1 < count; ++y) {
    if (!(slope[y] > slope[y - 1] && slope[y] >= slope[y + 1] && slope[y] > 0)) continue;
    if (slope[y] > finder.threshold()) {
      best = y;
      edge.above_threshold = true;
      break;
    }
    if (best < 0 || slope[y] > slope[best]) best = y;
  }
  if (best < 0) return edge;
  const float previous = slope[best - 1], current = slope[best], next = slope[best + 1];
  const float curvature = previous - 2 * current + next;
  edge.found = true;
  edge.y = best + (curvature < 0 ? 0.5 * (previous - next) / curvature : 0.0);
  edge.strength = current;
  return edge;
}

void ExpectSameEdge(const ScanLineEdge& found, const ScanLineEdge& plain, const std::string& what) {
  EXPECT_EQ(found.found, plain.found) << what;
  EXPECT_EQ(found.above_threshold, plain.above_threshold) << what;
  EXPECT_EQ(found.y, plain.y) << what;  // bit for bit: the same arithmetic
  EXPECT_EQ(found.strength, plain.strength) << what;
}

// A random column of one of several kinds: speckle, a step (anywhere, also at either end),
// flat runs broken by single steps (plateaus of s'), a constant, or a falling edge.
std::vector<uint8_t> RandomColumn(std::mt19937_64& rng, int count) {
  std::vector<uint8_t> column(count);
  std::uniform_int_distribution<int> grey(0, 255), kind(0, 4);
  const int k = kind(rng);
  const int at = std::uniform_int_distribution<int>(0, std::max(0, count - 1))(rng);
  const int low = grey(rng) / 2, high = 128 + grey(rng) / 2;
  for (int y = 0; y < count; ++y) {
    switch (k) {
      case 0: column[y] = static_cast<uint8_t>(grey(rng)); break;
      case 1: column[y] = static_cast<uint8_t>(std::clamp((y < at ? low : high) + grey(rng) / 16 - 8, 0, 255)); break;
      case 2: column[y] = static_cast<uint8_t>(low + 20 * (y / std::max(1, at / 4 + 1)) % 200); break;
      case 3: column[y] = static_cast<uint8_t>(low); break;
      default: column[y] = static_cast<uint8_t>(y < at ? high : low); break;
    }
  }
  return column;
}

TEST(ScanLineEdgeFinderTest, MatchesAPlainTopDownSearchBitForBitOnRandomColumns) {
  // Run lengths around the block size (32) and the kernel's reach, and long ones; T from 0
  // (every maximum is above it) to never exceeded (the fallback); sigma 2 (the default, r 6)
  // and others (other radii). Inside an image (stride = width) and on their own (stride 1).
  std::mt19937_64 rng(20261214);
  const std::vector<int> counts = {0, 1, 2, 3, 4, 5, 7, 8, 31, 32, 33, 37, 38, 39, 63, 64, 65, 70, 96, 97, 200, 509, 510};
  int edges_above_t = 0, fallbacks = 0, none = 0;
  for (const double sigma : {2.0, 0.7, 1.3, 3.5}) {
    for (const float threshold : {0.0f, 2.0f, 6.0f, 25.0f, 1e6f}) {
      const ScanLineEdgeFinder finder(sigma, threshold);
      std::vector<float> scratch;
      for (int trial = 0; trial < 60; ++trial) {
        const int count = trial < static_cast<int>(counts.size())
                              ? counts[trial]
                              : std::uniform_int_distribution<int>(3, 300)(rng);
        const std::vector<uint8_t> column = RandomColumn(rng, count);
        const std::string what = "sigma " + std::to_string(sigma) + " T " + std::to_string(threshold) +
                                 " count " + std::to_string(count) + " trial " + std::to_string(trial);
        const ScanLineEdge plain = PlainTopDownSearch(finder, column.data(), 1, count);
        ExpectSameEdge(finder.Find(column.data(), 1, count, &scratch), plain, what);
        // The same samples as a column of a 7-pixel-wide image.
        std::vector<uint8_t> image(std::max(1, count) * 7, 0);
        for (int y = 0; y < count; ++y) image[y * 7 + 5] = column[y];
        ExpectSameEdge(finder.Find(image.data() + 5, 7, count, &scratch), plain, what + " stride 7");
        edges_above_t += plain.above_threshold;
        fallbacks += plain.found && !plain.above_threshold;
        none += !plain.found;
      }
    }
  }
  // Every branch of the search was exercised.
  EXPECT_GT(edges_above_t, 100);
  EXPECT_GT(fallbacks, 100);
  EXPECT_GT(none, 50);
}

TEST(ScanLineEdgeFinderTest, EdgesAtTheFirstAndLastSearchableSamples) {
  // The first sample that has a neighbour above (y = 1) and the last with one below
  // (count - 2), across block boundaries: a step from sample s - 1 to s puts the maximum of
  // s' at s - 1/2, a plateau s'(s - 1) = s'(s) that counts at s - 1 (so s >= 2).
  const ScanLineEdgeFinder finder(2.0, 6);
  std::vector<float> scratch;
  for (const int count : {3, 4, 31, 32, 33, 34, 64, 65, 66, 100}) {
    for (const int step_at : {2, 3, count - 2, count - 1}) {
      if (step_at < 2 || step_at >= count) continue;
      std::vector<uint8_t> column(count);
      for (int y = 0; y < count; ++y) column[y] = y < step_at ? 10 : 200;
      const ScanLineEdge plain = PlainTopDownSearch(finder, column.data(), 1, count);
      ExpectSameEdge(finder.Find(column.data(), 1, count, &scratch), plain,
                     "count " + std::to_string(count) + " step at " + std::to_string(step_at));
      ASSERT_TRUE(plain.found);
      EXPECT_NEAR(plain.y, step_at - 0.5, 1.0);
    }
  }
}

TEST(ScanLineEdgeFinderTest, APlateauOfTheSlopeCountsAtItsFirstSample) {
  // A ramp of 3 grey levels per pixel from 20 to 99: s' is exactly flat (3) well inside it,
  // so the maximum is a plateau; it counts once, at its first sample, above T and below.
  std::vector<uint8_t> ramp(140);
  for (int y = 0; y < 140; ++y) ramp[y] = static_cast<uint8_t>(3 * std::clamp(y, 20, 99));
  std::vector<float> scratch;
  for (const float threshold : {2.0f, 100.0f}) {
    const ScanLineEdgeFinder finder(2.0, threshold);
    const ScanLineEdge plain = PlainTopDownSearch(finder, ramp.data(), 1, 140);
    const ScanLineEdge found = finder.Find(ramp.data(), 1, 140, &scratch);
    ExpectSameEdge(found, plain, "T " + std::to_string(threshold));
    ASSERT_TRUE(found.found);
    EXPECT_EQ(found.above_threshold, threshold < 3);
    EXPECT_NEAR(found.strength, 3.0, 1e-4);
    EXPECT_LT(found.y, 30);  // the start of the plateau, not its middle or end
  }
}

}  // namespace
}  // namespace uscal
