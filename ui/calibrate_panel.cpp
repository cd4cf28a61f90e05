#include "ui/calibrate_panel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace uscal::ui {

CalibratePanel::CalibratePanel(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  method_ = new QLabel(this);
  method_->setObjectName("calibrationMethod");
  solver_ = new QComboBox(this);
  solver_->setObjectName("calibrationSolver");
  for (CalibrationSolver s : {CalibrationSolver::kLevenbergMarquardt, CalibrationSolver::kClosedForm,
                              CalibrationSolver::kDetmer}) {
    solver_->addItem(SolverName(s), static_cast<int>(s));
  }
  solver_->setToolTip("lm: Levenberg-Marquardt (Prager et al. 1998, eq. 6); closed-form: the "
                      "analytic solution of Yaniv et al. 2011 alone; detmer: constrained least "
                      "squares (Detmer et al. 1994, cross-wire)");
  ransac_ = new QCheckBox("RANSAC (reject outlying frames)", this);
  ransac_->setObjectName("calibrationRansac");
  threshold_ = new QDoubleSpinBox(this);
  threshold_->setObjectName("calibrationThreshold");
  threshold_->setRange(0.01, 100);
  threshold_->setSuffix(" mm");
  threshold_->setKeyboardTracking(false);
  seed_ = new QSpinBox(this);
  seed_->setObjectName("calibrationSeed");
  seed_->setRange(0, 1 << 30);
  seed_->setKeyboardTracking(false);
  validation_ = new QPushButton("Validation recording...", this);
  validation_->setObjectName("validationRecordingButton");
  validation_->setToolTip("N-wire: a second recording of the phantom, segmented and measured "
                          "with PLUS's validation measure; the calibration never sees it");
  validation_label_ = new ElidedLabel(this);
  validation_label_->setObjectName("validationRecordingLabel");
  calibrate_ = new QPushButton("Calibrate", this);
  calibrate_->setObjectName("calibrateButton");
  cancel_ = new QPushButton("Cancel", this);
  cancel_->setObjectName("cancelCalibrationButton");
  progress_ = new JobProgressBar(this);
  progress_->setObjectName("calibrationProgress");

  auto* form = new QFormLayout;
  form->addRow("equations", method_);
  form->addRow("solver", solver_);
  form->addRow(ransac_);
  form->addRow("RANSAC threshold", threshold_);
  form->addRow("RANSAC seed", seed_);
  validation_row_ = new QWidget(this);
  auto* validation = new QHBoxLayout(validation_row_);
  validation->setContentsMargins(0, 0, 0, 0);
  validation->addWidget(validation_);
  validation->addWidget(validation_label_, 1);
  form->addRow(validation_row_);
  auto* run = new QHBoxLayout;
  run->addWidget(calibrate_, 1);
  run->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(form);
  layout->addLayout(run);
  layout->addWidget(progress_);

  connect(solver_, qOverload<int>(&QComboBox::currentIndexChanged), this, &CalibratePanel::SendOptions);
  connect(ransac_, &QCheckBox::toggled, this, &CalibratePanel::SendOptions);
  connect(threshold_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &CalibratePanel::SendOptions);
  connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, &CalibratePanel::SendOptions);
  connect(validation_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, "Open the validation recording", {}, "Tracked sequences (*.mha *.mhd *.nrrd)");
    if (!path.isEmpty()) SetValidationRecording(path);
  });
  connect(calibrate_, &QPushButton::clicked, this, [this] { controller_->session().calibration().RequestCalibrate(); });
  connect(cancel_, &QPushButton::clicked, this, [this] { controller_->session().RequestCancel(); });
  connect(controller_, &SessionController::documentChanged, this, &CalibratePanel::ShowDocument);
  connect(controller_, &SessionController::stateChanged, this, &CalibratePanel::ShowState);
  connect(controller_, &SessionController::progressChanged, this, &CalibratePanel::ShowProgress);
  ShowDocument();
  ShowState();
}

bool CalibratePanel::SetValidationRecording(const QString& path) {
  return controller_->session().calibration().RequestSetValidationRecording(path.toStdString());
}

void CalibratePanel::ShowDocument() {
  const CalibrationOptions options =
      controller_->session().calibration().EffectiveCalibrationOptions();
  const SessionDocument& document = controller_->session().document();
  const bool n_wire = controller_->session().points().SegmentsAutomatically();
  method_->setText(n_wire ? QString("N-wire, as PLUS fCal")
                          : QString("%1 (%2 phantom)")
                                .arg(MethodName(options.method),
                                     QString::fromStdString(options.phantom_name)));
  method_->setToolTip(n_wire ? QString("uscal calibrate --plus-config: the cost chosen by "
                                       "cross-validation within the recording, the phantom's "
                                       "pose from the device set's Phantom->Reference")
                             : QString());
  validation_row_->setVisible(n_wire);
  validation_label_->SetFullText(
      document.validation_path.empty()
          ? QString("none (optional)")
          : QFileInfo(QString::fromStdString(document.validation_path)).fileName());
  const QSignalBlocker b1(solver_), b2(ransac_), b3(threshold_), b4(seed_);
  solver_->setCurrentIndex(solver_->findData(static_cast<int>(options.solver)));
  ransac_->setChecked(options.use_ransac);
  threshold_->setValue(options.ransac.max_error);
  seed_->setValue(static_cast<int>(options.ransac.seed));
  threshold_->setEnabled(options.use_ransac && solver_->isEnabled());
  seed_->setEnabled(options.use_ransac && solver_->isEnabled());
}

void CalibratePanel::ShowState() {
  const bool editable = controller_->Accepts(SessionInput::kRequestSetCalibrationOptions);
  solver_->setEnabled(editable);
  validation_->setEnabled(editable);
  ransac_->setEnabled(editable);
  calibrate_->setEnabled(controller_->Accepts(SessionInput::kRequestCalibrate));
  const bool calibrating = controller_->session().state() == SessionState::kCalibrating;
  cancel_->setEnabled(calibrating && controller_->Accepts(SessionInput::kRequestCancel));
  progress_->SetRunning(calibrating);
  ShowDocument();
}

void CalibratePanel::SendOptions() {
  CalibrationOptions options = controller_->session().document().calibration;
  options.solver = static_cast<CalibrationSolver>(solver_->currentData().toInt());
  options.use_ransac = ransac_->isChecked();
  options.ransac.max_error = threshold_->value();
  options.ransac.seed = static_cast<uint64_t>(seed_->value());
  if (!controller_->session().calibration().RequestSetCalibrationOptions(options)) ShowDocument();
}

void CalibratePanel::ShowProgress(const QString& stage, qint64 done, qint64 total) {
  // The automatic segmentation of the recording (step 2 shows it) may run meanwhile.
  if (stage == "segmenting wires") return;
  if (controller_->session().state() == SessionState::kCalibrating) progress_->Show(stage, done, total);
}

}  // namespace uscal::ui
