#pragma once
// The progress of one of the session's jobs (issue 18): busy until the first report, then
// "STAGE done / total", and empty again when the job ends (a finished bar must not keep
// saying "detecting lines 201 / 201").
#include <QProgressBar>

namespace uscal::ui {

class JobProgressBar : public QProgressBar {
  Q_OBJECT
 public:
  explicit JobProgressBar(QWidget* parent = nullptr);

  // The job started (running) or ended (idle: the bar is cleared).
  void SetRunning(bool running);
  void Show(const QString& stage, qint64 done, qint64 total);
  bool running() const { return running_; }

 private:
  bool running_ = false;
};

}  // namespace uscal::ui
