#include "core/simulation/demo_scans.h"

namespace uscal {

SimulationOptions DemoOptions(Phantom phantom) {
  SimulationOptions options;
  options.phantom = phantom;
  options.seed = 1;
  switch (phantom) {
    case Phantom::kCrossWire: options.frames = 53; break;
    case Phantom::kThreeWire: options.frames = 90; break;
    case Phantom::kWire: options.frames = 90; break;
    case Phantom::kSingleWall: options.frames = 120; break;
    case Phantom::kCambridge: options.frames = 120; break;
    case Phantom::kPointer: options.frames = 60; break;
    case Phantom::kPivot: options.frames = 40; break;
  }
  return options;
}

SimulatedScan DemoScan(Phantom phantom, const JobControl* control) {
  return Simulate(DemoOptions(phantom), control);
}

}  // namespace uscal
