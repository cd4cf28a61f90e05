#include "core/session/live_calibration_options.h"

#include <cmath>

namespace uscal {

bool LiveCalibrationOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (MethodOf(phantom) != CalibrationMethod::kPlane) {
    return fail(std::string("live calibration segments the plane phantoms (single-wall, "
                            "cambridge); ") + PhantomName(phantom) +
                " frames are recorded, then segmented and calibrated (uscal calibrate)");
  }
  if (!detector.roi.boundary().empty()) {
    std::string detector_why;
    if (!detector.IsValid(&detector_why)) return fail("line detector: " + detector_why);
  }
  if (solve_every_frames < 1) return fail("solve every: at least 1 frame");
  if (!(solve_every_s > 0) || !std::isfinite(solve_every_s)) {
    return fail("solve every: a positive number of seconds");
  }
  if (!(target_mm > 0) || !std::isfinite(target_mm)) return fail("target: a positive mm");
  if (!(max_condition > 1) || !std::isfinite(max_condition)) {
    return fail("condition limit: a number above 1");
  }
  for (const double need : {needs.tilt_deg, needs.rock_deg, needs.twist_deg,
                            needs.depth_fraction, needs.lateral_fraction}) {
    if (!(need >= 0) || !std::isfinite(need)) return fail("coverage needs: numbers >= 0");
  }
  std::string calibration_why;
  CalibrationOptions engine = calibration;
  engine.method = CalibrationMethod::kPlane;
  if (!engine.IsValid(&calibration_why)) return fail("calibration: " + calibration_why);
  return true;
}

}  // namespace uscal
