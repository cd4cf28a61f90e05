#pragma once
// A simulated scan small enough to drive a session through every state in well under a
// second, with enough motion for a well-posed calibration of any phantom.
#include <cstdint>

#include "core/simulation/simulation_options.h"

namespace uscal::testing {

inline SimulationOptions SmallScan(Phantom phantom, uint64_t seed) {
  SimulationOptions options;
  options.phantom = phantom;
  options.frames = 30;
  options.seed = seed;
  options.width = 320;
  options.height = 240;
  return options;
}

}  // namespace uscal::testing
