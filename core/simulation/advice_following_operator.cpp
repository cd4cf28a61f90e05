#include "core/simulation/advice_following_operator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/simulation/random_streams.h"

namespace uscal {
namespace {

constexpr std::array<std::pair<ProbeMotion, const char*>, 5> kMotionNames = {{
    {ProbeMotion::kTilt, "tilt"},
    {ProbeMotion::kRock, "rock"},
    {ProbeMotion::kTwist, "twist"},
    {ProbeMotion::kDepth, "depth"},
    {ProbeMotion::kLateral, "lateral"},
}};

bool Contains(const std::vector<ProbeMotion>& motions, ProbeMotion motion) {
  return std::find(motions.begin(), motions.end(), motion) != motions.end();
}

}  // namespace

bool OperatorOptions::IsValid(std::string* why) const {
  const bool ok = std::isfinite(reaction_min_s) && std::isfinite(reaction_max_s) &&
                  std::isfinite(ramp_s) && reaction_min_s >= 0 &&
                  reaction_max_s >= reaction_min_s && ramp_s > 0;
  if (!ok && why != nullptr) {
    *why = "the operator's reaction time must be 0 <= min <= max and its ramp > 0 s";
  }
  return ok;
}

const char* ProbeMotionName(ProbeMotion motion) {
  for (const auto& [key, name] : kMotionNames) {
    if (key == motion) return name;
  }
  return "?";
}

std::optional<ProbeMotion> ParseProbeMotion(const std::string& name) {
  for (const auto& [key, text] : kMotionNames) {
    if (name == text) return key;
  }
  return std::nullopt;
}

AdviceFollowingOperator::AdviceFollowingOperator(uint64_t seed, std::vector<ProbeMotion> held,
                                                 OperatorOptions options)
    : options_(options),
      held_(held),
      initially_held_(std::move(held)),
      rng_(MakeStream(seed, RandomStream::kOperator)) {}

std::optional<OperatorReaction> AdviceFollowingOperator::Hear(HeardAdvice advice) {
  if (!heard_.empty()) advice.time_s = std::max(advice.time_s, heard_.back().time_s);
  heard_.push_back(advice);
  const auto named = std::find_if(advice.motions.begin(), advice.motions.end(),
                                  [this](ProbeMotion m) { return Contains(held_, m); });
  if (named == advice.motions.end()) return std::nullopt;
  held_.erase(std::find(held_.begin(), held_.end(), *named));
  std::uniform_real_distribution<double> delay(options_.reaction_min_s, options_.reaction_max_s);
  OperatorReaction reaction;
  reaction.motion = *named;
  reaction.advised_s = advice.time_s;
  reaction.start_s = advice.time_s + delay(rng_);
  reaction.full_s = reaction.start_s + options_.ramp_s;
  reactions_.push_back(reaction);
  return reaction;
}

double AdviceFollowingOperator::Gain(ProbeMotion motion, double t) const {
  if (!Contains(initially_held_, motion)) return 1;
  for (const OperatorReaction& reaction : reactions_) {
    if (reaction.motion != motion) continue;
    const double x = std::clamp((t - reaction.start_s) / (reaction.full_s - reaction.start_s),
                                0.0, 1.0);
    return x * x * (3 - 2 * x);  // smoothstep: the motion starts and arrives without a jerk
  }
  return 0;
}

std::optional<AdviceFollowingOperator> OperatorFor(ScanProtocol protocol, uint64_t seed,
                                                   const std::vector<HeardAdvice>& history) {
  std::vector<ProbeMotion> held;
  if (protocol == ScanProtocol::kOperatorFollowsAdvice) {
    held = {ProbeMotion::kTilt, ProbeMotion::kRock, ProbeMotion::kTwist};
  } else if (protocol == ScanProtocol::kOperatorNoTiltFollowsAdvice) {
    held = {ProbeMotion::kTilt, ProbeMotion::kRock};
  } else {
    return std::nullopt;
  }
  AdviceFollowingOperator person(seed, std::move(held));
  for (const HeardAdvice& advice : history) person.Hear(advice);
  return person;
}

}  // namespace uscal
