#include "core/calibration/pivot_estimator.h"

#include <cmath>

#include "core/calibration/linear_least_squares.h"

namespace uscal {

std::vector<PivotModel> PivotEstimator::Estimate(const std::vector<Datum>& sample) const {
  const int n = static_cast<int>(sample.size());
  Eigen::MatrixXd a(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (int i = 0; i < n; ++i) {
    a.block<3, 3>(3 * i, 0) = sample[i].topLeftCorner<3, 3>();
    a.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
    b.segment<3>(3 * i) = -sample[i].topRightCorner<3, 1>();
  }
  Eigen::VectorXd x;
  if (!SolveLinearLeastSquares(a, b, &x)) return {};
  return {PivotModel{x.head<3>(), x.tail<3>()}};
}

void PivotEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                               std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const Eigen::Vector3d tip = data[i].topLeftCorner<3, 3>() * model.tip_in_tool + data[i].topRightCorner<3, 1>();
    (*residuals)[i] = (tip - model.pivot_in_tracker).norm();
  }
}

PivotIterationResult SolvePivotIteratively(const std::vector<Eigen::Matrix4d>& poses,
                                           const Eigen::Vector3d& start_tip, int max_iterations,
                                           double tolerance_mm) {
  PivotIterationResult result;
  result.model.tip_in_tool = start_tip;
  const double n = static_cast<double>(poses.size());
  if (poses.empty()) return result;
  double previous_error = INFINITY;
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    result.iterations = iteration;
    // P-bar: the mean of the estimates P = R_p + R_o A (eq. 3).
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Matrix4d& p : poses) mean += p.topLeftCorner<3, 3>() * result.model.tip_in_tool + p.topRightCorner<3, 1>();
    mean /= n;
    result.model.pivot_in_tracker = mean;
    // Eq. 6 with R_o^T R_o = sum R_i^T R_i = N I, since each R_i is a rotation.
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();
    for (const Eigen::Matrix4d& p : poses) tip += p.topLeftCorner<3, 3>().transpose() * (mean - p.topRightCorner<3, 1>());
    tip /= n;
    const double step = (tip - result.model.tip_in_tool).norm();
    result.model.tip_in_tool = tip;
    // Eq. 5: L, the total squared error around the mean.
    double error = 0;
    for (const Eigen::Matrix4d& p : poses) error += (p.topLeftCorner<3, 3>() * tip + p.topRightCorner<3, 1>() - mean).squaredNorm();
    if (step < tolerance_mm || std::abs(previous_error - error) <= 1e-15 * (1 + error)) {
      result.converged = true;
      break;
    }
    previous_error = error;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Matrix4d& p : poses) mean += p.topLeftCorner<3, 3>() * result.model.tip_in_tool + p.topRightCorner<3, 1>();
  result.model.pivot_in_tracker = mean / n;
  return result;
}

}  // namespace uscal
