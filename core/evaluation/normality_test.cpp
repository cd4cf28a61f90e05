#include "core/evaluation/normality_test.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/evaluation/sample_statistics.h"
#include "core/geometry/fixed_angles.h"

namespace uscal {

double StandardNormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double KolmogorovSmirnovStatistic(std::vector<double> values,
                                  const std::function<double(double)>& cdf) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  double d = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const double f = cdf(values[i]);
    // The empirical distribution jumps from i/n to (i+1)/n at values[i].
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

double KolmogorovSurvival(double lambda) {
  if (lambda <= 0) return 1;
  if (lambda < 1.18) {
    // P(lambda) = sqrt(2 pi) / lambda sum_{j>=1} exp(-(2j-1)^2 pi^2 / (8 lambda^2)).
    const double y = std::exp(-kPi * kPi / (8 * lambda * lambda));
    double sum = 0;
    for (int j = 1; j <= 50; ++j) {
      const double term = std::pow(y, (2 * j - 1) * (2 * j - 1));
      sum += term;
      if (term < 1e-17 * sum) break;
    }
    return std::clamp(1 - std::sqrt(2 * kPi) / lambda * sum, 0.0, 1.0);
  }
  double sum = 0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 == 1 ? term : -term);
    if (term < 1e-17) break;
  }
  return std::clamp(2 * sum, 0.0, 1.0);
}

double KolmogorovPValue(double d, int64_t n) {
  if (n <= 0) return 1;
  const double root_n = std::sqrt(static_cast<double>(n));
  return KolmogorovSurvival((root_n + 0.12 + 0.11 / root_n) * d);
}

double LillieforsPValue(double d, int64_t n) {
  double dd = d;
  double nd = static_cast<double>(n);
  if (n > 100) {
    dd = d * std::pow(nd / 100.0, 0.49);
    nd = 100;
  }
  // Dallal and Wilkinson (1986), eq. for the upper tail of the Lilliefors distribution.
  const double p = std::exp(-7.01256 * dd * dd * (nd + 2.78019) +
                            2.99587 * dd * std::sqrt(nd + 2.78019) - 0.122119 +
                            0.974598 / std::sqrt(nd) + 1.67997 / nd);
  return std::min(p, 0.1);
}

nlohmann::json NormalityTestReport::ToJson() const {
  return {{"count", count},
          {"mean", mean},
          {"std_dev", std_dev},
          {"ks_statistic", statistic},
          {"lilliefors_p_value", lilliefors_p_value},
          {"p_above_0_1", p_above_0_1},
          {"kolmogorov_p_value", kolmogorov_p_value},
          {"applicable", applicable},
          {"consistent_with_normal", ConsistentWithNormal()}};
}

NormalityTestReport TestNormality(const std::vector<double>& values) {
  NormalityTestReport report;
  const SampleSummary summary = Summarize(values);
  report.count = summary.count;
  report.mean = summary.mean;
  report.std_dev = summary.std_dev;
  if (summary.count < 5 || !(summary.std_dev > 0)) return report;
  report.applicable = true;
  const double mean = summary.mean;
  const double std_dev = summary.std_dev;
  report.statistic = KolmogorovSmirnovStatistic(
      values, [mean, std_dev](double x) { return StandardNormalCdf((x - mean) / std_dev); });
  report.lilliefors_p_value = LillieforsPValue(report.statistic, report.count);
  report.p_above_0_1 = report.lilliefors_p_value >= 0.1;
  report.kolmogorov_p_value = KolmogorovPValue(report.statistic, report.count);
  return report;
}

}  // namespace uscal
