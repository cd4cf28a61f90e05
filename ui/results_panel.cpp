#include "ui/results_panel.h"

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/calibration/calibration_model.h"
#include "core/geometry/fixed_angles.h"
#include "ui/next_step_text.h"

namespace uscal::ui {

namespace {

QString Row(const QString& name, double value, double std_dev, const QString& unit, int decimals) {
  return QString("<tr><td>%1</td><td align='right'>%2</td><td>&plusmn; %3</td><td>%4</td></tr>")
      .arg(name)
      .arg(value, 0, 'f', decimals)
      .arg(std_dev, 0, 'f', decimals)
      .arg(unit);
}

// The phantom parameters the equations leave free (Prager et al. 1998, Table 1): with them
// in, J^T J is singular and the condition number of all parameters is infinite by design.
QStringList UndeterminedPhantomParameters(const CalibrationReport& r) {
  QStringList free;
  if (!r.has_phantom_pose) return free;
  for (int k = kPhantomX; k <= kPhantomGamma; ++k) {
    const std::string name = CalibrationParameterName(k);
    const auto& known = r.identifiable_phantom_parameters;
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      free.append(QString::fromStdString(name));
    }
  }
  return free;
}

QString ConditionNumbersHtml(const CalibrationReport& r) {
  const ConditionNumbers& c = r.condition_numbers;
  QString all = QString::number(c.all, 'g', 3);
  if (!std::isfinite(c.all)) {
    const QStringList free = UndeterminedPhantomParameters(r);
    all = free.isEmpty()
              ? QString("infinite")
              : QString("infinite by design (the %1 equations do not determine %2; "
                        "Table 1)")
                    .arg(QString::fromStdString(r.method), free.join(", "));
  }
  return QString("Condition numbers (Prager et al. 1998, Table 7): all %1; identifiable "
                 "%2; scaled <b>%3</b> (below 100 is well conditioned).<br>")
      .arg(all)
      .arg(c.identifiable, 0, 'g', 3)
      .arg(c.scaled, 0, 'g', 3);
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
  html += QString("RMS residual <b>%1 mm</b> over %2 equations; %3.<br>")
              .arg(r.rms_mm, 0, 'f', 3)
              .arg(r.num_equations)
              .arg(ObservationsUsedText(r));
  html += ConditionNumbersHtml(r);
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

QString ObservationsUsedText(const CalibrationReport& r) {
  const int observations = static_cast<int>(r.inlier_mask.size());
  if (r.equations == CalibrationMethod::kPlane) {
    return QString("%1 of %2 frames used (a line each)").arg(r.num_inliers()).arg(observations);
  }
  // A point target's observation is a point, and a frame may hold several: an N-wire
  // frame's three N-fiducials give three, so "570 of 570 frames" was 570 points of 190
  // frames.
  std::set<int> frames, frames_used;
  for (size_t i = 0; i < r.residuals.size(); ++i) {
    frames.insert(r.residuals[i].frame);
    if (i < r.inlier_mask.size() && r.inlier_mask[i]) frames_used.insert(r.residuals[i].frame);
  }
  if (frames.size() == r.residuals.size()) {
    return QString("%1 of %2 frames used (a point each)").arg(r.num_inliers()).arg(observations);
  }
  return QString("%1 of %2 points used, from %3 of %4 frames")
      .arg(r.num_inliers())
      .arg(observations)
      .arg(frames_used.size())
      .arg(frames.size());
}

ResultsPanel::ResultsPanel(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  summary_ = new QLabel(this);
  summary_->setObjectName("resultsSummary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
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
  chart_->setObjectName("residualChart");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(failure_);
  layout->addWidget(summary_);
  layout->addWidget(chart_, 2);
  layout->addWidget(full_report_, 1);

  connect(controller_, &SessionController::documentChanged, this, &ResultsPanel::Refresh);
  connect(controller_, &SessionController::stateChanged, this, &ResultsPanel::Refresh);
  // The running calibration of point targets is part of what is said before calibrating.
  connect(controller_, &SessionController::annotationResultsChanged, this, &ResultsPanel::Refresh);
  connect(controller_, &SessionController::errorOccurred, this, &ResultsPanel::ShowFailure);
  Refresh();
}

// PLUS's figures first for an N-wire recording: they are what a PLUS user compares.
QString ResultsPanel::NWireHtml(const std::optional<NWireWorkflowReport>& n_wire) {
  if (!n_wire) return {};
  QString html = QString("<p><b>N-wire (PLUS's measure, best 95 %)</b><br>method: %1<br>"
                         "calibration recording: %2 +- %3 mm")
                     .arg(QString::fromStdString(n_wire->method.Name()))
                     .arg(n_wire->on_calibration.mean_mm(), 0, 'f', 3)
                     .arg(n_wire->on_calibration.std_mm(), 0, 'f', 3);
  if (n_wire->validation) {
    html += QString("<br><b>validation recording: %1 +- %2 mm</b> (%3 frames)")
                .arg(n_wire->validation->mean_mm(), 0, 'f', 3)
                .arg(n_wire->validation->std_mm(), 0, 'f', 3)
                .arg(n_wire->validation->frames);
  } else {
    html += "<br>no validation recording (step 3, \"Validation recording...\")";
  }
  return html + "</p>";
}

void ResultsPanel::Refresh() {
  const CalibrationSessionComponent& session = controller_->session();
  const SessionState state = session.state();
  if (state == SessionState::kCalibrating || state == SessionState::kLoading) {
    calibration_failed_ = false;
    failure_->hide();
  }
  // A calibration belongs to its data: new data drops the stale one.
  if (session.sequence().get() != stale_data_) stale_.reset();
  const auto& report = session.calibration().report();
  if (report) {
    failure_->hide();
    stale_ = *report;
    stale_data_ = session.sequence().get();
    const auto& n_wire = session.calibration().n_wire_report();
    summary_->setText(NWireHtml(n_wire) + ReportHtml(*report));
    full_report_->setPlainText(
        QString::fromStdString(n_wire ? n_wire->FullReport() : report->FullReport()));
    full_report_->setEnabled(true);
    full_report_->setVisible(true);
    chart_->SetResiduals(report->residuals);
    chart_->setVisible(true);
    return;
  }
  const QString next = NextStepText(session, calibration_failed_);
  if (stale_ && state != SessionState::kCalibrating) {
    // Still shown, greyed: the user sees what the edit changed, and that it needs redoing.
    summary_->setText("<div style='background:#fff5d6; color:#6a4b00; padding:4px'><b>Stale:"
                      "</b> the features or the options changed after this calibration. Press "
                      "Calibrate (step 3) to recalibrate.</div><span style='color:#8a8a8a'>" +
                      ReportHtml(*stale_) + "</span>");
    full_report_->setPlainText(QString::fromStdString(stale_->FullReport()));
    full_report_->setEnabled(false);
    full_report_->setVisible(true);
    chart_->setVisible(false);
    return;
  }
  summary_->setText(next.toHtmlEscaped());
  full_report_->clear();
  full_report_->setVisible(false);
  chart_->SetResiduals({});
  chart_->setVisible(false);  // an empty chart's axis says nothing ("0 0 0 0 1")
}

void ResultsPanel::ShowFailure(const QString& message) {
  if (!message.startsWith("calibration failed")) return;
  calibration_failed_ = true;
  failure_->setText("<b>The calibration failed.</b> " + message.toHtmlEscaped());
  failure_->show();
  Refresh();
}

}  // namespace uscal::ui
