#include "core/robust/ransac.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

namespace uscal {
namespace {

// A 2-D line through two points: the smallest estimator that exercises the template.
struct TestLineEstimator {
  using Datum = Eigen::Vector2d;
  struct Model {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
  };
  static constexpr int kMinNumSamples = 2;
  std::vector<Model> Estimate(const std::vector<Datum>& s) const {
    const Eigen::Vector2d d = s[1] - s[0];
    if (d.norm() < 1e-12) return {};
    return {Model{s[0], Eigen::Vector2d(-d.y(), d.x()).normalized()}};
  }
  void Residuals(const std::vector<Datum>& data, const Model& m, std::vector<double>* r) const {
    r->resize(data.size());
    for (size_t i = 0; i < data.size(); ++i) (*r)[i] = std::abs((data[i] - m.point).dot(m.normal));
  }
};

std::vector<Eigen::Vector2d> NoisyLineWithOutliers(uint64_t seed, int n, double outlier_fraction,
                                                   std::vector<char>* is_outlier) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0, 100), y(-50, 50), u(0, 1);
  std::normal_distribution<double> noise(0, 0.2);
  std::vector<Eigen::Vector2d> points;
  is_outlier->clear();
  for (int i = 0; i < n; ++i) {
    const bool outlier = u(rng) < outlier_fraction;
    const double xi = x(rng);
    points.emplace_back(xi, outlier ? y(rng) : 0.5 * xi - 10 + noise(rng));
    is_outlier->push_back(outlier);
  }
  return points;
}

TEST(RansacTest, OptionsValidation) {
  std::string why;
  EXPECT_TRUE(RansacOptions().IsValid(&why));
  RansacOptions bad;
  bad.max_error = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_EQ(why, "max_error must be > 0");
  bad = RansacOptions();
  bad.confidence = 1;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(RansacTest, ExhaustiveWhenFewSubsets) {
  std::vector<char> outlier;
  const auto points = NoisyLineWithOutliers(1, 40, 0.3, &outlier);
  RansacOptions options;
  options.max_error = 1.0;
  const auto report = Ransac<TestLineEstimator>(options).Estimate(points);
  EXPECT_TRUE(report.success);
  EXPECT_TRUE(report.exhaustive);
  EXPECT_EQ(report.trials, 40 * 39 / 2);
}

TEST(RansacTest, FindsTheLineWithThirtyPercentOutliersOverManySeeds) {
  for (uint64_t seed = 0; seed < 50; ++seed) {
    std::vector<char> outlier;
    const auto points = NoisyLineWithOutliers(seed, 500, 0.3, &outlier);
    RansacOptions options;
    options.max_error = 1.0;
    options.seed = seed;
    const auto report = Ransac<TestLineEstimator>(options).Estimate(points);
    ASSERT_TRUE(report.success);
    EXPECT_FALSE(report.exhaustive);
    EXPECT_LT(report.trials, 100) << "adaptive stopping should end early at 70% inliers";
    int inliers_kept = 0, outliers_kept = 0, true_inliers = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      true_inliers += !outlier[i];
      inliers_kept += report.inlier_mask[i] && !outlier[i];
      outliers_kept += report.inlier_mask[i] && outlier[i];
    }
    EXPECT_GT(inliers_kept, 0.95 * true_inliers) << "seed " << seed;
    EXPECT_LT(outliers_kept, 0.05 * points.size()) << "seed " << seed;
    // The model's slope is that of y = 0.5 x - 10: normal proportional to (0.5, -1).
    const Eigen::Vector2d n = report.model.normal;
    EXPECT_NEAR(std::abs(n.dot(Eigen::Vector2d(0.5, -1).normalized())), 1.0, 1e-3) << "seed " << seed;
  }
}

TEST(RansacTest, DeterministicForASeed) {
  std::vector<char> outlier;
  const auto points = NoisyLineWithOutliers(3, 300, 0.4, &outlier);
  RansacOptions options;
  options.seed = 42;
  const auto a = Ransac<TestLineEstimator>(options).Estimate(points);
  const auto b = Ransac<TestLineEstimator>(options).Estimate(points);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.inlier_mask, b.inlier_mask);
}

TEST(RansacTest, TooFewDataIsNoSuccess) {
  const auto report = Ransac<TestLineEstimator>(RansacOptions()).Estimate({Eigen::Vector2d(1, 2)});
  EXPECT_FALSE(report.success);
  EXPECT_EQ(report.trials, 0);
}

TEST(RansacTest, SubsetEnumerationVisitsEachOnce) {
  std::vector<int> idx = {0, 1, 2};
  int count = 1;
  while (ransac_internal::NextSubset(&idx, 6)) ++count;
  EXPECT_EQ(count, 20);
  EXPECT_EQ(ransac_internal::CountSubsets(6, 3, 1000), 20u);
  EXPECT_EQ(ransac_internal::CountSubsets(1000, 5, 1000), 1001u);
}

TEST(RansacTest, RequiredTrialsNeverUnderflows) {
  // 3 inliers of 530 with samples of 20: p_good ~ 1e-45, and log(1 - p_good) rounds to 0.
  EXPECT_EQ(ransac_internal::RequiredTrials(3, 530, 20, 0.999, 5000), 5000);
  EXPECT_EQ(ransac_internal::RequiredTrials(530, 530, 20, 0.999, 5000), 1);
  EXPECT_GT(ransac_internal::RequiredTrials(371, 530, 20, 0.999, 100000), 1000);
}

TEST(RansacTest, LargerSampleSizeIsUsed) {
  std::vector<char> outlier;
  const auto points = NoisyLineWithOutliers(2, 30, 0.0, &outlier);
  RansacOptions options;
  options.sample_size = 29;  // C(30, 29) = 30 subsets: exhaustive
  const auto report = Ransac<TestLineEstimator>(options).Estimate(points);
  EXPECT_TRUE(report.exhaustive);
  EXPECT_EQ(report.trials, 30);
  options.sample_size = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
