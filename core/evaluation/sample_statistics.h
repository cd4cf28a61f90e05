#pragma once
// Summary figures of a sample of errors or distances, in the layout of Prager 1998 Tables 4-6
// (count, mean, std (n-1), min, max) plus the median (Yaniv 2011) and the RMS (Table 3).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace uscal {

struct SampleSummary {
  int64_t count = 0;
  double mean = 0;
  double std_dev = 0;  // sigma_{n-1}, as Prager 1998 Table 6; 0 when count < 2
  double min = 0;
  double max = 0;
  double median = 0;   // mean of the two middle values when count is even
  double rms = 0;      // sqrt(mean of squares)

  nlohmann::json ToJson() const;
};

// All zeros for an empty sample.
SampleSummary Summarize(const std::vector<double>& values);

// Equal-width bins over [lo, hi]. Values outside are counted in `below` / `above`, so nothing
// is silently dropped. Used for the reports' histograms.
struct Histogram {
  double lo = 0;
  double bin_width = 1;
  std::vector<int64_t> counts;
  int64_t below = 0;
  int64_t above = 0;

  // `bins` >= 1 bins over [lo, hi] (hi > lo; hi itself falls in the last bin).
  static Histogram WithRange(double lo, double hi, int bins);
  void Add(double value, int64_t times = 1);
  double hi() const { return lo + bin_width * static_cast<double>(counts.size()); }
  int64_t total() const;

  nlohmann::json ToJson() const;
};

// `bins` equal bins from 0 (errors and distances are >= 0; a negative minimum extends the
// range down) to the largest value. bins >= 1.
Histogram MakeHistogram(const std::vector<double>& values, int bins);

// Pearson's correlation coefficient of two equally long samples; 0 when either is constant
// or shorter than 2.
double Correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace uscal
