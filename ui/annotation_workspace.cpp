#include "ui/annotation_workspace.h"

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace uscal::ui {

AnnotationWorkspace::AnnotationWorkspace(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  view_ = new AnnotationView(this);
  view_->setObjectName("annotationView");
  strip_ = new FrameStatusStrip(this);
  strip_->setObjectName("frameStatusStrip");
  frame_line_ = new ElidedLabel(this);
  frame_line_->setObjectName("annotationFrameLine");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_, 1);
  layout->addWidget(strip_);
  layout->addWidget(frame_line_);
  connect(view_, &AnnotationView::pointClicked, this, &AnnotationWorkspace::Click);
  connect(view_, &AnnotationView::pointDragged, this,
          [this](const QString& label, double u, double v) {
            controller_->session().points().RequestAnnotate(frame_, u, v, label.toStdString());
          });
  connect(view_, &AnnotationView::commandRequested, this, &AnnotationWorkspace::Execute);
  connect(strip_, &FrameStatusStrip::frameClicked, this, &AnnotationWorkspace::SetCurrentFrame);
  connect(controller_, &SessionController::documentChanged, this, &AnnotationWorkspace::Refresh);
  connect(controller_, &SessionController::annotationResultsChanged, this,
          &AnnotationWorkspace::Refresh);
}

std::string AnnotationWorkspace::LabelOfFrame(int frame) const {
  return WireOfFrame(controller_->session().document().wire_ranges, frame);
}

bool AnnotationWorkspace::ClicksTakeNextWire() const {
  const CalibrationSessionComponent& session = controller_->session();
  return session.document().phantom == Phantom::kWire && !session.points().WireNames().empty();
}

std::string AnnotationWorkspace::NextWire() const {
  if (!ClicksTakeNextWire()) return {};
  if (!chosen_wire_.empty()) return chosen_wire_;
  const SessionDocument& document = controller_->session().document();
  const auto annotation = document.annotations.find(frame_);
  for (const std::string& wire : controller_->session().points().WireNames()) {
    const bool has_dot =
        annotation != document.annotations.end() &&
        std::any_of(annotation->second.points.begin(), annotation->second.points.end(),
                    [&](const AnnotatedPoint& point) { return point.label == wire; });
    if (!has_dot) return wire;
  }
  return {};  // every wire has its dot
}

void AnnotationWorkspace::ChooseNextWire(const std::string& wire) {
  chosen_wire_ = wire;
  Refresh();
}

std::string AnnotationWorkspace::NearestLabel(double u, double v) const {
  const SessionDocument& document = controller_->session().document();
  const auto annotation = document.annotations.find(frame_);
  if (annotation == document.annotations.end()) return {};
  std::string nearest;
  double best = std::numeric_limits<double>::infinity();
  for (const AnnotatedPoint& point : annotation->second.points) {
    const double distance = std::hypot(point.u - u, point.v - v);
    if (distance < best) best = distance, nearest = point.label;
  }
  return nearest;
}

void AnnotationWorkspace::Click(double u, double v) {
  std::string label = LabelOfFrame(frame_);
  if (ClicksTakeNextWire()) {
    label = NextWire();
    if (label.empty()) label = NearestLabel(u, v);  // every wire has its dot: move the nearest
    chosen_wire_.clear();
  }
  controller_->session().points().RequestAnnotate(frame_, u, v, label);
}

void AnnotationWorkspace::SetCurrentFrame(int frame) {
  const int count = controller_->session().frame_count();
  frame = count > 0 ? std::clamp(frame, 0, count - 1) : 0;
  const bool changed = frame != frame_;
  if (changed) chosen_wire_.clear();
  frame_ = frame;
  Refresh();
  if (changed) emit currentFrameChanged(frame_);
}

bool AnnotationWorkspace::Execute(AnnotationCommand command) {
  CalibrationSessionComponent& session = controller_->session();
  switch (command) {
    case AnnotationCommand::kNext: SetCurrentFrame(frame_ + 1); return true;
    case AnnotationCommand::kPrevious: SetCurrentFrame(frame_ - 1); return true;
    case AnnotationCommand::kSkip:
      if (!session.points().RequestSkipFrame(frame_)) return false;
      SetCurrentFrame(frame_ + 1);
      return true;
    case AnnotationCommand::kUndo:
    case AnnotationCommand::kRedo: {
      const bool done =
          command == AnnotationCommand::kUndo ? session.points().RequestUndo()
                                              : session.points().RequestRedo();
      if (done) SetCurrentFrame(session.points().last_edited_frame());
      return done;
    }
    case AnnotationCommand::kNextUnannotated: {
      const auto next =
          NextUnannotatedFrame(session.document().annotations, session.frame_count(), frame_);
      if (next) SetCurrentFrame(*next);
      return next.has_value();
    }
    case AnnotationCommand::kAcceptSuggestion:
      if (!session.points().RequestAcceptSuggestion(frame_)) return false;
      SetCurrentFrame(frame_ + 1);
      return true;
  }
  return false;
}

