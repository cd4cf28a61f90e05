#pragma once
// One simulated calibration per method, run through the front doors (calibrate.h), for the
// accuracy, robustness and degeneracy tests.
#include <string>

#include "core/calibration/calibrate.h"
#include "tests/core/calibration/simulated_observations.h"

namespace uscal::testing {

struct MethodCase {
  std::string name;  // the CLI's --phantom name
  Phantom phantom;
  bool moving_phantom = false;
  CalibrationMethod method = CalibrationMethod::kPointTarget;
  // Issue 4: Levenberg-Marquardt from the closed form in <= 15 iterations, the single wall
  // included (Prager 1998 finds it "slightly ill-conditioned": its scaled condition number is
  // 250-400 here, against < 100 for the others).
  int max_iterations = 15;
  // Whether the simulator's degenerate protocols are degenerate for this method. The
  // pointer's tip moves, so translations alone determine its 8 parameters (Yaniv 2011, B.1);
  // the three wires' three directions make up for a beam that stays vertical.
  bool translation_only_degenerate = true;
  bool no_tilt_degenerate = true;
};

// Cross-wire (stationary and moving), pointer, three-wire (pose estimated and given),
// single-wall, Cambridge (stationary and moving).
std::vector<MethodCase> AllMethodCases();

// Simulates `settings` for the case's phantom, clicks its features and calibrates.
CalibrationReport CalibrateCase(const MethodCase& c, SimulationSettings settings, CalibrationOptions options,
                                SimulatedScan* scan = nullptr);

// The checks of issue 4's "Must show", over seeds [first, first + count) at the simulator's
// default noise, shared by the few-seed `unit` tests and the many-seed `slow` sweeps:
// the corner error is under 3 predicted standard deviations in >= 95% of seeds, and
// Levenberg-Marquardt from the closed form converges in <= 15 iterations (both in >= 95%).
void ExpectRecoveredWithinPrediction(const MethodCase& c, uint64_t first, int count);
// With 30% of the frames' probe poses grossly wrong, RANSAC keeps the true answer (the
// same 3-sigma test) and rejects the bad frames.
void ExpectRansacKeepsTheAnswer(const MethodCase& c, uint64_t first, int count);

}  // namespace uscal::testing
