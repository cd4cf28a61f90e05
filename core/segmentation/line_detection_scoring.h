#pragma once
// How far detected lines are from the true ones (issue "line detection", Must show):
// the two ends the detector reports where the line leaves the ROI (the calibration points
// of Prager 1998, eq. 8) against the true line at the same u, and the mean signed offset in
// bins of an angle (the beam-thickness bias of Prager 1998, Fig. 5, against the angle of
// incidence). Sign: detected v minus true v, so negative is toward the probe face (v = 0).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/segmentation/line_detection.h"

namespace uscal {

struct LineEndOffsets {
  double end1_px = 0;  // at end1's u
  double end2_px = 0;  // at end2's u
  double MaxAbs() const;
};

// The signed vertical offsets of an accepted detection's ends from the true line through
// true_a and true_b (two distinct points, e.g. where the true line leaves the image);
// nullopt when the detection is not accepted or the true line is vertical.
std::optional<LineEndOffsets> ScoreLineEnds(const LineDetection& detection,
                                            const Eigen::Vector2d& true_a,
                                            const Eigen::Vector2d& true_b);

struct AngleBin {
  double from_deg = 0, to_deg = 0;  // [from, to)
  int count = 0;
  double mean_offset_px = 0;        // mean of the offsets whose angle falls in the bin
};

// Offsets (pixels) grouped by their angle (degrees, >= 0) in bins of bin_deg from 0; bins
// with no offset are left out. angles_deg and offsets_px have the same size.
std::vector<AngleBin> BinOffsetsByAngle(const std::vector<double>& angles_deg,
                                        const std::vector<double>& offsets_px, double bin_deg);

// A Markdown table: angle, frames, mean signed offset in pixels and in mm (mm_per_pixel).
std::string AngleBinTable(const std::vector<AngleBin>& bins, double mm_per_pixel);

}  // namespace uscal
