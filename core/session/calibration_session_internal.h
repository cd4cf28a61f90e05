#pragma once
// What the calibration session's translation units (calibration_session_*.cpp) derive from
// the session's phantom; not part of the component's API.
#include <optional>

#include "core/calibration/calibration_options.h"
#include "core/data/phantom_definition.h"
#include "core/session/session_document.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

// The equation family of a phantom (calibration_options.h).
inline CalibrationMethod MethodFor(SimulatedPhantom phantom) {
  switch (phantom) {
    case SimulatedPhantom::kCrossWire: return CalibrationMethod::kPointTarget;
    case SimulatedPhantom::kPointer:
    case SimulatedPhantom::kPivot: return CalibrationMethod::kPointer;
    case SimulatedPhantom::kThreeWire:
    case SimulatedPhantom::kWire: return CalibrationMethod::kWirePhantom;
    case SimulatedPhantom::kSingleWall:
    case SimulatedPhantom::kCambridge: return CalibrationMethod::kPlane;
  }
  return CalibrationMethod::kPlane;
}

// The wire phantom's definition: the simulation's; for a sequence the one the user gave,
// else the built-in three-wire phantom.
inline std::optional<PhantomDefinition> WirePhantomOf(const SessionDocument& document) {
  if (MethodFor(document.phantom) != CalibrationMethod::kWirePhantom) return std::nullopt;
  if (document.source.kind == DataSourceKind::kSimulated) {
    return document.source.simulation.phantom_definition;
  }
  if (document.phantom_definition) return document.phantom_definition;
  if (document.phantom == SimulatedPhantom::kThreeWire) return BuiltInThreeWirePhantom();
  return std::nullopt;
}

}  // namespace uscal
