#pragma once
// Opens a live calibration's recording in the calibration session for review and export
// (issue 20): loads it with its phantom, detects its lines with the live calibration's
// settings (its ROI and the default detector) and calibrates it, each step a request sent when the
// session's state says the previous one finished, as a user would press the buttons. The session
// then holds the recording, its lines and its calibration with the full report (Results),
// exportable in step 4. It only sends requests; a failure stops it with the session's message.
#include <QObject>
#include <QString>
#include <optional>

#include "core/data/phantom.h"
#include "core/session/roi_shape.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class RecordingReview : public QObject {
  Q_OBJECT
 public:
  // `roi`: the live calibration's detector rectangle (none: the session's default, the
  // middle 80 % of the image, which is the live calibration's default too).
  RecordingReview(SessionController* session, QString path, Phantom phantom,
                  std::optional<RoiShape> roi, QObject* parent = nullptr);
  // Sends the load request; false (and finished) when the session refuses it.
  bool Start();

 signals:
  // Calibrated (ok), or stopped at a refused request or a failed step, with the reason.
  void finished(bool ok, const QString& message);

 private:
  void Advance(SessionState state);
  void Finish(bool ok, const QString& message);

  SessionController* session_;
  QString path_;
  Phantom phantom_;
  std::optional<RoiShape> roi_;
  bool sending_ = false;  // the states our own requests pass through are not steps
  bool loading_ = false;  // the load was sent: FramesLoaded is this recording's
  bool detecting_ = false, calibrating_ = false;
  bool done_ = false;
};

}  // namespace uscal::ui
