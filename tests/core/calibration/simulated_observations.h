#pragma once
// Calibration observations from a simulated scan (core/simulation), as a user would make
// them: the true image features clicked with a little pixel noise, with the poses the
// tracker recorded (noise, gross errors and dropouts included).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/calibration/observations.h"
#include "core/simulation/simulator.h"

namespace uscal::testing {

struct SimulationSettings {
  Phantom phantom = Phantom::kCrossWire;
  uint64_t seed = 1;
  ScanProtocol protocol = ScanProtocol::kPaper;
  double outlier_fraction = 0;
  bool moving_phantom = false;
  int frames = 0;  // 0: the simulator's default for the phantom
  bool noise_free = false;  // no tracker noise (closed forms must then be exact)
};

SimulatedScan SimulateForCalibration(const SimulationSettings& settings);

// One row per feature point of every frame whose ProbeToTracker is OK; pixel noise is
// Gaussian, `pixel_noise` px per axis. Pointer rows carry TipInTracker from the recorded
// StylusToTracker and the calibrated tip.
TrackedPoints PointsFromScan(const SimulatedScan& scan, double pixel_noise, uint64_t seed);

// The recorded StylusToTracker of every frame where it is OK (the pivot phantom).
std::vector<Eigen::Matrix4d> StylusPoses(const SimulatedScan& scan);

// Distance between where two calibrations put an image point in the Probe frame (Prager 1998,
// eq. 9), for the bottom-right corner of the scan's image.
double CornerError(const ProbeFromImage& estimate, const SimulatedScan& scan);

constexpr double kClickNoisePixels = 0.5;

}  // namespace uscal::testing
