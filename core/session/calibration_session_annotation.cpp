// The calibration session's point targets: annotation requests (clicks, suggestions, skip,
// clear, undo, redo, wires, points files, stylus tip), the detector's suggestions and the
// running calibration.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/session/calibration_session_component.h"
#include "core/session/calibration_session_internal.h"
#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

// --- Point targets: annotation ------------------------------------------------------------

bool CalibrationSessionComponent::IsAnnotatedPhantom(SimulatedPhantom phantom) {
  return MethodFor(phantom) != CalibrationMethod::kPlane;
}

std::vector<std::string> CalibrationSessionComponent::WireNames() const {
  std::vector<std::string> names;
  if (const auto phantom = WirePhantomOf(document_)) {
    for (const Wire& wire : phantom->wires) names.push_back(wire.name);
  }
  return names;
}

std::optional<PointTargetCandidate> CalibrationSessionComponent::Suggestion(int frame) const {
  if (frame < 0 || frame >= static_cast<int>(suggestions_.size())) return std::nullopt;
  return suggestions_[frame];
}

AnnotatedTrackedPoints CalibrationSessionComponent::AnnotatedPoints() const {
  if (!sequence_) return {};
  const bool pointer = MethodFor(document_.phantom) == CalibrationMethod::kPointer;
  return TrackedPointsFromAnnotations(*sequence_, document_.annotations,
                                      pointer ? document_.tip_in_stylus : std::nullopt);
}
bool CalibrationSessionComponent::CheckFrame(int frame) {
  if (frame >= 0 && frame < frame_count()) return true;
  return Fail("there is no frame " + std::to_string(frame) + " (the data has " +
              std::to_string(frame_count()) + " frames)");
}

bool CalibrationSessionComponent::CheckLabel(const std::string& label) {
  const std::vector<std::string> wires = WireNames();
  if (wires.empty()) {
    if (label.empty()) return true;
    if (MethodFor(document_.phantom) == CalibrationMethod::kWirePhantom) {
      return Fail("the wires of this recorded phantom are not known yet: give its definition in "
                  "step 1 (\"Phantom definition...\", formats.md 2.3)");
    }
    return Fail(std::string("the ") + PhantomName(document_.phantom) +
                " phantom has no wires to label a point with ('" + label + "')");
  }
  for (const std::string& wire : wires) {
    if (wire == label) return true;
  }
  std::string names;
  for (const std::string& wire : wires) names += (names.empty() ? "" : ", ") + wire;
  return Fail(label.empty() ? "choose the wire this dot lies on (" + names + ")"
                            : "'" + label + "' is not a wire of the phantom (" + names + ")");
}

bool CalibrationSessionComponent::Edit(int frame, const FrameAnnotation& after) {
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  document_.annotation_history.Apply(&document_.annotations, frame, after);
  last_edited_frame_ = frame;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestAnnotate(int frame, double u, double v,
                                                  const std::string& label) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame) || !CheckLabel(label)) return false;
  // Pixel centres are at integers, so the image covers [-0.5, width - 0.5).
  if (!std::isfinite(u) || !std::isfinite(v) || u < -0.5 || v < -0.5 ||
      u >= sequence_->width - 0.5 || v >= sequence_->height - 0.5) {
    return Fail("the point (" + std::to_string(u) + ", " + std::to_string(v) +
                ") is outside the image");
  }
  FrameAnnotation after = document_.annotations.count(frame) ? document_.annotations.at(frame)
                                                             : FrameAnnotation();
  after.Place({label, u, v, false});
  return Edit(frame, after);
}

bool CalibrationSessionComponent::RequestAcceptSuggestion(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  const std::optional<PointTargetCandidate> suggestion = Suggestion(frame);
  if (!suggestion) {
    return Fail("frame " + std::to_string(frame) +
                (suggested_frames_ < frame_count()
                     ? " has no suggestion yet (they are being computed)"
                     : " has no suggestion: click the target or skip the frame"));
  }
  const std::string label = WireOfFrame(document_.wire_ranges, frame);
  if (!CheckLabel(label)) return false;
  FrameAnnotation after = document_.annotations.count(frame) ? document_.annotations.at(frame)
                                                             : FrameAnnotation();
  after.Place({label, suggestion->u, suggestion->v, true});
  return Edit(frame, after);
}

bool CalibrationSessionComponent::RequestSkipFrame(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  FrameAnnotation skipped;
  skipped.skipped = true;
  return Edit(frame, skipped);
}

bool CalibrationSessionComponent::RequestClearFrame(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  return Edit(frame, FrameAnnotation());
}

