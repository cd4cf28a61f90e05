#include "core/data/phantom_definition.h"

#include <Eigen/Geometry>
#include <cmath>

namespace uscal {

const Wire* PhantomDefinition::FindWire(const std::string& wire_name) const {
  for (const Wire& wire : wires) {
    if (wire.name == wire_name) return &wire;
  }
  return nullptr;
}

std::string NWirePatternProblem(const PhantomDefinition& phantom, const NWirePattern& pattern) {
  const int count = static_cast<int>(phantom.wires.size());
  for (int index : pattern.wires) {
    if (index < 0 || index >= count) return "a wire index is out of range";
  }
  if (pattern.wires[0] == pattern.wires[1] || pattern.wires[1] == pattern.wires[2] ||
      pattern.wires[0] == pattern.wires[2]) {
    return "the same wire is used twice";
  }
  const Wire& first = phantom.wires[pattern.wires[0]];
  const Wire& middle = phantom.wires[pattern.wires[1]];
  const Wire& last = phantom.wires[pattern.wires[2]];
  const Eigen::Vector3d along = (first.to - first.from).normalized();
  const Eigen::Vector3d last_along = (last.to - last.from).normalized();
  constexpr double kParallelSine = 0.0087;  // sin(0.5 degree)
  if (along.cross(last_along).norm() > kParallelSine) {
    return "the outer wires '" + first.name + "' and '" + last.name + "' are not parallel";
  }
  const Eigen::Vector3d across = last.from - first.from;
  const Eigen::Vector3d normal = along.cross(across);
  if (normal.norm() < 1e-9)
    return "the outer wires '" + first.name + "' and '" + last.name + "' coincide";
  const Eigen::Vector3d unit_normal = normal.normalized();
  constexpr double kCoplanar_mm = 0.01;
  for (const Eigen::Vector3d& point : {last.to, middle.from, middle.to}) {
    if (std::abs(unit_normal.dot(point - first.from)) > kCoplanar_mm) {
      return "the wires '" + first.name + "', '" + middle.name + "' and '" + last.name +
             "' are not in one plane";
    }
  }
  if (along.cross((middle.to - middle.from).normalized()).norm() <= kParallelSine) {
    return "the middle wire '" + middle.name +
           "' is parallel to the outer ones (it must be diagonal)";
  }
  return "";
}

PhantomDefinition BuiltInThreeWirePhantom() {
  PhantomDefinition phantom;
  phantom.name = "three-wire";
  const double half = 100;
  phantom.wires = {{"x", Eigen::Vector3d(-half, 0, 0), Eigen::Vector3d(half, 0, 0)},
                   {"y", Eigen::Vector3d(0, -half, 0), Eigen::Vector3d(0, half, 0)},
                   {"z", Eigen::Vector3d(0, 0, -half), Eigen::Vector3d(0, 0, half)}};
  return phantom;
}

}  // namespace uscal
