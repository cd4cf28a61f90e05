#include "core/simulation/phantom_model.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/simulation/rigid_transform.h"

namespace uscal {
namespace {

// Two cotton wires crossing at the origin, 60 degrees apart seen from above, each 30 degrees
// from the y axis (the plane's normal at rest, so a plane through the crossing cuts both),
// slightly out of one plane (Detmer's "nonplanar X-formation", Detmer 1994), 120 mm long.
std::vector<Wire> CrossWires() {
  const double half = 60;
  const Eigen::Vector3d a = Eigen::Vector3d(0.5, 0.866, 0.08).normalized() * half;
  const Eigen::Vector3d b = Eigen::Vector3d(-0.5, 0.866, -0.08).normalized() * half;
  return {{"a", -a, a}, {"b", -b, b}};
}

// Adds the image point of a plane point when it lies on the image and in the scan region.
void AddIfVisible(const ProbeModel& probe, const Eigen::Vector3d& in_plane,
                  const std::string& label, FeatureTruth* features) {
  const Eigen::Vector2d uv = probe.PixelFromPlane(in_plane.head<2>());
  if (!probe.InScanRegion(uv.x(), uv.y())) return;
  features->points.push_back(uv);
  features->labels.push_back(label);
}

}  // namespace

PhantomModel MakePhantomModel(const SimulationOptions& options) {
  PhantomModel model;
  switch (options.phantom) {
    case Phantom::kCrossWire:
      model.wires = CrossWires();
      model.point_target = Eigen::Vector3d::Zero();
      break;
    case Phantom::kThreeWire:
    case Phantom::kWire:
      model.wires = options.phantom_definition.wires;
      model.wires_are_features = true;
      break;
    case Phantom::kSingleWall:
      model.plane_target = true;
      model.physical_wall = true;
      break;
    case Phantom::kCambridge:
      model.plane_target = true;
      break;
    case Phantom::kPointer:
    case Phantom::kPivot:
      break;  // the stylus moves: its tip and shaft are given per frame
  }
  return model;
}

FeatureTruth ComputeFeatures(int frame, const PhantomModel& phantom, const ProbeModel& probe,
                             const Eigen::Matrix4d& plane_from_phantom,
                             const std::optional<Eigen::Vector3d>& tip_in_phantom) {
  FeatureTruth features;
  features.frame = frame;
  for (const auto& point : {phantom.point_target, tip_in_phantom}) {
    if (!point) continue;
    const Eigen::Vector3d in_plane = TransformPoint(plane_from_phantom, *point);
    if (std::abs(in_plane.z()) <= kOnPlaneTolerance_mm) AddIfVisible(probe, in_plane, "", &features);
  }
  if (phantom.wires_are_features) {
    for (const Wire& wire : phantom.wires) {
      const Eigen::Vector3d a = TransformPoint(plane_from_phantom, wire.from);
      const Eigen::Vector3d b = TransformPoint(plane_from_phantom, wire.to);
      if (a.z() * b.z() > 0 || a.z() == b.z()) continue;  // both ends on one side
      const Eigen::Vector3d along = b - a;
      if (std::abs(along.z()) < std::sin(kMinWireCrossingAngle) * along.norm()) continue;
      // Prager 1998, eq. 7: the wire's point in the plane (elevation exactly 0).
      Eigen::Vector3d crossing = a + along * (a.z() / (a.z() - b.z()));
      crossing.z() = 0;
      AddIfVisible(probe, crossing, wire.name, &features);
    }
  }
  if (phantom.plane_target) {
    // Prager 1998, eq. 8: image points whose phantom z is 0. Phantom z of a plane point p is
    // row 2 of phantom_from_plane applied to p, i.e. column 2 of plane_from_phantom's
    // rotation dotted with (p - translation).
    const Eigen::Vector3d normal = plane_from_phantom.block<3, 1>(0, 2);
    const Eigen::Vector3d offset = plane_from_phantom.topRightCorner<3, 1>();
    const std::vector<Eigen::Vector2d> ends =
        ClipLineToImage(normal.x() * probe.sx(), normal.y() * probe.sy(), -normal.dot(offset),
                        probe.width(), probe.height());
    for (const Eigen::Vector2d& end : ends) {
      features.points.push_back(end);
      features.labels.emplace_back();
    }
  }
  return features;
}

std::vector<Eigen::Vector2d> ClipLineToImage(double a, double b, double c, int width, int height) {
  const double u_max = width - 1;
  const double v_max = height - 1;
  std::vector<Eigen::Vector2d> hits;
  const auto keep = [&](double u, double v) {
    const double slack = 1e-9;
    if (u < -slack || u > u_max + slack || v < -slack || v > v_max + slack) return;
    for (const Eigen::Vector2d& hit : hits) {
      if ((hit - Eigen::Vector2d(u, v)).norm() < 1e-6) return;  // a corner met twice
    }
    hits.emplace_back(u, v);
  };
  if (b != 0) {
    keep(0, -c / b);
    keep(u_max, -(c + a * u_max) / b);
  }
  if (a != 0) {
    keep(-c / a, 0);
    keep(-(c + b * v_max) / a, v_max);
  }
  if (hits.size() < 2) return {};
  // The two hits farthest apart (more than two only when the line runs along a border).
  size_t first = 0, second = 1;
  for (size_t i = 0; i < hits.size(); ++i) {
    for (size_t j = i + 1; j < hits.size(); ++j) {
      if ((hits[i] - hits[j]).norm() > (hits[first] - hits[second]).norm()) first = i, second = j;
    }
  }
  Eigen::Vector2d p = hits[first], q = hits[second];
  if (q.x() < p.x() || (q.x() == p.x() && q.y() < p.y())) std::swap(p, q);
  return {p, q};
}

}  // namespace uscal
