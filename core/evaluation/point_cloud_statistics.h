#pragma once
// Detmer 1994's description of a cloud of reconstructions of one fixed point (Tables 1-2,
// Fig. 9, 11): per-axis standard deviation and range around the mean, the RMS location
// uncertainty (the vector sum of the three standard deviations), the correlations of the
// x, y and z scatter, and a Kolmogorov-Smirnov test that each axis is normal.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/evaluation/normality_test.h"

namespace uscal {

struct PointCloudReport {
  int64_t count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_dev = Eigen::Vector3d::Zero();  // sigma_{n-1} per axis
  // "The range was calculated as the difference between the maximum and minimum deviations
  // from the mean" (Detmer 1994, Table 2).
  Eigen::Vector3d range = Eigen::Vector3d::Zero();
  double rms_location_uncertainty = 0;  // sqrt(std_x^2 + std_y^2 + std_z^2)
  double correlation_xy = 0, correlation_xz = 0, correlation_yz = 0;
  std::array<NormalityTestReport, 3> normality;  // x, y, z deviations from the mean

  // Lines in the layout of Detmer 1994 Table 2 (mm).
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

PointCloudReport AnalysePointCloud(const std::vector<Eigen::Vector3d>& points);

}  // namespace uscal
