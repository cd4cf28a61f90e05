#include "core/segmentation/line_estimator.h"

#include <gtest/gtest.h>

#include <random>

namespace uscal {
namespace {

TEST(LineEstimatorTest, MinimalSampleGivesTheLineThroughBothPoints) {
  const LineEstimator estimator;
  const auto models = estimator.Estimate({{10, 20}, {30, 10}});
  ASSERT_EQ(models.size(), 1u);
  EXPECT_NEAR(models[0].VAt(10), 20, 1e-12);
  EXPECT_NEAR(models[0].VAt(30), 10, 1e-12);
  EXPECT_NEAR(models[0].direction.norm(), 1, 1e-12);
  EXPECT_GT(models[0].direction.x(), 0);
  // Two points in one column define no v(u).
  EXPECT_TRUE(estimator.Estimate({{10, 20}, {10, 30}}).empty());
}

TEST(LineEstimatorTest, ResidualsAreVerticalDistances) {
  const LineEstimator estimator;
  const ImageLine line = estimator.Estimate({{0, 0}, {10, 10}}).front();  // 45 degrees
  std::vector<double> residuals;
  estimator.Residuals({{5, 8}, {5, 2}, {20, 20}}, line, &residuals);
  ASSERT_EQ(residuals.size(), 3u);
  EXPECT_NEAR(residuals[0], 3, 1e-12);  // the perpendicular distance would be 3 / sqrt(2)
  EXPECT_NEAR(residuals[1], 3, 1e-12);
  EXPECT_NEAR(residuals[2], 0, 1e-12);
}

TEST(LineEstimatorTest, LeastSquaresRecoversANoisyLineOverManySeeds) {
  const LineEstimator estimator;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0, 0.5);
    std::uniform_real_distribution<double> slope_dist(-0.8, 0.8);
    const double slope = slope_dist(rng), intercept = 200;
    std::vector<Eigen::Vector2d> points;
    for (int u = 0; u < 400; u += 10) points.emplace_back(u, intercept + slope * u + noise(rng));
    const ImageLine line = estimator.Estimate(points).front();
    // 40 points with 0.5 px noise: the standard error of the ends is about 0.16 px.
    EXPECT_NEAR(line.VAt(0), intercept, 0.6) << "seed " << seed;
    EXPECT_NEAR(line.VAt(390), intercept + slope * 390, 0.6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace uscal
