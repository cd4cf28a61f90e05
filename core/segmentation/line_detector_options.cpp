#include "core/segmentation/line_detector_options.h"

#include <cmath>

namespace uscal {

bool LineDetectorOptions::IsValid(std::string* why) const {
  std::string roi_why;
  if (!roi.IsValid(&roi_why)) return *why = "roi: " + roi_why, false;
  if (num_scan_lines < 2) return *why = "n (scan lines) must be >= 2", false;
  // One scan line per pixel column at most: more would sample some columns twice.
  const double roi_columns = std::floor(roi.max_corner().x()) - std::ceil(roi.min_corner().x()) + 1;
  if (num_scan_lines > roi_columns) {
    return *why = "n (scan lines) must not exceed the ROI's width in pixels", false;
  }
  if (!(sigma >= 0.5 && sigma <= 50)) return *why = "sigma must be in [0.5, 50] pixels", false;
  if (!(threshold >= 0 && std::isfinite(threshold))) return *why = "threshold T must be >= 0", false;
  if (!(distance > 0 && std::isfinite(distance))) return *why = "distance d must be > 0", false;
  if (!(fraction > 0 && fraction <= 1)) return *why = "fraction p must be in (0, 1]", false;
  if (!(max_tilt_deg > 0 && max_tilt_deg <= 90)) return *why = "max tilt must be in (0, 90] degrees", false;
  return true;
}

}  // namespace uscal
