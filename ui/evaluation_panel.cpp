#include "ui/evaluation_panel.h"

#include <QFileDialog>
#include <QFontDatabase>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QFileInfo>
#include <QScrollArea>
#include <algorithm>

#include "ui/histogram_chart_widget.h"

namespace uscal::ui {

namespace {

constexpr EvaluationMeasure kMeasures[] = {EvaluationMeasure::kPrecision,
                                           EvaluationMeasure::kReconstruction,
                                           EvaluationMeasure::kAccuracy,
                                           EvaluationMeasure::kValidation};

QString MeasureLabel(EvaluationMeasure measure) {
  switch (measure) {
    case EvaluationMeasure::kPrecision: return "Calibration precision + operator variability";
    case EvaluationMeasure::kReconstruction:
      return "Reconstruction precision (a point, many views)";
    case EvaluationMeasure::kAccuracy: return "Reconstruction accuracy (known distances)";
    case EvaluationMeasure::kValidation: return "Validation on an independent set";
  }
  return {};
}

QDoubleSpinBox* Coordinate(const QString& name, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setRange(-10000, 10000);
  box->setDecimals(3);
  return box;
}

QString Mm(double value) { return QString::number(value, 'f', 2); }

// One summary row of the table: Prager 1998's columns (count, mean, std, min, max) and the median.
void AddSummaryRow(QTableWidget* table, const QString& name, const SampleSummary& s,
                   const QString& unit) {
  const int row = table->rowCount();
  table->insertRow(row);
  const QString cells[] = {name,       QString::number(s.count), Mm(s.mean),   Mm(s.std_dev),
                           Mm(s.min),  Mm(s.max),                Mm(s.median), unit};
  for (int c = 0; c < 8; ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table->setItem(row, c, item);
  }
}

// The session's calibration as one of the evaluated calibrations.
CalibrationFileSummary SessionCalibrationSummary(const SessionCalibration& c) {
  CalibrationFileSummary summary;
  summary.source = c.imported_from.empty() ? "the current session" : c.imported_from + " (session)";
  summary.description = "the calibration of the current uscal-studio session";
  summary.estimation_error_mm = c.rms_mm;
  summary.probe_from_image = ProbeFromImage::FromAffine(c.probe_from_image.topRows<3>());
  return summary;
}

}  // namespace

EvaluationPanel::EvaluationPanel(EvaluationController* controller, SessionController* session,
                                 QWidget* parent)
    : QWidget(parent), controller_(controller), session_(session) {
  auto* content = new QWidget(this);
  auto* content_layout = new QVBoxLayout(content);
  content_layout->addWidget(BuildInputs());
  content_layout->addWidget(BuildResults(), 1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the content fits the width
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);

  connect(controller_, &EvaluationController::evaluationStateChanged, this,
          &EvaluationPanel::ShowState);
  connect(controller_, &EvaluationController::evaluationFinished, this,
          &EvaluationPanel::ShowReport);
  connect(controller_, &EvaluationController::evaluationError, this,
          &EvaluationPanel::ShowError);
  connect(controller_, &EvaluationController::evaluationProgress, this,
          [this](const QString& stage, qint64 done, qint64 total) {
            progress_->setFormat(stage + " %v/%m");
            progress_->setRange(0, static_cast<int>(std::max<qint64>(total, 1)));
            progress_->setValue(static_cast<int>(done));
          });
  connect(session_, &SessionController::documentChanged, this,
          &EvaluationPanel::ShowSessionCalibration);
  connect(session_, &SessionController::stateChanged, this,
          &EvaluationPanel::ShowSessionCalibration);
  ShowInputsFor(EvaluationMeasure::kPrecision);
  ShowError({});
  ShowSessionCalibration();
  ShowReport();
}

QWidget* EvaluationPanel::FileRow(QLineEdit** field, const char* name, const QString& placeholder,
                                  const QString& filter) {
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* edit = new QLineEdit(row);
  edit->setObjectName(name);
  edit->setPlaceholderText(placeholder);
  auto* browse = new QPushButton("Choose...", row);
  layout->addWidget(edit, 1);
  layout->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this, edit, filter] {
    const QString path = QFileDialog::getOpenFileName(this, "Choose a file", {}, filter);
    if (!path.isEmpty()) edit->setText(path);
  });
  *field = edit;
  return row;
}

