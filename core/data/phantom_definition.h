#pragma once
// A phantom of known wires (docs/formats.md 2.3): straight wires in the Phantom frame, in mm.
// Labels in the tracked points CSV name these wires.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace uscal {

struct Wire {
  std::string name;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();
};

struct PhantomDefinition {
  std::string name;
  std::string units = "mm";
  std::vector<Wire> wires;

  // nullptr when no wire has that name.
  const Wire* FindWire(const std::string& wire_name) const;
};

// Prager's three-wire phantom (Prager 1998, Fig. 3b, eq. 7): wires x, y and z along the axes of
// the Phantom frame, through its origin, 200 mm long each, centred on the origin.
PhantomDefinition BuiltInThreeWirePhantom();

}  // namespace uscal
