// The point targets' background work: the detector's suggestions for every frame and the
// running calibration after each change of the annotations (both coalesced).
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "core/session/calibration_step.h"
#include "core/session/point_target_workflow_component.h"

namespace uscal {

void PointTargetWorkflowComponent::ResetForNewData() {
  last_edited_frame_ = -1;
  running_ = RunningCalibration();
}

void PointTargetWorkflowComponent::AnnotationsChanged() {
  ScheduleRunningCalibration();
  context_->Changed();
}

void PointTargetWorkflowComponent::StartSuggestions() {
  suggestions_.assign(context_->frame_count(), std::nullopt);
  suggested_frames_ = 0;
  ++suggestion_request_;
  if (!context_->sequence || !context_->point_targets() || !context_->document.roi ||
      SegmentsAutomatically()) {
    suggestion_job_.Cancel();
    return;
  }
  suggestion_job_.Request([this] {
    auto found = std::make_shared<std::vector<std::optional<PointTargetCandidate>>>();
    const std::shared_ptr<const TrackedSequence> sequence = context_->sequence;
    const RegionOfInterest roi = context_->document.roi->ToRegion();
    const PointTargetDetectorOptions options = point_detector_options();
    const uint64_t request = suggestion_request_;
    BatchJobComponent::Work work = [found, sequence, roi, options](JobControl* control) {
      const PointTargetDetector detector(options);
      const int64_t total = static_cast<int64_t>(sequence->frames.size());
      for (const TrackedFrame& frame : sequence->frames) {
        if (Cancelled(control)) return JobOutcome::Cancelled();
        const std::vector<PointTargetCandidate> candidates = detector.Detect(frame.image, roi);
        found->push_back(candidates.empty() ? std::nullopt : std::optional(candidates.front()));
        ReportProgress(control, "finding suggestions", static_cast<int64_t>(found->size()), total);
      }
      return JobOutcome::Succeeded();
    };
    // A run that finished although a newer request cancelled it searched other data or
    // another ROI: dropped.
    BatchJobComponent::Finish finish = [this, found, request](const JobOutcome& outcome) {
      if (outcome.kind != JobOutcome::Kind::kSucceeded || request != suggestion_request_) return;
      suggestions_ = std::move(*found);
      suggested_frames_ = static_cast<int>(suggestions_.size());
      context_->AnnotationResultsChanged();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

void PointTargetWorkflowComponent::ScheduleRunningCalibration() {
  if (!context_->sequence || !context_->point_targets()) return;
  const int point_count = Progress().points;
  if (point_count < kMinRunningCalibrationPoints) {
    running_ = RunningCalibration();
    running_.status = "the running calibration starts at " +
                      std::to_string(kMinRunningCalibrationPoints) + " points (" +
                      std::to_string(point_count) + " so far)";
    context_->AnnotationResultsChanged();
    return;
  }
  running_job_.Request([this] {
    auto data = std::make_shared<CalibrationData>();
    auto report = std::make_shared<CalibrationReport>();
    std::string why;
    const bool ready = calibration_->CalibrationInput(data.get(), &why);
    const CalibrationOptions options = calibration_->EffectiveCalibrationOptions();
    const uint64_t generation = context_->data_generation;
    BatchJobComponent::Work work = [ready, why, data, options, report](JobControl* control) {
      if (!ready) return JobOutcome::Failed(why);
      *report = Calibrate(*data, options, control);
      return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
    };
    BatchJobComponent::Finish finish = [this, data, report, generation](const JobOutcome& outcome) {
      // Out of date: other data, or undone below the minimum meanwhile (status already set).
      if (generation != context_->data_generation ||
          Progress().points < kMinRunningCalibrationPoints) {
        return;
      }
      running_ = RunningCalibration();
      if (outcome.kind != JobOutcome::Kind::kSucceeded) {
        running_.status = "no running calibration: " + outcome.message;
      } else {
        // One residual per observation, and here every observation is one point.
        const TrackedPoints& points = data->points;
        for (size_t i = 0; i < points.size() && i < report->residuals.size(); ++i) {
          running_.residuals.push_back({points[i].frame, points[i].label, points[i].u, points[i].v,
                                        report->residuals[i].residual_mm,
                                        report->residuals[i].inlier});
        }
        char status[96];
        std::snprintf(status, sizeof(status), "RMS %.2f mm over %d points", report->rms_mm,
                      static_cast<int>(points.size()));
        running_.status = status;
        running_.report = std::move(*report);
      }
      context_->AnnotationResultsChanged();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

}  // namespace uscal
