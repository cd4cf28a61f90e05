#include "app/studio_demo/annotation_demo.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/evaluation/sample_statistics.h"
#include "app/studio_demo/window_parts.h"
#include "core/simulation/demo_scans.h"
#include "ui/annotation_workspace.h"
#include "ui/residual_list_widget.h"

namespace uscal::ui {

namespace {

// The truth's target on `frame`, if the frame shows it.
std::optional<Eigen::Vector2d> TrueTarget(const CalibrationSessionComponent& session, int frame) {
  const FeatureTruth& truth = session.truth()->features[frame];
  if (truth.points.empty()) return std::nullopt;
  return truth.points[0];
}

}  // namespace

AnnotationWorkspace* AnnotationDemo::Workspace() {
  return WindowPart<AnnotationWorkspace>(window_, "annotationWorkspace");
}

AnnotationDemo::AnnotationDemo(MainWindow* window, Goal goal, QObject* parent)
    : QObject(parent), window_(window), goal_(goal) {
  connect(window_->controller(), &SessionController::annotationResultsChanged, this,
          &AnnotationDemo::OnResults);
  connect(window_->controller(), &SessionController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
}

void AnnotationDemo::Start() {
  SimulationOptions options = DemoOptions(Phantom::kCrossWire);
  if (goal_ == Goal::kWalkthrough) options.frames = kWalkthroughFrames;
  window_->controller()->session().RequestLoadSimulated(options);
}

void AnnotationDemo::OnResults() {
  const CalibrationSessionComponent& session = window_->controller()->session();
  if (annotating_ || session.frame_count() == 0 ||
      session.points().suggested_frame_count() < session.frame_count()) {
    return;
  }
  annotating_ = true;
  Workspace()->SetCurrentFrame(0);
  if (goal_ == Goal::kWalkthrough) {
    // How good the suggestions are, whatever the simulated user does with them.
    std::vector<double> errors;
    for (int frame = 0; frame < session.frame_count(); ++frame) {
      const auto target = TrueTarget(session, frame);
      const auto suggestion = session.points().Suggestion(frame);
      if (target && suggestion) {
        errors.push_back(std::hypot(suggestion->u - target->x(), suggestion->v - target->y()));
      }
    }
    std::printf("walkthrough_suggestions_on_targets: %zu frames\n", errors.size());
    std::printf("walkthrough_suggestion_error_median: %.3f px\n", Summarize(errors).median);
    std::printf("walkthrough_acceptable_error: %.1f px\n", kAcceptablePx);
    clock_.start();
    QTimer::singleShot(0, this, &AnnotationDemo::WalkthroughStep);
  } else {
    QTimer::singleShot(0, this, &AnnotationDemo::AnnotateByHand);
  }
}

void AnnotationDemo::PressKey(int key) {
  QKeyEvent press(QEvent::KeyPress, key, Qt::NoModifier);
  QKeyEvent release(QEvent::KeyRelease, key, Qt::NoModifier);
  QApplication::sendEvent(Workspace()->view(), &press);
  QApplication::sendEvent(Workspace()->view(), &release);
  ++keys_;
}

void AnnotationDemo::ClickImagePoint(double u, double v) {
  AnnotationView* view = Workspace()->view();
  const QPointF at = view->ImageToWidget().map(QPointF(u, v));
  QMouseEvent press(QEvent::MouseButtonPress, at, view->mapToGlobal(at), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &press);
}

void AnnotationDemo::AnnotateByHand() {
  CalibrationSessionComponent& session = window_->controller()->session();
  AnnotationWorkspace* workspace = Workspace();
  std::normal_distribution<double> noise(0, 0.5);
  const int count = session.frame_count();
  int wrong_frame = -1;
  for (int frame = 0; frame < count; ++frame) {
    workspace->SetCurrentFrame(frame);
    const auto target = TrueTarget(session, frame);
    if (!target || frame % 11 == 10) {
      PressKey(Qt::Key_S);  // nothing to click (and a few left for later)
      continue;
    }
    if (frame % 4 == 1 && session.points().Suggestion(frame)) {
      PressKey(Qt::Key_Return);
      continue;
    }
    // One slip of the hand, 40 px off, for the residual view to find.
    const double slip = frame == count / 2 ? 40 : 0;
    if (slip > 0) wrong_frame = frame;
    ClickImagePoint(target->x() + noise(random_) + slip, target->y() + noise(random_));
  }
  // The last frames stay to do, so the picture shows all three states.
  for (int frame = count - 4; frame < count; ++frame) session.points().RequestClearFrame(frame);
  // The annotate picture: a clicked frame (its cross beside the suggestion's ring).
  int clicked = count / 3;
  while (clicked < count - 1 &&
         (StatusOf(session.document().annotations, clicked) != FrameStatus::kAnnotated ||
          session.document().annotations.at(clicked).points[0].from_suggestion)) {
    ++clicked;
  }
  const int shown = goal_ == Goal::kAnnotate ? clicked : wrong_frame;
  workspace->SetCurrentFrame(shown);
  if (goal_ == Goal::kAnnotate) {
    if (const auto target = TrueTarget(session, shown)) {
      workspace->view()->ShowMagnifierAt(target->x() + 6, target->y() - 4);
    }
    window_->ShowTab(MainWindow::Tab::kFrames);
  }
  // Wait for the running calibration of the last click, then picture it.
  connect(window_->controller(), &SessionController::annotationResultsChanged, this, [this, shown] {
    const CalibrationSessionComponent& s = window_->controller()->session();
    if (s.points().running_calibration_busy() || !s.points().running_calibration().report) return;
    if (goal_ == Goal::kResultsBefore) {
      window_->ShowTab(MainWindow::Tab::kResults);
    } else if (goal_ == Goal::kResultsAfter) {
      if (!calibrate_requested_) {
        calibrate_requested_ = true;
        connect(window_->controller(), &SessionController::stateChanged, this,
                [this](SessionState state) {
                  if (state != SessionState::kCalibrated) return;
                  window_->ShowTab(MainWindow::Tab::kResults);
                  Finish(true, "cross-wire scan calibrated");
                });
        window_->controller()->session().calibration().RequestCalibrate();
      }
      return;
    }
    if (goal_ == Goal::kResiduals) {
      window_->ShowTab(MainWindow::Tab::kFrames);
      WindowPart<ResidualListWidget>(window_, "residualList")->table()->sortByColumn(2, Qt::DescendingOrder);
      WindowPart<ResidualListWidget>(window_, "residualList")->table()->selectRow(0);
    }
    Finish(true, QString("annotated: %1; %2; frame %3 shown")
                     .arg(QString::fromStdString(s.points().Progress().Text()),
                          QString::fromStdString(s.points().running_calibration().status))
                     .arg(shown));
  });
}

void AnnotationDemo::WalkthroughStep() {
  CalibrationSessionComponent& session = window_->controller()->session();
  AnnotationWorkspace* workspace = Workspace();
  const int frame = workspace->current_frame();
  if (session.points().Progress().left == 0) {
    const double elapsed_s = clock_.nsecsElapsed() * 1e-9;
    const SampleSummary accepted = Summarize(accepted_errors_px_);
    const AnnotationProgress progress = session.points().Progress();
    std::printf("walkthrough_frames: %d frames\n", session.frame_count());
    std::printf("walkthrough_key_presses: %d keys\n", keys_);
    std::printf("walkthrough_suggestions_accepted: %d frames\n", progress.annotated);
    std::printf("walkthrough_frames_skipped: %d frames\n", progress.skipped);
    std::printf("walkthrough_accepted_error_mean: %.3f px\n", accepted.mean);
    std::printf("walkthrough_accepted_error_max: %.3f px\n", accepted.max);
    std::printf("walkthrough_wall_time: %.3f s\n", elapsed_s);
    std::printf("walkthrough_human_estimate_at_1_key_per_s: %d s\n", keys_);
    std::fflush(stdout);
    return Finish(true, QString("walkthrough: %1 keys, %2 suggestions accepted, %3 s")
                            .arg(keys_).arg(progress.annotated).arg(elapsed_s, 0, 'f', 2));
  }
  // The simulated user looks at the ring: on the cross, Enter; otherwise S.
  const auto target = TrueTarget(session, frame);
  const auto suggestion = session.points().Suggestion(frame);
  const double error = target && suggestion
                           ? std::hypot(suggestion->u - target->x(), suggestion->v - target->y())
                           : std::numeric_limits<double>::infinity();
  if (error <= kAcceptablePx) {
    accepted_errors_px_.push_back(error);
    PressKey(Qt::Key_Return);
  } else {
    PressKey(Qt::Key_S);
  }
  QTimer::singleShot(0, this, &AnnotationDemo::WalkthroughStep);
}

void AnnotationDemo::Finish(bool ok, const QString& message) {
  if (done_) return;
  done_ = true;
  // Let the window lay out and paint before anyone looks at it.
  QTimer::singleShot(500, this, [this, ok, message] { emit finished(ok, message); });
}

}  // namespace uscal::ui
