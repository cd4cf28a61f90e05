#include "ui/pivot_panel.h"

#include <QFileDialog>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "core/geometry/frames.h"

namespace uscal::ui {

namespace {

QString Mm(double value) { return QString::number(value, 'f', 2); }

const char* JobStateText(JobState state) {
  switch (state) {
    case JobState::kIdle: return "No pivot calibration yet.";
    case JobState::kRunning: return "Calibrating...";
    case JobState::kCancelling: return "Cancelling...";
    case JobState::kSucceeded: return "Calibrated.";
    case JobState::kFailed: return "The pivot calibration failed.";
    case JobState::kCancelled: return "Cancelled.";
  }
  return "";
}

}  // namespace

PivotPanel::PivotPanel(EvaluationController* controller, SessionController* session,
                       QWidget* parent)
    : QWidget(parent), controller_(controller), session_(session) {
  const PivotOptions defaults;
  path_ = new QLineEdit(this);
  path_->setObjectName("pivotPath");
  path_->setPlaceholderText("recording (.igs.mha) or poses CSV");
  browse_ = new QPushButton("Choose...", this);
  browse_->setObjectName("pivotBrowseButton");
  tool_ = new QLineEdit("Stylus", this);
  tool_->setObjectName("pivotTool");
  tool_->setToolTip("The tool's frame name in the recording: its <Tool>ToTracker transform");
  solver_ = new QComboBox(this);
  solver_->setObjectName("pivotSolver");
  solver_->addItem("algebraic, one step", static_cast<int>(PivotSolver::kAlgebraic));
  solver_->addItem("iterative (Detmer et al. 1994, eq. 5-6)", static_cast<int>(PivotSolver::kIterative));
  ransac_ = new QCheckBox("reject gross outliers first (RANSAC)", this);
  ransac_->setObjectName("pivotRansac");
  ransac_->setChecked(defaults.use_ransac);
  threshold_ = new QDoubleSpinBox(this);
  threshold_->setObjectName("pivotThreshold");
  threshold_->setRange(0.1, 100);
  threshold_->setSuffix(" mm");
  threshold_->setValue(defaults.ransac.max_error);
  run_ = new QPushButton("Run pivot calibration", this);
  run_->setObjectName("pivotRunButton");
  use_tip_ = new QPushButton("Use for pointer calibration", this);
  use_tip_->setObjectName("useTipButton");
  use_tip_->setToolTip("Gives the tip to the calibration session's pointer method");
  state_ = new QLabel(this);
  state_->setObjectName("pivotState");
  summary_ = new QLabel(this);
  summary_->setObjectName("pivotSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_ = new QLabel(this);
  error_->setObjectName("pivotError");
  error_->setWordWrap(true);
  error_->setStyleSheet("QLabel { color: #86181d; font-weight: bold; }");
  axes_ = new QTableWidget(3, 4, this);
  axes_->setObjectName("pivotAxes");
  axes_->setHorizontalHeaderLabels(
      {"tip_in_stylus\n(mm)", "pivot_in_tracker\n(mm)", "std. dev.\n(mm)", "range\n(mm)"});
  axes_->setVerticalHeaderLabels({"x", "y", "z"});
  axes_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  axes_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  axes_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  axes_->setFixedHeight(axes_->horizontalHeader()->sizeHint().height() +
                        3 * axes_->verticalHeader()->defaultSectionSize() +
                        2 * axes_->frameWidth());
  full_report_ = new QPlainTextEdit(this);
  full_report_->setObjectName("pivotReport");
  full_report_->setReadOnly(true);
  full_report_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));

