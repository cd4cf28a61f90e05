#pragma once
// `uscal pivot`: where a tracked tool's tip is (tip_in_tool) from poses rotated about a
// fixed point (pivot_in_tracker), with Detmer 1994's statistics of the scatter of the tip
// estimates around their mean: per-axis standard deviations and ranges, their vector sum
// (the "RMS location uncertainty"), and the correlations between the axes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/pivot_estimator.h"
#include "core/robust/ransac.h"

namespace uscal {

enum class PivotSolver { kAlgebraic, kIterative };
const char* PivotSolverName(PivotSolver solver);  // "algebraic", "iterative"

struct PivotOptions {
  PivotSolver solver = PivotSolver::kAlgebraic;
  bool use_ransac = false;
  // Inlier threshold in mm of tip scatter; Detmer 1994's tool scattered by 1.4 mm RMS.
  RansacOptions ransac = [] {
    RansacOptions r;
    r.max_error = 3.0;
    return r;
  }();
  int max_iterations = 10000;   // Detmer 1994's iteration (eq. 5-6)
  double tolerance_mm = 1e-9;   // stop when the tip moves less than this
  // Above this condition number of [R_i -I] (unit-free) the poses did not turn about two
  // different axes: the tip is undetermined along the axis of rotation.
  double max_condition = 1e3;
  bool IsValid(std::string* why) const;
};

struct PivotReport {
  PivotSolver solver = PivotSolver::kAlgebraic;
  Eigen::Vector3d tip_in_tool = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot_in_tracker = Eigen::Vector3d::Zero();
  double rms_mm = 0;  // RMS distance of the tip estimates from the pivot
  // Detmer 1994: scatter of R_i tip + t_i around the pivot, per tracker axis.
  Eigen::Vector3d standard_deviation_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d range_mm = Eigen::Vector3d::Zero();  // max - min deviation
  double rms_uncertainty_mm = 0;  // |standard_deviation_mm|, the vector sum
  Eigen::Vector3d correlation = Eigen::Vector3d::Zero();  // x-y, x-z, y-z
  double condition_number = 0;
  int iterations = 0;  // 1 for the algebraic solve
  int poses_used = 0;
  int poses_rejected = 0;
  std::vector<char> inlier_mask;
  std::vector<std::string> warnings;

  std::string BriefReport() const;
  std::string FullReport() const;
  std::string ToJson() const;  // tip_in_tool, pivot_in_tracker, rms_mm, and the statistics
};

// Throws InputError when a pose is not rigid, UnidentifiableError when fewer than 3 poses
// are given or they do not turn about two axes.
PivotReport CalibratePivot(const std::vector<Eigen::Matrix4d>& tracker_from_tool,
                           const PivotOptions& options, const std::string& source = "poses");

}  // namespace uscal