QWidget* EvaluationPanel::BuildInputs() {
  auto* box = new QGroupBox("What to evaluate", this);
  form_ = new QFormLayout(box);
  measure_ = new QComboBox(box);
  measure_->setObjectName("evaluationMeasure");
  for (EvaluationMeasure m : kMeasures) measure_->addItem(MeasureLabel(m), static_cast<int>(m));
  form_->addRow("Measure", measure_);

  calibrations_ = new QListWidget(box);
  calibrations_->setObjectName("evaluationCalibrations");
  calibrations_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  calibrations_->setMaximumHeight(110);
  auto* add = new QPushButton("Add...", box);
  add->setObjectName("addCalibrationButton");
  auto* remove = new QPushButton("Remove", box);
  remove->setObjectName("removeCalibrationButton");
  include_session_ = new QCheckBox(box);
  include_session_->setObjectName("includeSessionCalibration");
  auto* list_buttons = new QHBoxLayout;
  list_buttons->addWidget(add);
  list_buttons->addWidget(remove);
  list_buttons->addStretch(1);
  auto* list_box = new QWidget(box);
  auto* list_layout = new QVBoxLayout(list_box);
  list_layout->setContentsMargins(0, 0, 0, 0);
  list_layout->addWidget(calibrations_);
  list_layout->addLayout(list_buttons);
  list_layout->addWidget(include_session_);
  form_->addRow("Calibrations", list_box);

  corner_row_ = new QWidget(box);
  auto* corner_layout = new QHBoxLayout(corner_row_);
  corner_layout->setContentsMargins(0, 0, 0, 0);
  const CalibrationPrecisionOptions precision;
  corner_u_ = new QSpinBox(corner_row_);
  corner_u_->setObjectName("precisionCornerU");
  corner_v_ = new QSpinBox(corner_row_);
  corner_v_->setObjectName("precisionCornerV");
  for (QSpinBox* s : {corner_u_, corner_v_}) s->setRange(1, 16383);
  corner_u_->setValue(static_cast<int>(precision.corner.x()));
  corner_v_->setValue(static_cast<int>(precision.corner.y()));
  corner_layout->addWidget(new QLabel("u", corner_row_));
  corner_layout->addWidget(corner_u_);
  corner_layout->addWidget(new QLabel("v", corner_row_));
  corner_layout->addWidget(corner_v_);
  corner_layout->addStretch(1);
  form_->addRow("Image corner (pixels)", corner_row_);

  form_->addRow("Points CSV", FileRow(&points_, "evaluationPoints",
                                      "tracked points (a CSV file)", "Points (*.csv)"));
  form_->addRow("Distances CSV", FileRow(&distances_, "evaluationDistances",
                                         "label_a,label_b,distance_mm", "Distances (*.csv)"));
  target_kind_ = new QComboBox(box);
  target_kind_->setObjectName("validationKind");
  target_kind_->addItem("point target", static_cast<int>(ValidationTarget::Kind::kPoint));
  target_kind_->addItem("wires (phantom definition)",
                        static_cast<int>(ValidationTarget::Kind::kWire));
  target_kind_->addItem("plane", static_cast<int>(ValidationTarget::Kind::kPlane));
  form_->addRow("Known geometry", target_kind_);
  target_row_ = new QWidget(box);
  auto* target_layout = new QHBoxLayout(target_row_);
  target_layout->setContentsMargins(0, 0, 0, 0);
  const char* target_names[] = {"validationTargetX", "validationTargetY", "validationTargetZ"};
  for (int i = 0; i < 3; ++i) {
    target_[i] = Coordinate(target_names[i], target_row_);
    target_layout->addWidget(target_[i]);
  }
  form_->addRow("Target in Phantom (mm)", target_row_);
  form_->addRow("Phantom definition", FileRow(&phantom_def_, "validationPhantomDef",
                                              "DEF.json (a phantom definition)", "Phantoms (*.json)"));
  plane_row_ = new QWidget(box);
  auto* plane_layout = new QHBoxLayout(plane_row_);
  plane_layout->setContentsMargins(0, 0, 0, 0);
  const char* plane_names[] = {"validationPlaneNx", "validationPlaneNy", "validationPlaneNz",
                               "validationPlaneD"};
  for (int i = 0; i < 4; ++i) {
    plane_[i] = Coordinate(plane_names[i], plane_row_);
    plane_layout->addWidget(plane_[i]);
  }
  plane_[2]->setValue(1);
  form_->addRow("Plane N.x = D", plane_row_);

  run_ = new QPushButton("Evaluate", box);
  run_->setObjectName("evaluateButton");
  cancel_ = new QPushButton("Cancel", box);
  cancel_->setObjectName("cancelEvaluationButton");
  progress_ = new QProgressBar(box);
  progress_->setObjectName("evaluationProgress");
  progress_->setTextVisible(true);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_);
  run_row->addWidget(cancel_);
  run_row->addWidget(progress_, 1);
  form_->addRow(run_row);

  connect(measure_, &QComboBox::currentIndexChanged, this, [this] {
    ShowInputsFor(static_cast<EvaluationMeasure>(measure_->currentData().toInt()));
  });
  connect(target_kind_, &QComboBox::currentIndexChanged, this, [this] {
    ShowInputsFor(static_cast<EvaluationMeasure>(measure_->currentData().toInt()));
  });
  connect(add, &QPushButton::clicked, this, [this] {
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, "Add calibrations", {}, "Calibrations (*.xml *.tfm *.txt *.h5);;All files (*)");
    AddCalibrationFiles(paths);
  });
  connect(remove, &QPushButton::clicked, this,
          [this] { qDeleteAll(calibrations_->selectedItems()); });
  connect(run_, &QPushButton::clicked, this, &EvaluationPanel::Evaluate);
  connect(cancel_, &QPushButton::clicked, this,
          [this] { controller_->evaluation().RequestCancel(); });
  return box;
}

