#pragma once
// The Qt face of the CalibrationSessionComponent (core/session): owns the component and
// its GUI job runner, and turns the component's events into Qt signals, all emitted on the
// GUI thread. Widgets are given this controller explicitly; they send requests through
// session() and enable their buttons from session().Accepts(input) when stateChanged fires.
#include <QObject>
#include <QString>

#include "core/session/calibration_session_component.h"
#include "ui/qt_job_runner.h"

namespace uscal::ui {

class SessionController : public QObject {
  Q_OBJECT
 public:
  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;

  CalibrationSessionComponent& session() { return session_; }
  const CalibrationSessionComponent& session() const { return session_; }
  bool Accepts(SessionInput input) const { return session_.Accepts(input); }
  QString StateName() const;

 signals:
  void stateChanged(SessionState state);
  // A request the state did not accept, with advice ("... detect the lines first.").
  void requestRejected(const QString& message);
  // A failed attempt or a bad argument, in words with what to do.
  void errorOccurred(const QString& message);
  void progressChanged(const QString& stage, qint64 done, qint64 total);
  void documentChanged();
  // New point-target suggestions or a new running calibration.
  void annotationResultsChanged();

 private:
  QtJobRunner runner_;  // declared first: destroyed after the component that uses it
  CalibrationSessionComponent session_;
};

}  // namespace uscal::ui
