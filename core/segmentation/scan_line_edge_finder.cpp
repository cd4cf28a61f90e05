#include "core/segmentation/scan_line_edge_finder.h"

#include <algorithm>
#include <cmath>

namespace uscal {

ScanLineEdgeFinder::ScanLineEdgeFinder(double sigma, float threshold) : threshold_(threshold) {
  // Three sigmas hold all but 0.3% of the Gaussian.
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  // -g'_sigma(k) is proportional to k exp(-k^2 / (2 sigma^2)) (eq. 12). The sampled and
  // truncated kernel is scaled so that a unit ramp I(y) = y gives s' = 1, as the continuous
  // g' does: s' is then the smoothed slope in grey levels per pixel, the unit of T.
  double ramp_response = 0;
  for (int k = 1; k <= radius; ++k) {
    weights_.push_back(static_cast<float>(k * std::exp(-k * k / (2 * sigma * sigma))));
    ramp_response += 2.0 * k * weights_.back();
  }
  for (float& w : weights_) w = static_cast<float>(w / ramp_response);
}

ScanLineEdge ScanLineEdgeFinder::Find(const uint8_t* first, std::ptrdiff_t stride, int count,
                                      std::vector<float>* scratch) const {
  ScanLineEdge edge;
  if (count < 3) return edge;  // a local maximum needs a neighbour on each side
  const int r = radius();
  // scratch: the run padded by r samples at each end, then s' for each sample of the run.
  // Both are filled block by block as the search goes down, so a column is read only as far
  // as its first strong edge (plus the kernel's reach): most of a frame is never touched.
  scratch->resize(static_cast<size_t>(count) + 2 * r + count);
  float* padded = scratch->data();
  float* slope = padded + count + 2 * r;
  std::fill(padded, padded + r, static_cast<float>(first[0]));
  constexpr int kBlock = 32;          // samples of s' computed at a time
  constexpr int kPrefetchAhead = 48;  // samples
  int read = 0;      // samples copied into padded
  int computed = 0;  // s' known for [0, computed)
  auto compute_up_to = [&](int end) {
    end = std::min(end, count);
    // s'(y) for y < end needs samples up to end - 1 + r.
    const int needed = std::min(count, end + r);
    for (; read < needed; ++read) {
      // A column walk touches a new cache line at every sample and the hardware does not
      // follow a stride of a whole image row well: ask for the samples a block ahead now,
      // so their loads overlap instead of queuing one after the other.
      if (read + kPrefetchAhead < count) {
        __builtin_prefetch(first + static_cast<std::ptrdiff_t>(read + kPrefetchAhead) * stride);
      }
      padded[r + read] = first[static_cast<std::ptrdiff_t>(read) * stride];
    }
    if (read == count && end + r > count) std::fill(padded + r + count, padded + 2 * r + count, padded[r + count - 1]);
    // One pass per kernel tap over the block: simple loops the compiler vectorises.
    std::fill(slope + computed, slope + end, 0.0f);
    for (int k = 1; k <= r; ++k) {
      const float w = weights_[k - 1];
      const float* below = padded + r + k;
      const float* above = padded + r - k;
      for (int y = computed; y < end; ++y) slope[y] += w * (below[y] - above[y]);
    }
    computed = end;
  };

  // Down the run: the first local maximum above T, else the largest one.
  int best_y = -1;
  for (int y = 1; y + 1 < count; ++y) {
    if (y + 1 >= computed) compute_up_to(computed + kBlock);
    const float current = slope[y];
    // A plateau counts once, at its first sample. Only s' > 0 is a dark-to-light edge.
    if (!(current > slope[y - 1] && current >= slope[y + 1] && current > 0)) continue;
    if (current > threshold_) {
      best_y = y;
      edge.above_threshold = true;
      break;
    }
    if (best_y < 0 || current > slope[best_y]) best_y = y;
  }
  if (best_y < 0) return edge;
  // The vertex of the parabola through the three samples around the maximum: the peak to
  // a fraction of a pixel (|offset| <= 1/2 since the centre sample is the largest).
  const float previous = slope[best_y - 1], current = slope[best_y], next = slope[best_y + 1];
  const float curvature = previous - 2 * current + next;
  const double offset = curvature < 0 ? 0.5 * (previous - next) / curvature : 0.0;
  edge.found = true;
  edge.y = best_y + offset;
  edge.strength = current;
  return edge;
}

}  // namespace uscal
