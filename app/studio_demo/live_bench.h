#pragma once
// `uscal-studio --bench-live` (run by `uscal bench live`): the Live tab of the real window
// live-calibrating the simulated source (820 x 616 at 30 frames/s by default) through its
// real controllers, as a user's clicks would, and measured where the user looks:
// - frames shown: paints of the live image that put a new frame on screen, counted in the
//   image view's paint path (ImageView::new_images_painted), while the recording runs;
// - the pipeline: frames arrived, recorded (read back from the file) and observed (none may
//   be lost), frames segmented per second, solves per second, and the latency from a
//   frame's arrival on the GUI thread to its segmentation and to its use in a solve;
// - the GUI thread's longest stall: the longest gap between two ticks of a 5 ms timer.
// Prints one `key: value unit` line per figure on stdout and never passes or fails; exit 2
// when the source cannot run.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>
#include <vector>

#include "ui/main_window.h"

namespace uscal::ui {

class ImageView;

struct LiveBenchOptions {
  QString phantom = "cambridge";
  double seconds = 20;
  double frame_rate = 30;
  int width = 820, height = 616;

  bool IsValid(QString* why) const;
};

class LiveBench : public QObject {
  Q_OBJECT
 public:
  LiveBench(MainWindow* window, LiveBenchOptions options, QObject* parent = nullptr);

  void Start();

 signals:
  // The figures are printed; `exit_code` 0, or 2 when the source failed.
  void finished(int exit_code);

 private:
  double Now() const { return clock_.nsecsElapsed() * 1e-9; }
  void OnRecordingFrame();
  void OnRecordingEnd();
  void OnTick();
  void Report();
  void Fail(const QString& message);

  MainWindow* window_;
  LiveBenchOptions options_;
  QTemporaryDir folder_;
  QString recording_;
  ImageView* view_ = nullptr;
  QElapsedTimer clock_;
  QTimer ticker_;
  bool done_ = false;
  std::vector<double> arrival_s_;  // per recorded frame, when it reached the GUI thread
  std::vector<double> segmentation_latency_s_, solve_latency_s_;
  double last_segmented_s_ = 0;
  double recording_end_s_ = -1;
  long long painted_at_start_ = 0, painted_at_end_ = 0;
  double last_tick_s_ = -1, longest_stall_s_ = 0;
};

}  // namespace uscal::ui
