#pragma once
// Temporal calibration (beyond the seeds; PLUS does the same in fCal): the video-tracker
// latency from a recording of a plane (water-tank floor, Cambridge bar) scanned while the
// probe moves up and down. The plane's line, found in each image by Prager's line detector,
// moves in the image as the probe moves; the tracker sees the same motion, shifted in time by
// the latency. The lag that best aligns the two signals is the latency.
//
// Signals: the video signal is the line's v at the ROI's centre column (pixels); the tracker
// signal is the probe's pose. PLUS projects the sensor's position on the principal axis of
// motion, which works for a probe moved straight up and down; here the height is regressed
// at each trial lag on the pose at (frame time + lag), affine in its position and rotation
// entries (temporal_calibration.cpp says why that model holds), so tilts and sideways sweeps
// do not spoil the alignment. The lag with the best fit (largest R^2) wins, refined by a
// parabola through its neighbours.
//
// Sign: the result is the tracker lag L, meaning the tracker reading stamped t describes the
// probe at t - L (the simulator's latency_s); set AcquisitionOptions::video_time_offset_s to
// L to pair each image with the pose at the moment it shows.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/data/tracked_frame.h"
#include "core/segmentation/line_detector_options.h"
#include "core/util/job_control.h"

namespace uscal {

struct TemporalCalibrationOptions {
  // The ROI and parameters of the line detector; an empty ROI means the whole image.
  LineDetectorOptions line_detector;
  double max_lag_s = 0.5;       // lags searched: -max_lag_s .. +max_lag_s
  double lag_step_s = 0.001;    // the search grid, before the parabolic refinement
  std::string probe_transform = "ProbeToTracker";
  int min_frames = 40;          // frames with a line and a pose needed (>= 20)
  double min_line_motion_px = 2.0;  // standard deviation of the line's height needed
  double min_fit = 0.5;         // R^2 of the best lag needed to trust it
  // The lag must stand out: the unexplained variance (1 - R^2) at the lags two frame periods
  // (at least 0.1 s) either side of the best must be at least this many times the best's. A
  // scan that moves every degree of freedom at once lets the affine model absorb a shifted
  // pose (1 - R^2 changes by 4-50 % over +-0.2 s), and the best lag is then one of the
  // frame-rate ripples: 0.45 s found on a 0.05 s latency. Up-and-down scans give 5-24 times.
  double min_lag_contrast = 2.0;

  bool IsValid(std::string* why) const;
};

struct TemporalCalibrationReport {
  double tracker_lag_s = 0;     // L: set video_time_offset_s = L
  double fit = 0;               // R^2 of the line's height on the pose at the best lag
  double frame_period_s = 0;    // median spacing of the frames used
  int frames = 0, frames_used = 0, frames_without_line = 0, frames_without_pose = 0;
  double line_motion_px = 0;    // standard deviation of the line's height
  std::vector<std::pair<double, double>> fit_by_lag;  // (lag, R^2) over the grid, for plots
  std::vector<std::string> warnings;

  // "tracker lag 0.100 s (video_time_offset_s = 0.100), R^2 0.998, 187 of 200 frames".
  std::string BriefReport() const;
  std::string FullReport() const;
};

// Throws InputError for invalid options and UnidentifiableError when the recording cannot
// determine the lag (too few lines, the line barely moves, no lag fits), saying what to
// record instead.
TemporalCalibrationReport CalibrateVideoLatency(const TrackedSequence& sequence,
                                                const TemporalCalibrationOptions& options,
                                                const JobControl* control = nullptr);

// The same with the frames given one at a time (a streaming reader): each image is used and
// dropped, so a long recording needs the memory of one frame, not of all. `next` fills the
// next frame and returns false after the last; `width`, `height` and `frames` are the
// sequence's (0 x 0: tracker-only).
using NextFrame = std::function<bool(TrackedFrame* frame)>;
TemporalCalibrationReport CalibrateVideoLatency(int width, int height, int frames, const NextFrame& next,
                                                const TemporalCalibrationOptions& options,
                                                const JobControl* control = nullptr);

}  // namespace uscal
