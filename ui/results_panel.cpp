#include "ui/results_panel.h"

#include <QVBoxLayout>

#include "core/geometry/fixed_angles.h"

namespace uscal::ui {

namespace {

QString Row(const QString& name, double value, double std_dev, const QString& unit, int decimals) {
  return QString("<tr><td>%1</td><td align='right'>%2</td><td>&plusmn; %3</td><td>%4</td></tr>")
      .arg(name)
      .arg(value, 0, 'f', decimals)
      .arg(std_dev, 0, 'f', decimals)
      .arg(unit);
}

QString ReportHtml(const CalibrationReport& r) {
  const CalibrationParameters& p = r.canonical;
  const CalibrationParameters& s = r.parameter_std;
  QString html = "<b>probe_from_image</b> (Image &rarr; Probe, canonical form)<table cellspacing='4'>";
  html += Row("sx", p.sx, s.sx, "mm/pixel", 5);
  html += Row("sy", p.sy, s.sy, "mm/pixel", 5);
  html += Row("x", p.x, s.x, "mm", 3);
  html += Row("y", p.y, s.y, "mm", 3);
  html += Row("z", p.z, s.z, "mm", 3);
  html += Row("&alpha;", Degrees(p.angles.alpha), Degrees(s.angles.alpha), "degrees", 3);
  html += Row("&beta;", Degrees(p.angles.beta), Degrees(s.angles.beta), "degrees", 3);
  html += Row("&gamma;", Degrees(p.angles.gamma), Degrees(s.angles.gamma), "degrees", 3);
  html += "</table>";
  html += QString("RMS residual <b>%1 mm</b> over %2 equations; %3 of %4 frames used.<br>")
              .arg(r.rms_mm, 0, 'f', 3)
              .arg(r.num_equations)
              .arg(r.num_inliers())
              .arg(r.inlier_mask.size());
  html += QString("Condition numbers (seed 000, Table 7): all %1, identifiable %2, scaled <b>%3</b>"
                  " (below 100 is well conditioned).<br>")
              .arg(r.condition_numbers.all, 0, 'g', 3)
              .arg(r.condition_numbers.identifiable, 0, 'g', 3)
              .arg(r.condition_numbers.scaled, 0, 'g', 3);
  html += QString("Predicted precision of the image corner (%1, %2): %3 mm.<br>")
              .arg(r.corner.x(), 0, 'f', 0)
              .arg(r.corner.y(), 0, 'f', 0)
              .arg(r.corner_precision_mm, 0, 'f', 3);
  if (r.warnings.empty()) {
    html += "<span style='color:#1a7f37'>No warnings.</span>";
  } else {
    for (const std::string& w : r.warnings) {
      html += "<br><span style='color:#b35900'><b>Warning:</b> " +
              QString::fromStdString(w).toHtmlEscaped() + "</span>";
    }
  }
  return html;
}

}  // namespace

ResultsPanel::ResultsPanel(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  summary_ = new QLabel(this);
  summary_->setObjectName("resultsSummary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  failure_ = new QLabel(this);
  failure_->setObjectName("resultsFailure");
  failure_->setWordWrap(true);
  failure_->setStyleSheet("QLabel { background: #fde7e9; color: #86181d; padding: 6px; }");
  failure_->hide();
  full_report_ = new QPlainTextEdit(this);
  full_report_->setObjectName("resultsFullReport");
  full_report_->setReadOnly(true);
  QFont mono("monospace");
  mono.setStyleHint(QFont::Monospace);
  full_report_->setFont(mono);
  chart_ = new ResidualChartWidget(this);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(failure_);
  layout->addWidget(summary_);
  layout->addWidget(chart_, 2);
  layout->addWidget(full_report_, 1);

  connect(controller_, &SessionController::documentChanged, this, &ResultsPanel::Refresh);
  connect(controller_, &SessionController::stateChanged, this, &ResultsPanel::Refresh);
  connect(controller_, &SessionController::errorOccurred, this, &ResultsPanel::ShowFailure);
  Refresh();
}

void ResultsPanel::Refresh() {
  const auto& report = controller_->session().calibration().report();
  if (report) {
    failure_->hide();
    summary_->setText(ReportHtml(*report));
    full_report_->setPlainText(QString::fromStdString(report->FullReport()));
    chart_->SetResiduals(report->residuals);
    return;
  }
  const SessionState state = controller_->session().state();
  summary_->setText(state == SessionState::kCalibrating
                        ? "Calibrating..."
                        : "No calibration yet: detect the lines, then press Calibrate (step 4).");
  full_report_->clear();
  chart_->SetResiduals({});
}

void ResultsPanel::ShowFailure(const QString& message) {
  if (!message.startsWith("calibration failed")) return;
  failure_->setText("<b>The calibration failed.</b> " + message.toHtmlEscaped());
  failure_->show();
}

}  // namespace uscal::ui
