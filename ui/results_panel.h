#pragma once
// The calibration's results in words: the canonical parameters (Prager 1998, eq. 1-2) with
// one standard deviation each, the RMS residual, Table 7's condition numbers (saying which
// parameters make one infinite by design), the predicted precision of the image corner,
// warnings, and, when a calibration failed, why and what to do (the degeneracy advice of the
// calibration engine). Without a calibration it says what to do next for the phantom and
// state. An edit after calibrating leaves the last calibration shown, greyed and marked
// stale, until the next one (issue 18: nothing disappears silently). All text comes from
// the session's CalibrationReport; the panel formats, it never computes. The residual plot
// is below it, hidden while there is nothing to plot.
#include <QLabel>
#include <QPlainTextEdit>
#include <QWidget>
#include <optional>

#include "ui/residual_chart_widget.h"
#include "ui/session_controller.h"

namespace uscal::ui {

// What a calibration used, counted in its observations: "55 of 55 frames used (a line
// each)" for a plane, and for point targets, whose frames may hold several points (an N-wire
// frame's three N-fiducials), "570 of 570 points used, from 190 of 190 frames".
QString ObservationsUsedText(const CalibrationReport& report);

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  ResultsPanel(SessionController* controller, QWidget* parent = nullptr);

  // The calibration shown is older than the features (greyed, "recalibrate").
  bool showing_stale() const { return stale_.has_value() && !controller_->session().calibration().report(); }

 private:
  void Refresh();
  static QString NWireHtml(const std::optional<NWireWorkflowReport>& n_wire);
  void ShowFailure(const QString& message);

  SessionController* controller_;
  QLabel* summary_;
  QLabel* failure_;
  QPlainTextEdit* full_report_;
  ResidualChartWidget* chart_;
  // The last calibration of the data shown, kept when an edit drops the session's.
  std::optional<CalibrationReport> stale_;
  const TrackedSequence* stale_data_ = nullptr;
  bool calibration_failed_ = false;
};

}  // namespace uscal::ui
