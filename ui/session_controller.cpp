#include "ui/session_controller.h"

namespace uscal::ui {

SessionController::SessionController(QObject* parent) : QObject(parent), session_(&runner_) {
  SessionEvents events;
  events.state_changed = [this](SessionState, SessionInput, SessionState to) {
    emit stateChanged(to);
  };
  events.request_rejected = [this](const SessionRejection& rejection) {
    emit requestRejected(QString::fromStdString(rejection.message));
  };
  events.error = [this](const std::string& message) {
    emit errorOccurred(QString::fromStdString(message));
  };
  events.progress = [this](const JobProgress& progress) {
    emit progressChanged(QString::fromStdString(progress.stage), progress.done, progress.total);
  };
  events.document_changed = [this] { emit documentChanged(); };
  events.annotation_results_changed = [this] { emit annotationResultsChanged(); };
  session_.SetEvents(std::move(events));
}

SessionController::~SessionController() { session_.SetEvents({}); }

QString SessionController::StateName() const {
  return QString::fromStdString(SessionStateName(session_.state()));
}

}  // namespace uscal::ui
