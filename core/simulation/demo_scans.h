#pragma once
// Small demo examinations of every phantom, simulated in-process (no files, nothing to run
// by hand): what uscal-studio --demo shows and what tests and examples start from. Each
// takes well under a second to simulate on two cores.
#include "core/simulation/simulator.h"

namespace uscal {

// Paper protocol, default noise, 640 x 480 at 40 mm, seed 1; 40-120 frames per phantom.
SimulationOptions DemoOptions(Phantom phantom);
SimulatedScan DemoScan(Phantom phantom, const JobControl* control = nullptr);

}  // namespace uscal
