#include "devices/pose_history.h"

#include <algorithm>

#include "core/geometry/pose_interpolation.h"

namespace uscal {

namespace {
bool Earlier(const ToolPose& a, const ToolPose& b) { return a.timestamp < b.timestamp; }
}  // namespace

PoseHistory::PoseHistory(double max_gap_s, std::vector<std::string> required_tools)
    : max_gap_s_(max_gap_s), tools_(std::move(required_tools)) {
  for (const std::string& tool : tools_) samples_[tool];
}

void PoseHistory::Add(const ToolPose& pose) {
  auto [it, inserted] = samples_.try_emplace(pose.transform);
  if (inserted) tools_.push_back(pose.transform);
  std::deque<ToolPose>& samples = it->second;
  if (samples.empty() || samples.back().timestamp <= pose.timestamp) {
    samples.push_back(pose);
  } else {
    samples.insert(std::upper_bound(samples.begin(), samples.end(), pose, Earlier), pose);
  }
}

bool PoseHistory::Settled(double t) const {
  for (const auto& [tool, samples] : samples_) {
    if (samples.empty() || samples.back().timestamp < t) return false;
  }
  return true;
}

FrameTransform PoseHistory::PoseAt(const std::deque<ToolPose>& samples, double t) const {
  FrameTransform result;  // INVALID identity unless a good bracket is found
  ToolPose probe;
  probe.timestamp = t;
  // First sample strictly after t; the one before it is the last at or before t.
  const auto after = std::upper_bound(samples.begin(), samples.end(), probe, Earlier);
  if (after == samples.begin()) return result;
  const ToolPose& before = *(after - 1);
  // An exact hit needs no second sample; otherwise the first sample after t must exist.
  if (before.timestamp != t && after == samples.end()) return result;
  const ToolPose& next = before.timestamp == t ? before : *after;
  if (before.status != TransformStatus::kOk || next.status != TransformStatus::kOk) return result;
  if (t - before.timestamp > max_gap_s_ || next.timestamp - t > max_gap_s_) return result;
  result.matrix =
      InterpolatePoseAtTime(before.timestamp, before.matrix, next.timestamp, next.matrix, t);
  result.status = TransformStatus::kOk;
  return result;
}

std::map<std::string, FrameTransform> PoseHistory::PosesAt(double t) const {
  std::map<std::string, FrameTransform> poses;
  for (const auto& [tool, samples] : samples_) poses[tool] = PoseAt(samples, t);
  return poses;
}

void PoseHistory::ForgetBefore(double t) {
  for (auto& [tool, samples] : samples_) {
    while (samples.size() >= 2 && samples[1].timestamp <= t) samples.pop_front();
  }
}

std::optional<ToolPose> PoseHistory::Latest(const std::string& tool) const {
  const auto it = samples_.find(tool);
  if (it == samples_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

}  // namespace uscal
