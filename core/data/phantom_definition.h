#pragma once
// A phantom of known wires (formats.md 2.3): straight wires in the Phantom frame, in mm.
// Labels in the tracked points CSV name these wires.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace uscal {

struct Wire {
  std::string name;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();
};

// An N-wire pattern (a "Multi-N" phantom's unit, Pagoulatos et al. 2001; Comeau et al. 2000):
// three coplanar wires, the first and the last parallel, the middle one diagonal between them.
// The image plane cuts them in three collinear dots; where the middle dot lies between the
// outer two tells where the plane cuts the diagonal wire. Indices into PhantomDefinition::wires.
struct NWirePattern {
  std::array<int, 3> wires = {0, 1, 2};
};

// A named point of the phantom (PLUS's <Landmark>), touched by a tracked stylus to register
// the phantom to its reference sensor.
struct PhantomLandmark {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct PhantomDefinition {
  std::string name;
  std::string units = "mm";
  std::vector<Wire> wires;
  // Empty for phantoms that are not made of N patterns (the three-wire phantom).
  std::vector<NWirePattern> patterns;
  std::vector<PhantomLandmark> landmarks;

  // nullptr when no wire has that name.
  const Wire* FindWire(const std::string& wire_name) const;
};

// Empty when `pattern` is a valid N: three distinct wires in one plane (within 0.01 mm), the
// outer two parallel (within 0.5 degree) and the middle one not parallel to them; else why not.
std::string NWirePatternProblem(const PhantomDefinition& phantom, const NWirePattern& pattern);

// Prager's three-wire phantom (seed 000, Fig. 3b, eq. 7): wires x, y and z along the axes of
// the Phantom frame, through its origin, 200 mm long each, centred on the origin.
PhantomDefinition BuiltInThreeWirePhantom();

}  // namespace uscal
