#pragma once
// Generic RANSAC (Fischler and Bolles 1981; Yaniv 2011's "generic RANSAC over estimators";
// the COLMAP optim/ransac.h model). A template over an estimator type:
//
//   struct SomeEstimator {
//     using Datum = ...;                       // one observation
//     using Model = ...;                       // what is estimated
//     static constexpr int kMinNumSamples = k; // size of a minimal sample
//     // Closed form on a minimal or any larger set; zero or more models.
//     std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
//     // One residual per datum, in the units of RansacOptions::max_error.
//     void Residuals(const std::vector<Datum>& data, const Model& model,
//                    std::vector<double>* residuals) const;
//   };
//
// Deterministic for a seed. When the number of minimal subsets is at most max_trials, every
// subset is tried once in lexicographic order (Prager's line detector tries all nC2 pairs);
// otherwise subsets are drawn at random and the number of trials adapts to the inlier ratio.
// The best model has the largest consensus set; ties go to the smaller sum of inlier
// residuals. Least-squares refinement on the consensus set is a separate step.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace uscal {

struct RansacOptions {
  // A datum is an inlier when its residual is at most this (same units as Residuals()).
  double max_error = 1.0;
  // Probability that at least one all-inlier sample was drawn (adaptive stopping).
  double confidence = 0.999;
  int min_trials = 0;
  int max_trials = 10000;
  uint64_t seed = 0;
  // Data per hypothesis; 0: the estimator's kMinNumSamples. A closed form that is exact on
  // a minimal sample can be so noise-sensitive there that no hypothesis gathers its true
  // consensus (a lifted linear system with no redundancy); a somewhat larger sample trades
  // more trials for hypotheses close enough to the truth.
  int sample_size = 0;

  bool IsValid(std::string* why) const {
    if (!(max_error > 0)) return *why = "max_error must be > 0", false;
    if (!(confidence > 0 && confidence < 1)) return *why = "confidence must be in (0, 1)", false;
    if (max_trials < 1) return *why = "max_trials must be >= 1", false;
    if (min_trials < 0 || min_trials > max_trials) {
      return *why = "min_trials must be in [0, max_trials]", false;
    }
    if (sample_size < 0) return *why = "sample_size must be >= 0", false;
    return true;
  }
};

template <typename Model>
struct RansacReport {
  bool success = false;
  int trials = 0;
  bool exhaustive = false;  // every minimal subset was tried
  int num_inliers = 0;
  double inlier_residual_sum = 0;
  std::vector<char> inlier_mask;  // one per datum
  Model model{};
};

namespace ransac_internal {

// Number of k-subsets of n, saturating at `cap` + 1 to avoid overflow.
inline uint64_t CountSubsets(int n, int k, uint64_t cap) {
  if (k > n) return 0;
  // C(n, k) = C(n, n - k); with k <= n / 2 the partial products C(n, i) only grow, so
  // saturating on one of them is right (C(30, 29) = 30 passes through C(30, 4) otherwise).
  k = std::min(k, n - k);
  long double count = 1;
  for (int i = 0; i < k; ++i) {
    count = count * (n - i) / (i + 1);
    if (count > static_cast<long double>(cap)) return cap + 1;
  }
  return static_cast<uint64_t>(std::llround(count));
}

// Advances `indices` (sorted, size k, values < n) to the next subset; false after the last.
inline bool NextSubset(std::vector<int>* indices, int n) {
  const int k = static_cast<int>(indices->size());
  for (int i = k - 1; i >= 0; --i) {
    if ((*indices)[i] < n - k + i) {
      ++(*indices)[i];
      for (int j = i + 1; j < k; ++j) (*indices)[j] = (*indices)[j - 1] + 1;
      return true;
    }
  }
  return false;
}

// Trials needed so that an all-inlier sample was drawn with probability `confidence`.
inline int RequiredTrials(int num_inliers, int num_data, int k, double confidence, int max_trials) {
  const double inlier_ratio = static_cast<double>(num_inliers) / num_data;
  const double p_good = std::pow(inlier_ratio, k);
  if (p_good >= 1) return 1;
  // log1p: for a tiny p_good, log(1 - p_good) rounds to 0 and the division to -infinity.
  const double log_miss = std::log1p(-p_good);
  if (!(log_miss < 0)) return max_trials;
  const double trials = std::log(1 - confidence) / log_miss;
  return trials >= max_trials ? max_trials : static_cast<int>(std::ceil(trials));
}

}  // namespace ransac_internal

