#pragma once
// The recent poses of each tracked tool, and the pose of every tool at an image's timestamp:
// interpolated between the last sample at or before the time and the first at or after it
// (position linearly, rotation by slerp: core/geometry/pose_interpolation.h). A tool's pose
// is INVALID at that time when either sample is missing, is itself INVALID (tool not seen),
// or lies more than max_gap_s away: interpolating across a gap would invent motion.
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"
#include "devices/device.h"

namespace uscal {

class PoseHistory {
 public:
  // `required_tools` are waited for and reported (INVALID) even before their first sample,
  // so a frame never silently lacks its ProbeToTracker.
  PoseHistory(double max_gap_s, std::vector<std::string> required_tools);

  // Samples normally arrive in time order; a late one is inserted in its place.
  void Add(const ToolPose& pose);

  // True when every known tool has a sample at or after t: waiting longer cannot change
  // PosesAt(t).
  bool Settled(double t) const;
  // Every known tool's transform at time t.
  std::map<std::string, FrameTransform> PosesAt(double t) const;
  // Forgets samples no longer needed to pair images at or after t (keeps, per tool, the
  // last sample at or before t), so memory stays bounded during long recordings.
  void ForgetBefore(double t);

  // Known tools in first-seen order (required ones first).
  const std::vector<std::string>& tools() const { return tools_; }
  // The newest sample of a tool, if any.
  std::optional<ToolPose> Latest(const std::string& tool) const;

 private:
  FrameTransform PoseAt(const std::deque<ToolPose>& samples, double t) const;

  double max_gap_s_;
  std::vector<std::string> tools_;
  std::map<std::string, std::deque<ToolPose>> samples_;
};

}  // namespace uscal
