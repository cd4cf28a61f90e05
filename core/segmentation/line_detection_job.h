#pragma once
// Line detection over a whole tracked sequence (the controller behind `uscal detect-lines`
// and the GUI's batch; architecture.md "Long jobs"). Frames are pulled one at a time from a
// FrameSource (e.g. SequenceMetafileReader::ReadNextFrame, which inflates frame by frame)
// on the calling thread and handed through a bounded queue to a pool of worker threads, so
// a long sequence never has to be in memory decompressed: at most `queue_frames` decoded
// frames wait at any time. Each frame's detection depends only on that frame, so the
// results, kept in frame order, are the same for any number of threads.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/data/line_record.h"
#include "core/data/tracked_frame.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/line_detector_options.h"
#include "core/util/job_control.h"

namespace uscal {

// Fills the next frame; false after the last one. May throw (InputError on a corrupt file).
using FrameSource = std::function<bool(TrackedFrame*)>;

struct LineDetectionJobOptions {
  LineDetectorOptions detector;
  int threads = 0;       // worker threads; 0: one per hardware thread
  int queue_frames = 0;  // decoded frames allowed to wait; 0: two per worker
  // When set, one PNG per frame, "<overlay_dir>/frame_0000.png" (DrawLineOverlay). The
  // folder must exist.
  std::string overlay_dir;

  bool IsValid(std::string* why) const;
  int WorkerCount() const;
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