template <typename Estimator>
class Ransac {
 public:
  using Datum = typename Estimator::Datum;
  using Model = typename Estimator::Model;
  using Report = RansacReport<Model>;

  Ransac(RansacOptions options, Estimator estimator = Estimator())
      : options_(options), estimator_(std::move(estimator)) {}

  Report Estimate(const std::vector<Datum>& data) const {
    const int k = std::max(Estimator::kMinNumSamples, options_.sample_size);
    const int n = static_cast<int>(data.size());
    Report best;
    best.inlier_mask.assign(n, 0);
    if (n < k) return best;

    std::vector<int> indices(k);
    std::vector<Datum> sample(k);
    std::vector<double> residuals;
    const uint64_t subsets =
        ransac_internal::CountSubsets(n, k, static_cast<uint64_t>(options_.max_trials));
    best.exhaustive = subsets <= static_cast<uint64_t>(options_.max_trials);

    std::mt19937_64 rng(options_.seed);
    int trials_needed = best.exhaustive ? static_cast<int>(subsets) : options_.max_trials;
    for (int i = 0; i < k; ++i) indices[i] = i;
    for (int trial = 0; trial < trials_needed; ++trial) {
      if (best.exhaustive) {
        if (trial > 0) ransac_internal::NextSubset(&indices, n);
      } else {
        DrawSample(n, &rng, &indices);
      }
      for (int i = 0; i < k; ++i) sample[i] = data[indices[i]];
      ++best.trials;
      for (const Model& model : estimator_.Estimate(sample)) {
        estimator_.Residuals(data, model, &residuals);
        // Count first, in a branch-free loop the compiler vectorises; the residual sum only
        // matters for a model that at least ties the best, so only those pay for it.
        const double max_error = options_.max_error;
        int count = 0;
        for (int i = 0; i < n; ++i) count += residuals[i] <= max_error;
        if (count < best.num_inliers || count == 0) continue;
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += residuals[i] <= max_error ? residuals[i] : 0.0;
        if (count > best.num_inliers || sum < best.inlier_residual_sum) {
          best.success = true;
          best.num_inliers = count;
          best.inlier_residual_sum = sum;
          best.model = model;
          for (int i = 0; i < n; ++i) best.inlier_mask[i] = residuals[i] <= options_.max_error;
          if (!best.exhaustive) {
            trials_needed = std::max(
                options_.min_trials,
                ransac_internal::RequiredTrials(count, n, k, options_.confidence, options_.max_trials));
          }
        }
      }
    }
    return best;
  }

  const RansacOptions& options() const { return options_; }
  const Estimator& estimator() const { return estimator_; }

 private:
  // k distinct indices, uniformly, sorted (Floyd's algorithm keeps it O(k^2) for small k).
  static void DrawSample(int n, std::mt19937_64* rng, std::vector<int>* indices) {
    const int k = static_cast<int>(indices->size());
    int filled = 0;
    for (int j = n - k; j < n; ++j) {
      const int t = std::uniform_int_distribution<int>(0, j)(*rng);
      const bool seen = std::find(indices->begin(), indices->begin() + filled, t) != indices->begin() + filled;
      (*indices)[filled++] = seen ? j : t;
    }
    std::sort(indices->begin(), indices->end());
  }

  RansacOptions options_;
  Estimator estimator_;
};

}  // namespace uscal
