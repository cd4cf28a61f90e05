#include "core/geometry/pose_interpolation.h"

#include <Eigen/Geometry>

#include "core/geometry/fixed_angles.h"

namespace uscal {

Eigen::Matrix4d InterpolatePose(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double w) {
  const Eigen::Quaterniond qa(NearestRotation(a.topLeftCorner<3, 3>()));
  const Eigen::Quaterniond qb(NearestRotation(b.topLeftCorner<3, 3>()));
  // Eigen's slerp already picks the shorter arc (it flips qb when qa.qb < 0).
  const Eigen::Quaterniond q = qa.slerp(w, qb);
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
  pose.topRightCorner<3, 1>() =
      (1 - w) * a.topRightCorner<3, 1>() + w * b.topRightCorner<3, 1>();
  return pose;
}

Eigen::Matrix4d InterpolatePoseAtTime(double t0, const Eigen::Matrix4d& a, double t1,
                                      const Eigen::Matrix4d& b, double t) {
  const double span = t1 - t0;
  const double w = span > 0 ? (t - t0) / span : 0.0;
  return InterpolatePose(a, b, w);
}

}  // namespace uscal
