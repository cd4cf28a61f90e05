#include "core/evaluation/point_cloud_statistics.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/evaluation/sample_statistics.h"

namespace uscal {

PointCloudReport AnalysePointCloud(const std::vector<Eigen::Vector3d>& points) {
  PointCloudReport report;
  report.count = static_cast<int64_t>(points.size());
  if (points.empty()) return report;
  std::array<std::vector<double>, 3> axes;
  for (const Eigen::Vector3d& p : points) {
    for (int k = 0; k < 3; ++k) axes[k].push_back(p[k]);
  }
  for (int k = 0; k < 3; ++k) {
    const SampleSummary s = Summarize(axes[k]);
    report.mean[k] = s.mean;
    report.std_dev[k] = s.std_dev;
    report.range[k] = s.max - s.min;  // max deviation minus min deviation from the mean
    report.normality[k] = TestNormality(axes[k]);
  }
  report.rms_location_uncertainty = report.std_dev.norm();
  report.correlation_xy = Correlation(axes[0], axes[1]);
  report.correlation_xz = Correlation(axes[0], axes[2]);
  report.correlation_yz = Correlation(axes[1], axes[2]);
  return report;
}

std::string PointCloudReport::FullReport() const {
  char buffer[256];
  std::string text;
  std::snprintf(buffer, sizeof(buffer), "  points: %lld\n", static_cast<long long>(count));
  text += buffer;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::snprintf(buffer, sizeof(buffer),
                  "  %s: mean %.2f mm, st. dev. %.2f mm, range %.2f mm, KS D = %.3f (%s)\n",
                  names[k], mean[k], std_dev[k], range[k], normality[k].statistic,
                  !normality[k].applicable          ? "too few points for the normality test"
                  : normality[k].ConsistentWithNormal() ? "consistent with normal"
                                                        : "not normal at 5%");
    text += buffer;
  }
  std::snprintf(buffer, sizeof(buffer),
                "  RMS location uncertainty: %.2f mm; correlations x-y %.2f, x-z %.2f, "
                "y-z %.2f\n",
                rms_location_uncertainty, correlation_xy, correlation_xz, correlation_yz);
  text += buffer;
  return text;
}

nlohmann::json PointCloudReport::ToJson() const {
  nlohmann::json normality_json = nlohmann::json::array();
  for (const NormalityTestReport& n : normality) normality_json.push_back(n.ToJson());
  return {{"count", count},
          {"mean", {mean.x(), mean.y(), mean.z()}},
          {"std_dev", {std_dev.x(), std_dev.y(), std_dev.z()}},
          {"range", {range.x(), range.y(), range.z()}},
          {"rms_location_uncertainty_mm", rms_location_uncertainty},
          {"correlation_xy", correlation_xy},
          {"correlation_xz", correlation_xz},
          {"correlation_yz", correlation_yz},
          {"normality_xyz", normality_json}};
}

}  // namespace uscal
