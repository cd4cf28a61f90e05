#include "core/geometry/fixed_angles.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

namespace uscal {

Eigen::Matrix3d RotationFromFixedAngles(const FixedAngles& a) {
  return (Eigen::AngleAxisd(a.alpha, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.beta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.gamma, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

FixedAngles FixedAnglesFromRotation(const Eigen::Matrix3d& r) {
  // Eq. 2: r20 = -sin(beta), r00 = cos(a)cos(b), r10 = sin(a)cos(b), r21 = cos(b)sin(g),
  // r22 = cos(b)cos(g).
  FixedAngles a;
  const double cos_beta = std::hypot(r(0, 0), r(1, 0));
  a.beta = std::atan2(-r(2, 0), cos_beta);
  if (cos_beta > 1e-12) {
    a.alpha = std::atan2(r(1, 0), r(0, 0));
    a.gamma = std::atan2(r(2, 1), r(2, 2));
  } else {
    // Singular: only alpha - gamma (beta = +pi/2) or alpha + gamma (beta = -pi/2) is defined.
    a.gamma = 0;
    a.alpha = std::atan2(-r(0, 1), r(1, 1));
  }
  return a;
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

double WrapAngle(double angle) {
  double wrapped = std::remainder(angle, 2 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2 * kPi;
  return wrapped;
}

}  // namespace uscal