bool CalibrationSessionComponent::RequestUndo() {
  if (machine_.Accepts(I::kRequestAnnotate) && !CanUndo()) return Fail("nothing to undo");
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  last_edited_frame_ = *document_.annotation_history.Undo(&document_.annotations);
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestRedo() {
  if (machine_.Accepts(I::kRequestAnnotate) && !CanRedo()) return Fail("nothing to redo");
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  last_edited_frame_ = *document_.annotation_history.Redo(&document_.annotations);
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetWire(int first_frame, const std::string& wire) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(first_frame) || !CheckLabel(wire)) return false;
  machine_.Process(I::kRequestAnnotate);
  document_.wire_ranges[first_frame] = wire;
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestExportPoints(const std::string& path) {
  if (!machine_.Process(I::kRequestExportPoints)) return false;
  try {
    WritePointsCsv(AnnotatedPoints().points, path);
  } catch (const InputError& e) {
    return Fail(std::string("exporting the points failed: ") + e.what() +
                " (choose another folder or name)");
  }
  LogInfo("CalibrationSession: points written to " + path);
  return true;
}

bool CalibrationSessionComponent::RequestImportPoints(const std::string& path) {
  FrameAnnotations imported;
  if (machine_.Accepts(I::kRequestImportPoints)) {
    try {
      imported = AnnotationsFromTrackedPoints(ReadPointsCsv(path), *sequence_, path);
    } catch (const InputError& e) {
      return Fail(std::string("importing points failed: ") + e.what());
    }
  }
  if (!machine_.Process(I::kRequestImportPoints)) return false;
  // Every frame the import changes is one command, so undo walks back through them.
  std::vector<int> frames;
  for (const auto& entry : document_.annotations) frames.push_back(entry.first);
  for (const auto& entry : imported) frames.push_back(entry.first);
  for (int frame : frames) {
    const auto it = imported.find(frame);
    document_.annotation_history.Apply(&document_.annotations, frame,
                   it != imported.end() ? it->second : FrameAnnotation());
  }
  last_edited_frame_ = imported.empty() ? -1 : imported.begin()->first;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetStylusTip(const Eigen::Vector3d& tip_in_stylus) {
  if (machine_.Accepts(I::kRequestSetStylusTip) && !tip_in_stylus.allFinite()) {
    return Fail("the stylus tip must be three finite numbers (mm)");
  }
  if (!machine_.Process(I::kRequestSetStylusTip)) return false;
  document_.tip_in_stylus = tip_in_stylus;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetPhantomDefinition(const std::string& path) {
  // Checked only when the machine takes the request: in other states it is refused as any
  // request is.
  std::optional<PhantomDefinition> definition;
  if (machine_.Accepts(I::kRequestSetPhantomDefinition)) {
    try {
      definition = ReadPhantomDefinition(path);
    } catch (const InputError& e) {
      return Fail(e.what());
    }
  }
  if (!machine_.Process(I::kRequestSetPhantomDefinition)) return false;
  document_.phantom_definition = std::move(definition);
  document_.phantom_definition_path = path;
  AnnotationsChanged();  // the wire names, and the running calibration's phantom
  return true;
}

void CalibrationSessionComponent::AnnotationsChanged() {
  ScheduleRunningCalibration();
  Changed();
}

void CalibrationSessionComponent::KeepAnnotatedFeatures() {
  if (annotating() && machine_.state() == S::kFramesLoaded && Progress().points > 0) {
    machine_.Process(I::kFeaturesRestored);
  }
}

bool CalibrationSessionComponent::RequestSetSuggestionOptions(
    const PointTargetDetectorOptions& options) {
  if (machine_.Accepts(I::kRequestSetSuggestionOptions)) {
    std::string why;
    if (!options.IsValid(&why)) return Fail("suggestions: " + why);
  }
  if (!machine_.Process(I::kRequestSetSuggestionOptions)) return false;
  document_.point_detector = options;
  StartSuggestions();
  Changed();
  return true;
}

PointTargetDetectorOptions CalibrationSessionComponent::point_detector_options() const {
  PointTargetDetectorOptions options = document_.point_detector;
  using Shape = PointTargetDetectorOptions::Shape;
  options.shape = document_.phantom == SimulatedPhantom::kCrossWire ? Shape::kCross : Shape::kDot;
  return options;
}

void CalibrationSessionComponent::StartSuggestions() {
  suggestions_.assign(frame_count(), std::nullopt);
  suggested_frames_ = 0;
  ++suggestion_request_;
  if (!sequence_ || !annotating() || !document_.roi) {
    suggestion_job_.Cancel();
    return;
  }
  suggestion_job_.Request([this] {
    auto found = std::make_shared<std::vector<std::optional<PointTargetCandidate>>>();
    const std::shared_ptr<const TrackedSequence> sequence = sequence_;
    const RegionOfInterest roi = document_.roi->ToRegion();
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
      if (events_.annotation_results_changed) events_.annotation_results_changed();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

void CalibrationSessionComponent::ScheduleRunningCalibration() {
  if (!sequence_ || !annotating()) return;
  const int point_count = Progress().points;
  if (point_count < kMinRunningCalibrationPoints) {
    running_ = RunningCalibration();
    running_.status = "the running calibration starts at " +
                      std::to_string(kMinRunningCalibrationPoints) + " points (" +
                      std::to_string(point_count) + " so far)";
    if (events_.annotation_results_changed) events_.annotation_results_changed();
    return;
  }
  running_job_.Request([this] {
    auto data = std::make_shared<CalibrationData>();
    auto report = std::make_shared<CalibrationReport>();
    std::string why;
    const bool ready = CalibrationInput(data.get(), &why);
    const CalibrationOptions options = EffectiveCalibrationOptions();
    const uint64_t generation = data_generation_;
    BatchJobComponent::Work work = [ready, why, data, options, report](JobControl* control) {
      if (!ready) return JobOutcome::Failed(why);
      *report = Calibrate(*data, options, control);
      return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
    };
    BatchJobComponent::Finish finish = [this, data, report, generation](const JobOutcome& outcome) {
      // Out of date: other data, or undone below the minimum meanwhile (status already set).
      if (generation != data_generation_ || Progress().points < kMinRunningCalibrationPoints) {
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
      if (events_.annotation_results_changed) events_.annotation_results_changed();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

}  // namespace uscal
