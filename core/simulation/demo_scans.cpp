#include "core/simulation/demo_scans.h"

namespace uscal {

SimulationOptions DemoOptions(SimulatedPhantom phantom) {
  SimulationOptions options;
  options.phantom = phantom;
  options.seed = 1;
  switch (phantom) {
    case SimulatedPhantom::kCrossWire: options.frames = 53; break;
    case SimulatedPhantom::kThreeWire: options.frames = 90; break;
    case SimulatedPhantom::kWire: options.frames = 90; break;
    case SimulatedPhantom::kSingleWall: options.frames = 120; break;
    case SimulatedPhantom::kCambridge: options.frames = 120; break;
    case SimulatedPhantom::kPointer: options.frames = 60; break;
    case SimulatedPhantom::kPivot: options.frames = 40; break;
  }
  return options;
}

SimulatedScan DemoScan(SimulatedPhantom phantom, const JobControl* control) {
  return Simulate(DemoOptions(phantom), control);
}

}  // namespace uscal
