#include "core/segmentation/line_detection_job.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/segmentation/line_detector.h"
#include "core/segmentation/line_overlay.h"

namespace uscal {

bool LineDetectionJobOptions::IsValid(std::string* why) const {
  return detector.IsValid(why) && FrameJobOptions::IsValid(why);
}

LineRecords LineDetectionJobReport::ToLineRecords() const {
  LineRecords records;
  for (size_t i = 0; i < detections.size(); ++i) {
    records.push_back(detections[i].ToLineRecord(static_cast<int>(i)));
  }
  return records;
}

std::string LineDetectionJobReport::BriefReport() const {
  std::ostringstream out;
  const int frames = static_cast<int>(detections.size());
  out << frames << " frames: " << accepted << " accepted, " << frames - accepted << " rejected"
      << CountsText(rejected_by_reason);
  if (cancelled) out << "; cancelled";
  return out.str();
}

std::string LineDetectionJobReport::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  for (size_t i = 0; i < detections.size(); ++i) {
    out << "frame " << i << ": " << detections[i].BriefReport() << "\n";
  }
  return out.str();
}

LineDetectionJob::LineDetectionJob(LineDetectionJobOptions options, int width, int height,
                                   FrameSource source, int64_t total_frames)
    : options_(std::move(options)),
      width_(width),
      height_(height),
      source_(std::move(source)),
      total_frames_(total_frames) {}

LineDetectionJobReport LineDetectionJob::Run(JobControl* control) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("line detection job: " + why);
  const LineDetector detector(options_.detector, width_, height_);
  const FramePipelineSettings settings = options_.Settings("detecting lines", total_frames_);
  const std::function<LineDetection(int, const TrackedFrame&)> detect =
      [&](int index, const TrackedFrame& frame) {
        LineDetection detection = detector.Detect(frame.image_ok ? frame.image : GrayImage());
        if (!options_.overlay_dir.empty()) {
          WritePng(DrawLineOverlay(frame.image, options_.detector.roi, detection,
                                   "frame " + std::to_string(index)),
                   options_.OverlayPath(index));
        }
        return detection;
      };
  FramePipelineOutput<LineDetection> output = RunFramePipeline(source_, settings, detect, control);

  LineDetectionJobReport report;
  report.cancelled = output.cancelled;
  report.detections = std::move(output.results);
  for (const LineDetection& detection : report.detections) {
    if (detection.accepted) {
      ++report.accepted;
    } else {
      ++report.rejected_by_reason[detection.reason];
    }
  }
  return report;
}

}  // namespace uscal
