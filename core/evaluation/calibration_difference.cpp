#include "core/evaluation/calibration_difference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/evaluation/streaming_summary.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// The difference of two calibrations is again affine in (u, v): d(u, v) = |D (u, v, 1)|.
struct AffineDifference {
  Eigen::Vector3d du, dv, d0;
  double At(double u, double v) const { return (du * u + dv * v + d0).norm(); }
};

AffineDifference Difference(const ProbeFromImage& a, const ProbeFromImage& b) {
  const Matrix34 d = a.Affine() - b.Affine();
  return {d.col(0), d.col(1), d.col(3)};
}

}  // namespace

bool CalibrationDifferenceOptions::IsValid(std::string* why) const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    *why = "image size must be 1 to 16384 pixels each way";
    return false;
  }
  if (histogram_bins < 1 || histogram_bins > 1000) {
    *why = "histogram_bins must be 1 to 1000";
    return false;
  }
  if (map_columns < 2 || map_rows < 2 || map_columns > 1024 || map_rows > 1024) {
    *why = "map size must be 2 to 1024 nodes each way";
    return false;
  }
  return true;
}

CalibrationDifferenceReport EvaluateCalibrationDifference(
    const std::vector<ProbeFromImage>& calibrations,
    const CalibrationDifferenceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("calibration difference: " + why);
  if (calibrations.size() < 2) {
    throw InputError("calibration difference needs at least two calibrations (got " +
                     std::to_string(calibrations.size()) + ")");
  }
  std::vector<AffineDifference> differences;
  for (size_t i = 0; i < calibrations.size(); ++i) {
    for (size_t j = i + 1; j < calibrations.size(); ++j) {
      differences.push_back(Difference(calibrations[i], calibrations[j]));
    }
  }
  const double u_max = options.width - 1;
  const double v_max = options.height - 1;
  // |D p| is convex in p, so its maximum over the image is at one of the four corners; that
  // fixes the histograms' range before the single pass over the pixels.
  double max_distance = 0;
  for (const AffineDifference& d : differences) {
    max_distance = std::max({max_distance, d.At(0, 0), d.At(u_max, 0), d.At(0, v_max),
                             d.At(u_max, v_max)});
  }
  StreamingSummary distances(max_distance);
  CalibrationDifferenceReport report;
  for (const AffineDifference& d : differences) {
    for (int v = 0; v < options.height; ++v) {
      const Eigen::Vector3d row = d.dv * v + d.d0;
      for (int u = 0; u < options.width; ++u) distances.Add((d.du * u + row).norm());
    }
  }
  report.histogram = distances.Rebinned(options.histogram_bins);
  report.summary = distances.Summary();

  report.width = options.width;
  report.height = options.height;
  report.calibrations = static_cast<int>(calibrations.size());
  report.pairs = static_cast<int64_t>(differences.size());
  ImageErrorMap& map = report.mean_map;
  map.width = options.width;
  map.height = options.height;
  map.columns = options.map_columns;
  map.rows = options.map_rows;
  for (int r = 0; r < map.rows; ++r) {
    const double v = v_max * r / (map.rows - 1);
    for (int c = 0; c < map.columns; ++c) {
      const double u = u_max * c / (map.columns - 1);
      double mean = 0;
      for (const AffineDifference& d : differences) mean += d.At(u, v);
      map.values.push_back(mean / static_cast<double>(differences.size()));
    }
  }
  return report;
}

std::string CalibrationDifferenceReport::BriefReport() const {
  char buffer[240];
  std::snprintf(buffer, sizeof(buffer),
                "calibration difference (all %d x %d image points, %lld pairs): median %.2f mm, "
                "std %.2f mm, mean %.2f mm, max %.2f mm\n",
                width, height, static_cast<long long>(pairs), summary.median, summary.std_dev,
                summary.mean, summary.max);
  return buffer;
}

std::string CalibrationDifferenceReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "  (Yaniv et al. 2011, operator variability) min %.2f mm, RMS %.2f mm\n",
                summary.min, summary.rms);
  text += buffer;
  text += "  histogram (mm: image points; empty bins left out):\n";
  for (size_t i = 0; i < histogram.counts.size(); ++i) {
    if (histogram.counts[i] == 0) continue;
    std::snprintf(buffer, sizeof(buffer), "    %7.3f - %7.3f: %lld\n",
                  histogram.lo + histogram.bin_width * static_cast<double>(i),
                  histogram.lo + histogram.bin_width * static_cast<double>(i + 1),
                  static_cast<long long>(histogram.counts[i]));
    text += buffer;
  }
  return text;
}

nlohmann::json CalibrationDifferenceReport::ToJson() const {
  return {{"measure", "calibration_difference"},
          {"image_size", {width, height}},
          {"calibrations", calibrations},
          {"pairs", pairs},
          {"summary", summary.ToJson()},
          {"histogram", histogram.ToJson()},
          {"mean_map", {{"columns", mean_map.columns},
                        {"rows", mean_map.rows},
                        {"values_mm", mean_map.values}}}};
}

}  // namespace uscal
