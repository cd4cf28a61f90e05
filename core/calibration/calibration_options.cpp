#include "core/calibration/calibration_options.h"

namespace uscal {

const char* MethodName(CalibrationMethod method) {
  switch (method) {
    case CalibrationMethod::kPointTarget: return "point-target";
    case CalibrationMethod::kPointer: return "pointer";
    case CalibrationMethod::kWirePhantom: return "wire";
    case CalibrationMethod::kPlane: return "plane";
  }
  return "?";
}

const char* SolverName(CalibrationSolver solver) {
  switch (solver) {
    case CalibrationSolver::kLevenbergMarquardt: return "lm";
    case CalibrationSolver::kClosedForm: return "closed-form";
    case CalibrationSolver::kDetmer: return "detmer";
  }
  return "?";
}

std::optional<CalibrationSolver> ParseSolver(const std::string& text) {
  for (CalibrationSolver s : {CalibrationSolver::kLevenbergMarquardt, CalibrationSolver::kClosedForm,
                              CalibrationSolver::kDetmer}) {
    if (text == SolverName(s)) return s;
  }
  return std::nullopt;
}

RansacOptions DefaultCalibrationRansacOptions() {
  RansacOptions options;
  options.max_error = 4.0;
  options.confidence = 0.999;
  options.max_trials = 5000;
  return options;
}

double DefaultRansacThreshold(CalibrationMethod method) {
  switch (method) {
    case CalibrationMethod::kPointTarget:
    case CalibrationMethod::kPointer: return 4.0;
    case CalibrationMethod::kWirePhantom: return 3.0;
    case CalibrationMethod::kPlane: return 2.0;
  }
  return 4.0;
}

bool CalibrationOptions::IsValid(std::string* why) const {
  if (use_ransac && !ransac.IsValid(why)) return *why = "ransac: " + *why, false;
  if (image_width < 0 || image_height < 0) return *why = "image size must be >= 0", false;
  if (max_iterations < 1) return *why = "max_iterations must be >= 1", false;
  if (detmer_max_iterations < 1) return *why = "detmer_max_iterations must be >= 1", false;
  if (!(max_scaled_condition > 1)) return *why = "max_scaled_condition must be > 1", false;
  if (!(warn_scaled_condition > 1)) return *why = "warn_scaled_condition must be > 1", false;
  if (solver == CalibrationSolver::kDetmer && method != CalibrationMethod::kPointTarget) {
    return *why = "the detmer solver is for the point target (cross-wire) only", false;
  }
  return true;
}

}  // namespace uscal
