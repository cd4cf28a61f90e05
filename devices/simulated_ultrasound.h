#pragma once
// The simulated device pair, the default source everywhere (issue 9): the simulator of
// core/simulation as a live ultrasound machine and tracker at the simulation's frame rate,
// with its noise, outliers, dropouts and video-tracker latency (the pose delivered with the
// image stamped t is the tracker's reading of the probe at t - latency_s, as in the
// simulator). The scan is simulated when the device starts, then replayed in real time.
#include <memory>

#include "core/simulation/simulation_options.h"
#include "devices/sequence_playback.h"

namespace uscal {

// Throws std::invalid_argument when the options are not valid (callers check IsValid()).
std::shared_ptr<SequencePlayback> MakeSimulatedUltrasound(const SimulationOptions& simulation,
                                                          const PlaybackOptions& playback = {});

}  // namespace uscal
