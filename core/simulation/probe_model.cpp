#include "core/simulation/probe_model.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/fixed_angles.h"

namespace uscal {
namespace {

// Where the position sensor sits relative to the probe face (face frame: x lateral, y along
// the beam, z elevational): up the handle, to the side, off the plane. Prager 1998 mounted its
// receiver ~25 cm away on an extension bar; nearer is the common practice today.
const Eigen::Vector3d kSensorInFace(10, -90, 15);
// Orientation of the face frame in the sensor frame (Prager 1998, eq. 2 angles).
const FixedAngles kProbeFromFaceAngles{Radians(20), Radians(-35), Radians(110)};

// A microconvex probe: apex half a depth behind the face, fan at most +-35 degrees.
constexpr double kCurvilinearRadiusPerDepth = 0.5;
constexpr double kMaxHalfAngle = 35 * kPi / 180;

}  // namespace

ProbeModel::ProbeModel(const SimulationOptions& options)
    : width_(options.width),
      height_(options.height),
      scale_(options.depth_mm / options.height),
      depth_mm_(options.depth_mm),
      geometry_(options.probe),
      face_centre_x_((options.width - 1) * 0.5 * scale_) {
  if (geometry_ == ProbeGeometry::kCurvilinear) {
    radius_mm_ = kCurvilinearRadiusPerDepth * depth_mm_;
    // The widest fan whose deepest arc still fits across the image.
    half_angle_ = std::min(kMaxHalfAngle, std::asin(std::min(1.0, face_centre_x_ /
                                                                      (radius_mm_ + depth_mm_))));
  }
  const Eigen::Matrix3d rotation = RotationFromFixedAngles(kProbeFromFaceAngles);
  const Eigen::Vector3d face_in_plane(face_centre_x_, 0, 0);
  probe_from_image_ =
      ProbeFromImage(rotation, rotation * (-face_in_plane - kSensorInFace), scale_, scale_);
}

Eigen::Matrix4d ProbeModel::ProbeFromPlane() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = probe_from_image_.rotation();
  m.topRightCorner<3, 1>() = probe_from_image_.translation();
  return m;
}

bool ProbeModel::InScanRegion(double u, double v) const {
  if (u < -0.5 || v < -0.5 || u > width_ - 0.5 || v > height_ - 0.5) return false;
  if (geometry_ == ProbeGeometry::kLinear) return true;
  const Eigen::Vector2d from_apex = PlaneFromPixel({u, v}) - apex();
  const double r = from_apex.norm();
  return r >= radius_mm_ && r <= radius_mm_ + depth_mm_ &&
         std::abs(std::atan2(from_apex.x(), from_apex.y())) <= half_angle_;
}

Eigen::Vector2d ProbeModel::BeamDirection(const Eigen::Vector2d& xy) const {
  if (geometry_ == ProbeGeometry::kLinear) return Eigen::Vector2d::UnitY();
  const Eigen::Vector2d from_apex = xy - apex();
  const double r = from_apex.norm();
  return r > 0 ? Eigen::Vector2d(from_apex / r) : Eigen::Vector2d::UnitY();
}

double ProbeModel::DepthOf(const Eigen::Vector2d& xy) const {
  if (geometry_ == ProbeGeometry::kLinear) return xy.y();
  return (xy - apex()).norm() - radius_mm_;
}

Eigen::Vector2d ProbeModel::PlanePointAt(double lateral, double depth_fraction,
                                         double margin) const {
  const double depth = depth_fraction * depth_mm_;
  if (geometry_ == ProbeGeometry::kLinear) {
    return {face_centre_x_ * (1 + lateral * margin), depth};
  }
  const double angle = lateral * margin * half_angle_;
  return apex() + (radius_mm_ + depth) * Eigen::Vector2d(std::sin(angle), std::cos(angle));
}

}  // namespace uscal
