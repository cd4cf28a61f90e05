// The calibration session's plane-phantom line detection: phantom, ROI, detector settings,
// preview frame, the batch detection and the accept/reject toggle of a frame.
#include <memory>
#include <random>
#include <string>
#include <utility>

#include "core/segmentation/line_detector.h"
#include "core/session/calibration_session_component.h"
#include "core/session/calibration_session_internal.h"

namespace uscal {

// --- Settings ----------------------------------------------------------------------------

bool CalibrationSessionComponent::RequestSetPhantom(SimulatedPhantom phantom) {
  if (!machine_.Process(I::kRequestSetPhantom)) return false;
  document_.phantom = phantom;
  // The RANSAC threshold follows the residual's dimension (calibration_options.h).
  document_.calibration.ransac.max_error = DefaultRansacThreshold(MethodFor(phantom));
  KeepAnnotatedFeatures();
  if (suggested_frames_ == 0) StartSuggestions();
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetRoi(RoiShape roi) {
  if (machine_.Accepts(I::kRequestSetRoi)) {
    std::string why;
    if (!roi.IsValid(&why)) return Fail(why);
    if (!roi.ToRegion().FitsInImage(sequence_->width, sequence_->height)) {
      return Fail("the ROI must lie inside the " + std::to_string(sequence_->width) + " x " +
                  std::to_string(sequence_->height) + " image");
    }
  }
  if (!machine_.Process(I::kRequestSetRoi)) return false;
  document_.roi = std::move(roi);
  KeepAnnotatedFeatures();
  StartSuggestions();  // the suggestions are searched inside the ROI
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestSetDetectorOptions(const LineDetectorOptions& options) {
  if (machine_.Accepts(I::kRequestSetDetectorOptions)) {
    LineDetectorOptions with_roi = options;
    with_roi.roi = document_.roi->ToRegion();
    std::string why;
    if (!with_roi.IsValid(&why)) return Fail("line detector: " + why);
  }
  if (!machine_.Process(I::kRequestSetDetectorOptions)) return false;
  document_.line_detector = options;
  document_.line_detector.roi = RegionOfInterest();
  KeepAnnotatedFeatures();
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestSetSampleFrame(int frame) {
  if (machine_.Accepts(I::kRequestSetSampleFrame) && (frame < 0 || frame >= frame_count())) {
    return Fail("there is no frame " + std::to_string(frame) + " (the data has " +
                std::to_string(frame_count()) + " frames)");
  }
  if (!machine_.Process(I::kRequestSetSampleFrame)) return false;
  document_.sample_frame = frame;
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestRandomSampleFrame() {
  if (!machine_.Accepts(I::kRequestSetSampleFrame)) {
    return machine_.Process(I::kRequestSetSampleFrame);
  }
  std::uniform_int_distribution<int> pick(0, frame_count() - 1);
  return RequestSetSampleFrame(pick(sample_random_));
}

std::optional<LineDetectorOptions> CalibrationSessionComponent::DetectorOptions(
    std::string* why) const {
  if (!document_.roi) {
    *why = "no ROI yet: load data first";
    return std::nullopt;
  }
  LineDetectorOptions options = document_.line_detector;
  options.roi = document_.roi->ToRegion();
  if (!options.IsValid(why)) return std::nullopt;
  return options;
}

std::optional<LineDetection> CalibrationSessionComponent::PreviewDetection(int frame,
                                                                          std::string* why) const {
  if (!sequence_ || frame < 0 || frame >= frame_count()) {
    *why = "no such frame";
    return std::nullopt;
  }
  const auto options = DetectorOptions(why);
  if (!options) return std::nullopt;
  const LineDetector detector(*options, sequence_->width, sequence_->height);
  return detector.Detect(sequence_->frames[frame].image);
}

// --- Detection -----------------------------------------------------------------------------

void CalibrationSessionComponent::ClearFeatures() {
  ClearResult();
  detections_.clear();
  document_.lines.clear();
  document_.accepted_by_hand.clear();
}

bool CalibrationSessionComponent::RequestDetectLines() {
  std::string why;
  std::optional<LineDetectorOptions> options;
  if (machine_.Accepts(I::kRequestDetectLines)) {
    if (annotating()) {
      return Fail(std::string("the ") + PhantomName(document_.phantom) +
                  " phantom's targets are clicked, not detected: annotate the frames "
                  "(Enter accepts a suggestion)");
    }
    options = DetectorOptions(&why);
    if (!options) return Fail("line detector: " + why);
  }
  if (!machine_.Process(I::kRequestDetectLines)) return false;
  auto detected = std::make_shared<std::vector<LineDetection>>();
  std::shared_ptr<const TrackedSequence> sequence = sequence_;
  detection_job_.RequestStart(
      [sequence, options = *options, detected](JobControl* control) {
        const LineDetector detector(options, sequence->width, sequence->height);
        const int64_t total = static_cast<int64_t>(sequence->frames.size());
        detected->reserve(sequence->frames.size());
        for (const TrackedFrame& frame : sequence->frames) {
          if (Cancelled(control)) return JobOutcome::Cancelled();
          detected->push_back(detector.Detect(frame.image));
          ReportProgress(control, "detecting lines", static_cast<int64_t>(detected->size()), total);
        }
        // No line at all is not a result to calibrate from: say what to change.
        for (const LineDetection& detection : *detected) {
          if (detection.accepted) return JobOutcome::Succeeded();
        }
        return JobOutcome::Failed(
            "no frame has an accepted line; check on a few frames that the ROI covers the "
            "plane's echo, then lower T or p, or widen d");
      },
      [this, detected](const JobOutcome& outcome) { FinishDetection(outcome, detected.get()); });
  Changed();
  return true;
}

void CalibrationSessionComponent::FinishDetection(const JobOutcome& outcome,
                                                  std::vector<LineDetection>* detected) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      detections_ = std::move(*detected);
      for (size_t i = 0; i < detections_.size(); ++i) {
        document_.lines.push_back(detections_[i].ToLineRecord(static_cast<int>(i)));
      }
      machine_.Process(I::kDetectionSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: machine_.Process(I::kDetectionCancelled); break;
    case JobOutcome::Kind::kFailed:
      machine_.Process(I::kDetectionFailed);
      Fail("line detection failed: " + outcome.message);
      break;
  }
  Changed();
}

bool CalibrationSessionComponent::RequestToggleFrame(int frame) {
  if (machine_.Accepts(I::kRequestToggleFrame)) {
    if (frame < 0 || frame >= static_cast<int>(document_.lines.size())) {
      return Fail("there is no frame " + std::to_string(frame) + " to accept or reject");
    }
    const LineRecord& record = document_.lines[frame];
    if (!document_.FrameAccepted(record) && !record.has_line) {
      return Fail("frame " + std::to_string(frame) + " has no line (" + record.reason +
                  "), so it cannot be accepted; adjust the ROI or the detector settings");
    }
  }
  if (!machine_.Process(I::kRequestToggleFrame)) return false;
  const LineRecord& record = document_.lines[frame];
  const bool accepted = !document_.FrameAccepted(record);
  if (accepted == record.accepted) {
    document_.accepted_by_hand.erase(frame);  // back to the detector's verdict
  } else {
    document_.accepted_by_hand[frame] = accepted;
  }
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestCancel() { return machine_.Process(I::kRequestCancel); }

}  // namespace uscal
