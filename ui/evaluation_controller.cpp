#include "ui/evaluation_controller.h"

namespace uscal::ui {

EvaluationController::EvaluationController(QObject* parent)
    : QObject(parent), pivot_(&runner_), evaluation_(&runner_) {
  ReportJob<PivotReport>::Observers pivot;
  pivot.state_changed = [this](JobState state) { emit pivotStateChanged(state); };
  pivot.finished = [this](const JobOutcome&) { emit pivotFinished(); };
  pivot.error = [this](const std::string& message) {
    emit pivotError(QString::fromStdString(message));
  };
  pivot.rejected = pivot.error;
  pivot_.job().SetObservers(std::move(pivot));

  ReportJob<EvaluationReport>::Observers evaluation;
  evaluation.state_changed = [this](JobState state) { emit evaluationStateChanged(state); };
  evaluation.progress = [this](const JobProgress& progress) {
    emit evaluationProgress(QString::fromStdString(progress.stage), progress.done, progress.total);
  };
  evaluation.finished = [this](const JobOutcome&) { emit evaluationFinished(); };
  evaluation.error = [this](const std::string& message) {
    emit evaluationError(QString::fromStdString(message));
  };
  evaluation.rejected = evaluation.error;
  evaluation_.job().SetObservers(std::move(evaluation));
}

EvaluationController::~EvaluationController() {
  pivot_.job().SetObservers({});
  evaluation_.job().SetObservers({});
}

}  // namespace uscal::ui
