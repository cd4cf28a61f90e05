#pragma once
// The exhaustive RANSAC of Prager's line detector (Prager 1998, Appendix): the line through
// every pair of edge points (nC2 lines: 780 for n = 40), each scored by its consensus set,
// the points at most d above or below it. It gives what Ransac<LineEstimator> gives with
// max_trials = nC2 (the same pairs in the same order, ties to the smaller sum of inlier
// residuals) without the generic template's per-trial model vector and residual array:
// the consensus is counted in one branch-free loop over the points held as two float
// arrays, which the compiler vectorises. It stops as soon as a line holds every point,
// since no other line can have a larger consensus and the refinement on the consensus set
// (all points) no longer depends on which pair it was.
#include <Eigen/Core>
#include <vector>

#include "core/segmentation/line_estimator.h"

namespace uscal {

struct PairLineConsensus {
  bool found = false;              // false: fewer than 2 points, or all in one column
  ImageLine line;                  // through the best pair
  int consensus = 0;
  std::vector<char> inlier_mask;   // one per point
  int pairs_tried = 0;
};

// max_distance > 0, pixels (the detector's d).
PairLineConsensus BestLineThroughPairs(const std::vector<Eigen::Vector2d>& points, double max_distance);

}  // namespace uscal
