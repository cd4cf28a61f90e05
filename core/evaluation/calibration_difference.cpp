#include "core/evaluation/calibration_difference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/util/errors.h"

namespace uscal {
namespace {

constexpr int kMedianBins = 1 << 16;

// The difference of two calibrations is again affine in (u, v): d(u, v) = |D (u, v, 1)|.
struct AffineDifference {
  Eigen::Vector3d du, dv, d0;
  double At(double u, double v) const { return (du * u + dv * v + d0).norm(); }
};

AffineDifference Difference(const ProbeFromImage& a, const ProbeFromImage& b) {
  const Matrix34 d = a.Affine() - b.Affine();
  return {d.col(0), d.col(1), d.col(3)};
}

// The distribution of the distances in 2^16 bins up to the maximum, with the smallest and
// largest value seen in each bin: a value at a given rank is then exact when its bin holds a
// single distinct value, else interpolated between the bin's actual extremes (error below
// max / 2^16), without storing the tens of millions of distances.
class FineDistribution {
 public:
  explicit FineDistribution(double max_value)
      : histogram_(Histogram::WithRange(0, max_value > 0 ? max_value : 1.0, kMedianBins)),
        bin_min_(kMedianBins, 0),
        bin_max_(kMedianBins, 0) {}

  void Add(double value) {
    const auto bin = static_cast<size_t>(std::clamp(
        static_cast<int64_t>(std::floor(value / histogram_.bin_width)), int64_t{0},
        int64_t{kMedianBins - 1}));
    const int64_t count = histogram_.counts[bin]++;
    bin_min_[bin] = count == 0 ? value : std::min(bin_min_[bin], value);
    bin_max_[bin] = count == 0 ? value : std::max(bin_max_[bin], value);
  }

  // The value of 0-based rank `rank` in the sorted sample.
  double ValueAtRank(int64_t rank) const {
    int64_t before = 0;
    for (size_t bin = 0; bin < histogram_.counts.size(); ++bin) {
      const int64_t count = histogram_.counts[bin];
      if (rank < before + count) {
        if (count == 1) return bin_min_[bin];
        const double fraction =
            static_cast<double>(rank - before) / static_cast<double>(count - 1);
        return bin_min_[bin] + fraction * (bin_max_[bin] - bin_min_[bin]);
      }
      before += count;
    }
    return histogram_.hi();
  }

  double Median(int64_t n) const {
    return 0.5 * (ValueAtRank((n - 1) / 2) + ValueAtRank(n / 2));
  }

  // The same counts in `bins` coarse bins over the same range (for the report's plot).
  Histogram Rebinned(int bins) const {
    Histogram coarse = Histogram::WithRange(0, histogram_.hi(), bins);
    for (size_t bin = 0; bin < histogram_.counts.size(); ++bin) {
      if (histogram_.counts[bin] > 0) {
        coarse.Add(0.5 * (bin_min_[bin] + bin_max_[bin]), histogram_.counts[bin]);
      }
    }
    return coarse;
  }

 private:
  Histogram histogram_;
  std::vector<double> bin_min_, bin_max_;
};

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
  FineDistribution fine(max_distance);
  CalibrationDifferenceReport report;
  double sum = 0, sum_squares = 0, min_distance = max_distance;
  for (const AffineDifference& d : differences) {
    for (int v = 0; v < options.height; ++v) {
      const Eigen::Vector3d row = d.dv * v + d.d0;
      for (int u = 0; u < options.width; ++u) {
        const double distance = (d.du * u + row).norm();
        sum += distance;
        sum_squares += distance * distance;
        min_distance = std::min(min_distance, distance);
        fine.Add(distance);
      }
    }
  }
  report.histogram = fine.Rebinned(options.histogram_bins);
  const auto n = static_cast<int64_t>(differences.size()) * options.width * options.height;
  const double count = static_cast<double>(n);
  SampleSummary& s = report.summary;
  s.count = n;
  s.mean = sum / count;
  s.rms = std::sqrt(sum_squares / count);
  s.std_dev = n > 1 ? std::sqrt(std::max(0.0, (sum_squares - count * s.mean * s.mean) / (count - 1)))
                    : 0.0;
  s.min = min_distance;
  s.max = max_distance;
  s.median = fine.Median(n);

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