QWidget* EvaluationPanel::BuildResults() {
  auto* box = new QGroupBox("Results", this);
  auto* layout = new QVBoxLayout(box);
  error_ = new QLabel(box);
  error_->setObjectName("evaluationError");
  error_->setWordWrap(true);
  error_->setStyleSheet("QLabel { color: #86181d; font-weight: bold; }");
  summary_ = new QLabel(box);
  summary_->setObjectName("evaluationSummary");
  summary_->setWordWrap(true);
  table_ = new QTableWidget(0, 8, box);
  table_->setObjectName("evaluationTable");
  table_->setHorizontalHeaderLabels({"measure", "n", "mean", "std", "min", "max", "median", ""});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  export_ = new QPushButton("Export HTML report...", box);
  export_->setObjectName("exportHtmlButton");
  charts_ = new QWidget(box);
  charts_->setObjectName("evaluationCharts");
  charts_layout_ = new QVBoxLayout(charts_);
  charts_layout_->setContentsMargins(0, 0, 0, 0);
  full_report_ = new QPlainTextEdit(box);
  full_report_->setObjectName("evaluationReport");
  full_report_->setReadOnly(true);
  full_report_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  full_report_->setMinimumHeight(160);
  layout->addWidget(error_);
  layout->addWidget(summary_);
  layout->addWidget(table_);
  layout->addWidget(export_);
  layout->addWidget(charts_);
  layout->addWidget(full_report_, 1);
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the evaluation report",
                                                      "evaluation_report.html", "HTML (*.html)");
    if (!path.isEmpty()) ExportHtml(path);
  });
  return box;
}

