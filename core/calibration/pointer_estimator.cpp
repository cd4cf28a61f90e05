#include "core/calibration/pointer_estimator.h"

#include "core/calibration/linear_least_squares.h"

namespace uscal {

std::vector<ProbeFromImage> PointerEstimator::Estimate(const std::vector<Datum>& sample) const {
  const int n = static_cast<int>(sample.size());
  Eigen::MatrixXd a(3 * n, 9);
  Eigen::VectorXd b(3 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d r = sample[i].tracker_from_probe.topLeftCorner<3, 3>();
    a.block<3, 3>(3 * i, 0) = sample[i].u * r;
    a.block<3, 3>(3 * i, 3) = sample[i].v * r;
    a.block<3, 3>(3 * i, 6) = r;
    b.segment<3>(3 * i) = sample[i].tip_in_tracker.value_or(Eigen::Vector3d::Zero()) -
                          sample[i].tracker_from_probe.topRightCorner<3, 1>();
  }
  Eigen::VectorXd x;
  if (!SolveLinearLeastSquares(a, b, &x)) return {};
  const std::optional<ProbeFromImage> probe_from_image = ProbeFromImageUnknowns(x);
  if (!probe_from_image) return {};
  return {*probe_from_image};
}

void PointerEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                                 std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const Eigen::Vector3d p = data[i].tracker_from_probe.topLeftCorner<3, 3>() *
                                  model.PointInProbe(data[i].u, data[i].v) +
                              data[i].tracker_from_probe.topRightCorner<3, 1>();
    (*residuals)[i] = (p - data[i].tip_in_tracker.value_or(Eigen::Vector3d::Zero())).norm();
  }
}

}  // namespace uscal
