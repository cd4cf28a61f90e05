#include "ui/line_detector_panel.h"

#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "ui/roi_numbers_widget.h"

namespace uscal::ui {

namespace {

QDoubleSpinBox* NumberBox(const char* name, double low, double high, double step, int decimals,
                          QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setRange(low, high);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setKeyboardTracking(false);  // one request per finished edit, not per keystroke
  return box;
}

QPushButton* Button(const char* text, const char* name, QWidget* parent) {
  auto* button = new QPushButton(text, parent);
  button->setObjectName(name);
  return button;
}

}  // namespace

LineDetectorPanel::LineDetectorPanel(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  rectangle_ = Button("Rectangle", "roiRectangleButton", this);
  polygon_ = Button("Polygon", "roiPolygonButton", this);
  sector_ = Button("Sector", "roiSectorButton", this);
  reset_roi_ = Button("Reset", "roiResetButton", this);
  rectangle_->setToolTip("Drag on the image to draw a rectangle");
  polygon_->setToolTip("Click the vertices; double-click or click the first vertex to close");
  sector_->setToolTip("Drag from the sector's apex to a point on its outer arc");
  n_ = new QSpinBox(this);
  n_->setObjectName("detectorN");
  n_->setRange(2, 1000);
  n_->setKeyboardTracking(false);
  sigma_ = NumberBox("detectorSigma", 0.5, 50, 0.1, 2, this);
  threshold_ = NumberBox("detectorThreshold", 0, 255, 0.5, 2, this);
  distance_ = NumberBox("detectorDistance", 0.1, 100, 0.1, 2, this);
  fraction_ = NumberBox("detectorFraction", 0.01, 1, 0.05, 2, this);
  max_tilt_ = NumberBox("detectorMaxTilt", 1, 90, 1, 1, this);
  n_->setToolTip("n: vertical scan lines across the ROI");
  sigma_->setToolTip("sigma: width of the Gaussian edge filter, pixels");
  threshold_->setToolTip("T: threshold on the smoothed slope s', grey levels per pixel");
  distance_->setToolTip("d: consensus distance above or below the line, pixels");
  fraction_->setToolTip("p: accept when the consensus is at least p times m");
  max_tilt_->setToolTip("Reject lines steeper than this: the beam's lateral width pulls a tilted "
                        "line toward the probe (90: keep all, as the paper)");
  random_frame_ = Button("Another random frame", "randomFrameButton", this);
  detect_all_ = Button("Detect all frames", "detectAllButton", this);
  cancel_ = Button("Cancel", "cancelDetectionButton", this);
  progress_ = new JobProgressBar(this);
  progress_->setObjectName("detectionProgress");
  verdict_ = new QLabel(this);
  verdict_->setObjectName("previewVerdict");
  verdict_->setWordWrap(true);
  summary_ = new QLabel(this);
  summary_->setObjectName("detectionSummary");
  summary_->setWordWrap(true);

  auto* roi_box = new QGroupBox("Region of interest (draw on the image)", this);
  auto* roi_layout = new QVBoxLayout(roi_box);
  auto* roi_tools = new QHBoxLayout;
  for (QPushButton* b : {rectangle_, polygon_, sector_, reset_roi_}) roi_tools->addWidget(b);
  roi_layout->addLayout(roi_tools);
  roi_layout->addWidget(new RoiNumbersWidget(controller_, roi_box));
  auto* parameters = new QGroupBox("Line detector (Prager et al. 1998, Appendix)", this);
  auto* form = new QFormLayout(parameters);
  form->addRow("n scan lines", n_);
  form->addRow("sigma (px)", sigma_);
  form->addRow("T threshold", threshold_);
  form->addRow("d distance (px)", distance_);
  form->addRow("p fraction", fraction_);
  form->addRow("max tilt (deg)", max_tilt_);
  form->addRow(random_frame_);
  form->addRow(verdict_);
  auto* run = new QHBoxLayout;
  run->addWidget(detect_all_, 1);
  run->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(roi_box);
  layout->addWidget(parameters);
  layout->addLayout(run);
  layout->addWidget(progress_);
  layout->addWidget(summary_);

  connect(rectangle_, &QPushButton::clicked, this, [this] { emit roiToolChosen(RoiTool::kDrawRectangle); });
  connect(polygon_, &QPushButton::clicked, this, [this] { emit roiToolChosen(RoiTool::kDrawPolygon); });
  connect(sector_, &QPushButton::clicked, this, [this] { emit roiToolChosen(RoiTool::kDrawSector); });
  connect(reset_roi_, &QPushButton::clicked, this, &LineDetectorPanel::resetRoiRequested);
  connect(n_, qOverload<int>(&QSpinBox::valueChanged), this, &LineDetectorPanel::SendOptions);
  for (QDoubleSpinBox* box : {sigma_, threshold_, distance_, fraction_, max_tilt_}) {
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &LineDetectorPanel::SendOptions);
  }
  connect(random_frame_, &QPushButton::clicked, this,
          [this] { controller_->session().RequestRandomSampleFrame(); });
  connect(detect_all_, &QPushButton::clicked, this,
          [this] { controller_->session().plane().RequestDetectLines(); });
  connect(cancel_, &QPushButton::clicked, this, [this] { controller_->session().RequestCancel(); });
  connect(controller_, &SessionController::documentChanged, this, &LineDetectorPanel::ShowDocument);
  connect(controller_, &SessionController::stateChanged, this, &LineDetectorPanel::ShowState);
  connect(controller_, &SessionController::progressChanged, this, &LineDetectorPanel::ShowProgress);
  ShowDocument();
  ShowState();
}

