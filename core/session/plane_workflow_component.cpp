// The plane phantoms' workflow: its table, the detector's settings and preview, the batch
// detection and the accept/reject toggle of a frame.
#include "core/session/plane_workflow_component.h"

#include <memory>
#include <string>
#include <utility>

#include "core/segmentation/line_detector.h"

namespace uscal {

namespace {
using S = SessionState;
using I = SessionInput;
}  // namespace

std::vector<WorkflowMachine::Transition> PlaneWorkflowComponent::Table(
    WorkflowMachine::Action cancel_calibration) {
  const auto clear_features = [this] { ClearFeatures(); };
  const auto clear_result = [this] { context_->ClearResult(); };
  std::vector<WorkflowMachine::Transition> table =
      SharedWorkflowTransitions({clear_features, clear_result, std::move(cancel_calibration)});
  // New settings make the detected lines stale.
  for (I setting : {I::kRequestSetPhantom, I::kRequestSetRoi, I::kRequestSetDetectorOptions}) {
    table.push_back({S::kFramesLoaded, setting, S::kFramesLoaded, nullptr});
    for (S s : kFeatureStates) table.push_back({s, setting, S::kFramesLoaded, clear_features});
  }
  for (S s : kIdleDataStates) {
    table.push_back({s, I::kRequestDetectLines, S::kDetecting, clear_features});
  }
  table.push_back({S::kDetecting, I::kDetectionSucceeded, S::kFeaturesReady, nullptr});
  table.push_back({S::kDetecting, I::kDetectionFailed, S::kFramesLoaded, nullptr});
  table.push_back({S::kDetecting, I::kDetectionCancelled, S::kFramesLoaded, nullptr});
  table.push_back({S::kDetecting, I::kRequestCancel, S::kDetecting,
                   [this] { detection_job_.RequestCancel(); }});
  // A new verdict on a frame makes the calibration stale.
  table.push_back({S::kFeaturesReady, I::kRequestToggleFrame, S::kFeaturesReady, nullptr});
  for (S s : kResultStates) {
    table.push_back({s, I::kRequestToggleFrame, S::kFeaturesReady, clear_result});
  }
  return table;
}

PlaneWorkflowComponent::PlaneWorkflowComponent(SessionContext* context,
                                               WorkflowMachine::Action cancel_calibration)
    : context_(context),
      detection_job_("DetectionJob", context->runner),
      machine_("PlaneWorkflow", S::kNoData, WorkflowStateNames(/*with_detecting=*/true),
               SessionInputNames(), Table(std::move(cancel_calibration))) {
  detection_job_.SetProgressObserver([this](const JobProgress& progress) {
    if (context_->events.progress) context_->events.progress(progress);
  });
}

bool PlaneWorkflowComponent::RequestSetDetectorOptions(const LineDetectorOptions& options) {
  SessionDocument& document = context_->document;
  const bool done = context_->Request(I::kRequestSetDetectorOptions, [&] {
    LineDetectorOptions with_roi = options;
    with_roi.roi = document.roi->ToRegion();
    std::string why;
    return with_roi.IsValid(&why) || context_->Fail("line detector: " + why);
  });
  if (!done) return false;
  document.line_detector = options;
  document.line_detector.roi = RegionOfInterest();
  context_->Changed();
  return true;
}

std::optional<LineDetectorOptions> PlaneWorkflowComponent::DetectorOptions(std::string* why) const {
  const SessionDocument& document = context_->document;
  if (!document.roi) {
    *why = "no ROI yet: load data first";
    return std::nullopt;
  }
  LineDetectorOptions options = document.line_detector;
  options.roi = document.roi->ToRegion();
  if (!options.IsValid(why)) return std::nullopt;
  return options;
}

std::optional<LineDetection> PlaneWorkflowComponent::PreviewDetection(int frame,
                                                                     std::string* why) const {
  const auto& sequence = context_->sequence;
  if (!sequence || frame < 0 || frame >= context_->frame_count()) {
    *why = "no such frame";
    return std::nullopt;
  }
  const auto options = DetectorOptions(why);
  if (!options) return std::nullopt;
  const LineDetector detector(*options, sequence->width, sequence->height);
  return detector.Detect(sequence->frames[frame].image);
}

void PlaneWorkflowComponent::ClearFeatures() {
  context_->ClearResult();
  detections_.clear();
  context_->document.lines.clear();
  context_->document.accepted_by_hand.clear();
}

bool PlaneWorkflowComponent::RequestDetectLines() {
  std::optional<LineDetectorOptions> options;
  const bool done = context_->Request(I::kRequestDetectLines, [&] {
    std::string why;
    options = DetectorOptions(&why);
    return options.has_value() || context_->Fail("line detector: " + why);
  });
  if (!done) return false;
  auto detected = std::make_shared<std::vector<LineDetection>>();
  std::shared_ptr<const TrackedSequence> sequence = context_->sequence;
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
  context_->Changed();
  return true;
}

void PlaneWorkflowComponent::FinishDetection(const JobOutcome& outcome,
                                             std::vector<LineDetection>* detected) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      detections_ = std::move(*detected);
      for (size_t i = 0; i < detections_.size(); ++i) {
        context_->document.lines.push_back(detections_[i].ToLineRecord(static_cast<int>(i)));
      }
      context_->Process(I::kDetectionSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: context_->Process(I::kDetectionCancelled); break;
    case JobOutcome::Kind::kFailed:
      context_->Process(I::kDetectionFailed);
      context_->Fail("line detection failed: " + outcome.message);
      break;
  }
  context_->Changed();
}

bool PlaneWorkflowComponent::RequestToggleFrame(int frame) {
  SessionDocument& document = context_->document;
  const bool done = context_->Request(I::kRequestToggleFrame, [&] {
    if (frame < 0 || frame >= static_cast<int>(document.lines.size())) {
      return context_->Fail("there is no frame " + std::to_string(frame) + " to accept or reject");
    }
    const LineRecord& record = document.lines[frame];
    if (!document.FrameAccepted(record) && !record.has_line) {
      return context_->Fail("frame " + std::to_string(frame) + " has no line (" + record.reason +
                            "), so it cannot be accepted; adjust the ROI or the detector settings");
    }
    return true;
  });
  if (!done) return false;
  const LineRecord& record = document.lines[frame];
  const bool accepted = !document.FrameAccepted(record);
  if (accepted == record.accepted) {
    document.accepted_by_hand.erase(frame);  // back to the detector's verdict
  } else {
    document.accepted_by_hand[frame] = accepted;
  }
  context_->Changed();
  return true;
}

}  // namespace uscal
