#pragma once
// The PLUS fCal steps of `uscal-studio --screenshot F --screenshot-step STEP` (issue 17), on
// PLUS's own fCal 2.0 recordings (`--plus-data DIR`, default ../shared/data), through the
// window's widgets as a user would: phantom "wire", PLUS's device set as the definition, the
// calibration recording opened and segmented on loading;
// - plus-segmented: a frame with its nine automatic (amber) labelled dots;
// - plus-corrected: the same frame after one dot was dragged 4 px (green: edited);
// - plus-calibrated: the validation recording chosen, calibrated, the Results tab with PLUS's
//   measure on the validation recording.
#include <QObject>
#include <QString>

#include "ui/main_window.h"

namespace uscal::ui {

class PlusDemo : public QObject {
  Q_OBJECT
 public:
  enum class Goal { kSegmented, kCorrected, kCalibrated };
  // The frame the pictures show.
  static constexpr int kShownFrame = 60;

  PlusDemo(MainWindow* window, Goal goal, QString data_dir, QObject* parent = nullptr);
  void Start();

 signals:
  void finished(bool ok, const QString& message);

 private:
  void OnSegmented();
  void Finish(bool ok, const QString& message);
  QString DataFile(const char* name) const;

  MainWindow* window_;
  Goal goal_;
  QString data_dir_;
  bool reviewed_ = false;
  bool done_ = false;
};

}  // namespace uscal::ui
