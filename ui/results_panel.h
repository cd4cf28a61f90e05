#pragma once
// The calibration's results in words: the canonical parameters (seed 000 eq. 1-2) with one
// standard deviation each, the RMS residual, Table 7's condition numbers, the predicted
// precision of the image corner, warnings, and, when a calibration failed, why and what to
// do (the degeneracy advice of the calibration engine). All text comes from the session's
// CalibrationReport; the panel formats, it never computes. The residual plot is below it.
#include <QLabel>
#include <QPlainTextEdit>
#include <QWidget>

#include "ui/residual_chart_widget.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  ResultsPanel(SessionController* controller, QWidget* parent = nullptr);

 private:
  void Refresh();
  void ShowFailure(const QString& message);

  SessionController* controller_;
  QLabel* summary_;
  QLabel* failure_;
  QPlainTextEdit* full_report_;
  ResidualChartWidget* chart_;
};

}  // namespace uscal::ui
