#include "core/calibration/detmer_solver.h"

#include <Eigen/LU>
#include <cmath>

#include "core/calibration/observations.h"

namespace uscal {

DetmerResult SolvePointTargetDetmer(const std::vector<TrackedPoint>& points,
                                    const PointTargetModel& start, int max_iterations) {
  const int n = static_cast<int>(points.size());
  // R-hat_o rows (eq. 9): P_i = t_i + [R_i  u R_i  v R_i] S'.
  std::vector<Eigen::Matrix<double, 3, 9>> r_hat(n);
  std::vector<Eigen::Vector3d> r_p(n);
  Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix4d pose = ReferenceFromProbe(points[i].tracker_from_probe, points[i].tracker_from_phantom);
    const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
    r_hat[i] << r, points[i].u * r, points[i].v * r;
    r_p[i] = pose.topRightCorner<3, 1>();
    normal += r_hat[i].transpose() * r_hat[i];
  }
  Eigen::Matrix<double, 9, 1> s;
  const Matrix34 affine = start.probe_from_image.Affine();
  s << affine.col(3), affine.col(0), affine.col(1);
  Eigen::Vector3d mean = start.target_in_reference;

  DetmerResult result;
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    result.iterations = iteration;
    // Eq. 16: a2o . a1 + a1o . a2 = a1o . a2o (orthogonality linearised about S'_o).
    Eigen::Matrix<double, 1, 9> c = Eigen::Matrix<double, 1, 9>::Zero();
    c.segment<3>(3) = s.segment<3>(6).transpose();
    c.segment<3>(6) = s.segment<3>(3).transpose();
    const double d = s.segment<3>(3).dot(s.segment<3>(6));
    // Eq. 20 as a linear system: [2 R^T R  C^T; C  0] (S', -lambda) = (2 R^T (P-bar - R_p), D).
    Eigen::Matrix<double, 10, 10> kkt = Eigen::Matrix<double, 10, 10>::Zero();
    kkt.topLeftCorner<9, 9>() = 2 * normal;
    kkt.block<9, 1>(0, 9) = c.transpose();
    kkt.block<1, 9>(9, 0) = c;
    Eigen::Matrix<double, 10, 1> rhs = Eigen::Matrix<double, 10, 1>::Zero();
    for (int i = 0; i < n; ++i) rhs.head<9>() += 2 * r_hat[i].transpose() * (mean - r_p[i]);
    rhs[9] = d;
    const Eigen::Matrix<double, 9, 1> before = s;
    const Eigen::Matrix<double, 10, 1> solution = kkt.fullPivLu().solve(rhs);
    if (!solution.allFinite()) break;
    s = solution.head<9>();
    // P-bar: the mean of the new estimates (eq. 4).
    mean.setZero();
    for (int i = 0; i < n; ++i) mean += r_p[i] + r_hat[i] * s;
    mean /= n;
    // Converged when S' stops moving (the alternation creeps along the valley long after L
    // has stopped falling) and the axes are orthogonal.
    const double step = (s - before).norm();
    if (step <= 1e-10 * s.norm() && std::abs(s.segment<3>(3).dot(s.segment<3>(6))) <
                                        1e-9 * s.segment<3>(3).norm() * s.segment<3>(6).norm()) {
      result.converged = true;
      break;
    }
  }
  Matrix34 solved = Matrix34::Zero();
  solved.col(0) = s.segment<3>(3);
  solved.col(1) = s.segment<3>(6);
  solved.col(3) = s.segment<3>(0);
  result.model.probe_from_image = ProbeFromImage::FromAffine(solved);
  result.model.target_in_reference = mean;
  return result;
}

}  // namespace uscal
