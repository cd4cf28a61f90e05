#include "ui/qt_job_runner.h"

#include <QMetaObject>

namespace uscal::ui {

QtJobRunner::QtJobRunner() {
  // Jobs are few and long; each controller parallelises inside itself where it can.
  pool_.setMaxThreadCount(2);
}

QtJobRunner::~QtJobRunner() { pool_.waitForDone(); }

void QtJobRunner::RunInBackground(std::function<void()> work) {
  pool_.start([work = std::move(work)] { work(); });
}

void QtJobRunner::PostToOwner(std::function<void()> task) {
  QMetaObject::invokeMethod(&receiver_, [task = std::move(task)] { task(); }, Qt::QueuedConnection);
}

}  // namespace uscal::ui
