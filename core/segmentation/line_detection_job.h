#pragma once
// Line detection over a whole tracked sequence (the controller behind `uscal detect-lines`
// and the GUI's batch; architecture.md "Long jobs"), streamed through RunFramePipeline
// (frame_pipeline.h): frames from a FrameSource (e.g. SequenceMetafileReader::ReadNextFrame,
// which inflates frame by frame) go to a pool of worker threads, at most `queue_frames`
// decoded frames waiting at any time; the results are the same for any number of threads.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/data/line_record.h"
#include "core/data/tracked_frame.h"
#include "core/segmentation/frame_pipeline.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/line_detector_options.h"
#include "core/util/job_control.h"

namespace uscal {

// threads, queue_frames and overlay_dir (DrawLineOverlay) as every frame job.
struct LineDetectionJobOptions : FrameJobOptions {
  LineDetectorOptions detector;

  bool IsValid(std::string* why) const;
};

struct LineDetectionJobReport {
  bool cancelled = false;  // detections then hold the frames finished before the cancel
  std::vector<LineDetection> detections;  // one per frame, in frame order
  int accepted = 0;
  std::map<std::string, int> rejected_by_reason;

  LineRecords ToLineRecords() const;
  // "201 frames: 199 accepted, 2 rejected (low_consensus 2)".
  std::string BriefReport() const;
  // The brief line, then one line per frame.
  std::string FullReport() const;
};

class LineDetectionJob {
 public:
  // Frames must be width x height (others are rejected as no_image). `total_frames` is for
  // progress only (0 when unknown).
  LineDetectionJob(LineDetectionJobOptions options, int width, int height, FrameSource source,
                   int64_t total_frames = 0);

  // Throws std::invalid_argument for invalid options; rethrows what the source or the
  // overlay writer threw (after stopping the workers).
  LineDetectionJobReport Run(JobControl* control);

 private:
  LineDetectionJobOptions options_;
  int width_;
  int height_;
  FrameSource source_;
  int64_t total_frames_;
};

}  // namespace uscal
