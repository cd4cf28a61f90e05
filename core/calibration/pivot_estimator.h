#pragma once
// Pivot calibration: a tool rotated about a fixed point (Detmer 1994's bead experiment, App.
// eq. 1-6: P = R_p + R_o A). Every pose satisfies R_i tip_in_tool + t_i = pivot_in_tracker.
// Algebraic one-step: [R_i  -I] (tip, pivot) = -t_i, least squares (>= 3 poses).
// Iterative (Detmer 1994, eq. 5-6): alternately pivot = mean of the estimates R_i tip + t_i, and
// tip = (R_o^T R_o)^-1 R_o^T (pivot - R_p), until the total squared error stops falling.
#include <Eigen/Core>
#include <vector>

namespace uscal {

struct PivotModel {
  Eigen::Vector3d tip_in_tool = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot_in_tracker = Eigen::Vector3d::Zero();
};

class PivotEstimator {
 public:
  using Datum = Eigen::Matrix4d;  // tracker_from_tool
  using Model = PivotModel;
  // Two poses leave the tip undetermined along their relative rotation axis.
  static constexpr int kMinNumSamples = 3;

  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // Distance (mm) of each pose's tip estimate from the pivot.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

struct PivotIterationResult {
  PivotModel model;
  int iterations = 0;
  bool converged = false;
};

// Detmer 1994, eq. 5-6, from the guess `start_tip` (the tool origin by default).
PivotIterationResult SolvePivotIteratively(const std::vector<Eigen::Matrix4d>& tracker_from_tool,
                                           const Eigen::Vector3d& start_tip, int max_iterations,
                                           double tolerance_mm);

}  // namespace uscal
