#include "devices/acquisition_options.h"

#include <algorithm>
#include <cmath>

namespace uscal {

namespace {
bool Fail(std::string* why, const std::string& text) {
  if (why != nullptr) *why = text;
  return false;
}
}  // namespace

bool AcquisitionOptions::IsValid(std::string* why) const {
  if (!std::isfinite(video_time_offset_s)) return Fail(why, "video_time_offset_s must be finite");
  if (!(max_pose_gap_s > 0)) return Fail(why, "max_pose_gap_s must be > 0");
  if (!(pairing_timeout_s > 0)) return Fail(why, "pairing_timeout_s must be > 0");
  if (max_queued_frames < 1) return Fail(why, "max_queued_frames must be >= 1");
  for (const std::string& tool : required_tools) {
    if (tool.empty()) return Fail(why, "required_tools has an empty name");
  }
  const bool required = std::find(required_tools.begin(), required_tools.end(),
                                  poses_only_tool) != required_tools.end();
  if (!poses_only_tool.empty() && !required) {
    return Fail(why, "poses_only_tool " + poses_only_tool + " is not one of required_tools");
  }
  return true;
}

bool RecordingOptions::IsValid(std::string* why) const {
  if (path.empty()) return Fail(why, "the recording needs an output path");
  const std::string suffix = ".igs.mha";
  if (path.size() < suffix.size() || path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return Fail(why, path + ": recordings are written as .igs.mha");
  }
  if (max_frames < 0) return Fail(why, "max_frames must be >= 0");
  if (!(max_duration_s >= 0) || !std::isfinite(max_duration_s)) {
    return Fail(why, "max_duration_s must be >= 0");
  }
  if (!(max_wall_s >= 0) || !std::isfinite(max_wall_s)) return Fail(why, "max_wall_s must be >= 0");
  return true;
}

}  // namespace uscal