void EvaluationPanel::ShowInputsFor(EvaluationMeasure measure) {
  const bool precision = measure == EvaluationMeasure::kPrecision;
  const bool validation = measure == EvaluationMeasure::kValidation;
  const auto kind = static_cast<ValidationTarget::Kind>(target_kind_->currentData().toInt());
  form_->setRowVisible(corner_row_, precision);
  form_->setRowVisible(points_->parentWidget(), !precision);
  form_->setRowVisible(distances_->parentWidget(), measure == EvaluationMeasure::kAccuracy);
  form_->setRowVisible(target_kind_, validation);
  form_->setRowVisible(target_row_, validation && kind == ValidationTarget::Kind::kPoint);
  form_->setRowVisible(phantom_def_->parentWidget(),
                       validation && kind == ValidationTarget::Kind::kWire);
  form_->setRowVisible(plane_row_, validation && kind == ValidationTarget::Kind::kPlane);
}

void EvaluationPanel::ShowSessionCalibration() {
  const std::optional<SessionCalibration>& result = session_->session().document().result;
  include_session_->setEnabled(result.has_value());
  include_session_->setText(result ? QString("include the session's calibration (RMS %1 mm)")
                                         .arg(Mm(result->rms_mm))
                                   : QString("include the session's calibration (none yet)"));
  if (!result) include_session_->setChecked(false);
}

void EvaluationPanel::SetMeasure(EvaluationMeasure measure) {
  measure_->setCurrentIndex(measure_->findData(static_cast<int>(measure)));
}

void EvaluationPanel::SetCalibrationFiles(const QStringList& paths) {
  calibrations_->clear();
  AddCalibrationFiles(paths);
}

void EvaluationPanel::AddCalibrationFiles(const QStringList& paths) {
  // The file's name is shown (the panel is narrow), its path is the item's data and tooltip.
  for (const QString& path : paths) {
    auto* item = new QListWidgetItem(QFileInfo(path).fileName(), calibrations_);
    item->setData(Qt::UserRole, path);
    item->setToolTip(path);
  }
}

void EvaluationPanel::SetIncludeSessionCalibration(bool include) {
  include_session_->setChecked(include && include_session_->isEnabled());
}

void EvaluationPanel::SetPointsFile(const QString& path) { points_->setText(path); }

void EvaluationPanel::SetDistancesFile(const QString& path) { distances_->setText(path); }

void EvaluationPanel::SetValidationPoint(const Eigen::Vector3d& point_in_phantom) {
  target_kind_->setCurrentIndex(
      target_kind_->findData(static_cast<int>(ValidationTarget::Kind::kPoint)));
  for (int i = 0; i < 3; ++i) target_[i]->setValue(point_in_phantom(i));
}

EvaluationOptions EvaluationPanel::Options() const {
  EvaluationOptions options;
  options.measure = static_cast<EvaluationMeasure>(measure_->currentData().toInt());
  const std::optional<SessionCalibration>& result = session_->session().document().result;
  if (include_session_->isChecked() && result) {
    options.calibrations.push_back(SessionCalibrationSummary(*result));
  }
  for (int i = 0; i < calibrations_->count(); ++i) {
    options.calibration_files.push_back(
        calibrations_->item(i)->data(Qt::UserRole).toString().toStdString());
  }
  options.precision.corner = {corner_u_->value(), corner_v_->value()};
  options.points_file = points_->text().trimmed().toStdString();
  options.distances_file = distances_->text().trimmed().toStdString();
  options.target.kind = static_cast<ValidationTarget::Kind>(target_kind_->currentData().toInt());
  switch (options.target.kind) {
    case ValidationTarget::Kind::kPoint:
      options.target.point_in_phantom =
          Eigen::Vector3d(target_[0]->value(), target_[1]->value(), target_[2]->value());
      break;
    case ValidationTarget::Kind::kWire:
      options.phantom_definition_file = phantom_def_->text().trimmed().toStdString();
      break;
    case ValidationTarget::Kind::kPlane:
      options.target.plane_normal =
          Eigen::Vector3d(plane_[0]->value(), plane_[1]->value(), plane_[2]->value());
      options.target.plane_offset = plane_[3]->value();
      break;
  }
  options.command_line = "uscal-studio, Evaluation tab";
  return options;
}

