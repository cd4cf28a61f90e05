#pragma once
// The settings of Prager's line detector (Prager 1998, Appendix): the ROI and the paper's five
// parameters n, sigma, T, d and p, plus one acceptance limit of ours, the steepest line. The
// paper notes that "the algorithm is not particularly sensitive" to them; the defaults work
// unchanged on the simulator's Cambridge and single-wall images and on the real water-tank
// recording (docs/line-detection.md says why each value was chosen; line_detector_test pins
// them).
#include <string>

#include "core/segmentation/region_of_interest.h"

namespace uscal {

struct LineDetectorOptions {
  // Where the ultrasound data is; must be set (the default ROI is empty, hence invalid).
  RegionOfInterest roi;
  // n: vertical scan lines at regular intervals across the ROI. 40 gives 780 pairs for the
  // exhaustive RANSAC and enough redundancy to outvote a few outliers.
  int num_scan_lines = 40;
  // sigma: width of the Gaussian whose derivative is the edge filter, pixels. Wide enough to
  // average out speckle along the scan line, narrow enough not to merge the wall echo with
  // its reverberation.
  double sigma = 2.0;
  // T: threshold on s' (the smoothed slope), grey levels per pixel. The first local maximum
  // of s' above T is the edge.
  double threshold = 6.0;
  // d: a point is in a line's consensus set when it is at most d pixels above or below it.
  double distance = 2.0;
  // p: the line is accepted when its consensus is at least p times m, the number of scan
  // lines whose span inside the ROI the line crosses.
  double fraction = 0.6;
  // Beyond the paper: a line tilted in the image by more than this (degrees from the image's
  // horizontal, in pixels) is rejected as too steep. The beam's lateral width blurs a tilted
  // line along the scan lines by sigma_lateral * tan(tilt); log compression lifts the blur's
  // weak leading part, so the edge points move toward the probe by about 0.8 sigma_lateral
  // tan(tilt), the in-plane twin of the beam-thickness bias of Prager 1998, Fig. 5. On a 7 MHz
  // probe with 0.083 mm pixels that is a pixel at about 30 degrees (docs/line-detection.md).
  // The default keeps every line, as the paper does: on simulated Cambridge scans a 30 degree
  // limit removes half the frames and makes the calibration worse, not better (same page).
  double max_tilt_deg = 90.0;

  bool IsValid(std::string* why) const;
};

}  // namespace uscal
