#include "tests/core/segmentation/synthetic_images.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace uscal::testing {

double SyntheticEdgeV(const SyntheticLineImage& spec, double u) {
  const Eigen::Vector2d d = spec.edge_to - spec.edge_from;
  return spec.edge_from.y() + (u - spec.edge_from.x()) * d.y() / d.x();
}

GrayImage DrawSyntheticLineImage(const SyntheticLineImage& spec) {
  GrayImage image(spec.width, spec.height);
  // Rayleigh amplitude (fully developed speckle), sqrt(-2 ln U), from a table of 4096
  // quantiles indexed by 12 random bits at a time (drawing is then cheap enough for tests
  // over hundreds of seeds), scaled to the requested mean and spread.
  std::vector<double> rayleigh(4096);
  const double rayleigh_mean = std::sqrt(3.14159265358979 / 2);
  const double rayleigh_sd = std::sqrt(2 - 3.14159265358979 / 2);
  for (size_t i = 0; i < rayleigh.size(); ++i) {
    const double quantile = std::sqrt(-2 * std::log(1 - (i + 0.5) / rayleigh.size()));
    rayleigh[i] = spec.noise_mean + spec.noise_sigma * (quantile - rayleigh_mean) / rayleigh_sd;
  }
  std::mt19937_64 rng(spec.seed);
  uint64_t bits = 0;
  int bits_left = 0;
  auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  // Beyond this distance from the band's edges the blur has no visible effect.
  const double reach = 6 * spec.edge_blur;
  for (int v = 0; v < spec.height; ++v) {
    uint8_t* row = image.mutable_data() + static_cast<size_t>(v) * spec.width;
    for (int u = 0; u < spec.width; ++u) {
      if (bits_left < 12) bits = rng(), bits_left = 64;
      double value = rayleigh[bits & 4095];
      bits >>= 12;
      bits_left -= 12;
      // Below the edge by depth: a blurred box from 0 to band_thickness.
      const double depth = v - SyntheticEdgeV(spec, u);
      if (spec.draw_band && depth > -reach && depth < spec.band_thickness + reach) {
        value += spec.band_brightness * (phi(depth / spec.edge_blur) -
                                         phi((depth - spec.band_thickness) / spec.edge_blur));
      }
      row[u] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return image;
}

}  // namespace uscal::testing
