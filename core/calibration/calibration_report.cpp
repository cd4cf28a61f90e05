#include "core/calibration/calibration_report.h"

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <cstdarg>
#include <cstdio>

#include "core/geometry/fixed_angles.h"
#include "core/util/json_number.h"

namespace uscal {
namespace {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

const char* EquationText(CalibrationMethod method) {
  switch (method) {
    case CalibrationMethod::kPointTarget: return "point target, Prager et al. 1998 eq. 3";
    case CalibrationMethod::kPointer: return "calibrated pointer, Yaniv et al. 2011 B.1";
    case CalibrationMethod::kWirePhantom: return "wire phantom, Prager et al. 1998 eq. 7";
    case CalibrationMethod::kPlane: return "plane, Prager et al. 1998 eq. 8";
  }
  return "?";
}

std::string PhantomText(const CalibrationReport& r) {
  const std::string reference = r.reference_is_phantom_sensor ? "the phantom's sensor" : "Tracker";
  const Eigen::Matrix3d rotation = r.phantom_from_reference.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = r.phantom_from_reference.topRightCorner<3, 1>();
  switch (r.equations) {
    case CalibrationMethod::kPointTarget: {
      const Eigen::Vector3d target = -rotation.transpose() * translation;
      return Format("Target in %s: (%.3f, %.3f, %.3f) mm +- (%.3f, %.3f, %.3f)\n", reference.c_str(),
                    target.x(), target.y(), target.z(), r.phantom_parameter_std[0],
                    r.phantom_parameter_std[1], r.phantom_parameter_std[2]);
    }
    case CalibrationMethod::kPlane: {
      const Eigen::Vector3d normal = rotation.row(2).transpose();
      return Format("Plane in %s: normal (%.5f, %.5f, %.5f), n.p + %.3f = 0 (mm)\n", reference.c_str(),
                    normal.x(), normal.y(), normal.z(), translation.z());
    }
    case CalibrationMethod::kWirePhantom: {
      if (!r.has_phantom_pose) return "Phantom pose: given for every point (PhantomToTracker)\n";
      const Eigen::Matrix4d reference_from_phantom = r.phantom_from_reference.inverse();
      std::string text = reference + "_from_phantom (mm):\n";
      for (int row = 0; row < 3; ++row) {
        text += Format("  [ %10.6f %10.6f %10.6f | %10.3f ]\n", reference_from_phantom(row, 0),
                       reference_from_phantom(row, 1), reference_from_phantom(row, 2),
                       reference_from_phantom(row, 3));
      }
      return text;
    }
    case CalibrationMethod::kPointer: return "";
  }
  return "";
}

}  // namespace

int CalibrationReport::num_inliers() const {
  int count = 0;
  for (char inlier : inlier_mask) count += inlier ? 1 : 0;
  return count;
}

std::string CalibrationReport::BriefReport() const {
  return Format("%s (%s): sx %.5f sy %.5f mm/pixel, RMS %.3f mm, corner precision %.3f mm, "
                "scaled condition %.3g, %d of %zu observations used",
                method.c_str(), SolverName(solver), canonical.sx, canonical.sy, rms_mm,
                corner_precision_mm, condition_numbers.scaled, num_inliers(), inlier_mask.size());
}

std::string CalibrationReport::FullReport() const {
  std::string text = Format("Calibration: %s (%s), solver %s\n", method.c_str(), EquationText(equations),
                            SolverName(solver));
  text += "Canonical parameters (Prager et al. 1998 eq. 1-2, canonical form), +- one standard "
          "deviation:\n";
  text += Format("  sx    = %12.6f +- %.6f mm/pixel\n", canonical.sx, parameter_std.sx);
  text += Format("  sy    = %12.6f +- %.6f mm/pixel\n", canonical.sy, parameter_std.sy);
  text += Format("  x     = %12.4f +- %.4f mm\n", canonical.x, parameter_std.x);
  text += Format("  y     = %12.4f +- %.4f mm\n", canonical.y, parameter_std.y);
  text += Format("  z     = %12.4f +- %.4f mm\n", canonical.z, parameter_std.z);
  text += Format("  alpha = %12.4f +- %.4f degrees\n", Degrees(canonical.angles.alpha), Degrees(parameter_std.angles.alpha));
  text += Format("  beta  = %12.4f +- %.4f degrees\n", Degrees(canonical.angles.beta), Degrees(parameter_std.angles.beta));
  text += Format("  gamma = %12.4f +- %.4f degrees\n", Degrees(canonical.angles.gamma), Degrees(parameter_std.angles.gamma));
  text += probe_from_image.MatrixText();
  text += PhantomText(*this);
  if (near_edge_echo) {
    text += Format("Wall echo from the beam's near edge (Prager et al. 1998, Fig. 5): effective "
                   "elevational half-width %.3f +- %.3f mm\n",
                   echo_half_width_mm, echo_half_width_std_mm);
  }
  text += Format("RMS residual: %.4f mm (%d equations)\n", rms_mm, num_equations);
  text += Format("Iterations: %d%s\n", iterations, converged ? "" : " (not converged)");
  if (reclassification_rounds > 0) {
    text += Format("Consensus set reclassified at the refined solution: %d time(s), %d further iterations\n",
                   reclassification_rounds, reclassification_iterations);
  }
  text += Format("Condition numbers (Prager et al. 1998, Table 7): all parameters %.3g, "
                 "identifiable %.3g, "
                 "identifiable and scaled %.3g\n",
                 condition_numbers.all, condition_numbers.identifiable, condition_numbers.scaled);
  text += Format("Predicted precision of the image corner (%.0f, %.0f) in Probe: %.3f mm\n", corner.x(),
                 corner.y(), corner_precision_mm);
  text += Format("Inliers: %d of %zu observations; frames used %d, rejected %d\n", num_inliers(),
                 inlier_mask.size(), frames_used, frames_rejected);
  if (warnings.empty()) text += "Warnings: none\n";
  for (const std::string& w : warnings) text += "Warning: " + w + "\n";
  return text;
}

std::string CalibrationReport::ToJson() const {
  nlohmann::json j;
  j["method"] = method;
  j["equations"] = MethodName(equations);
  j["solver"] = SolverName(solver);
  const Eigen::Matrix4d m = probe_from_image.Matrix4();
  std::vector<double> matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix.push_back(m(r, c));
  }
  j["probe_from_image"] = matrix;
  j["sx"] = canonical.sx;
  j["sy"] = canonical.sy;
  j["x"] = canonical.x;
  j["y"] = canonical.y;
  j["z"] = canonical.z;
  j["alpha"] = Degrees(canonical.angles.alpha);
  j["beta"] = Degrees(canonical.angles.beta);
  j["gamma"] = Degrees(canonical.angles.gamma);
  j["parameter_std"] = {{"sx", parameter_std.sx}, {"sy", parameter_std.sy}, {"x", parameter_std.x},
                        {"y", parameter_std.y}, {"z", parameter_std.z},
                        {"alpha", Degrees(parameter_std.angles.alpha)},
                        {"beta", Degrees(parameter_std.angles.beta)},
                        {"gamma", Degrees(parameter_std.angles.gamma)}};
  if (near_edge_echo) {
    j["near_edge_echo"] = {{"half_width_mm", echo_half_width_mm},
                           {"half_width_std_mm", echo_half_width_std_mm}};
  }
  j["rms_mm"] = rms_mm;
  j["iterations"] = iterations;
  j["reclassification_rounds"] = reclassification_rounds;
  j["reclassification_iterations"] = reclassification_iterations;
  j["condition_numbers"] = {{"all", NumberOrInf(condition_numbers.all)},
                            {"identifiable", NumberOrInf(condition_numbers.identifiable)},
                            {"scaled", NumberOrInf(condition_numbers.scaled)}};
  j["frames_used"] = frames_used;
  j["frames_rejected"] = frames_rejected;
  j["corner_precision_mm"] = corner_precision_mm;
  j["corner"] = {corner.x(), corner.y()};
  j["inliers"] = num_inliers();
  j["observations"] = inlier_mask.size();
  j["warnings"] = warnings;
  return j.dump(2) + "\n";
}

}  // namespace uscal
