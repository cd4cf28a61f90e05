#pragma once
// A simulated operator who follows the live calibration's advice (issue 20, item 4): the
// scan starts poorly (translation only, or without tilt) and each motion held back is
// added only once the advice names it, after a person's reaction time, and then faded in
// smoothly so the probe's pose and velocity stay continuous. The motion itself is the
// scan trajectory's (core/simulation/scan_trajectory.h); the operator only scales each
// held motion by a gain in [0, 1] that depends on the time and on the advice heard so far.
// Deterministic for a seed and an advice history, so a live run can be replayed (the
// history is kept in the simulation's options and its truth, docs/formats.md 2.4).
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/simulation/heard_advice.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

// The operator's reply to one piece of advice: from `start_s` (the advice's time plus the
// reaction time) it adds `motion`, which moves with its full range from `full_s`.
struct OperatorReaction {
  ProbeMotion motion = ProbeMotion::kTilt;
  double advised_s = 0;
  double start_s = 0;
  double full_s = 0;
};

struct OperatorOptions {
  // A person's delay between reading the advice and acting on it, drawn uniformly per
  // reaction (visual choice reaction times are 0.4-0.8 s; a sonographer also has to
  // decide how to turn the probe).
  double reaction_min_s = 0.5;
  double reaction_max_s = 1.0;
  // From rest to the full motion: a smooth start (zero acceleration jump at both ends).
  double ramp_s = 1.5;

  bool IsValid(std::string* why) const;
};

// "tilt", "rock", "twist", "depth", "lateral" (the status's coverage names).
const char* ProbeMotionName(ProbeMotion motion);
std::optional<ProbeMotion> ParseProbeMotion(const std::string& name);

class AdviceFollowingOperator {
 public:
  // `held`: the motions left out until the advice names them. `seed` draws the reaction
  // times, in the order of the reactions.
  AdviceFollowingOperator(uint64_t seed, std::vector<ProbeMotion> held,
                          OperatorOptions options = {});

  // Advice heard at `advice.time_s`, which must not be earlier than the last heard (a later
  // time is used instead). When it names motions still held, the operator adds the first
  // of them (one new motion at a time, as a person would) and returns that reaction.
  std::optional<OperatorReaction> Hear(HeardAdvice advice);

  // The scale of `motion` at time t: 1 for motions never held; 0 for held ones until the
  // reaction starts, then rising as smoothstep to 1 at full_s (continuous with its slope).
  double Gain(ProbeMotion motion, double t) const;

  const std::vector<HeardAdvice>& heard() const { return heard_; }
  const std::vector<OperatorReaction>& reactions() const { return reactions_; }

 private:
  OperatorOptions options_;
  std::vector<ProbeMotion> held_;  // still held (not yet advised)
  std::vector<ProbeMotion> initially_held_;
  std::mt19937_64 rng_;
  std::vector<HeardAdvice> heard_;
  std::vector<OperatorReaction> reactions_;
};

// The operator of a protocol that follows advice (ScanProtocol::kOperatorFollowsAdvice...),
// having heard `history` in order; none for the other protocols.
std::optional<AdviceFollowingOperator> OperatorFor(ScanProtocol protocol, uint64_t seed,
                                                   const std::vector<HeardAdvice>& history);

}  // namespace uscal
