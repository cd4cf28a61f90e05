#include "core/segmentation/pair_line_search.h"

#include <cmath>
#include <limits>

namespace uscal {

PairLineConsensus BestLineThroughPairs(const std::vector<Eigen::Vector2d>& points, double max_distance) {
  PairLineConsensus best;
  const int n = static_cast<int>(points.size());
  best.inlier_mask.assign(points.size(), 0);
  // Pixel coordinates below a few thousand: float keeps a residual to 1e-3 px, far inside d.
  std::vector<float> u(points.size()), v(points.size());
  for (int i = 0; i < n; ++i) {
    u[i] = static_cast<float>(points[i].x());
    v[i] = static_cast<float>(points[i].y());
  }
  const float d = static_cast<float>(max_distance);
  float best_sum = std::numeric_limits<float>::infinity();
  float best_slope = 0;
  int best_j = -1, best_k = -1;
  for (int j = 0; j < n && best.consensus < n; ++j) {
    for (int k = j + 1; k < n; ++k) {
      ++best.pairs_tried;
      const float du = u[k] - u[j];
      if (du == 0) continue;  // one column: no line v(u)
      const float slope = (v[k] - v[j]) / du;
      const float u0 = u[j], v0 = v[j];
      int count = 0;
      for (int i = 0; i < n; ++i) count += std::abs(v[i] - v0 - (u[i] - u0) * slope) <= d;
      if (count < best.consensus || count == 0) continue;
      float sum = 0;
      for (int i = 0; i < n; ++i) {
        const float r = std::abs(v[i] - v0 - (u[i] - u0) * slope);
        sum += r <= d ? r : 0.0f;
      }
      if (count > best.consensus || sum < best_sum) {
        best.consensus = count;
        best_sum = sum;
        best_slope = slope;
        best_j = j;
        best_k = k;
        if (count == n) break;
      }
    }
  }
  if (best_j < 0) return best;
  best.found = true;
  best.line = LineEstimator().Estimate({points[best_j], points[best_k]}).front();
  // The same float expression as the count, so the mask holds exactly `consensus` points.
  for (int i = 0; i < n; ++i) {
    best.inlier_mask[i] = std::abs(v[i] - v[best_j] - (u[i] - u[best_j]) * best_slope) <= d ? 1 : 0;
  }
  return best;
}

}  // namespace uscal
