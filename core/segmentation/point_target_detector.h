#pragma once
// Suggestions for point targets (beyond seed 000, which located crosses by hand, the slow
// part): the cross centre of a cross-wire phantom, the dot of a wire (three-wire, N-wire)
// or the pointer tip. The GUI shows the candidates; the user accepts one with a key.
//
// A dot and a crossing of two wires are compact bright blobs; a lone wire seen lengthwise, a
// wall or the Cambridge bar is a ridge. The determinant of the Hessian of the smoothed image
// tells them apart: large and positive at a bright blob (both principal curvatures strongly
// negative), near zero along a ridge (one curvature near zero). Candidates are its local
// maxima inside the ROI, scored in units of the response's spread over the ROI (mostly
// speckle), so a score means the same in any image. Each candidate's u is the response's
// sub-pixel peak; v is the blob's leading edge, the steepest dark-to-light rise above the
// peak in that column, because an echo starts where the pulse meets the reflector and
// extends away from the probe (the same edge the line detector finds). A wire's ring-down
// echoes below a brighter dot are dropped.
#include <string>
#include <vector>

#include "core/data/gray_image.h"
#include "core/segmentation/region_of_interest.h"

namespace uscal {

struct PointTargetDetectorOptions {
  // Smoothing before the Hessian, pixels: about half the size of a dot.
  double sigma = 3.0;
  // Least score (response above the ROI's median, in robust standard deviations).
  double min_score = 25.0;
  // Least ratio of the weaker to the stronger principal curvature: 1 for a round blob, 0
  // along a ridge (a wire seen lengthwise, a wall).
  double min_roundness = 0.3;
  // Two candidates closer than this (pixels) are one; the stronger stays.
  double min_separation = 10.0;
  // A candidate at most this far (pixels) below a brighter one and within min_separation to
  // its side is that one's ring-down echo (a comet tail) and is dropped.
  double tail_reach = 40.0;
  int max_candidates = 16;

  bool IsValid(std::string* why) const;
};

struct PointTargetCandidate {
  double u = 0, v = 0;    // pixels: the suggested target position
  double score = 0;       // response in robust standard deviations of the ROI's response
  double confidence = 0;  // in [0, 1): score / (score + min_score); 0.5 at the threshold
};

class PointTargetDetector {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit PointTargetDetector(PointTargetDetectorOptions options);

  // Candidates inside `roi`, strongest first. Empty for an empty image or when nothing
  // scores min_score.
  std::vector<PointTargetCandidate> Detect(const GrayImage& image, const RegionOfInterest& roi) const;

  const PointTargetDetectorOptions& options() const { return options_; }

 private:
  PointTargetDetectorOptions options_;
};

}  // namespace uscal
