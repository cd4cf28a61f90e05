#pragma once
// The tracked freehand examination simulator (issue 3, docs/simulation.md): a sequence as a
// real recording would give it (B-scans, noisy tracker poses with latency, outliers and
// dropouts) and the ground truth it was made from.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"
#include "core/geometry/probe_from_image.h"
#include "core/simulation/phantom_model.h"
#include "core/simulation/simulation_options.h"
#include "core/util/job_control.h"

namespace uscal {

struct SimulationTruth {
  Phantom phantom = Phantom::kCambridge;
  uint64_t seed = 1;
  ProbeFromImage probe_from_image;       // the true calibration (sx, sy inside)
  Eigen::Matrix4d tracker_from_phantom = Eigen::Matrix4d::Identity();  // first frame's
  int width = 0, height = 0;             // the image size (0 x 0 for the pivot: no images)
  SimulationOptions options;             // the settings used (truth.json "noise")
  // One per frame (frame = index), points empty when nothing is visible.
  std::vector<FeatureTruth> features;
  // Noise-free poses at each image's time, one per frame (no probe poses for the pivot).
  std::vector<Eigen::Matrix4d> true_tracker_from_probe;
  std::vector<Eigen::Matrix4d> true_tracker_from_phantom;  // constant unless moving
  std::vector<Eigen::Matrix4d> true_tracker_from_stylus;   // pointer and pivot, else empty
  Eigen::Vector3d tip_in_stylus = Eigen::Vector3d::Zero();     // pointer / pivot
  Eigen::Vector3d pivot_in_tracker = Eigen::Vector3d::Zero();  // pivot: the fixed point
  // Frames whose recorded primary pose (ProbeToTracker; StylusToTracker for the pivot)
  // carries a gross error, and frames where it is INVALID. Ascending.
  std::vector<int> outlier_frames;
  std::vector<int> dropout_frames;
};

struct SimulatedScan {
  TrackedSequence sequence;
  SimulationTruth truth;
};

// Throws InputError when !options.IsValid(). Deterministic for options (seed included): the
// same options give the same poses and the same pixels, whatever the number of threads.
// Images are rendered on all cores (each frame from its own random stream). A cancelled job
// returns an empty scan.
SimulatedScan Simulate(const SimulationOptions& options, const JobControl* control = nullptr);

}  // namespace uscal
