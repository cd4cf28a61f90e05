#pragma once
// Settings of the acquisition component (devices/acquisition_component.h) and of one
// recording. Plain structs with documented defaults; the CLI fills them from flags, the GUI
// binds its widgets to them.
#include <string>
#include <vector>

namespace uscal {

struct AcquisitionOptions {
  // Seconds added to every video timestamp before the tracker is looked up (PLUS's
  // LocalTimeOffsetSec of the video device). When the tracker reading stamped t describes
  // the probe at t - L (the tracker lags the video by L), set L here: `uscal
  // temporal-calibrate` estimates it.
  double video_time_offset_s = 0;
  // A tool's pose is INVALID for a frame when the tracker samples around the frame's time
  // are farther than this from it (0.1 s: two samples of a 20 Hz tracker, far shorter than
  // a freehand sweep takes to move the probe by millimetres).
  double max_pose_gap_s = 0.1;
  // Wall-clock seconds an image waits for the tracker to report a sample at or after its
  // time before it is paired with what there is (its pose then INVALID).
  double pairing_timeout_s = 0.5;
  // Video frames waiting in the component's queue before new ones are dropped (and
  // counted): bounds memory when the disk or the GUI falls behind.
  int max_queued_frames = 64;
  // Tools every frame carries, INVALID when the tracker does not report them.
  std::vector<std::string> required_tools = {"ProbeToTracker"};
  // "": a frame for every image (the video source sets the pace). A tool's name: a frame,
  // without an image, for every sample of that tool, and images are ignored. For the
  // tracker alone: a stylus pivoting about a fixed point (pivot calibration), points
  // digitized with a pointer one trigger each. Must be one of required_tools.
  std::string poses_only_tool;

  bool IsValid(std::string* why) const;
};

struct RecordingOptions {
  std::string path;            // the .igs.mha written incrementally
  int max_frames = 0;          // stop after this many recorded frames; 0: until stopped
  double max_duration_s = 0;   // stop after this span of frame timestamps; 0: until stopped
  // Stop (as RequestStop does) this many wall-clock seconds after the start, whatever the
  // devices deliver: bounds a recording whose peer stalls. 0: no bound.
  double max_wall_s = 0;

  bool IsValid(std::string* why) const;
};

}  // namespace uscal
