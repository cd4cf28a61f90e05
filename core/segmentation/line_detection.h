#pragma once
// What the line detector found in one frame (Prager 1998, Appendix): the verdict with its
// reason, the fitted line and its two ends where it leaves the ROI (the two calibration
// points of eq. 8), and the per-scan-line evidence the GUI overlay draws.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/line_record.h"
#include "core/segmentation/line_estimator.h"
#include "core/segmentation/region_of_interest.h"

namespace uscal {

// Reason words of a rejected frame (the `reason` column of the lines CSV, docs/formats.md 2.2).
inline constexpr const char* kReasonNoImage = "no_image";            // empty or INVALID frame
inline constexpr const char* kReasonNoEdges = "no_edges";            // fewer than 2 edge points
inline constexpr const char* kReasonLowConsensus = "low_consensus";  // consensus < p * m
inline constexpr const char* kReasonOutsideRoi = "line_outside_roi"; // fitted line misses the ROI
inline constexpr const char* kReasonTooSteep = "too_steep";          // tilt > max_tilt_deg

struct ScanLineResult {
  int x = 0;                       // pixel column sampled
  std::vector<ColumnSpan> spans;   // where the column is inside the ROI (and the image)
  bool has_edge = false;
  double edge_y = 0;               // edge point (x, edge_y), pixels
  float strength = 0;              // s' at the edge, grey levels per pixel
  bool above_threshold = false;    // false: the fallback "largest local maximum"
  bool inlier = false;             // in the consensus set of the line
};

struct LineDetection {
  bool accepted = false;
  std::string reason;              // empty when accepted
  // The line: the least-squares refinement on the consensus set when accepted; the best
  // RANSAC line when rejected for low consensus (so the user sees what failed); none else.
  bool has_line = false;
  ImageLine line;
  Eigen::Vector2d end1 = Eigen::Vector2d::Zero();  // where the line leaves the ROI, smaller u
  Eigen::Vector2d end2 = Eigen::Vector2d::Zero();
  int num_edges = 0;               // scan lines with an edge point
  int consensus = 0;               // size of the best line's consensus set
  int m = 0;                       // scan lines whose ROI span that line crosses
  double tilt_deg = 0;             // the line's angle to the image's horizontal (when has_line)
  std::vector<ScanLineResult> scan_lines;

  // One line: "accepted: 40 edge points, consensus 38 of m 40, ends (225.00, 180.30)
  // (574.00, 150.20), tilt 4.9 deg".
  std::string BriefReport() const;
  // The brief line, then one line per scan line.
  std::string FullReport() const;
  LineRecord ToLineRecord(int frame) const;
};

}  // namespace uscal
