#pragma once
// A phantom registration simulated (docs/simulation.md, "Stylus on landmarks"): a tracked
// stylus, its tip at kTipInStylus, touches each landmark of a phantom once, held at a
// random tilt (up to max_tilt_deg from the phantom's normal, any roll), while the phantom's
// reference sensor sits still. Every recorded pose (StylusToTracker, ReferenceToTracker)
// gets the tracker's noise (tracker_noise.h), independently. The result is a poses-only
// sequence, one frame per landmark, as `uscal record --poses-only` writes it.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/data/tracked_frame.h"

namespace uscal {

struct StylusLandmarkOptions {
  uint64_t seed = 1;
  double noise_position_mm = 0.25;  // RMS 3-D, as SimulationOptions (optical tracker)
  double noise_rotation_deg = 0.1;
  double max_tilt_deg = 40;
  // Where the phantom sits in the reference sensor's frame, and the sensor in the tracker's.
  Eigen::Matrix4d reference_from_phantom = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d tracker_from_reference = Eigen::Matrix4d::Identity();

  bool IsValid(std::string* why) const;
};

struct StylusLandmarkScan {
  TrackedSequence sequence;  // tracker-only: StylusToTracker, ReferenceToTracker
  Eigen::Vector3d tip_in_stylus = Eigen::Vector3d::Zero();
  Eigen::Matrix4d true_reference_from_phantom = Eigen::Matrix4d::Identity();
};

// A plausible placement for the defaults: the phantom 300 mm in front of the tracker, its
// reference sensor beside it, both turned by a few tens of degrees.
StylusLandmarkOptions DefaultStylusLandmarkPlacement(uint64_t seed);

StylusLandmarkScan SimulateStylusOnLandmarks(const std::vector<PhantomLandmark>& landmarks,
                                             const StylusLandmarkOptions& options);

}  // namespace uscal
