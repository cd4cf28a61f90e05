#include "core/evaluation/calibration_precision.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/util/errors.h"

namespace uscal {

bool CalibrationPrecisionOptions::IsValid(std::string* why) const {
  if (!std::isfinite(corner.x()) || !std::isfinite(corner.y()) || corner.x() < 0 ||
      corner.y() < 0) {
    *why = "corner must be a pixel position (u, v) with u, v >= 0";
    return false;
  }
  return true;
}

CalibrationPrecisionReport EvaluateCalibrationPrecision(
    const std::vector<ProbeFromImage>& calibrations, const CalibrationPrecisionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("calibration precision: " + why);
  if (calibrations.size() < 2) {
    throw InputError("calibration precision needs at least two calibrations (got " +
                     std::to_string(calibrations.size()) + ")");
  }
  CalibrationPrecisionReport report;
  report.corner = options.corner;
  for (const ProbeFromImage& c : calibrations) {
    report.corner_in_probe.push_back(c.PointInProbe(options.corner.x(), options.corner.y()));
  }
  report.distances_mm = AllPairDistances(
      report.corner_in_probe,
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); });
  report.summary = Summarize(report.distances_mm);
  return report;
}

std::string CalibrationPrecisionReport::BriefReport() const {
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer),
                "calibration precision |Delta R x| at (u, v) = (%.0f, %.0f): %lld pairs, "
                "mean %.2f mm, max %.2f mm\n",
                corner.x(), corner.y(), static_cast<long long>(summary.count), summary.mean,
                summary.max);
  return buffer;
}

std::string CalibrationPrecisionReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer),
                "  (Prager et al. 1998 eq. 9, Table 4) calibrations: %zu; std %.2f mm, "
                "min %.2f mm, "
                "median %.2f mm\n",
                corner_in_probe.size(), summary.std_dev, summary.min, summary.median);
  text += buffer;
  for (size_t i = 0; i < corner_in_probe.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "  calibration %zu: corner_in_probe = (%.3f, %.3f, %.3f) mm\n",
                  i + 1, corner_in_probe[i].x(), corner_in_probe[i].y(), corner_in_probe[i].z());
    text += buffer;
  }
  return text;
}

nlohmann::json CalibrationPrecisionReport::ToJson() const {
  nlohmann::json corners = nlohmann::json::array();
  for (const Eigen::Vector3d& c : corner_in_probe) corners.push_back({c.x(), c.y(), c.z()});
  return {{"measure", "calibration_precision"},
          {"corner_uv", {corner.x(), corner.y()}},
          {"corner_in_probe_mm", corners},
          {"distances_mm", distances_mm},
          {"summary", summary.ToJson()}};
}

}  // namespace uscal
