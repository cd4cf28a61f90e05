#include "core/segmentation/frame_pipeline.h"

#include <cstdio>
#include <filesystem>

namespace uscal {

bool FrameJobOptions::IsValid(std::string* why) const {
  if (threads < 0) return *why = "threads must be >= 0 (0: one per hardware thread)", false;
  if (queue_frames < 0) return *why = "queue_frames must be >= 0 (0: two per worker)", false;
  return true;
}

int FrameJobOptions::WorkerCount() const {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

FramePipelineSettings FrameJobOptions::Settings(const std::string& progress_label,
                                                int64_t total_frames) const {
  FramePipelineSettings settings;
  settings.workers = WorkerCount();
  settings.queue_frames = queue_frames;
  settings.progress_label = progress_label;
  settings.total_frames = total_frames;
  return settings;
}

std::string FrameJobOptions::OverlayPath(int frame) const {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04d.png", frame);
  return (std::filesystem::path(overlay_dir) / name).string();
}

std::string CountsText(const std::map<std::string, int>& counts) {
  if (counts.empty()) return "";
  std::string text = " (";
  for (auto it = counts.begin(); it != counts.end(); ++it) {
    text += (it == counts.begin() ? "" : ", ") + it->first + " " + std::to_string(it->second);
  }
  return text + ")";
}

}  // namespace uscal
