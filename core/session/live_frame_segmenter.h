#pragma once
// How a live calibration segments one frame, by its phantom's method (issue 20, item 1):
// Prager's line detector for the plane phantoms; the automatic, labelled wire-dot
// segmentation for wire phantoms with N patterns (WireSegmenter, the code `uscal
// segment-wires` runs); the point-target detector's suggestions for the cross-wire, which
// the user confirms (LiveCalibrationComponent::RequestConfirmSuggestion).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"
#include "core/data/tracked_point.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/point_target_detector.h"
#include "core/segmentation/wire_segmentation.h"
#include "core/session/live_calibration_options.h"

namespace uscal {

class LineDetector;
class WireSegmenter;
struct WireDotFinderBuffers;

// A frame's segmentation, for the observations and the live image's overlay.
struct LiveSegmentedFrame {
  long long index = 0;      // 0-based, in the order frames were added
  double timestamp = 0;
  LiveFeatures features = LiveFeatures::kLines;
  LineDetection detection;  // kLines: the line detector's verdict and line
  WireSegmentation wires;   // kWireDots: ok() with one labelled dot per wire
  // kSuggestions: the detector's candidates, strongest first (the first is offered).
  std::vector<PointTargetCandidate> suggestions;
  bool has_pose = false;    // the frame has a valid ProbeToTracker

  // A line accepted, or every wire's dot labelled, with the probe's pose. A suggestion is
  // not a feature until it is confirmed.
  bool has_features() const;
};

class LiveFrameSegmenter {
 public:
  // For frames of width x height; throws InputError saying why the options cannot segment
  // them (a ROI beyond the image, wire parameters that do not fit).
  LiveFrameSegmenter(const LiveCalibrationOptions& options, int width, int height);
  ~LiveFrameSegmenter();
  LiveFrameSegmenter(const LiveFrameSegmenter&) = delete;
  LiveFrameSegmenter& operator=(const LiveFrameSegmenter&) = delete;

  // Not reentrant (its buffers): one batch of frames at a time.
  LiveSegmentedFrame Segment(const TrackedFrame& frame, long long index);
  // The labelled dots of a kWireDots frame as observations (formats.md 2.1), with
  // PhantomToTracker when the frame records it, or its ReferenceToTracker and the setup's
  // Phantom->Reference give it; none when the frame was not segmented.
  TrackedPoints WireDots(const LiveSegmentedFrame& segmented, const TrackedFrame& frame) const;

  int width() const { return width_; }
  int height() const { return height_; }
  // The ROI's columns as a fraction of the image's width (1 without a ROI).
  double roi_width_fraction() const { return roi_width_fraction_; }

 private:
  LiveFeatures features_;
  int width_, height_;
  double roi_width_fraction_ = 1;
  RegionOfInterest roi_;
  std::optional<Eigen::Matrix4d> reference_from_phantom_;
  std::unique_ptr<LineDetector> lines_;
  std::unique_ptr<WireSegmenter> wires_;
  std::unique_ptr<WireDotFinderBuffers> buffers_;
  std::unique_ptr<PointTargetDetector> points_;
};

// The confirmed suggestion of a frame as an observation: the point target's position with
// the frame's poses (PhantomToTracker when recorded).
TrackedPoint ConfirmedPoint(const PointTargetCandidate& suggestion, const TrackedFrame& frame,
                            long long index);

}  // namespace uscal
