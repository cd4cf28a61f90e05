// BestLineThroughPairs against the generic exhaustive Ransac<LineEstimator> it replaces in
// the line detector: same consensus and same inliers on noisy lines with outliers, over
// many seeds; early exit when a line holds every point.
#include "core/segmentation/pair_line_search.h"

#include <gtest/gtest.h>

#include <random>

#include "core/robust/ransac.h"

namespace uscal {
namespace {

// n edge points, one per column as the detector makes them: on v = a + b u with noise,
// a fraction of them anywhere in the column.
std::vector<Eigen::Vector2d> EdgePoints(uint64_t seed, int n, double outliers) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> slope(-1.2, 1.2), height(100, 400), anywhere(0, 480), unit(0, 1);
  std::normal_distribution<double> noise(0, 0.7);
  const double a = height(rng), b = slope(rng);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double u = 64 + 12.8 * i;
    points.emplace_back(u, unit(rng) < outliers ? anywhere(rng) : a + b * (u - 320) + noise(rng));
  }
  return points;
}

TEST(PairLineSearchTest, AgreesWithExhaustiveRansacOverManySeeds) {
  int compared = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const std::vector<Eigen::Vector2d> points = EdgePoints(seed, 40, 0.05 + 0.4 * (seed % 5) / 4.0);
    RansacOptions options;
    options.max_error = 2.0;
    options.max_trials = 40 * 39 / 2;
    const auto ransac = Ransac<LineEstimator>(options).Estimate(points);
    const PairLineConsensus pairs = BestLineThroughPairs(points, 2.0);
    ASSERT_TRUE(ransac.success && pairs.found) << "seed " << seed;
    EXPECT_EQ(pairs.consensus, ransac.num_inliers) << "seed " << seed;
    EXPECT_EQ(pairs.inlier_mask, ransac.inlier_mask) << "seed " << seed;
    ++compared;
  }
  EXPECT_EQ(compared, 300);
}

TEST(PairLineSearchTest, StopsOnceALineHoldsEveryPoint) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 40; ++i) points.emplace_back(10.0 * i, 200 + 0.5 * i);
  const PairLineConsensus pairs = BestLineThroughPairs(points, 2.0);
  ASSERT_TRUE(pairs.found);
  EXPECT_EQ(pairs.consensus, 40);
  EXPECT_EQ(pairs.pairs_tried, 1);
  EXPECT_NEAR(pairs.line.slope(), 0.05, 1e-12);
}

TEST(PairLineSearchTest, NoLineFromOnePointOrOneColumn) {
  EXPECT_FALSE(BestLineThroughPairs({Eigen::Vector2d(1, 2)}, 2.0).found);
  EXPECT_FALSE(BestLineThroughPairs({Eigen::Vector2d(5, 2), Eigen::Vector2d(5, 9)}, 2.0).found);
}

}  // namespace
}  // namespace uscal
