#pragma once
// Calibration precision, Prager 1998 eq. 9 and Table 4: how far a fixed point of the B-scan (the
// bottom-right corner (u_max, v_max)) moves relative to the position sensor between two
// calibrations, |Delta R x| = |probe_from_image_1 (u_max, v_max) - probe_from_image_2 (u_max,
// v_max)|, over all pairs of repeated calibrations (20 trials give 190 values).
#include <Eigen/Core>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct CalibrationPrecisionOptions {
  // The image point followed, in pixels. Default: the bottom-right pixel of a 640 x 480
  // image (the simulator's default size); pass (width - 1, height - 1) of the real images.
  Eigen::Vector2d corner{639, 479};

  bool IsValid(std::string* why) const;
};

struct CalibrationPrecisionReport {
  Eigen::Vector2d corner{0, 0};
  std::vector<Eigen::Vector3d> corner_in_probe;  // one per calibration, mm
  // |Delta R x| for the pairs (0,1), (0,2), ..., (1,2), ... in that order, mm.
  std::vector<double> distances_mm;
  SampleSummary summary;  // Table 4: count, mean, max (and the rest)

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Throws InputError when fewer than two calibrations are given.
CalibrationPrecisionReport EvaluateCalibrationPrecision(
    const std::vector<ProbeFromImage>& calibrations, const CalibrationPrecisionOptions& options);

// The values of all pairs i < j of `items`, in the order (0,1), (0,2), ..., (1,2), ...: the
// "all possible pairs" of Prager 1998 eq. 9-10.
template <typename T, typename Distance>
std::vector<double> AllPairDistances(const std::vector<T>& items, Distance distance) {
  std::vector<double> values;
  if (items.size() < 2) return values;
  values.reserve(items.size() * (items.size() - 1) / 2);
  for (size_t i = 0; i < items.size(); ++i) {
    for (size_t j = i + 1; j < items.size(); ++j) values.push_back(distance(items[i], items[j]));
  }
  return values;
}

}  // namespace uscal
