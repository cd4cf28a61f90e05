#include "devices/acquisition_stats.h"

#include <cstdio>

#include "core/geometry/frames.h"

namespace uscal {

std::string AcquisitionStats::BriefReport() const {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: %.1f frames/s, tracker %.1f Hz, %lld received, %lld recorded, %lld dropped, "
                "%lld without pose, %lld triggers",
                AcquisitionStateName(state), video_rate_hz, tracker_rate_hz, frames_received,
                frames_recorded, frames_dropped, frames_without_pose, triggers);
  std::string text = line;
  if (skipped.empty()) return text;
  const long long total = MessagesSkipped();
  text += ", " + std::to_string(total) + (total == 1 ? " message" : " messages") + " skipped (";
  for (size_t i = 0; i < skipped.size(); ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(skipped[i].second) + " " + skipped[i].first;
  }
  return text + ")";
}

long long AcquisitionStats::MessagesSkipped() const {
  long long total = 0;
  for (const auto& reason : skipped) total += reason.second;
  return total;
}

void AcquisitionStats::CountSkipped(const std::string& reason) {
  for (auto& counted : skipped) {
    if (counted.first == reason) {
      ++counted.second;
      return;
    }
  }
  skipped.emplace_back(reason, 1);
}

std::string AcquisitionStats::FullReport() const {
  std::string text = BriefReport() + "\n";
  if (!recording_path.empty()) text += "recording to " + recording_path + "\n";
  for (const DeviceHealth& d : devices) {
    text += "device " + d.device + ": " +
            (d.reported ? DeviceStatusName(d.status) : "waiting") +
            (d.message.empty() ? "" : " (" + d.message + ")") + "\n";
  }
  for (const ToolPose& pose : last_poses) {
    TransformName name;
    const std::string label =
        ParsePlusTransformName(pose.transform, &name) ? name.TargetFromSource() : pose.transform;
    char head[128];
    std::snprintf(head, sizeof(head), "%s at %.3f s%s (mm):\n", label.c_str(), pose.timestamp,
                  pose.status == TransformStatus::kOk ? "" : " INVALID");
    text += head;
    for (int r = 0; r < 3; ++r) {
      char row[128];
      std::snprintf(row, sizeof(row), "  %10.4f %10.4f %10.4f %10.3f\n", pose.matrix(r, 0),
                    pose.matrix(r, 1), pose.matrix(r, 2), pose.matrix(r, 3));
      text += row;
    }
  }
  return text;
}

}  // namespace uscal
