// The point targets' workflow: its table and the annotation requests (clicks, suggestions,
// skip, clear, undo, redo, wires, points files, the suggestions' detector).
#include "core/session/point_target_workflow_component.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/io/points_csv.h"
#include "core/session/calibration_step.h"
#include "core/session/n_wire_session.h"
#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

namespace {
using S = SessionState;
using I = SessionInput;
}  // namespace

std::vector<WorkflowMachine::Transition> PointTargetWorkflowComponent::Table() {
  const auto clear_result = [this] { context_->ClearResult(); };
  // Leaving the workflow makes its calibration stale; its clicks stay in the document.
  std::vector<WorkflowMachine::Transition> table = SharedWorkflowTransitions(
      {clear_result, clear_result, [this] { calibration_->CancelCalibration(); }});
  // Clicked points are the features: the first edit makes them ready, and any edit, like
  // a new phantom or ROI (the clicks stay valid), makes a calibration stale.
  for (I input : {I::kRequestSetPhantom, I::kRequestSetRoi}) {
    table.push_back({S::kFramesLoaded, input, S::kFramesLoaded, nullptr});
  }
  for (I edit : {I::kRequestAnnotate, I::kRequestImportPoints}) {
    table.push_back({S::kFramesLoaded, edit, S::kFeaturesReady, nullptr});
  }
  for (I input :
       {I::kRequestAnnotate, I::kRequestImportPoints, I::kRequestSetPhantom, I::kRequestSetRoi}) {
    table.push_back({S::kFeaturesReady, input, S::kFeaturesReady, nullptr});
    for (S s : kResultStates) table.push_back({s, input, S::kFeaturesReady, clear_result});
  }
  // Exporting the points changes nothing.
  for (S s : kIdleDataStates) table.push_back({s, I::kRequestExportPoints, s, nullptr});
  return table;
}

PointTargetWorkflowComponent::PointTargetWorkflowComponent(SessionContext* context,
                                                           CalibrationStep* calibration)
    : context_(context),
      calibration_(calibration),
      suggestion_job_("SuggestionJob", context->runner, /*cancel_running=*/true),
      running_job_("RunningCalibrationJob", context->runner, /*cancel_running=*/false),
      segmentation_job_("WireSegmentationJob", context->runner, /*cancel_running=*/true),
      machine_("PointTargetWorkflow", S::kNoData, WorkflowStateNames(/*with_detecting=*/false),
               SessionInputNames(), Table()) {
  for (CoalescedJob* job : {&suggestion_job_, &segmentation_job_}) {
    job->SetProgressObserver([this](const JobProgress& progress) {
      if (context_->events.progress) context_->events.progress(progress);
    });
  }
}

std::vector<std::string> PointTargetWorkflowComponent::WireNames() const {
  std::vector<std::string> names;
  const SessionDocument& document = context_->document;
  if (const auto phantom = SessionWirePhantom(document, document.phantom)) {
    for (const Wire& wire : phantom->wires) names.push_back(wire.name);
  }
  return names;
}

std::optional<PointTargetCandidate> PointTargetWorkflowComponent::Suggestion(int frame) const {
  if (frame < 0 || frame >= static_cast<int>(suggestions_.size())) return std::nullopt;
  return suggestions_[frame];
}

AnnotatedTrackedPoints PointTargetWorkflowComponent::AnnotatedPoints() const {
  if (!context_->sequence) return {};
  const SessionDocument& document = context_->document;
  const bool pointer = MethodOf(document.phantom) == CalibrationMethod::kPointer;
  return TrackedPointsFromAnnotations(*context_->sequence, document.annotations,
                                      pointer ? document.tip_in_stylus : std::nullopt,
                                      SessionReferenceFromPhantom(document));
}

bool PointTargetWorkflowComponent::CheckFrame(int frame) {
  if (frame >= 0 && frame < context_->frame_count()) return true;
  return context_->Fail("there is no frame " + std::to_string(frame) + " (the data has " +
                        std::to_string(context_->frame_count()) + " frames)");
}

bool PointTargetWorkflowComponent::CheckLabel(const std::string& label) {
  const std::vector<std::string> wires = WireNames();
  const Phantom phantom = context_->document.phantom;
  if (wires.empty()) {
    if (label.empty()) return true;
    if (NeedsDefinition(phantom)) {
      return context_->Fail("the wires of this recorded phantom are not known yet: give its "
                            "definition in step 1 (\"Phantom definition...\", "
                            "docs/formats.md 2.3)");
    }
    return context_->Fail(std::string("the ") + PhantomName(phantom) +
                          " phantom has no wires to label a point with ('" + label + "')");
  }
  for (const std::string& wire : wires) {
    if (wire == label) return true;
  }
  std::string names;
  for (const std::string& wire : wires) names += (names.empty() ? "" : ", ") + wire;
  return context_->Fail(label.empty()
                            ? "choose the wire this dot lies on (" + names + ")"
                            : "'" + label + "' is not a wire of the phantom (" + names + ")");
}

FrameAnnotation PointTargetWorkflowComponent::AnnotationOf(int frame) const {
  const FrameAnnotations& annotations = context_->document.annotations;
  const auto it = annotations.find(frame);
  return it != annotations.end() ? it->second : FrameAnnotation();
}

bool PointTargetWorkflowComponent::Edit(int frame, const FrameAnnotation& after,
                                        const std::function<bool()>& valid) {
  if (!context_->Request(I::kRequestAnnotate, valid)) return false;
  SessionDocument& document = context_->document;
  document.annotation_history.Apply(&document.annotations, frame, after);
  last_edited_frame_ = frame;
  AnnotationsChanged();
  return true;
}