void LineDetectorPanel::SetPreviewVerdict(const QString& verdict) { verdict_->setText(verdict); }

void LineDetectorPanel::ShowDocument() {
  const LineDetectorOptions& o = controller_->session().document().line_detector;
  const QSignalBlocker b1(n_), b2(sigma_), b3(threshold_), b4(distance_), b5(fraction_),
      b6(max_tilt_);
  n_->setValue(o.num_scan_lines);
  sigma_->setValue(o.sigma);
  threshold_->setValue(o.threshold);
  distance_->setValue(o.distance);
  fraction_->setValue(o.fraction);
  max_tilt_->setValue(o.max_tilt_deg);
  const SessionDocument& d = controller_->session().document();
  if (d.lines.empty()) {
    summary_->setText("Lines not detected yet.");
  } else {
    summary_->setText(QString("%1 of %2 frames accepted (%3 changed by hand).")
                          .arg(d.AcceptedFrameCount())
                          .arg(d.lines.size())
                          .arg(d.accepted_by_hand.size()));
  }
}

void LineDetectorPanel::ShowState() {
  const SessionController& c = *controller_;
  const bool roi = c.Accepts(SessionInput::kRequestSetRoi);
  for (QPushButton* b : {rectangle_, polygon_, sector_, reset_roi_}) b->setEnabled(roi);
  const bool options = c.Accepts(SessionInput::kRequestSetDetectorOptions);
  n_->setEnabled(options);
  sigma_->setEnabled(options);
  threshold_->setEnabled(options);
  distance_->setEnabled(options);
  fraction_->setEnabled(options);
  max_tilt_->setEnabled(options);
  random_frame_->setEnabled(c.Accepts(SessionInput::kRequestSetSampleFrame));
  detect_all_->setEnabled(c.Accepts(SessionInput::kRequestDetectLines));
  const bool detecting = c.session().state() == SessionState::kDetecting;
  cancel_->setEnabled(detecting && c.Accepts(SessionInput::kRequestCancel));
  progress_->SetRunning(detecting);
  ShowDocument();
}

void LineDetectorPanel::SendOptions() {
  LineDetectorOptions options = controller_->session().document().line_detector;
  options.num_scan_lines = n_->value();
  options.sigma = sigma_->value();
  options.threshold = threshold_->value();
  options.distance = distance_->value();
  options.fraction = fraction_->value();
  options.max_tilt_deg = max_tilt_->value();
  // A refused edit (an invalid value, or a job running) puts the widgets back.
  if (!controller_->session().plane().RequestSetDetectorOptions(options)) ShowDocument();
}

void LineDetectorPanel::ShowProgress(const QString& stage, qint64 done, qint64 total) {
  if (controller_->session().state() == SessionState::kDetecting) progress_->Show(stage, done, total);
}

}  // namespace uscal::ui
