#include "ui/recording_review.h"

namespace uscal::ui {

RecordingReview::RecordingReview(SessionController* session, QString path, Phantom phantom,
                                 std::optional<RoiShape> roi, QObject* parent)
    : QObject(parent),
      session_(session),
      path_(std::move(path)),
      phantom_(phantom),
      roi_(std::move(roi)) {
  connect(session_, &SessionController::stateChanged, this, &RecordingReview::Advance);
  connect(session_, &SessionController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
}

bool RecordingReview::Start() {
  loading_ = session_->session().RequestLoadSequence(path_.toStdString(), phantom_);
  if (!loading_) {
    Finish(false, QString::fromStdString(session_->session().last_error()));
  }
  return loading_;
}

void RecordingReview::Advance(SessionState state) {
  if (done_ || !loading_ || sending_) return;
  CalibrationSessionComponent& session = session_->session();
  // Each step is sent once: coming back to a state (a failed calibration returns to
  // FeaturesReady) ends the review with the session's message instead of a loop.
  bool sent = true;
  sending_ = true;
  if (state == SessionState::kFramesLoaded && !detecting_) {
    detecting_ = true;
    sent = (!roi_ || session.RequestSetRoi(*roi_)) && session.plane().RequestDetectLines();
  } else if (state == SessionState::kFeaturesReady && !calibrating_) {
    calibrating_ = true;
    sent = session.calibration().RequestCalibrate();
  } else if (state == SessionState::kCalibrated) {
    Finish(true, "calibrated in the session");
  } else if (state == SessionState::kFramesLoaded || state == SessionState::kFeaturesReady) {
    Finish(false, QString::fromStdString(session.last_error()));
  }
  sending_ = false;
  if (!sent) Finish(false, QString::fromStdString(session.last_error()));
}

void RecordingReview::Finish(bool ok, const QString& message) {
  if (done_) return;
  done_ = true;
  emit finished(ok, message);
}

}  // namespace uscal::ui
