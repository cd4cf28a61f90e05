#include "core/segmentation/pair_line_search.h"

#include <cmath>
#include <limits>

namespace uscal {
namespace {

// The points with |dv_i - du_i slope| <= d: one pair's consensus, the detector's hottest
// loop after the column walk. Eight points per instruction where the processor has AVX2,
// four with SSE2 (the same operations on each point, so the same count either way).
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
int CountWithin(const float* du, const float* dv, int n, float slope, float d) {
  int count = 0;
  for (int i = 0; i < n; ++i) count += std::abs(dv[i] - du[i] * slope) <= d;
  return count;
}

}  // namespace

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
  // Every point relative to the pair's first point, once per first point: the residual
  // v_i - v_j - (u_i - u_j) slope is then one multiply and one subtract per point.
  std::vector<float> du(points.size()), dv(points.size());
  for (int j = 0; j < n && best.consensus < n; ++j) {
    for (int i = 0; i < n; ++i) {
      du[i] = u[i] - u[j];
      dv[i] = v[i] - v[j];
    }
    for (int k = j + 1; k < n; ++k) {
      ++best.pairs_tried;
      if (du[k] == 0) continue;  // one column: no line v(u)
      const float slope = dv[k] / du[k];
      const int count = CountWithin(du.data(), dv.data(), n, slope, d);
      if (count < best.consensus || count == 0) continue;
      float sum = 0;
      for (int i = 0; i < n; ++i) {
        const float r = std::abs(dv[i] - du[i] * slope);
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
