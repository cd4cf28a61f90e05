#include "ui/live_calibration_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "core/session/roi_text.h"
#include "core/util/errors.h"
#include "ui/coverage_bars_widget.h"
#include "ui/elided_label.h"
#include "ui/precision_chart_widget.h"

namespace uscal::ui {

namespace {

// The phantoms the live calibration segments (its options refuse the others).
constexpr Phantom kLivePhantoms[] = {Phantom::kCambridge, Phantom::kSingleWall, Phantom::kWire,
                                     Phantom::kCrossWire};

const char* kSignalIdle =
    "QLabel { background: #e6e6e6; color: #333; padding: 6px; border-radius: 4px; }";
const char* kSignalScanning =
    "QLabel { background: #fff5d6; color: #6a4b00; padding: 6px; "
    "border-radius: 4px; font-weight: bold; }";
const char* kSignalGood =
    "QLabel { background: #2ea043; color: white; padding: 6px; "
    "border-radius: 4px; font-weight: bold; }";

// Three decimals: 0.497 mm must not read as the target 0.50 mm it is below.
QString Mm(double mm) { return QString::number(mm, 'f', mm < 10 ? 3 : 1) + " mm"; }

bool Running(LiveState state) {
  return state == LiveState::kCollecting || state == LiveState::kSolving ||
         state == LiveState::kStopping;
}

}  // namespace

QString LiveSignalText(const LiveCalibrationStatus& status) {
  const QString target = Mm(status.target_mm);
  const QString precision = status.precision_mm ? Mm(*status.precision_mm) : QString();
  const QString condition = QString::number(status.scaled_condition, 'f', 0);
  switch (status.state) {
    case LiveState::kIdle:
      return "Live calibrate: connect, choose the phantom and the target, press Live "
             "calibrate and scan.";
    case LiveState::kStopping:
      return "Stopping: the last frames are being solved.";
    case LiveState::kStopped:
      if (!status.calibration) {
        return "Stopped: the data could not determine a calibration (see the advice).";
      }
      return QString("Stopped: %1 predicted (target %2), condition %3%4.")
          .arg(status.precision_mm ? precision : QString("precision not determined"), target,
               condition, status.good_enough ? ": good enough" : ": not yet good enough");
    case LiveState::kCollecting:
    case LiveState::kSolving:
      break;
  }
  if (status.good_enough) {
    return QString("GOOD ENOUGH: %1 predicted (target %2), condition %3. You can stop.")
        .arg(precision, target, condition);
  }
  if (!status.precision_mm) {
    return QString("Keep scanning: not determined yet (%1 frames with %2).")
        .arg(status.frames_with_features)
        .arg(QString::fromStdString(status.features_word));
  }
  QString missing = QString("%1 predicted, target %2").arg(precision, target);
  if (status.scaled_condition >= status.max_condition) {
    missing += QString("; condition %1 (below %2 needed)")
                   .arg(condition)
                   .arg(status.max_condition, 0, 'f', 0);
  }
  return "Keep scanning: " + missing + ".";
}

LiveCalibrationPanel::LiveCalibrationPanel(LiveCalibrationController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  phantom_ = new QComboBox(this);
  phantom_->setObjectName("liveCalibratePhantom");
  for (Phantom p : kLivePhantoms) phantom_->addItem(PhantomName(p), static_cast<int>(p));
  phantom_->setToolTip("Plane phantoms: a line per frame; wire: the labelled dots of its N "
                       "patterns; cross-wire: a suggestion you confirm (space bar, pedal)");
  target_ = new QDoubleSpinBox(this);
  target_->setObjectName("liveCalibrateTarget");
  target_->setRange(0.05, 10);
  target_->setSingleStep(0.1);
  target_->setDecimals(2);
  target_->setValue(LiveCalibrationOptions{}.target_mm);
  target_->setSuffix(" mm");
  target_->setToolTip(
      "Good enough: the predicted precision of the image corner below this, and "
      "the scaled condition number below 100");
  stop_when_good_ = new QCheckBox("stop when good enough", this);
  stop_when_good_->setObjectName("liveCalibrateStopWhenGood");
  roi_ = new QLineEdit(this);
  roi_->setObjectName("liveCalibrateRoi");
  roi_->setPlaceholderText("x, y, w, h (empty: the middle 80 % of the image)");
  roi_->setToolTip(
      "Where the line detector searches, in pixels, as uscal's --roi flags take it: a "
      "rectangle x, y, w, h (PLUS users type their clip rectangle, e.g. 225, 40, 350, 510), "
      "a polygon x,y; x,y; ... or a sector apex x, apex y, inner r, outer r, from, to (deg)");
  definition_ = new QLineEdit(this);
  definition_->setObjectName("liveCalibrateDefinition");
  definition_->setPlaceholderText("wire: definition with N patterns or PLUS config");
  start_ = new QPushButton("Live calibrate", this);
  start_->setObjectName("liveCalibrateButton");
  start_->setToolTip("Record (to the file above) and calibrate while you scan; Stop ends both");
  signal_ = new QLabel(this);
  signal_->setObjectName("liveCalibrateSignal");
  signal_->setWordWrap(true);
  // Two lines of room whatever the text: the panel does not move (issue 18).
  signal_->setFixedHeight(2 * signal_->fontMetrics().lineSpacing() + 14);
  bars_ = new CoverageBarsWidget(this);
  bars_->setObjectName("liveCoverageBars");
  chart_ = new PrecisionChartWidget(this);
  chart_->setObjectName("livePrecisionChartWidget");
  advice_ = new ElidedLabel(this);  // one line; the whole advice in its tooltip
  advice_->setObjectName("liveCalibrateAdvice");
  figures_ = new ElidedLabel(this);  // a line that grows must not widen the pane
  figures_->setObjectName("liveCalibrateFigures");

  // Three short rows: the pane beside the centre's live image is narrow.
  auto* choice = new QHBoxLayout;
  choice->addWidget(new QLabel("phantom", this));
  choice->addWidget(phantom_, 1);
  choice->addWidget(new QLabel("target", this));
  choice->addWidget(target_);
  auto* detector = new QHBoxLayout;
  detector->addWidget(new QLabel("ROI", this));
  detector->addWidget(roi_, 1);
  detector->addWidget(definition_, 1);
  auto* start = new QHBoxLayout;
  start->addWidget(stop_when_good_);
  start->addStretch(1);
  start->addWidget(start_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addLayout(choice);
  layout->addLayout(detector);
  layout->addLayout(start);
  layout->addWidget(signal_);
  layout->addWidget(bars_);
  layout->addWidget(chart_, 1);
  layout->addWidget(advice_);
  layout->addWidget(figures_);

  connect(start_, &QPushButton::clicked, this, &LiveCalibrationPanel::startRequested);
  connect(controller_, &LiveCalibrationController::statusChanged, this,
          &LiveCalibrationPanel::ShowStatus);
  // A state change (a solve starting or ending, four a second) changes the signal and the
  // buttons; the bars, chart and figures change with a solve's status only.
  connect(controller_, &LiveCalibrationController::stateChanged, this, [this](LiveState state) {
    if (state == LiveState::kIdle || state == LiveState::kStopped) {
      ShowStatus();
    } else {
      ShowSignal(controller_->status());
    }
    UpdateEditable();
  });
  connect(phantom_, &QComboBox::currentIndexChanged, this, [this] {
    if (!Running(controller_->state())) ShowStatus();  // the new phantom's needs
  });
  ShowStatus();
  UpdateEditable();
}

std::optional<RoiShape> LiveCalibrationPanel::roi() const {
  QString why;
  return ParsedRoi(&why);
}

std::optional<RoiShape> LiveCalibrationPanel::ParsedRoi(QString* why) const {
  const std::string text = roi_->text().trimmed().toStdString();
  if (text.empty()) return std::nullopt;
  try {
    const RoiShape shape = ParseRoiText(text, "ROI");  // the parser of `--roi` (core)
    std::string invalid;
    if (!shape.IsValid(&invalid)) throw InputError(invalid);
    return shape;
  } catch (const InputError& e) {
    *why = QString::fromStdString(e.what());
    return std::nullopt;
  }
}

bool LiveCalibrationPanel::Options(LiveCalibrationOptions* options, QString* why) const {
  *options = LiveCalibrationOptions::For(phantom());
  options->target_mm = target_->value();
  if (options->features() == LiveFeatures::kWireDots) {
    try {
      options->wire_setup = LoadWirePhantomSetup(definition_->text().trimmed().toStdString());
    } catch (const InputError& e) {
      *why = QString("Phantom definition: %1").arg(e.what());
      return false;
    }
  }
  QString problem;
  const std::optional<RoiShape> shape = ParsedRoi(&problem);
  if (!problem.isEmpty()) {
    *why = problem + ". Type four whole numbers x, y, w, h (e.g. 225, 40, 350, 510), a polygon "
                     "x,y; x,y; ..., or a sector of six numbers as --roi-sector takes it; or "
                     "leave it empty for the middle 80 % of the image.";
    return false;
  }
  if (shape) options->detector.roi = shape->ToRegion();
  return true;
}

void LiveCalibrationPanel::SetPhantom(Phantom phantom) {
  const int index = phantom_->findData(static_cast<int>(phantom));
  if (index >= 0) phantom_->setCurrentIndex(index);
}

Phantom LiveCalibrationPanel::phantom() const {
  return static_cast<Phantom>(phantom_->currentData().toInt());
}

QString LiveCalibrationPanel::advice_text() const { return advice_->full_text(); }

void LiveCalibrationPanel::SetStartEnabled(bool enabled) {
  start_enabled_ = enabled;
  UpdateEditable();
}

void LiveCalibrationPanel::UpdateEditable() {
  const bool running = Running(controller_->state());
  phantom_->setEnabled(!running);
  target_->setEnabled(!running);
  roi_->setEnabled(!running);
  start_->setEnabled(start_enabled_ && controller_->Accepts(LiveInput::kRequestStart));
}

void LiveCalibrationPanel::ShowStatus() {
  const LiveCalibrationStatus& status = controller_->status();
  ShowSignal(status);
  if (status.coverage.empty()) {
    // Before the first solve: what this phantom's scan needs.
    MotionCoverage nothing_yet;
    nothing_yet.axes_turned = 0;
    bars_->SetCoverage(CompareCoverage(nothing_yet, LiveCoverageNeedsFor(phantom())), false);
  } else {
    bars_->SetCoverage(status.coverage, true);
  }
  chart_->SetHistory(status.history,
                     status.state == LiveState::kIdle ? target_->value() : status.target_mm);
  advice_->SetFullText(status.advice.empty() ? QString()
                                             : "Advice: " + QString::fromStdString(status.advice));
  figures_->SetFullText(
      status.state == LiveState::kIdle
          ? QString()
          : QString("%1 frames (%2 with lines, %3 waiting), %4 solves, latency %5 s (at most %6 s)")
                .arg(status.frames_received)
                .arg(status.frames_with_features)
                .arg(status.frames_queued)
                .arg(status.solves_done)
                .arg(status.latency_s, 0, 'f', 2)
                .arg(status.max_latency_s, 0, 'f', 2));
}

void LiveCalibrationPanel::ShowSignal(const LiveCalibrationStatus& status) {
  signal_->setText(LiveSignalText(status));
  const bool good = status.good_enough && status.state != LiveState::kIdle;
  const bool scanning =
      status.state == LiveState::kCollecting || status.state == LiveState::kSolving;
  signal_->setStyleSheet(good ? kSignalGood : scanning ? kSignalScanning : kSignalIdle);
}

}  // namespace uscal::ui
