#include "core/evaluation/sample_statistics.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace uscal {

nlohmann::json SampleSummary::ToJson() const {
  return {{"count", count}, {"mean", mean},     {"std_dev", std_dev}, {"min", min},
          {"max", max},     {"median", median}, {"rms", rms}};
}

SampleSummary Summarize(const std::vector<double>& values) {
  SampleSummary s;
  if (values.empty()) return s;
  s.count = static_cast<int64_t>(values.size());
  const double n = static_cast<double>(values.size());
  double sum = 0, sum_squares = 0;
  s.min = values.front();
  s.max = values.front();
  for (const double v : values) {
    sum += v;
    sum_squares += v * v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / n;
  s.rms = std::sqrt(sum_squares / n);
  if (values.size() >= 2) {
    // Two-pass variance: the one-pass formula loses digits when the mean is large (positions
    // in tracker coordinates, hundreds of mm, scattered by a millimetre).
    double squared_deviations = 0;
    for (const double v : values) squared_deviations += (v - s.mean) * (v - s.mean);
    s.std_dev = std::sqrt(squared_deviations / (n - 1));
  }
  std::vector<double> sorted = values;
  const size_t middle = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(middle),
                   sorted.end());
  s.median = sorted[middle];
  if (sorted.size() % 2 == 0) {
    const double below = *std::max_element(
        sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(middle));
    s.median = 0.5 * (s.median + below);
  }
  return s;
}

Histogram Histogram::WithRange(double lo, double hi, int bins) {
  Histogram h;
  h.lo = lo;
  h.counts.assign(static_cast<size_t>(std::max(bins, 1)), 0);
  h.bin_width = hi > lo ? (hi - lo) / static_cast<double>(h.counts.size()) : 1.0;
  return h;
}

void Histogram::Add(double value, int64_t times) {
  const double position = (value - lo) / bin_width;
  if (position < 0) {
    below += times;
    return;
  }
  const auto last = static_cast<int64_t>(counts.size()) - 1;
  auto bin = static_cast<int64_t>(std::floor(position));
  // The upper edge belongs to the last bin (the maximum of a sample sits exactly there).
  if (bin > last) {
    if (value > hi() + 1e-12 * std::max(1.0, std::abs(hi()))) {
      above += times;
      return;
    }
    bin = last;
  }
  counts[static_cast<size_t>(bin)] += times;
}

nlohmann::json Histogram::ToJson() const {
  return {{"lo", lo}, {"bin_width", bin_width}, {"counts", counts}, {"below", below},
          {"above", above}};
}

int64_t Histogram::total() const {
  int64_t sum = below + above;
  for (const int64_t c : counts) sum += c;
  return sum;
}

Histogram MakeHistogram(const std::vector<double>& values, int bins) {
  if (values.empty()) return Histogram::WithRange(0, 1, bins);
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  const double lo = std::min(0.0, *min_it);
  Histogram h = Histogram::WithRange(lo, *max_it > lo ? *max_it : lo + 1, bins);
  for (const double v : values) h.Add(v);
  return h;
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return 0;
  const double n = static_cast<double>(a.size());
  double mean_a = 0, mean_b = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    mean_a += a[i];
    mean_b += b[i];
  }
  mean_a /= n;
  mean_b /= n;
  double cov = 0, var_a = 0, var_b = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    cov += (a[i] - mean_a) * (b[i] - mean_b);
    var_a += (a[i] - mean_a) * (a[i] - mean_a);
    var_b += (b[i] - mean_b) * (b[i] - mean_b);
  }
  if (var_a <= 0 || var_b <= 0) return 0;
  return cov / std::sqrt(var_a * var_b);
}

}  // namespace uscal
