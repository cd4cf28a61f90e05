#include "core/evaluation/reconstruct_point.h"

namespace uscal {

Eigen::Vector3d ReconstructInTracker(const TrackedPoint& point,
                                     const ProbeFromImage& calibration) {
  const Eigen::Vector3d in_probe = calibration.PointInProbe(point.u, point.v);
  return point.tracker_from_probe.topLeftCorner<3, 3>() * in_probe +
         point.tracker_from_probe.topRightCorner<3, 1>();
}

Matrix34 ReferenceFromImage(const TrackedPoint& point, const ProbeFromImage& calibration) {
  return ReferenceFromImage(point, calibration.Matrix4());
}

Matrix34 ReferenceFromImage(const TrackedPoint& point, const Eigen::Matrix4d& probe_from_image) {
  Eigen::Matrix4d reference_from_probe = point.tracker_from_probe;
  if (point.tracker_from_phantom) {
    // Rigid inverse: exact for a rotation, and avoids a general 4x4 inverse per point.
    const Eigen::Matrix3d r = point.tracker_from_phantom->topLeftCorner<3, 3>();
    const Eigen::Vector3d t = point.tracker_from_phantom->topRightCorner<3, 1>();
    Eigen::Matrix4d phantom_from_tracker = Eigen::Matrix4d::Identity();
    phantom_from_tracker.topLeftCorner<3, 3>() = r.transpose();
    phantom_from_tracker.topRightCorner<3, 1>() = -r.transpose() * t;
    reference_from_probe = phantom_from_tracker * point.tracker_from_probe;
  }
  return (reference_from_probe * probe_from_image).topRows<3>();
}

Eigen::Vector3d ReconstructInReference(const TrackedPoint& point,
                                       const ProbeFromImage& calibration) {
  return ReferenceFromImage(point, calibration) * Eigen::Vector4d(point.u, point.v, 0, 1);
}

}  // namespace uscal