bool PointTargetWorkflowComponent::RequestAnnotate(int frame, double u, double v,
                                                   const std::string& label) {
  FrameAnnotation after;
  return Edit(frame, after, [&] {
    if (!CheckFrame(frame) || !CheckLabel(label)) return false;
    // Pixel centres are at integers, so the image covers [-0.5, width - 0.5).
    const TrackedSequence& sequence = *context_->sequence;
    if (!std::isfinite(u) || !std::isfinite(v) || u < -0.5 || v < -0.5 ||
        u >= sequence.width - 0.5 || v >= sequence.height - 0.5) {
      return context_->Fail("the point (" + std::to_string(u) + ", " + std::to_string(v) +
                            ") is outside the image");
    }
    after = AnnotationOf(frame);
    after.Place({label, u, v, false});
    return true;
  });
}

bool PointTargetWorkflowComponent::RequestAcceptSuggestion(int frame) {
  FrameAnnotation after;
  return Edit(frame, after, [&] {
    if (!CheckFrame(frame)) return false;
    const std::optional<PointTargetCandidate> suggestion = Suggestion(frame);
    if (!suggestion) {
      return context_->Fail("frame " + std::to_string(frame) +
                            (suggested_frames_ < context_->frame_count()
                                 ? " has no suggestion yet (they are being computed)"
                                 : " has no suggestion: click the target or skip the frame"));
    }
    const std::string label = WireOfFrame(context_->document.wire_ranges, frame);
    if (!CheckLabel(label)) return false;
    after = AnnotationOf(frame);
    after.Place({label, suggestion->u, suggestion->v, true});
    return true;
  });
}

bool PointTargetWorkflowComponent::RequestSkipFrame(int frame) {
  FrameAnnotation skipped;
  skipped.skipped = true;
  return Edit(frame, skipped, [&] { return CheckFrame(frame); });
}

bool PointTargetWorkflowComponent::RequestClearFrame(int frame) {
  return Edit(frame, FrameAnnotation(), [&] { return CheckFrame(frame); });
}

bool PointTargetWorkflowComponent::RequestUndo() {
  if (!context_->Request(I::kRequestAnnotate,
                         [&] { return CanUndo() || context_->Fail("nothing to undo"); })) {
    return false;
  }
  SessionDocument& document = context_->document;
  last_edited_frame_ = *document.annotation_history.Undo(&document.annotations);
  AnnotationsChanged();
  return true;
}

bool PointTargetWorkflowComponent::RequestRedo() {
  if (!context_->Request(I::kRequestAnnotate,
                         [&] { return CanRedo() || context_->Fail("nothing to redo"); })) {
    return false;
  }
  SessionDocument& document = context_->document;
  last_edited_frame_ = *document.annotation_history.Redo(&document.annotations);
  AnnotationsChanged();
  return true;
}

bool PointTargetWorkflowComponent::RequestSetWire(int first_frame, const std::string& wire) {
  if (!context_->Request(I::kRequestAnnotate,
                         [&] { return CheckFrame(first_frame) && CheckLabel(wire); })) {
    return false;
  }
  context_->document.wire_ranges[first_frame] = wire;
  context_->Changed();
  return true;
}

bool PointTargetWorkflowComponent::RequestExportPoints(const std::string& path) {
  if (!context_->Request(I::kRequestExportPoints)) return false;
  try {
    WritePointsCsv(AnnotatedPoints().points, path);
  } catch (const InputError& e) {
    return context_->Fail(std::string("exporting the points failed: ") + e.what() +
                          " (choose another folder or name)");
  }
  LogInfo("CalibrationSession: points written to " + path);
  return true;
}

bool PointTargetWorkflowComponent::RequestImportPoints(const std::string& path) {
  FrameAnnotations imported;
  const bool done = context_->Request(I::kRequestImportPoints, [&] {
    try {
      imported = AnnotationsFromTrackedPoints(ReadPointsCsv(path), *context_->sequence, path);
      return true;
    } catch (const InputError& e) {
      return context_->Fail(std::string("importing points failed: ") + e.what());
    }
  });
  if (!done) return false;
  // Every frame the import changes is one command, so undo walks back through them.
  SessionDocument& document = context_->document;
  std::vector<int> frames;
  for (const auto& entry : document.annotations) frames.push_back(entry.first);
  for (const auto& entry : imported) frames.push_back(entry.first);
  for (int frame : frames) {
    const auto it = imported.find(frame);
    document.annotation_history.Apply(&document.annotations, frame,
                                      it != imported.end() ? it->second : FrameAnnotation());
  }
  last_edited_frame_ = imported.empty() ? -1 : imported.begin()->first;
  AnnotationsChanged();
  return true;
}

bool PointTargetWorkflowComponent::RequestSetSuggestionOptions(
    const PointTargetDetectorOptions& options) {
  const bool done = context_->Request(I::kRequestSetSuggestionOptions, [&] {
    std::string why;
    return options.IsValid(&why) || context_->Fail("suggestions: " + why);
  });
  if (!done) return false;
  context_->document.point_detector = options;
  StartSuggestions();
  context_->Changed();
  return true;
}

PointTargetDetectorOptions PointTargetWorkflowComponent::point_detector_options() const {
  PointTargetDetectorOptions options = context_->document.point_detector;
  using Shape = PointTargetDetectorOptions::Shape;
  options.shape = context_->document.phantom == Phantom::kCrossWire ? Shape::kCross : Shape::kDot;
  return options;
}

}  // namespace uscal
