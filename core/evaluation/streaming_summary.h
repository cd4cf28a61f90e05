#pragma once
// A sample of non-negative distances summarised as it streams by, without storing it (tens of
// millions of pair distances: Prager 1998's Table 5 over a long recording, Yaniv 2011's
// pixel-by-pixel variability). Count, mean, standard deviation (Welford's update, no loss of
// digits), min, max and RMS are exact. The median, and any rank, comes from up to 2^16 equal
// bins over [0, max_value] that keep each bin's smallest and largest value: exact when the
// values at that rank share their bin with no other distinct value, else interpolated between
// the bin's actual extremes, so off by less than max_value / bins.
#include <cstdint>
#include <vector>

#include "core/evaluation/sample_statistics.h"

namespace uscal {

class StreamingSummary {
 public:
  static constexpr int kMaxBins = 1 << 16;

  // `max_value`: no value added exceeds it (larger ones fall in the last bin); `expected`:
  // about how many values will come, so a small sample gets no more bins than values.
  explicit StreamingSummary(double max_value, int64_t expected = kMaxBins);

  void Add(double value);

  int64_t count() const { return count_; }
  // All zeros for an empty sample, as Summarize().
  SampleSummary Summary() const;
  // The counts in `bins` bins from 0 to the largest value (as MakeHistogram draws them), each
  // fine bin's values counted at the middle of its extremes.
  Histogram Rebinned(int bins) const;

 private:
  double ValueAtRank(int64_t rank) const;

  Histogram fine_;
  std::vector<double> bin_min_, bin_max_;
  int64_t count_ = 0;
  double mean_ = 0, squared_deviations_ = 0, sum_squares_ = 0;
  double min_ = 0, max_ = 0;
};

}  // namespace uscal