bool EvaluationPanel::Evaluate() {
  ShowError({});
  const EvaluationOptions options = Options();
  std::string why;
  if (!options.IsValid(&why)) {
    ShowError(QString::fromStdString(why));
    return false;
  }
  return controller_->evaluation().RequestEvaluate(options);
}

bool EvaluationPanel::ExportHtml(const QString& path) {
  ShowError({});
  const bool written = controller_->evaluation().RequestExportHtml(path.toStdString());
  if (written) summary_->setText(summary_->text() + "\nReport written to " + path);
  return written;
}

int EvaluationPanel::histogram_count() const {
  return static_cast<int>(charts_->findChildren<HistogramChartWidget*>().size());
}

void EvaluationPanel::ShowError(const QString& message) {
  error_->setText(message);
  error_->setVisible(!message.isEmpty());
}

void EvaluationPanel::ShowState() {
  const bool busy = controller_->evaluation().job().busy();
  run_->setEnabled(!busy);
  cancel_->setEnabled(controller_->evaluation().job().Accepts(JobInput::kRequestCancel));
  export_->setEnabled(!busy && controller_->evaluation().report().has_value());
  if (controller_->evaluation().job().state() == JobState::kRunning) {
    progress_->setRange(0, 0);  // busy until the first progress report
    progress_->setFormat("starting");
  }
}

void EvaluationPanel::ShowReport() {
  ShowState();
  qDeleteAll(charts_->findChildren<HistogramChartWidget*>(Qt::FindDirectChildrenOnly));
  table_->setRowCount(0);
  const std::optional<EvaluationReport>& report = controller_->evaluation().report();
  const JobState state = controller_->evaluation().job().state();
  progress_->setRange(0, 1);
  progress_->setValue(state == JobState::kSucceeded ? 1 : 0);
  progress_->setFormat(state == JobState::kSucceeded ? "done" : "");
  if (!report) {
    summary_->setText(state == JobState::kCancelled ? "Cancelled." : "No evaluation yet.");
    full_report_->clear();
    return;
  }
  ShowError({});
  summary_->setText(QString("<b>%1</b>: %2 calibration(s).")
                        .arg(QString::fromStdString(report->title))
                        .arg(report->calibrations.size()));
  const EvaluationTables& t = report->tables;
  if (t.calibration_precision) {
    AddSummaryRow(table_, "precision |\u0394Rx|", t.calibration_precision->summary, "mm");
  }
  if (t.calibration_difference) {
    AddSummaryRow(table_, "variability, pixels", t.calibration_difference->summary, "mm");
  }
  if (t.reconstruction_precision) {
    AddSummaryRow(table_, "reconstruction |\u0394Tx|", t.reconstruction_precision->summary, "mm");
  }
  if (t.reconstruction_accuracy) {
    AddSummaryRow(table_, "distance error", t.reconstruction_accuracy->summary, "mm");
  }
  if (t.validation) {
    AddSummaryRow(table_, "3-D error", t.validation->error_3d, "mm");
    AddSummaryRow(table_, "in-plane error", t.validation->in_plane_px, "px");
  }
  table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() +
                         table_->rowCount() * table_->verticalHeader()->defaultSectionSize() +
                         2 * table_->frameWidth());
  for (const EvaluationHistogram& h : EvaluationHistograms(t)) {
    charts_layout_->addWidget(new HistogramChartWidget(h, charts_));
  }
  full_report_->setPlainText(QString::fromStdString(report->FullReport()));
}

}  // namespace uscal::ui
