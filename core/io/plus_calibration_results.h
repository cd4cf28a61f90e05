#pragma once
// PLUS fCal's calibration results file (ProbeCalibrationResult, written by
// vtkPlusProbeCalibrationAlgo): the Image->Probe matrix it found, its error report and, for
// every frame of the calibration and validation recordings, the wire dots it segmented with
// their wire names and the poses the frame was seen with. uscal reads it to compare against
// PLUS; it is never an input of a calibration.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/tracked_point.h"

namespace uscal {

struct PlusSegmentedDot {
  std::string wire;  // the phantom definition's wire name, e.g. "8:L1_h1"
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // u, v in pixels
};

struct PlusResultsFrame {
  int index = -1;                      // the frame's index in its recording
  std::string status;                  // SegmentationStatus: "OK", "Failed", ...
  std::vector<PlusSegmentedDot> dots;  // empty unless status is OK
  // From the TrackedFrame's fields, when present and OK.
  std::optional<Eigen::Matrix4d> tracker_from_probe;
  std::optional<Eigen::Matrix4d> tracker_from_reference;
  double timestamp = 0;

  bool segmented() const { return status == "OK" && !dots.empty(); }
};

struct PlusWireError2d {
  std::string wire;
  Eigen::Vector2d validation_mean_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d validation_std_px = Eigen::Vector2d::Zero();
};

struct PlusCalibrationResults {
  Eigen::Matrix4d probe_from_image = Eigen::Matrix4d::Identity();  // pixel -> mm
  // ReprojectionError3DStatistics: PLUS's middle-wire 3-D error, best 95 % (mm).
  double validation_mean_mm = 0, validation_std_mm = 0;
  double calibration_mean_mm = 0, calibration_std_mm = 0;
  std::vector<PlusWireError2d> wire_errors_2d;
  std::vector<PlusResultsFrame> calibration_frames;
  std::vector<PlusResultsFrame> validation_frames;
};

// Throws InputError (file, line, element, what) when the file is not such a document or a
// number does not parse.
PlusCalibrationResults ReadPlusCalibrationResults(const std::string& path);
PlusCalibrationResults ParsePlusCalibrationResults(std::string_view text, const std::string& path);

int CountSegmentedFrames(const std::vector<PlusResultsFrame>& frames);

// The dots of the segmented frames with a ProbeToTracker, one row per dot labelled with its
// wire (formats.md 2.1). With `reference_from_phantom` (the device set's Phantom->Reference)
// rows get PhantomToTracker = ReferenceToTracker x Phantom->Reference where the frame has a
// ReferenceToTracker.
TrackedPoints PlusResultsPoints(const std::vector<PlusResultsFrame>& frames,
                                const std::optional<Eigen::Matrix4d>& reference_from_phantom);

}  // namespace uscal
