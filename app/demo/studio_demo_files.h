#pragma once
// Files a user of the studio's Pivot and Evaluation tabs would have, all simulated from one
// seed (for the demo screenshots and the tests; nothing is embedded): repeated cross-wire
// calibrations, the evaluation scans of Prager 1998 (49 views of a cross, Fig. 9; 8 views of
// each of 8 pins 100 mm apart, Fig. 10-11) with the pins' known distances, and a stylus
// recorded pivoting about a fixed point (Detmer 1994's bead experiment).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/simulation/simulator.h"

namespace uscal {

struct EvaluationDemoFiles {
  std::vector<std::string> calibrations;  // IGSTK XML, one per simulated calibration
  std::string cross_views;                // points CSV: one point target, label "cross"
  std::string pin_views;                  // points CSV: labels "pin1" .. "pin8"
  std::string distances;                  // distances CSV of the pins
  Eigen::Vector3d cross_in_tracker = Eigen::Vector3d::Zero();  // the validation target
  ProbeFromImage true_probe_from_image;   // what every scan was simulated with
};

// Writes calibration_1.xml ... into `folder` (which must exist), cross_views.csv,
// pin_views.csv and pin_distances.csv. Throws InputError when the
// folder is not writable.
EvaluationDemoFiles WriteEvaluationDemoFiles(const std::string& folder, uint64_t seed,
                                             int calibrations = 5);

// Writes a simulated pivot recording (StylusToTracker only, no images) and returns the
// simulator's truth (tip_in_stylus, pivot_in_tracker).
SimulationTruth WritePivotDemoSequence(const std::string& path, uint64_t seed);

}  // namespace uscal
