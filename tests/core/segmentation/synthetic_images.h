#pragma once
// Test images drawn in the test: speckle-like noise with, optionally, a bright band whose
// top edge is a known straight line (the echo of a wall or of the Cambridge phantom's bar).
#include <Eigen/Core>
#include <cstdint>

#include "core/data/gray_image.h"

namespace uscal::testing {

struct SyntheticLineImage {
  int width = 820, height = 616;
  // The band's top edge passes through these two points (pixels); v grows downwards.
  Eigen::Vector2d edge_from{0, 300};
  Eigen::Vector2d edge_to{819, 300};
  bool draw_band = true;
  double band_thickness = 12;  // pixels below the edge
  double band_brightness = 120;
  double edge_blur = 1.0;      // Gaussian blur of the band's edges, pixels
  double noise_mean = 20;      // Rayleigh speckle
  double noise_sigma = 12;
  uint64_t seed = 1;
};

GrayImage DrawSyntheticLineImage(const SyntheticLineImage& spec);

// v of the spec's edge line at column u.
double SyntheticEdgeV(const SyntheticLineImage& spec, double u);

}  // namespace uscal::testing
