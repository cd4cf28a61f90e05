#include "core/calibration/point_target_estimator.h"

#include "core/calibration/linear_least_squares.h"
#include "core/calibration/observations.h"

namespace uscal {

std::vector<PointTargetModel> PointTargetEstimator::Estimate(const std::vector<Datum>& sample) const {
  const int n = static_cast<int>(sample.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 12);
  Eigen::VectorXd b(3 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix4d pose = ReferenceFromProbe(sample[i].tracker_from_probe, sample[i].tracker_from_phantom);
    const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
    a.block<3, 3>(3 * i, 0) = sample[i].u * r;
    a.block<3, 3>(3 * i, 3) = sample[i].v * r;
    a.block<3, 3>(3 * i, 6) = r;
    a.block<3, 3>(3 * i, 9) = -Eigen::Matrix3d::Identity();
    b.segment<3>(3 * i) = -pose.topRightCorner<3, 1>();
  }
  Eigen::VectorXd x;
  if (!SolveLinearLeastSquares(a, b, &x)) return {};
  const std::optional<ProbeFromImage> probe_from_image = ProbeFromImageUnknowns(x);
  if (!probe_from_image) return {};
  return {PointTargetModel{*probe_from_image, x.segment<3>(9)}};
}

void PointTargetEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                                     std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const Eigen::Matrix4d pose = ReferenceFromProbe(data[i].tracker_from_probe, data[i].tracker_from_phantom);
    const Eigen::Vector3d p = pose.topLeftCorner<3, 3>() * model.probe_from_image.PointInProbe(data[i].u, data[i].v) +
                              pose.topRightCorner<3, 1>();
    (*residuals)[i] = (p - model.target_in_reference).norm();
  }
}

}  // namespace uscal
