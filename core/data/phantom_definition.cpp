#include "core/data/phantom_definition.h"

namespace uscal {

const Wire* PhantomDefinition::FindWire(const std::string& wire_name) const {
  for (const Wire& wire : wires) {
    if (wire.name == wire_name) return &wire;
  }
  return nullptr;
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
