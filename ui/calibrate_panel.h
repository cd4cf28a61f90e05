#pragma once
// Step 4: the calibration's options, bound to the CalibrationOptions struct the CLI fills
// from --solver, --ransac, --threshold and --seed; "Calibrate" runs it in the background
// with progress and cancel. The equations follow from the phantom (plane for single-wall
// and Cambridge, Prager 1998, eq. 8). An N-wire recording with a PLUS device set is
// calibrated as `uscal calibrate --plus-config` does, and validated on the second recording
// chosen here ("Validation recording...").
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QWidget>

#include "ui/elided_label.h"
#include "ui/job_progress_bar.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class CalibratePanel : public QWidget {
  Q_OBJECT
 public:
  CalibratePanel(SessionController* controller, QWidget* parent = nullptr);
  // What "Validation recording..." does after its file dialog (tests, demo drivers).
  bool SetValidationRecording(const QString& path);

 private:
  void ShowDocument();
  void ShowState();
  void SendOptions();
  void ShowProgress(const QString& stage, qint64 done, qint64 total);

  SessionController* controller_;
  QLabel* method_;
  QComboBox* solver_;
  QCheckBox* ransac_;
  QDoubleSpinBox* threshold_;
  QSpinBox* seed_;
  QWidget* validation_row_;
  QPushButton* validation_;
  ElidedLabel* validation_label_;
  QPushButton* calibrate_;
  QPushButton* cancel_;
  JobProgressBar* progress_;
};

}  // namespace uscal::ui
