#pragma once
// The Qt face of the pivot and evaluation components (core/session): owns them and their
// GUI job runner, and turns their observers into Qt signals on the GUI thread. The Pivot and
// Evaluation panels are given this controller and send requests through pivot() and
// evaluation(); they enable their buttons from the jobs' states when the signals fire.
#include <QObject>
#include <QString>

#include "core/session/evaluation_component.h"
#include "core/session/pivot_calibration_component.h"
#include "ui/qt_job_runner.h"

namespace uscal::ui {

class EvaluationController : public QObject {
  Q_OBJECT
 public:
  explicit EvaluationController(QObject* parent = nullptr);
  ~EvaluationController() override;

  PivotCalibrationComponent& pivot() { return pivot_; }
  EvaluationComponent& evaluation() { return evaluation_; }

 signals:
  void pivotStateChanged(JobState state);
  void pivotFinished();  // the report (or the error) is stored
  void pivotError(const QString& message);
  void evaluationStateChanged(JobState state);
  void evaluationProgress(const QString& stage, qint64 done, qint64 total);
  void evaluationFinished();
  // A failed run, export or request, in words.
  void evaluationError(const QString& message);

 private:
  QtJobRunner runner_;  // declared first: destroyed after the components that use it
  PivotCalibrationComponent pivot_;
  EvaluationComponent evaluation_;
};

}  // namespace uscal::ui
