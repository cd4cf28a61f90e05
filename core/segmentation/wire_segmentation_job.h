#pragma once
// Wire-dot segmentation over a whole tracked sequence (the controller behind
// `uscal segment-wires` and the GUI's loading of an N-wire recording), streamed through
// RunFramePipeline (frame_pipeline.h) like the line detection job: frames are read on the
// calling thread and segmented on a pool of workers; the results are the same for any number
// of threads.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/tracked_point.h"
#include "core/segmentation/frame_pipeline.h"
#include "core/segmentation/wire_segmenter.h"
#include "core/util/job_control.h"

namespace uscal {

// threads, queue_frames and overlay_dir (DrawWireOverlay).
using WireSegmentationJobOptions = FrameJobOptions;

// One frame's segmentation with the poses it was taken with.
struct SegmentedFrame {
  WireSegmentation segmentation;
  std::optional<Eigen::Matrix4d> tracker_from_probe;      // ProbeToTracker, when OK
  std::optional<Eigen::Matrix4d> tracker_from_reference;  // ReferenceToTracker, when OK
};

struct WireSegmentationJobReport {
  bool cancelled = false;              // frames then hold the ones finished before the cancel
  std::vector<SegmentedFrame> frames;  // in frame order
  int segmented = 0;
  std::map<std::string, int> failed_by_status;

  // The labelled dots of the segmented frames that have a probe pose (formats.md 2.1), with
  // tracker_from_phantom = tracker_from_reference x reference_from_phantom when the phantom's
  // pose in its reference sensor is known and the frame has the reference's pose.
  TrackedPoints ToTrackedPoints(const std::optional<Eigen::Matrix4d>& reference_from_phantom) const;
  // "190 frames: 186 segmented, 4 not (no_pattern 3, too_few_dots 1)".
  std::string BriefReport() const;
  // The brief line, then one line per frame.
  std::string FullReport() const;
};

class WireSegmentationJob {
 public:
  // `total_frames` is for progress only (0 when unknown).
  WireSegmentationJob(const WireSegmenter& segmenter, WireSegmentationJobOptions options,
                      FrameSource source, int64_t total_frames = 0);

  // Throws std::invalid_argument for invalid options; rethrows what the source or the
  // overlay writer threw (after stopping the workers).
  WireSegmentationJobReport Run(JobControl* control);

 private:
  const WireSegmenter& segmenter_;
  WireSegmentationJobOptions options_;
  FrameSource source_;
  int64_t total_frames_;
};

}  // namespace uscal
