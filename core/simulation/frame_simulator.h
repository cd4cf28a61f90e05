#pragma once
// The simulated examination one frame at a time: the poses the tracker reports (noise,
// latency, outliers, dropouts), the truth of the frame, and the scene its image is rendered
// from. `Simulate` (simulator.h) runs it over the whole scan; a live simulated source runs
// it as the scan is played, so an operator who follows advice can reply to what the live
// calibration said (devices/simulated_ultrasound.h). Frames must be made in order: the
// tracker's noise is one random stream.
#include <memory>

#include "core/simulation/bscan_renderer.h"
#include "core/simulation/scan_trajectory.h"
#include "core/simulation/simulator.h"

namespace uscal {

class FrameSimulator {
 public:
  // Throws InputError when !options.IsValid(). `person`: as ScanTrajectory's.
  explicit FrameSimulator(const SimulationOptions& options,
                          const AdviceFollowingOperator* person = nullptr);

  int frame_count() const { return trajectory_->frame_count(); }
  int next_frame() const { return next_; }
  double FrameTime(int frame) const { return trajectory_->FrameTime(frame); }
  // The pixels are rendered (from `scene`) by the caller, on any thread, with renderer().
  bool renders_images() const { return images_; }

  // Frame next_frame(): its timestamp, number and recorded transforms (no image), with its
  // truth appended to truth() and, when images are rendered, the scene of its image.
  void Next(TrackedFrame* frame, FrameScene* scene);

  const BScanRenderer& renderer() const { return *renderer_; }
  const SimulationTruth& truth() const { return truth_; }
  SimulationTruth TakeTruth() { return std::move(truth_); }

 private:
  SimulationOptions options_;
  ProbeModel probe_;
  PhantomModel phantom_;
  std::unique_ptr<ScanTrajectory> trajectory_;
  std::unique_ptr<BScanRenderer> renderer_;
  bool images_;
  Eigen::Matrix4d plane_from_probe_;
  std::mt19937_64 noise_;
  std::mt19937_64 outliers_;
  SimulationTruth truth_;
  int next_ = 0;
};

}  // namespace uscal
