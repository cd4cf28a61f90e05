#pragma once
// The first strong dark-to-light edge down one vertical scan line (Prager 1998, Appendix,
// eq. 11-12). The intensities I(y) are convolved once with the derivative of a Gaussian,
// s'(y) = g'_sigma(y) * I(y); the edge is the first local maximum of s' from the top that
// exceeds T, or, when none does, the largest local maximum.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace uscal {

struct ScanLineEdge {
  bool found = false;            // false: s' has no positive local maximum on the run
  double y = 0;                  // sub-pixel position, in samples from the run's first one
  float strength = 0;            // s'(y) at the maximum, grey levels per pixel
  bool above_threshold = false;  // false: the fallback "largest local maximum"
};

class ScanLineEdgeFinder {
 public:
  // sigma in pixels (> 0); threshold T on s', grey levels per pixel.
  ScanLineEdgeFinder(double sigma, float threshold);

  // The edge on `count` samples starting at `first`, `stride` bytes apart (a pixel column
  // of an image: stride = image width). Only these samples count: beyond either end the
  // run is continued with its end value, which adds no edge. `scratch` is reused between
  // calls to avoid allocating.
  ScanLineEdge Find(const uint8_t* first, std::ptrdiff_t stride, int count,
                    std::vector<float>* scratch) const;

  int radius() const { return static_cast<int>(weights_.size()); }
  const std::vector<float>& weights() const { return weights_; }  // w_1 .. w_radius
  float threshold() const { return threshold_; }

 private:
  // g' is odd, so s'(y) = sum_{k=1..radius} w_k (I(y + k) - I(y - k)) with w_k = -g'(k) > 0:
  // half the multiplications of the plain convolution.
  std::vector<float> weights_;
  float threshold_;
};

}  // namespace uscal
