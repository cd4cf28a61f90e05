#include "ui/job_progress_bar.h"

namespace uscal::ui {

JobProgressBar::JobProgressBar(QWidget* parent) : QProgressBar(parent) { SetRunning(false); }

void JobProgressBar::SetRunning(bool running) {
  if (running == running_ && running) return;
  running_ = running;
  if (running) {
    setRange(0, 0);  // busy until the first report
    setFormat("starting...");
    return;
  }
  setRange(0, 1);
  reset();
  setFormat("idle");
}

void JobProgressBar::Show(const QString& stage, qint64 done, qint64 total) {
  if (!running_) return;
  setRange(0, total > 0 ? static_cast<int>(total) : 0);
  setValue(static_cast<int>(done));
  setFormat(total > 0 ? stage + " %v / %m" : stage);
}

}  // namespace uscal::ui
