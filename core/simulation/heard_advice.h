#pragma once
// What a simulated operator heard from the live calibration (core/simulation/
// advice_following_operator.h): kept in the simulation's options so a scan that followed
// advice can be simulated again, exactly, from its seed and this history.
#include <vector>

#include "core/calibration/identifiability.h"

namespace uscal {

// One piece of advice the operator heard: at scan time `time_s`, naming `motions` in the
// order it names them (none: "keep scanning", "good enough"; two: "also tilt the probe ...
// and rock it").
struct HeardAdvice {
  double time_s = 0;
  std::vector<ProbeMotion> motions;
};

}  // namespace uscal
