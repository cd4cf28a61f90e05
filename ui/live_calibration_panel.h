#pragma once
// The Live tab's "Live calibrate" mode (issue 20): the phantom and the target precision, the
// ROI (typed as PLUS users have it), the Live calibrate button (it records as Record does, and
// calibrates while the user scans), then what the LiveCalibrationController reports after every
// solve: the signal (keep scanning, or good enough: stop), one coverage bar per motion, the
// predicted precision against time, the one line of advice and the frame, solve and latency
// figures. The panel sends no request of its own but startRequested; it only shows the component's
// status.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QWidget>
#include <optional>

#include "core/session/roi_shape.h"
#include "ui/live_calibration_controller.h"

namespace uscal::ui {

class CoverageBarsWidget;
class ElidedLabel;
class PrecisionChartWidget;

class LiveCalibrationPanel : public QWidget {
  Q_OBJECT
 public:
  LiveCalibrationPanel(LiveCalibrationController* controller, QWidget* parent = nullptr);

  // What a run starts with: the phantom, the target and the ROI typed here (the rest
  // default). False (with `why`) when the ROI text does not parse (core/session/roi_text.h:
  // a rectangle "x, y, w, h", a polygon "x,y; x,y; ...", a sector of six numbers) or its
  // shape is degenerate.
  bool Options(LiveCalibrationOptions* options, QString* why) const;
  // The ROI typed ("225, 40, 350, 510"), none when empty (the detector's default, the middle
  // 80 % of the image) or malformed.
  std::optional<RoiShape> roi() const;
  void SetPhantom(Phantom phantom);
  Phantom phantom() const;
  bool stop_when_good() const { return stop_when_good_->isChecked(); }
  // Whether "Live calibrate" can start now (the acquisition's part: connected, not ended).
  void SetStartEnabled(bool enabled);
  // The signal's text now ("Good enough: ...", "Keep scanning: ..."), the advice's.
  QString signal_text() const { return signal_->text(); }
  QString advice_text() const;

 signals:
  void startRequested();

 private:
  // The ROI typed; none when empty, or (with `why`) when it does not parse or is degenerate.
  std::optional<RoiShape> ParsedRoi(QString* why) const;
  void ShowStatus();
  void ShowSignal(const LiveCalibrationStatus& status);
  void UpdateEditable();

  LiveCalibrationController* controller_;
  QComboBox* phantom_;
  QDoubleSpinBox* target_;
  QCheckBox* stop_when_good_;
  QLineEdit* roi_;
  QLineEdit* definition_;  // wire phantoms: the definition with N patterns or a PLUS config
  QPushButton* start_;
  QLabel* signal_;
  CoverageBarsWidget* bars_;
  PrecisionChartWidget* chart_;
  ElidedLabel* advice_;
  ElidedLabel* figures_;
  bool start_enabled_ = false;
};

// "Good enough: 0.42 mm predicted (target 0.50 mm), condition 35: you can stop." and the
// other states' words, from the status alone.
QString LiveSignalText(const LiveCalibrationStatus& status);

}  // namespace uscal::ui
