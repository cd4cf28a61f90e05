#include "core/evaluation/normality_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace uscal {
namespace {

TEST(KolmogorovSmirnovStatisticTest, HandComputedThreePoints) {
  // F_n jumps 0 -> 1/3 -> 2/3 -> 1 at -1, 0, 1; Phi(-1) = 0.158655, Phi(0) = 0.5, Phi(1) =
  // 0.841345. Largest gap: 1/3 - Phi(-1) = Phi(1) - 2/3 = 0.174678.
  const double d = KolmogorovSmirnovStatistic({1, -1, 0}, StandardNormalCdf);
  EXPECT_NEAR(d, 1.0 / 3.0 - StandardNormalCdf(-1), 1e-15);
  EXPECT_NEAR(d, 0.174678, 1e-6);
}

TEST(KolmogorovSurvivalTest, KnownCriticalValues) {
  // The classic asymptotic critical values: 1.2238 (10%), 1.3581 (5%), 1.6276 (1%).
  EXPECT_NEAR(KolmogorovSurvival(1.2238), 0.10, 1e-4);
  EXPECT_NEAR(KolmogorovSurvival(1.3581), 0.05, 1e-4);
  EXPECT_NEAR(KolmogorovSurvival(1.6276), 0.01, 1e-4);
  EXPECT_NEAR(KolmogorovSurvival(1.0), 0.27, 1e-4);
  EXPECT_DOUBLE_EQ(KolmogorovSurvival(0), 1);
}

TEST(KolmogorovSurvivalTest, BothSeriesAgreeWhereTheySwitch) {
  EXPECT_NEAR(KolmogorovSurvival(1.18 - 1e-9), KolmogorovSurvival(1.18 + 1e-9), 1e-8);
  EXPECT_NEAR(KolmogorovSurvival(0.5), 0.963945, 1e-6);
}

TEST(LillieforsPValueTest, DallalWilkinsonHandComputed) {
  // exp(-7.01256 D^2 (n + 2.78019) + 2.99587 D sqrt(n + 2.78019) - 0.122119
  //     + 0.974598 / sqrt(n) + 1.67997 / n) at D = 0.19, n = 20: 0.05668; Lilliefors' own
  // table gives 0.190 as the 5% critical value for n = 20.
  EXPECT_NEAR(LillieforsPValue(0.19, 20), 0.05668, 1e-5);
  EXPECT_DOUBLE_EQ(LillieforsPValue(0.05, 20), 0.1);  // only "p > 0.1"
}

// The p-values must be calibrated: under the null hypothesis, p < 0.05 in about 5% of the
// samples. 4000 samples: the binomial standard deviation of the rate is 0.0034.
double RejectionRate(int n, bool estimate_parameters, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(3.0, 2.0);
  int rejected = 0;
  const int repetitions = 4000;
  for (int r = 0; r < repetitions; ++r) {
    std::vector<double> sample(static_cast<size_t>(n));
    for (double& x : sample) x = normal(rng);
    if (estimate_parameters) {
      rejected += TestNormality(sample).lilliefors_p_value < 0.05;
    } else {
      const double d = KolmogorovSmirnovStatistic(
          sample, [](double x) { return StandardNormalCdf((x - 3.0) / 2.0); });
      rejected += KolmogorovPValue(d, n) < 0.05;
    }
  }
  return static_cast<double>(rejected) / repetitions;
}

TEST(NormalityTest, KolmogorovPValueIsCalibratedForAKnownDistribution) {
  EXPECT_NEAR(RejectionRate(40, false, 11), 0.05, 0.012);
}

TEST(NormalityTest, LillieforsPValueIsCalibratedWithEstimatedMeanAndStd) {
  EXPECT_NEAR(RejectionRate(30, true, 12), 0.05, 0.012);
  EXPECT_NEAR(RejectionRate(300, true, 13), 0.05, 0.012);
}

TEST(NormalityTest, KolmogorovPValueWithEstimatedParametersIsFarTooLarge) {
  // Why the decision uses Lilliefors: plugging the sample's own mean and std into the
  // Kolmogorov distribution almost never rejects a normal sample.
  std::mt19937_64 rng(14);
  std::normal_distribution<double> normal;
  int rejected = 0;
  for (int r = 0; r < 2000; ++r) {
    std::vector<double> sample(30);
    for (double& x : sample) x = normal(rng);
    rejected += TestNormality(sample).kolmogorov_p_value < 0.05;
  }
  EXPECT_LT(rejected, 10);
}

TEST(NormalityTest, RejectsExponentialSamples) {
  std::mt19937_64 rng(15);
  std::exponential_distribution<double> exponential(1.0);
  int rejected = 0;
  for (int r = 0; r < 200; ++r) {
    std::vector<double> sample(100);
    for (double& x : sample) x = exponential(rng);
    const NormalityTestReport report = TestNormality(sample);
    ASSERT_TRUE(report.applicable);
    rejected += !report.ConsistentWithNormal();
  }
  EXPECT_GT(rejected, 190);
}

TEST(NormalityTest, TooFewOrConstantValuesAreNotTested) {
  EXPECT_FALSE(TestNormality({1, 2, 3, 4}).applicable);
  EXPECT_FALSE(TestNormality({2, 2, 2, 2, 2, 2}).applicable);
  EXPECT_TRUE(TestNormality({1, 2, 3, 4}).ConsistentWithNormal());
}

}  // namespace
}  // namespace uscal
