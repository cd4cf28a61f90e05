// The point targets' automatic wire-dot segmentation of an N-wire recording (issue 17):
// every frame in the background with the PLUS device set's parameters (the WireSegmentationJob
// `uscal segment-wires` runs), the first run's dots put into the annotations for review.
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "core/segmentation/wire_segmenter.h"
#include "core/session/n_wire_session.h"
#include "core/session/point_target_workflow_component.h"
#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

std::string PointTargetWorkflowComponent::SegmentationOf(int frame) const {
  if (frame < 0 || frame >= static_cast<int>(segmentation_reports_.size())) return {};
  return segmentation_reports_[frame];
}

bool PointTargetWorkflowComponent::SegmentsAutomatically() const {
  try {
    return SessionWireSetup(context_->document).has_value();
  } catch (const InputError&) {
    return false;  // reported when the device set was given
  }
}

bool PointTargetWorkflowComponent::RequestCancelSegmentation() {
  if (!segmentation_job_.busy()) return context_->Fail("no segmentation is running");
  segmentation_job_.Cancel();
  return true;
}

void PointTargetWorkflowComponent::StartSegmentation() {
  segmentation_reports_.clear();
  segmentation_summary_.clear();
  ++segmentation_request_;
  std::optional<WirePhantomSetup> setup;
  try {
    setup = SessionWireSetup(context_->document);
  } catch (const InputError& e) {
    context_->Fail(std::string("the device set cannot be used: ") + e.what());
  }
  if (!context_->sequence || !setup) {
    segmentation_job_.Cancel();
    return;
  }
  segmentation_job_.Request([this, setup = *setup] {
    auto found = std::make_shared<WireSegmentationJobReport>();
    const std::shared_ptr<const TrackedSequence> sequence = context_->sequence;
    const uint64_t request = segmentation_request_;
    BatchJobComponent::Work work = [found, sequence, setup](JobControl* control) {
      const std::string problem = WireSegmentationProblem(setup.phantom, setup.parameters,
                                                          sequence->width, sequence->height);
      if (!problem.empty()) return JobOutcome::Failed("cannot segment the wire dots: " + problem);
      const WireSegmenter segmenter(setup.phantom, setup.parameters, sequence->width,
                                    sequence->height);
      size_t next = 0;
      WireSegmentationJob job(
          segmenter, WireSegmentationJobOptions{},
          [&](TrackedFrame* frame) {
            if (next >= sequence->frames.size()) return false;
            *frame = sequence->frames[next++];  // the pixels are shared, not copied
            return true;
          },
          static_cast<int64_t>(sequence->frames.size()));
      *found = job.Run(control);
      return found->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
    };
    BatchJobComponent::Finish finish = [this, found, request](const JobOutcome& outcome) {
      if (request != segmentation_request_) return;  // other data or another definition
      if (outcome.kind == JobOutcome::Kind::kFailed) {
        context_->Fail(outcome.message);
        return;
      }
      if (outcome.kind != JobOutcome::Kind::kSucceeded) {
        segmentation_summary_ = "segmentation cancelled: the frames are yours to annotate";
        context_->AnnotationResultsChanged();
        return;
      }
      segmentation_reports_.clear();
      for (const SegmentedFrame& frame : found->frames) {
        segmentation_reports_.push_back(frame.segmentation.BriefReport());
      }
      segmentation_summary_ = found->BriefReport();
      LogInfo("CalibrationSession: automatic segmentation, " + segmentation_summary_);
      ApplySegmentation(*found);
      context_->AnnotationResultsChanged();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

void PointTargetWorkflowComponent::ApplySegmentation(const WireSegmentationJobReport& report) {
  SessionDocument& document = context_->document;
  if (document.wires_segmented || !context_->Accepts(SessionInput::kRequestAnnotate)) return;
  std::set<int> in_history;
  for (const AnnotationHistory::Command& command : document.annotation_history.commands()) {
    in_history.insert(command.frame);
  }
  context_->Request(SessionInput::kRequestAnnotate);
  for (size_t i = 0; i < report.frames.size(); ++i) {
    const int frame = static_cast<int>(i);
    if (!AnnotationOf(frame).empty() || in_history.count(frame) == 1) continue;
    FrameAnnotation automatic;
    const WireSegmentation& segmentation = report.frames[i].segmentation;
    automatic.skipped = !segmentation.ok();
    for (const LabelledWireDot& dot : segmentation.dots) {
      automatic.points.push_back({dot.label, dot.position.x(), dot.position.y(),
                                  /*from_suggestion=*/true});
    }
    document.annotations[frame] = std::move(automatic);
  }
  document.wires_segmented = true;
  AnnotationsChanged();
}

}  // namespace uscal
