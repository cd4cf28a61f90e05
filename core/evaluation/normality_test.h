#pragma once
// Kolmogorov-Smirnov test of normality (Detmer 1994: "whether the data variability around the
// mean location is consistent with a normal distribution, indicating that the standard
// deviation could be used as a reasonable measure of the data scatter").
//
// The mean and standard deviation are estimated from the same sample, so the classic
// Kolmogorov distribution (which assumes a fully specified normal) gives p-values that are
// far too large. The decision uses the Lilliefors (1967) distribution instead, through the
// Dallal and Wilkinson (1986) approximation of its upper tail. The Kolmogorov p-value is
// reported beside it, because that is what a 1994 paper most likely quoted.
#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace uscal {

// D = sup_x |F_n(x) - cdf(x)| of the sample's empirical distribution against `cdf`.
double KolmogorovSmirnovStatistic(std::vector<double> values,
                                  const std::function<double(double)>& cdf);

// Q_KS(lambda) = 2 sum_{k>=1} (-1)^(k-1) exp(-2 k^2 lambda^2), the limiting distribution of
// sqrt(n) D; for small lambda the equivalent theta-function series is used (it converges
// where the alternating one does not).
double KolmogorovSurvival(double lambda);

// p-value of D for n values against a fully specified distribution: Q_KS at Stephens' (1970)
// small-sample effective lambda = (sqrt(n) + 0.12 + 0.11 / sqrt(n)) D.
double KolmogorovPValue(double d, int64_t n);

// p-value of D for n >= 5 values against a normal with the sample's own mean and std
// (Lilliefors). Dallal and Wilkinson's (1986) fit, accurate for p <= 0.1; above that it
// returns 0.1 and the test only says "p > 0.1". For n > 100 the fit is applied to
// D (n / 100)^0.49 at n = 100, as Dallal and Wilkinson recommend.
double LillieforsPValue(double d, int64_t n);

struct NormalityTestReport {
  int64_t count = 0;
  double mean = 0;
  double std_dev = 0;            // sigma_{n-1}
  double statistic = 0;          // D against Normal(mean, std_dev)
  double lilliefors_p_value = 1; // the decision's p-value (capped at 0.1, see above)
  bool p_above_0_1 = false;      // lilliefors_p_value is only a lower bound
  double kolmogorov_p_value = 1; // as if mean and std were known: too large, for comparison
  bool applicable = false;       // false when count < 5 or the sample is constant

  // Normality not rejected at the 5% level (also true when the test is not applicable:
  // nothing speaks against it).
  bool ConsistentWithNormal() const { return !applicable || lilliefors_p_value >= 0.05; }
  nlohmann::json ToJson() const;
};

NormalityTestReport TestNormality(const std::vector<double>& values);

// Standard normal distribution function.
double StandardNormalCdf(double x);

}  // namespace uscal
