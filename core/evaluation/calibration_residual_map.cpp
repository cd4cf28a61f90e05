#include "core/evaluation/calibration_residual_map.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace uscal {

ValidationTarget TargetFromCalibration(const CalibrationReport& report,
                                       const PhantomDefinition& phantom) {
  const Eigen::Matrix4d& phantom_from_reference = report.phantom_from_reference;
  const Eigen::Matrix3d rotation = phantom_from_reference.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = phantom_from_reference.topRightCorner<3, 1>();
  ValidationTarget target;
  switch (report.equations) {
    case CalibrationMethod::kPointTarget:
      // The target is the Phantom origin (calibration_model.h).
      target.kind = ValidationTarget::Kind::kPoint;
      target.point_in_phantom = -rotation.transpose() * translation;
      break;
    case CalibrationMethod::kPointer:
      target.kind = ValidationTarget::Kind::kPoint;  // every row carries its tip
      break;
    case CalibrationMethod::kPlane:
      // z = 0 of the Phantom frame: row 2 of phantom_from_reference . p + t_z = 0.
      target.kind = ValidationTarget::Kind::kPlane;
      target.plane_normal = rotation.row(2).transpose();
      target.plane_offset = -translation.z();
      break;
    case CalibrationMethod::kWirePhantom: {
      target.kind = ValidationTarget::Kind::kWire;
      target.wires = phantom;
      if (report.has_phantom_pose) {
        const Eigen::Matrix4d reference_from_phantom = phantom_from_reference.inverse();
        const auto to_reference = [&reference_from_phantom](const Eigen::Vector3d& p) {
          return Eigen::Vector3d((reference_from_phantom * p.homogeneous()).head<3>());
        };
        for (Wire& w : target.wires.wires) {
          w.from = to_reference(w.from);
          w.to = to_reference(w.to);
        }
      }
      break;
    }
  }
  return target;
}

TrackedPoints PointsFromPlaneObservations(const PlaneObservations& observations) {
  TrackedPoints points;
  for (const PlaneObservation& o : observations) {
    for (const Eigen::Vector2d& uv : o.points) {
      TrackedPoint p;
      p.frame = o.frame;
      p.u = uv.x();
      p.v = uv.y();
      p.tracker_from_probe = o.tracker_from_probe;
      p.tracker_from_phantom = o.tracker_from_phantom;
      points.push_back(std::move(p));
    }
  }
  return points;
}

ValidationReport ResidualsInImage(const CalibrationReport& report, const CalibrationData& data) {
  const TrackedPoints points = report.equations == CalibrationMethod::kPlane
                                   ? PointsFromPlaneObservations(data.planes)
                                   : data.points;
  return ValidateCalibration(points, report.probe_from_image,
                             TargetFromCalibration(report, data.phantom), ValidationOptions{});
}

}  // namespace uscal
