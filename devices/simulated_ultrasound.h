#pragma once
// The simulated device pair, the default source everywhere (issue 9): the simulator of
// core/simulation as a live ultrasound machine and tracker at the simulation's frame rate,
// with its noise, outliers, dropouts and video-tracker latency (the pose delivered with the
// image stamped t is the tracker's reading of the probe at t - latency_s, as in the
// simulator). The scan is simulated when the device starts, then replayed in real time;
// with a protocol whose operator follows advice (issue 20) each frame is made as it is due,
// so the operator can reply to what the live calibration said of the frames before.
#include <memory>
#include <mutex>
#include <vector>

#include "core/simulation/advice_following_operator.h"
#include "core/simulation/simulation_options.h"
#include "devices/sequence_playback.h"

namespace uscal {

// How the live calibration's advice reaches the simulated operator of a running source
// (--protocol operator-follows-advice): whoever shows the status passes on the motion its
// advice names; the source's operator hears it with the next frame it makes. Thread safe.
class SimulatedOperatorLink {
 public:
  // The motions the advice names now, in its order (none: it names none). Only changes
  // are passed on.
  void Advise(std::vector<ProbeMotion> motions);
  // What the operator heard so far (scan times) and how it replied.
  std::vector<HeardAdvice> Heard() const;
  std::vector<OperatorReaction> Reactions() const;

  // The source's side: `person` hears the advice given since the last call at `time_s`,
  // the time of the frame about to be made.
  void DeliverTo(AdviceFollowingOperator* person, double time_s);

 private:
  mutable std::mutex mutex_;
  bool advised_ = false;
  std::vector<ProbeMotion> last_;
  std::vector<std::vector<ProbeMotion>> pending_;
  std::vector<HeardAdvice> heard_;
  std::vector<OperatorReaction> reactions_;
};

// Throws std::invalid_argument when the options are not valid (callers check IsValid()).
// `link`: the advice for an operator who follows it (none: that operator hears nothing).
std::shared_ptr<SequencePlayback> MakeSimulatedUltrasound(
    const SimulationOptions& simulation, const PlaybackOptions& playback = {},
    std::shared_ptr<SimulatedOperatorLink> link = nullptr);

}  // namespace uscal
