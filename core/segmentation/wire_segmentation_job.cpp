#include "core/segmentation/wire_segmentation_job.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/segmentation/line_overlay.h"
#include "core/segmentation/wire_overlay.h"

namespace uscal {

TrackedPoints WireSegmentationJobReport::ToTrackedPoints(
    const std::optional<Eigen::Matrix4d>& reference_from_phantom) const {
  TrackedPoints points;
  for (size_t i = 0; i < frames.size(); ++i) {
    const SegmentedFrame& frame = frames[i];
    if (!frame.segmentation.ok() || !frame.tracker_from_probe) continue;
    std::optional<Eigen::Matrix4d> tracker_from_phantom;
    if (reference_from_phantom && frame.tracker_from_reference) {
      tracker_from_phantom = *frame.tracker_from_reference * *reference_from_phantom;
    }
    for (const LabelledWireDot& dot : frame.segmentation.dots) {
      TrackedPoint point;
      point.frame = static_cast<int>(i);
      point.label = dot.label;
      point.u = dot.position.x();
      point.v = dot.position.y();
      point.tracker_from_probe = *frame.tracker_from_probe;
      point.tracker_from_phantom = tracker_from_phantom;
      points.push_back(point);
    }
  }
  return points;
}

std::string WireSegmentationJobReport::BriefReport() const {
  std::ostringstream out;
  const int count = static_cast<int>(frames.size());
  out << count << " frames: " << segmented << " segmented, " << count - segmented << " not"
      << CountsText(failed_by_status);
  if (cancelled) out << "; cancelled";
  return out.str();
}

std::string WireSegmentationJobReport::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  for (size_t i = 0; i < frames.size(); ++i) {
    out << "frame " << i << ": " << frames[i].segmentation.BriefReport() << "\n";
  }
  return out.str();
}

WireSegmentationJob::WireSegmentationJob(const WireSegmenter& segmenter,
                                         WireSegmentationJobOptions options, FrameSource source,
                                         int64_t total_frames)
    : segmenter_(segmenter),
      options_(std::move(options)),
      source_(std::move(source)),
      total_frames_(total_frames) {}

WireSegmentationJobReport WireSegmentationJob::Run(JobControl* control) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("wire segmentation job: " + why);
  const FramePipelineSettings settings = options_.Settings("segmenting wires", total_frames_);
  const std::function<SegmentedFrame(int, const TrackedFrame&)> segment =
      [&](int index, const TrackedFrame& frame) {
        thread_local WireDotFinderBuffers buffers;  // one set per worker, reused frame after frame
        SegmentedFrame result;
        result.segmentation =
            segmenter_.Segment(frame.image_ok ? frame.image : GrayImage(), &buffers);
        result.tracker_from_probe = frame.Pose(kTrackerFromProbe);
        result.tracker_from_reference = frame.Pose(kTrackerFromReference);
        if (!options_.overlay_dir.empty()) {
          WritePng(DrawWireOverlay(frame.image, segmenter_, result.segmentation,
                                   "frame " + std::to_string(index)),
                   options_.OverlayPath(index));
        }
        return result;
      };
  FramePipelineOutput<SegmentedFrame> output =
      RunFramePipeline(source_, settings, segment, control);

  WireSegmentationJobReport report;
  report.cancelled = output.cancelled;
  report.frames = std::move(output.results);
  for (const SegmentedFrame& frame : report.frames) {
    if (frame.segmentation.ok()) {
      ++report.segmented;
    } else {
      ++report.failed_by_status[frame.segmentation.status];
    }
  }
  return report;
}

}  // namespace uscal
