#include "core/segmentation/scan_line_edge_finder.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace uscal {
namespace {

constexpr int kBlock = 32;          // samples of s' computed and searched at a time (one mask bit each)
constexpr int kPrefetchAhead = 48;  // samples

// Samples [from, to) of the run (`count` samples starting at `first`, `stride` bytes
// apart) into out[from .. to) as floats.
void GatherSamples(const uint8_t* first, std::ptrdiff_t stride, int count, int from, int to, float* out) {
  // A column walk touches a new cache line at every sample and the hardware does not follow
  // a stride of a whole image row well: ask for the sample kPrefetchAhead further down now,
  // so that the loads overlap instead of queuing one after the other.
  const uint8_t* sample = first + from * stride;
  const std::ptrdiff_t ahead = kPrefetchAhead * stride;
  const int prefetch_end = std::min(to, count - kPrefetchAhead);
  int i = from;
  for (; i < prefetch_end; ++i, sample += stride) {
    __builtin_prefetch(sample + ahead);
    out[i] = *sample;
  }
  for (; i < to; ++i, sample += stride) out[i] = *sample;
}

// s'(y) = sum_{k=1..r} w_k (I(y + k) - I(y - k)) for the kBlock samples from `centre`, the
// terms added in the order k = 1..r onto 0 (the same arithmetic for every sample, however the
// samples are grouped). Reads centre[-r .. kBlock + r).
void SlopeBlock(const float* centre, const std::vector<float>& weights, float* slope) {
  const int r = static_cast<int>(weights.size());
#if defined(__SSE2__)
  // All kBlock sums in registers, four samples each, tap by tap: eight independent chains
  // of additions, so that the adder's latency does not hold the loop back.
  constexpr int kVectors = kBlock / 4;
  __m128 sum[kVectors];
  for (__m128& s : sum) s = _mm_setzero_ps();
  for (int k = 1; k <= r; ++k) {
    const __m128 w = _mm_set1_ps(weights[k - 1]);
    for (int v = 0; v < kVectors; ++v) {
      const __m128 difference =
          _mm_sub_ps(_mm_loadu_ps(centre + 4 * v + k), _mm_loadu_ps(centre + 4 * v - k));
      sum[v] = _mm_add_ps(sum[v], _mm_mul_ps(w, difference));
    }
  }
  for (int v = 0; v < kVectors; ++v) _mm_storeu_ps(slope + 4 * v, sum[v]);
#else
  for (int y = 0; y < kBlock; ++y) {
    float sum = 0;
    for (int k = 1; k <= r; ++k) sum += weights[k - 1] * (centre[y + k] - centre[y - k]);
    slope[y] = sum;
  }
#endif
}

// The local maxima among the kBlock samples of s' from `slope`, as bits (bit j: sample j):
// s'(y) > s'(y - 1), s'(y) >= s'(y + 1) (a plateau counts once, at its first sample) and
// s'(y) > 0 (only a dark-to-light edge); `strong` keeps those above T. Only bits in
// [from, to) are set. Reads slope[-4 .. kBlock + 4).
struct PeakMasks {
  uint32_t peaks = 0;
  uint32_t strong = 0;
};
PeakMasks FindPeaks(const float* slope, float threshold, int from, int to) {
  PeakMasks masks;
#if defined(__SSE2__)
  // Whole vectors at the addresses SlopeBlock stored them, the neighbours y - 1 and y + 1
  // shuffled together from the vectors on either side: a load across two fresh stores would
  // wait for them to reach the cache.
  const __m128 zero = _mm_setzero_ps(), t = _mm_set1_ps(threshold);
  __m128 before = _mm_loadu_ps(slope - 4), current = _mm_loadu_ps(slope);
  for (int j = 0; j < kBlock; j += 4) {
    const __m128 after = _mm_loadu_ps(slope + j + 4);
    // [before3 current0 current1 current2] and [current1 current2 current3 after0]
    const __m128 previous = _mm_shuffle_ps(_mm_shuffle_ps(before, current, _MM_SHUFFLE(0, 0, 3, 3)), current,
                                           _MM_SHUFFLE(2, 1, 2, 0));
    const __m128 next = _mm_shuffle_ps(current, _mm_shuffle_ps(current, after, _MM_SHUFFLE(0, 0, 3, 3)),
                                       _MM_SHUFFLE(2, 0, 2, 1));
    const __m128 peak = _mm_and_ps(_mm_and_ps(_mm_cmpgt_ps(current, previous), _mm_cmpge_ps(current, next)),
                                   _mm_cmpgt_ps(current, zero));
    masks.peaks |= static_cast<uint32_t>(_mm_movemask_ps(peak)) << j;
    masks.strong |= static_cast<uint32_t>(_mm_movemask_ps(_mm_and_ps(peak, _mm_cmpgt_ps(current, t)))) << j;
    before = current;
    current = after;
  }
#else
  for (int j = 0; j < kBlock; ++j) {
    const float* s = slope + j;
    if (!(s[0] > s[-1] && s[0] >= s[1] && s[0] > 0)) continue;
    masks.peaks |= 1u << j;
    if (s[0] > threshold) masks.strong |= 1u << j;
  }
#endif
  static_assert(kBlock == 32, "one bit per sample of a block in a uint32_t");
  const uint32_t valid = from >= to ? 0u : (~0u >> (32 - (to - from))) << from;
  masks.peaks &= valid;
  masks.strong &= valid;
  return masks;
}

}  // namespace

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
  // scratch: the run padded by r samples above and r + kBlock + 4 below (the last block may
  // reach past the run's end), then s' for each sample with 8 values of room before it (the
  // first search looks at s'(-5)) and kBlock + 4 after it (the last block and the sample
  // below it). Both are filled block by block as the search goes down, so a column is read
  // only as far as its first strong edge (plus the kernel's reach): most of a frame is never
  // touched.
  const int padded_size = r + count + r + kBlock + 4;
  scratch->resize(static_cast<size_t>(padded_size) + 8 + count + kBlock + 8);
  float* padded = scratch->data();
  float* slope = padded + padded_size + 8;
  std::fill(padded, padded + r, static_cast<float>(first[0]));
  int read = 0;      // samples copied into padded
  int computed = 0;  // s' known for [0, computed), a multiple of kBlock
  int best_y = -1;
  // Down the run, one block at a time: the first local maximum above T, else the largest one.
  // Each pass computes s' for the next block and searches the kBlock samples from four before
  // it (whose peak test needs s' below them), the first searchable sample being 1.
  for (int searched = -4; searched < count - 1; searched += kBlock) {
    // s'(y) for y < computed + kBlock needs samples up to computed + kBlock - 1 + r.
    const int needed = std::min(count, computed + kBlock + r);
    GatherSamples(first, stride, count, read, needed, padded + r);
    read = needed;
    // Beyond its end the run is continued with its last value, which adds no edge.
    if (read == count) std::fill(padded + r + count, padded + padded_size, padded[r + count - 1]);
    SlopeBlock(padded + r + computed, weights_, slope + computed);
    computed += kBlock;
    const int search_from = std::max(1, searched), search_to = std::min(count - 1, searched + kBlock);
    const PeakMasks masks =
        FindPeaks(slope + searched, threshold_, search_from - searched, search_to - searched);
    if (masks.strong != 0) {
      best_y = searched + __builtin_ctz(masks.strong);
      edge.above_threshold = true;
      break;
    }
    // The largest maximum, the first of equal ones (the order of a top-down walk).
    for (uint32_t bits = masks.peaks; bits != 0; bits &= bits - 1) {
      const int y = searched + __builtin_ctz(bits);
      if (best_y < 0 || slope[y] > slope[best_y]) best_y = y;
    }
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