  auto* file_row = new QHBoxLayout;
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse_);
  auto* form = new QFormLayout;
  form->addRow("Poses", file_row);
  form->addRow("Tool", tool_);
  form->addRow("Solver", solver_);
  form->addRow(ransac_);
  form->addRow("RANSAC threshold", threshold_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(use_tip_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(state_);
  layout->addWidget(error_);
  layout->addWidget(summary_);
  layout->addWidget(axes_);
  layout->addWidget(full_report_, 1);

  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, "Pivot recording", {},
        "Recordings and poses (*.mha *.mhd *.nrrd *.csv);;All files (*)");
    if (!path.isEmpty()) path_->setText(path);
  });
  connect(run_, &QPushButton::clicked, this, [this] { CalibrateFile(path_->text()); });
  connect(use_tip_, &QPushButton::clicked, this, &PivotPanel::UseTipForPointer);
  connect(ransac_, &QCheckBox::toggled, threshold_, &QWidget::setEnabled);
  connect(controller_, &EvaluationController::pivotStateChanged, this, &PivotPanel::ShowState);
  connect(controller_, &EvaluationController::pivotFinished, this, &PivotPanel::ShowReport);
  connect(controller_, &EvaluationController::pivotError, this, &PivotPanel::ShowError);
  connect(session_, &SessionController::stateChanged, this, &PivotPanel::ShowState);
  threshold_->setEnabled(ransac_->isChecked());
  ShowError({});
  ShowReport();
}

PivotOptions PivotPanel::Options() const {
  PivotOptions options;
  options.solver = static_cast<PivotSolver>(solver_->currentData().toInt());
  options.use_ransac = ransac_->isChecked();
  options.ransac.max_error = threshold_->value();
  return options;
}

bool PivotPanel::CalibrateFile(const QString& path) {
  path_->setText(path);
  ShowError({});
  if (path.trimmed().isEmpty()) {
    ShowError("Choose the recording or the poses CSV first.");
    return false;
  }
  const PivotInput input{path.toStdString(), tool_->text().toStdString()};
  return controller_->pivot().RequestCalibrateFile(input, Options());
}

bool PivotPanel::CalibrateRecording(const QString& path, const QString& tool) {
  // The field holds the tool's frame ("Stylus"); the recording names its transform
  // ("StylusToTracker").
  TransformName name;
  if (ParsePlusTransformName(tool.toStdString(), &name)) tool_->setText(QString::fromStdString(name.from));
  return CalibrateFile(path);
}

bool PivotPanel::UseTipForPointer() {
  const std::optional<PivotReport>& report = controller_->pivot().report();
  if (!report) return false;
  const bool accepted = session_->session().RequestSetStylusTip(report->tip_in_tool);
  if (accepted) {
    state_->setText(QString("The pointer method now uses tip_in_stylus (%1, %2, %3) mm.")
                        .arg(Mm(report->tip_in_tool.x()), Mm(report->tip_in_tool.y()),
                             Mm(report->tip_in_tool.z())));
  }
  return accepted;
}

void PivotPanel::ShowError(const QString& message) {
  error_->setText(message);
  error_->setVisible(!message.isEmpty());
}

void PivotPanel::ShowState() {
  const JobState state = controller_->pivot().job().state();
  const bool busy = controller_->pivot().job().busy();
  run_->setEnabled(!busy);
  browse_->setEnabled(!busy);
  use_tip_->setEnabled(controller_->pivot().report().has_value() &&
                       session_->Accepts(SessionInput::kRequestSetStylusTip));
  state_->setText(JobStateText(state));
}

void PivotPanel::ShowReport() {
  ShowState();
  const std::optional<PivotReport>& report = controller_->pivot().report();
  if (!report) {
    summary_->clear();
    full_report_->clear();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) axes_->setItem(r, c, new QTableWidgetItem(""));
    }
    return;
  }
  ShowError({});
  summary_->setText(
      QString("<b>RMS %1 mm</b> (tip estimates from the pivot), RMS location uncertainty %2 mm "
              "(Detmer et al. 1994), %3 poses used, %4 rejected, condition number %5.")
          .arg(Mm(report->rms_mm), Mm(report->rms_uncertainty_mm))
          .arg(report->poses_used)
          .arg(report->poses_rejected)
          .arg(report->condition_number, 0, 'f', 1));
  for (int r = 0; r < 3; ++r) {
    const double values[4] = {report->tip_in_tool(r), report->pivot_in_tracker(r),
                              report->standard_deviation_mm(r), report->range_mm(r)};
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem(Mm(values[c]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      axes_->setItem(r, c, item);
    }
  }
  full_report_->setPlainText(QString::fromStdString(report->FullReport()));
}

}  // namespace uscal::ui
