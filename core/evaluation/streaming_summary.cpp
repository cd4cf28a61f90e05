#include "core/evaluation/streaming_summary.h"

#include <algorithm>
#include <cmath>

namespace uscal {

StreamingSummary::StreamingSummary(double max_value, int64_t expected) {
  const int bins = static_cast<int>(std::clamp<int64_t>(expected, 1, kMaxBins));
  fine_ = Histogram::WithRange(0, max_value > 0 ? max_value : 1.0, bins);
  bin_min_.assign(static_cast<size_t>(bins), 0);
  bin_max_.assign(static_cast<size_t>(bins), 0);
}

void StreamingSummary::Add(double value) {
  const auto last = static_cast<int64_t>(fine_.counts.size()) - 1;
  const auto bin = static_cast<size_t>(std::clamp(
      static_cast<int64_t>(std::floor(value / fine_.bin_width)), int64_t{0}, last));
  const int64_t in_bin = fine_.counts[bin]++;
  bin_min_[bin] = in_bin == 0 ? value : std::min(bin_min_[bin], value);
  bin_max_[bin] = in_bin == 0 ? value : std::max(bin_max_[bin], value);
  min_ = count_ == 0 ? value : std::min(min_, value);
  max_ = count_ == 0 ? value : std::max(max_, value);
  ++count_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(count_);
  squared_deviations_ += delta * (value - mean_);
  sum_squares_ += value * value;
}

double StreamingSummary::ValueAtRank(int64_t rank) const {
  int64_t before = 0;
  for (size_t bin = 0; bin < fine_.counts.size(); ++bin) {
    const int64_t in_bin = fine_.counts[bin];
    if (rank < before + in_bin) {
      if (in_bin == 1) return bin_min_[bin];
      const double fraction =
          static_cast<double>(rank - before) / static_cast<double>(in_bin - 1);
      return bin_min_[bin] + fraction * (bin_max_[bin] - bin_min_[bin]);
    }
    before += in_bin;
  }
  return max_;
}

SampleSummary StreamingSummary::Summary() const {
  SampleSummary s;
  if (count_ == 0) return s;
  const double n = static_cast<double>(count_);
  s.count = count_;
  s.mean = mean_;
  s.std_dev = count_ > 1 ? std::sqrt(squared_deviations_ / (n - 1)) : 0.0;
  s.min = min_;
  s.max = max_;
  s.rms = std::sqrt(sum_squares_ / n);
  s.median = 0.5 * (ValueAtRank((count_ - 1) / 2) + ValueAtRank(count_ / 2));
  return s;
}

Histogram StreamingSummary::Rebinned(int bins) const {
  Histogram coarse = Histogram::WithRange(0, max_ > 0 ? max_ : 1.0, bins);
  for (size_t bin = 0; bin < fine_.counts.size(); ++bin) {
    if (fine_.counts[bin] > 0) {
      coarse.Add(0.5 * (bin_min_[bin] + bin_max_[bin]), fine_.counts[bin]);
    }
  }
  return coarse;
}

}  // namespace uscal
