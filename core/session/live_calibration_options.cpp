#include "core/session/live_calibration_options.h"

#include <cmath>

namespace uscal {

std::optional<LiveFeatures> LiveFeaturesOf(Phantom phantom) {
  switch (MethodOf(phantom)) {
    case CalibrationMethod::kPlane: return LiveFeatures::kLines;
    case CalibrationMethod::kWirePhantom: return LiveFeatures::kWireDots;
    case CalibrationMethod::kPointTarget: return LiveFeatures::kSuggestions;
    case CalibrationMethod::kPointer: return std::nullopt;
  }
  return std::nullopt;
}

const char* LiveFeaturesWord(LiveFeatures features) {
  switch (features) {
    case LiveFeatures::kLines: return "lines";
    case LiveFeatures::kWireDots: return "dots";
    case LiveFeatures::kSuggestions: return "confirmed";
  }
  return "";
}

CoverageNeeds LiveCoverageNeedsFor(Phantom phantom) {
  if (MethodOf(phantom) == CalibrationMethod::kPlane) return CoverageNeedsFor(phantom);
  // Point observations (wire dots, cross-wire points): `uscal calibrate`'s own limits, 20
  // degrees of each rotation and a quarter of the image in depth and across
  // (identifiability.h, MotionAdvice), which the simulated cross-wire scans pass well before
  // they are good enough (docs/live-calibration.md, "Wire phantoms"). With the phantom's
  // pose known the N-wire engine needs no rotation; the component then asks for none.
  CoverageNeeds needs;
  needs.tilt_deg = needs.rock_deg = needs.twist_deg = 20;
  needs.depth_fraction = needs.lateral_fraction = 0.25;
  return needs;
}

LiveCalibrationOptions LiveCalibrationOptions::For(Phantom phantom) {
  LiveCalibrationOptions options;
  options.phantom = phantom;
  options.needs = LiveCoverageNeedsFor(phantom);
  if (LiveFeaturesOf(phantom) == LiveFeatures::kSuggestions) {
    options.calibration.use_ransac = true;
    options.calibration.ransac.max_error = DefaultRansacThreshold(MethodOf(phantom));
  }
  return options;
}

LiveFeatures LiveCalibrationOptions::features() const {
  return LiveFeaturesOf(phantom).value_or(LiveFeatures::kLines);
}

bool LiveCalibrationOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  const std::optional<LiveFeatures> kind = LiveFeaturesOf(phantom);
  if (!kind) {
    return fail(std::string("live calibration takes the plane phantoms (single-wall, "
                            "cambridge), wire phantoms with N patterns and the cross-wire; ") +
                PhantomName(phantom) + " frames are recorded, then calibrated (uscal calibrate)");
  }
  if (*kind == LiveFeatures::kWireDots && (!wire_setup || wire_setup->phantom.patterns.empty())) {
    return fail(std::string("the ") + PhantomName(phantom) +
                " phantom is segmented live by its N patterns: give a definition with "
                "\"patterns\" (--phantom-def) or a PLUS configuration (--config)");
  }
  if (!detector.roi.boundary().empty()) {
    std::string detector_why;
    if (!detector.IsValid(&detector_why)) return fail("line detector: " + detector_why);
  }
  std::string point_why;
  if (*kind == LiveFeatures::kSuggestions && !point_detector.IsValid(&point_why)) {
    return fail("point-target detector: " + point_why);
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
  engine.method = MethodOf(phantom);
  if (!engine.IsValid(&calibration_why)) return fail("calibration: " + calibration_why);
  return true;
}

}  // namespace uscal
