#include "core/evaluation/sample_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/evaluation/streaming_summary.h"

namespace uscal {
namespace {

TEST(SummarizeTest, HandComputedEvenSample) {
  const SampleSummary s = Summarize({4, 1, 3, 2});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  // sigma_{n-1} = sqrt((2.25 + 0.25 + 0.25 + 2.25) / 3)
  EXPECT_NEAR(s.std_dev, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.rms, std::sqrt(30.0 / 4.0), 1e-15);
}

TEST(SummarizeTest, OddSampleMedianIsTheMiddleValue) {
  EXPECT_DOUBLE_EQ(Summarize({3, 1, 2}).median, 2);
}

TEST(SummarizeTest, SingleValueHasNoSpread) {
  const SampleSummary s = Summarize({7});
  EXPECT_EQ(s.count, 1);
  EXPECT_DOUBLE_EQ(s.mean, 7);
  EXPECT_DOUBLE_EQ(s.std_dev, 0);
  EXPECT_DOUBLE_EQ(s.median, 7);
}

TEST(SummarizeTest, EmptyIsAllZero) {
  const SampleSummary s = Summarize({});
  EXPECT_EQ(s.count, 0);
  EXPECT_DOUBLE_EQ(s.mean, 0);
  EXPECT_DOUBLE_EQ(s.max, 0);
}

TEST(SummarizeTest, LargeOffsetKeepsTheSpread) {
  // Tracker coordinates: 500 mm away, scattered by +-1 mm.
  const SampleSummary s = Summarize({499, 501, 499, 501});
  EXPECT_NEAR(s.std_dev, std::sqrt(4.0 / 3.0), 1e-12);
}

TEST(HistogramTest, BinsFromZeroToTheMaximum) {
  const Histogram h = MakeHistogram({0, 0.5, 1, 2}, 2);
  EXPECT_DOUBLE_EQ(h.lo, 0);
  EXPECT_DOUBLE_EQ(h.bin_width, 1);
  ASSERT_EQ(h.counts.size(), 2u);
  EXPECT_EQ(h.counts[0], 2);  // 0, 0.5
  EXPECT_EQ(h.counts[1], 2);  // 1, and the maximum 2 on the upper edge
  EXPECT_EQ(h.total(), 4);
}

TEST(HistogramTest, NegativeValuesExtendTheRangeDown) {
  const Histogram h = MakeHistogram({-2, 2}, 4);
  EXPECT_DOUBLE_EQ(h.lo, -2);
  EXPECT_DOUBLE_EQ(h.bin_width, 1);
  EXPECT_EQ(h.counts.front(), 1);
  EXPECT_EQ(h.counts.back(), 1);
}

TEST(HistogramTest, OutOfRangeValuesAreCountedNotDropped) {
  Histogram h = Histogram::WithRange(0, 10, 5);
  h.Add(-1);
  h.Add(11, 3);
  h.Add(4.5);
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 3);
  EXPECT_EQ(h.counts[2], 1);
  EXPECT_EQ(h.total(), 5);
}

TEST(CorrelationTest, HandComputed) {
  EXPECT_NEAR(Correlation({1, 2, 3}, {2, 4, 6}), 1, 1e-15);
  EXPECT_NEAR(Correlation({1, 2, 3}, {3, 2, 1}), -1, 1e-15);
  // Deviations (-1.5, -0.5, 0.5, 1.5) and (-1.5, 0.5, -0.5, 1.5): 4 / sqrt(5 * 5).
  EXPECT_NEAR(Correlation({1, 2, 3, 4}, {1, 3, 2, 4}), 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(Correlation({1, 2, 3}, {5, 5, 5}), 0);
}

}  // namespace
}  // namespace uscal

namespace uscal {
namespace {

TEST(StreamingSummaryTest, AgreesWithTheSummaryOfTheStoredSample) {
  std::mt19937_64 rng(11);
  std::gamma_distribution<double> distances(2.0, 1.5);
  for (int n : {1, 2, 7, 1000, 200000}) {
    std::vector<double> values;
    for (int i = 0; i < n; ++i) values.push_back(distances(rng));
    const double max_value = *std::max_element(values.begin(), values.end()) * 1.3;
    StreamingSummary streamed(max_value, n);
    for (double v : values) streamed.Add(v);
    const SampleSummary exact = Summarize(values);
    const SampleSummary s = streamed.Summary();
    EXPECT_EQ(s.count, exact.count);
    EXPECT_NEAR(s.mean, exact.mean, 1e-12 * exact.max);
    EXPECT_NEAR(s.std_dev, exact.std_dev, 1e-9 * exact.max);
    EXPECT_EQ(s.min, exact.min);
    EXPECT_EQ(s.max, exact.max);
    EXPECT_NEAR(s.rms, exact.rms, 1e-12 * exact.max);
    // Within a fine bin (max_value / bins); exact when the middle values have bins to
    // themselves (ReconstructionPrecisionTest.HandComputedThreeViews).
    const double bin = max_value / std::min(n, StreamingSummary::kMaxBins);
    EXPECT_NEAR(s.median, exact.median, bin) << n;
    const Histogram coarse = streamed.Rebinned(24);
    EXPECT_EQ(coarse.total(), n);
    EXPECT_EQ(coarse.counts.size(), 24u);
  }
  EXPECT_EQ(StreamingSummary(1.0).Summary().count, 0);
}

}  // namespace
}  // namespace uscal
