#pragma once
// Operator variability, Yaniv 2011 section 3: "the distance between corresponding image points
// transformed to the DRF coordinate system attached to the US. We use all image points."
// Every pixel (u, v) of a width x height image is mapped into the Probe frame by two
// calibrations and the distance taken; with more than two calibrations every pair is pooled
// (Yaniv 2011 pools its three operators). Reported as Yaniv 2011 does: median, standard
// deviation, histogram; plus a coarse map of where in the image the calibrations disagree.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct CalibrationDifferenceOptions {
  int width = 640;   // pixels of the images the calibrations are for
  int height = 480;
  int histogram_bins = 40;
  int map_columns = 32;  // resolution of the error map (grid nodes across the image)
  int map_rows = 24;

  bool IsValid(std::string* why) const;
};

// Values on a regular grid of image points, row-major: value(r, c) is at
// (u, v) = (c * (width - 1) / (columns - 1), r * (height - 1) / (rows - 1)).
struct ImageErrorMap {
  int width = 0, height = 0;
  int columns = 0, rows = 0;
  std::vector<double> values;

  double at(int row, int column) const {
    return values[static_cast<size_t>(row) * static_cast<size_t>(columns) +
                  static_cast<size_t>(column)];
  }
};

struct CalibrationDifferenceReport {
  int width = 0, height = 0;
  int calibrations = 0;
  int64_t pairs = 0;
  // Over all pixels of all pairs, streamed (streaming_summary.h): the median is exact when
  // the middle values share a bin with no other distinct value, else within max / 65536; the
  // other figures are exact.
  SampleSummary summary;
  Histogram histogram;
  ImageErrorMap mean_map;  // mean over the pairs of the distance at each grid node, mm

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Throws InputError when fewer than two calibrations are given.
CalibrationDifferenceReport EvaluateCalibrationDifference(
    const std::vector<ProbeFromImage>& calibrations, const CalibrationDifferenceOptions& options);

}  // namespace uscal
