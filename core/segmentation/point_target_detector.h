#pragma once
// Suggestions for point targets (beyond Prager 1998, which located crosses by hand, the slow
// part): the cross centre of a cross-wire phantom, the dot of a wire (three-wire, N-wire)
// or the pointer tip. The GUI shows the candidates; the user accepts one with a key.
//
// A dot and a crossing of two wires are compact bright blobs; a lone wire seen lengthwise, a
// wall or the Cambridge bar is a ridge. The determinant of the Hessian of the smoothed image
// tells them apart: large and positive at a bright blob (both principal curvatures strongly
// negative), near zero along a ridge (one curvature near zero). Candidates are its local
// maxima inside the ROI, scored in units of the response's spread over the ROI (mostly
// speckle), so a score means the same in any image. v is the target's leading edge, not
// the blob's centre: an echo starts where the pulse meets the reflector and trails away
// from the probe, so the blob's centre lies below the target. It is the steepest
// dark-to-light rise of the candidate's column (ScanLineEdgeFinder, edge_sigma: the same
// edge the line detector finds) between a reach above the response's peak and the peak.
// What the target looks like (`shape`) sets u and the reach:
//  - kDot (wire phantoms, pointer tip): a wire crossing the beam obliquely draws a streak
//    whose brightness follows the beam's elevational profile, symmetric about the crossing;
//    log compression flattens its top, so u is the middle of the streak's half-maximum run
//    on the response's row, and the reach (dot_edge_reach) spans the dot's echo;
//  - kCross (cross-wire): u is the response's sub-pixel peak, where the two arms' echoes
//    overlap, a few pixels below the crossing; the reach is short (cross_edge_reach) since
//    a longer one climbs an arm that runs steeply up through the crossing's column.
// A wire's ring-down echoes below a brighter dot are dropped.
#include <string>
#include <vector>

#include "core/data/gray_image.h"
#include "core/segmentation/region_of_interest.h"
#include "core/segmentation/scan_line_edge_finder.h"

namespace uscal {

struct PointTargetDetectorOptions {
  // Smoothing before the Hessian, pixels: about half the size of a dot.
  double sigma = 3.0;
  // Least score (response above the ROI's median, in robust standard deviations).
  double min_score = 25.0;
  // Least ratio of the weaker to the stronger principal curvature: 1 for a round blob, 0
  // along a ridge (a wire seen lengthwise, a wall).
  double min_roundness = 0.3;
  // The leading edge: the derivative of a Gaussian of this width (pixels; the line
  // detector's sigma) down the candidate's column, searched from the reach (pixels) above
  // the response's peak to the peak. A dot's echo is about 0.6 mm (7 pixels at 0.083
  // mm/pixel) plus its ring-down long, and the response peaks near its middle; a cross's
  // response peaks where its arms overlap, within a few pixels of the crossing.
  double edge_sigma = 2.0;
  double dot_edge_reach = 10.0;
  double cross_edge_reach = 4.0;
  enum class Shape { kDot, kCross };
  Shape shape = Shape::kDot;
  // Two candidates closer than this (pixels) are one; the stronger stays.
  double min_separation = 10.0;
  // A candidate at most this far (pixels) below a brighter one and within min_separation to
  // its side is that one's ring-down echo (a comet tail) and is dropped.
  double tail_reach = 40.0;
  int max_candidates = 16;

  bool IsValid(std::string* why) const;
};

struct PointTargetCandidate {
  double u = 0, v = 0;    // pixels: the suggested target position (v: the leading edge)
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
  // The steepest dark-to-light rise in column round(u) from `reach` above peak_row down
  // to just below it, sub-pixel (peak_row when the column has no rise).
  double LeadingEdge(const GrayImage& image, double u, int peak_row, double reach) const;

  PointTargetDetectorOptions options_;
  ScanLineEdgeFinder edge_finder_;  // the largest rise in a window (no threshold)
};

}  // namespace uscal
