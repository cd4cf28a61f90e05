#pragma once
// Small helpers for rigid 4x4 transforms (target_from_source, mm) used across the simulator.
#include <Eigen/Core>

namespace uscal {

inline Eigen::Matrix4d RigidTransform(const Eigen::Matrix3d& rotation,
                                      const Eigen::Vector3d& translation) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

// The exact inverse of a rigid transform (transpose, not a general 4x4 inverse).
inline Eigen::Matrix4d RigidInverse(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d rotation_t = m.topLeftCorner<3, 3>().transpose();
  return RigidTransform(rotation_t, -rotation_t * m.topRightCorner<3, 1>());
}

inline Eigen::Vector3d TransformPoint(const Eigen::Matrix4d& target_from_source,
                                      const Eigen::Vector3d& point_in_source) {
  return target_from_source.topLeftCorner<3, 3>() * point_in_source +
         target_from_source.topRightCorner<3, 1>();
}

}  // namespace uscal