void AnnotationWorkspace::Refresh() {
  const CalibrationSessionComponent& session = controller_->session();
  const auto sequence = session.sequence();
  if (!sequence || !session.annotating()) {
    view_->SetImage(GrayImage());
    view_->SetOverlay({});
    strip_->SetStatuses({}, {}, -1);
    frame_line_->SetFullText({});
    shown_frame_ = -1;
    shown_sequence_ = nullptr;
    return;
  }
  const int count = session.frame_count();
  frame_ = std::clamp(frame_, 0, count - 1);
  if (frame_ != shown_frame_ || sequence.get() != shown_sequence_) {
    view_->SetImage(sequence->frames[frame_].image);
    if (sequence.get() != shown_sequence_) view_->ResetView();  // new data: automatic window
    shown_frame_ = frame_;
    shown_sequence_ = sequence.get();
  }
  const SessionDocument& document = session.document();
  const RunningCalibration& running = session.points().running_calibration();
  AnnotationOverlay overlay;
  overlay.suggestion = session.points().Suggestion(frame_);
  if (const auto it = document.annotations.find(frame_); it != document.annotations.end()) {
    overlay.annotation = it->second;
  }
  overlay.stands_out_above_mm = running.stands_out_above_mm();
  const std::string segmentation = session.points().SegmentationOf(frame_);
  if (!segmentation.empty() && segmentation.rfind("ok", 0) != 0) {
    overlay.skipped_reason =
        "the automatic segmentation rejected this frame: " + QString::fromStdString(segmentation);
  }
  std::vector<bool> stands_out(count, false);
  for (const PointResidual& residual : running.residuals) {
    if (residual.frame == frame_) overlay.residuals.push_back(residual);
    if (overlay.stands_out_above_mm > 0 && residual.residual_mm > overlay.stands_out_above_mm &&
        residual.frame < count) {
      stands_out[residual.frame] = true;
    }
  }
  view_->SetOverlay(std::move(overlay));
  std::vector<FrameStatus> statuses(count);
  for (int i = 0; i < count; ++i) statuses[i] = StatusOf(document.annotations, i);
  strip_->SetStatuses(std::move(statuses), std::move(stands_out), frame_);

  QString line = QString("Frame %1 of %2: ").arg(frame_).arg(count);
  switch (StatusOf(document.annotations, frame_)) {
    case FrameStatus::kLeft: line += "not annotated yet"; break;
    case FrameStatus::kSkipped:
      line += segmentation.empty() || segmentation.rfind("ok", 0) == 0
                  ? QString("skipped")
                  : "rejected by the automatic segmentation (" +
                        QString::fromStdString(segmentation) + ")";
      break;
    case FrameStatus::kAnnotated: {
      const FrameAnnotation& annotation = document.annotations.at(frame_);
      line += QString("%1 point(s)").arg(annotation.points.size());
      if (!segmentation.empty()) {
        const auto automatic = std::count_if(annotation.points.begin(), annotation.points.end(),
                                             [](const AnnotatedPoint& p) { return p.from_suggestion; });
        line += QString(", %1 automatic, %2 edited").arg(automatic).arg(
                    static_cast<qlonglong>(annotation.points.size()) - automatic);
      }
      if (annotation.points.size() == 1) {
        line += QString(" at (%1, %2)%3")
                    .arg(annotation.points[0].u, 0, 'f', 2)
                    .arg(annotation.points[0].v, 0, 'f', 2)
                    .arg(annotation.points[0].from_suggestion ? ", the suggestion" : ", clicked");
      }
      break;
    }
  }
  const std::string wire = LabelOfFrame(frame_);
  if (ClicksTakeNextWire()) {
    const std::vector<std::string> wires = session.points().WireNames();
    const std::string next = NextWire();
    const auto at = std::find(wires.begin(), wires.end(), next);
    line += next.empty() ? QString(" | every wire has its dot: a click moves the nearest")
                         : QString(" | next dot: wire %1 (%2 of %3)")
                               .arg(QString::fromStdString(next))
                               .arg(at - wires.begin() + 1)
                               .arg(wires.size());
  } else if (!session.points().WireNames().empty()) {
    line += wire.empty() ? " | no wire chosen for this frame"
                         : QString(" | wire %1").arg(QString::fromStdString(wire));
  }
  if (session.points().SegmentsAutomatically()) {
    if (session.points().segmentation_busy()) line += " | the automatic segmentation is running";
  } else if (const auto suggestion = session.points().Suggestion(frame_)) {
    line += QString(" | suggestion (%1, %2), score %3: Enter accepts")
                .arg(suggestion->u, 0, 'f', 1)
                .arg(suggestion->v, 0, 'f', 1)
                .arg(suggestion->score, 0, 'f', 0);
  } else if (session.points().suggested_frame_count() < count) {
    line += " | suggestions are being computed";
  } else {
    line += " | no suggestion";
  }
  frame_line_->SetFullText(line);
}

}  // namespace uscal::ui
