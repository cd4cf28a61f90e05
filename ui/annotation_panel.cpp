#include "ui/annotation_panel.h"

#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <utility>

namespace uscal::ui {

AnnotationPanel::AnnotationPanel(SessionController* controller, AnnotationWorkspace* workspace,
                                 QWidget* parent)
    : QWidget(parent), controller_(controller), workspace_(workspace) {
  progress_ = new QLabel(this);
  progress_->setObjectName("annotationProgress");
  progress_->setStyleSheet("QLabel { font-weight: bold; }");
  suggestions_ = new QLabel(this);
  suggestions_->setObjectName("suggestionStatus");
  segmentation_ = new JobProgressBar(this);
  segmentation_->setObjectName("segmentationProgress");
  segmentation_summary_ = new QLabel(this);
  segmentation_summary_->setObjectName("segmentationSummary");
  segmentation_summary_->setWordWrap(true);
  cancel_segmentation_ = new QPushButton("Cancel", this);
  cancel_segmentation_->setObjectName("cancelSegmentationButton");
  wire_label_ = new QLabel("wire from this frame on", this);
  wire_ = new QComboBox(this);
  wire_->setObjectName("annotationWire");
  wire_->setToolTip("The wire the dots of this and the following frames lie on (three-wire: the "
                    "wire scanned in this range of frames)");
  auto* grid = new QGridLayout;
  const auto add = [&](int row, int column, QPushButton* button) {
    grid->addWidget(button, row, column);
  };
  add(0, 0,
      CommandButton("Previous", "Left, P", "previousFrameButton", AnnotationCommand::kPrevious));
  add(0, 1, CommandButton("Next", "Right, N", "nextFrameButton", AnnotationCommand::kNext));
  add(0, 2, CommandButton("Next unannotated", "U, Tab", "nextUnannotatedButton",
                          AnnotationCommand::kNextUnannotated));
  add(1, 0, CommandButton("Accept suggestion", "Enter", "acceptSuggestionButton",
                          AnnotationCommand::kAcceptSuggestion));
  add(1, 1, CommandButton("Skip", "S", "skipFrameButton", AnnotationCommand::kSkip));
  add(1, 2, CommandButton("Undo", "Ctrl+Z", "undoAnnotationButton", AnnotationCommand::kUndo));
  add(2, 2, CommandButton("Redo", "Ctrl+Shift+Z, Ctrl+Y", "redoAnnotationButton",
                          AnnotationCommand::kRedo));
  export_ = new QPushButton("Export points...", this);
  export_->setObjectName("exportPointsButton");
  import_ = new QPushButton("Import points...", this);
  import_->setObjectName("importPointsButton");
  add(2, 0, export_);
  add(2, 1, import_);
  running_ = new QLabel(this);
  running_->setObjectName("runningCalibrationLine");
  running_->setWordWrap(true);
  auto* keys = new QLabel(
      "Click the cross centre, dot or tip (sub-pixel; wheel zooms, the inset magnifies). Enter "
      "accepts the dashed cyan suggestion and goes on; S skips a frame without a target. Every "
      "click is saved at once.",
      this);
  keys->setWordWrap(true);
  keys->setStyleSheet("QLabel { color: #555; }");

  suggestion_sigma_ = SuggestionBox("suggestionSigma", 0.5, 30, 1,
                                    "Smoothing before the blob test, pixels: about half a "
                                    "dot's size");
  suggestion_score_ = SuggestionBox("suggestionMinScore", 0.5, 10000, 1,
                                    "Least score: the response above the ROI's median in robust "
                                    "standard deviations; lower finds fainter targets");
  suggestion_roundness_ = SuggestionBox("suggestionRoundness", 0, 1, 2,
                                        "Least roundness: 1 a round blob, 0 a ridge (a wire seen "
                                        "lengthwise, a wall)");
  auto* suggestion_row = new QHBoxLayout;
  suggestion_row_widgets_ = {new QLabel("suggest: size", this), suggestion_sigma_,
                             new QLabel("score", this),         suggestion_score_,
                             new QLabel("round", this),         suggestion_roundness_};
  for (QWidget* widget : suggestion_row_widgets_) suggestion_row->addWidget(widget);

  auto* wire_row = new QHBoxLayout;
  wire_row->addWidget(wire_label_);
  wire_row->addWidget(wire_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(progress_);
  layout->addWidget(suggestions_);
  auto* segmentation_row = new QHBoxLayout;
  segmentation_row->addWidget(segmentation_, 1);
  segmentation_row->addWidget(cancel_segmentation_);
  layout->addLayout(segmentation_row);
  layout->addWidget(segmentation_summary_);
  layout->addLayout(suggestion_row);
  layout->addLayout(wire_row);
  layout->addLayout(grid);
  layout->addWidget(running_);
  layout->addWidget(keys);
  layout->addStretch(1);

  connect(wire_, &QComboBox::activated, this, [this](int index) {
    const std::string wire = wire_->itemText(index).toStdString();
    // A wire phantom's choice labels the next click only (a relabel); a three-wire
    // phantom's sets the wire of this and the following frames.
    if (controller_->session().document().phantom == Phantom::kWire) {
      workspace_->ChooseNextWire(wire);
    } else {
      controller_->session().points().RequestSetWire(workspace_->current_frame(), wire);
    }
    workspace_->view()->setFocus();
  });
  connect(cancel_segmentation_, &QPushButton::clicked, this,
          [this] { controller_->session().points().RequestCancelSegmentation(); });
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the annotated points",
                                                      "points.csv", "Tracked points CSV (*.csv)");
    if (!path.isEmpty()) ExportPointsTo(path);
  });
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Import tracked points", "",
                                                      "Tracked points CSV (*.csv)");
    if (!path.isEmpty()) ImportPointsFrom(path);
  });
  connect(controller_, &SessionController::documentChanged, this, &AnnotationPanel::Refresh);
  connect(controller_, &SessionController::stateChanged, this, &AnnotationPanel::Refresh);
  connect(controller_, &SessionController::annotationResultsChanged, this,
          &AnnotationPanel::Refresh);
  connect(controller_, &SessionController::progressChanged, this,
          [this](const QString& stage, qint64 done, qint64 total) {
            if (stage == "segmenting wires") segmentation_->Show(stage, done, total);
            if (stage == "finding suggestions") {
              suggestions_->setText(
                  QString("Suggestions: %1 of %2 frames").arg(done).arg(total));
            }
          });
  connect(workspace_, &AnnotationWorkspace::currentFrameChanged, this, &AnnotationPanel::Refresh);
  Refresh();
}

QPushButton* AnnotationPanel::CommandButton(const QString& text, const QString& keys,
                                            const char* name, AnnotationCommand command) {
  auto* button = new QPushButton(text, this);
  button->setObjectName(name);
  button->setToolTip(keys);
  connect(button, &QPushButton::clicked, this, [this, command] {
    workspace_->Execute(command);
    workspace_->view()->setFocus();  // the keys go on working after a click on a button
  });
  command_buttons_.push_back(button);
  return button;
}

QDoubleSpinBox* AnnotationPanel::SuggestionBox(const char* name, double low, double high,
                                               int decimals, const QString& tip) {
  auto* box = new QDoubleSpinBox(this);
  box->setObjectName(name);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setToolTip(tip);
  box->setKeyboardTracking(false);  // one request when the value is entered, not per key
  connect(box, &QDoubleSpinBox::valueChanged, this, &AnnotationPanel::RequestSuggestionOptions);
  return box;
}

void AnnotationPanel::RequestSuggestionOptions() {
  PointTargetDetectorOptions options = controller_->session().document().point_detector;
  options.sigma = suggestion_sigma_->value();
  options.min_score = suggestion_score_->value();
  options.min_roundness = suggestion_roundness_->value();
  // A refused value snaps back; the session says why (the window's banner).
  if (!controller_->session().points().RequestSetSuggestionOptions(options)) Refresh();
}

bool AnnotationPanel::ExportPointsTo(const QString& path) {
  return controller_->session().points().RequestExportPoints(path.toStdString());
}

bool AnnotationPanel::ImportPointsFrom(const QString& path) {
  return controller_->session().points().RequestImportPoints(path.toStdString());
}

void AnnotationPanel::Refresh() {
  const CalibrationSessionComponent& session = controller_->session();
  const bool editable =
      session.Accepts(SessionInput::kRequestAnnotate) && session.sequence() != nullptr;
  for (QPushButton* button : command_buttons_) button->setEnabled(editable);
  export_->setEnabled(session.Accepts(SessionInput::kRequestExportPoints) &&
                      session.points().Progress().points > 0);
  import_->setEnabled(session.Accepts(SessionInput::kRequestImportPoints));
  const PointTargetDetectorOptions& detector = session.document().point_detector;
  const bool tunable = session.Accepts(SessionInput::kRequestSetSuggestionOptions);
  for (auto [box, value] : {std::pair{suggestion_sigma_, detector.sigma},
                            std::pair{suggestion_score_, detector.min_score},
                            std::pair{suggestion_roundness_, detector.min_roundness}}) {
    const QSignalBlocker block(box);
    box->setValue(value);
    box->setEnabled(tunable);
  }
  progress_->setText(QString::fromStdString(session.points().Progress().Text()));
  // A recording segmented automatically has no suggestions to tune or to accept.
  const bool automatic = session.points().SegmentsAutomatically();
  suggestions_->setVisible(!automatic);
  for (QWidget* widget : suggestion_row_widgets_) widget->setVisible(!automatic);
  const bool segmenting = session.points().segmentation_busy();
  const std::string& summary = session.points().segmentation_summary();
  segmentation_->SetRunning(segmenting);
  segmentation_->setVisible(segmenting);
  cancel_segmentation_->setVisible(segmenting);
  segmentation_summary_->setVisible(!segmenting && !summary.empty());
  segmentation_summary_->setText(
      "Automatic segmentation: " + QString::fromStdString(summary) +
      ". Amber dots are automatic: drag one to correct it, or click with a wire chosen in "
      "\"next dot is wire\"; S rejects a frame.");
  const int count = session.frame_count();
  if (session.points().suggested_frame_count() == count && count > 0) {
    int with = 0;
    for (int frame = 0; frame < count; ++frame) with += session.points().Suggestion(frame) ? 1 : 0;
    suggestions_->setText(QString("Suggestions: %1 of %2 frames have one").arg(with).arg(count));
  }
  const std::vector<std::string> wires = session.points().WireNames();
  wire_label_->setVisible(!wires.empty());
  wire_->setVisible(!wires.empty());
  if (wire_->count() != static_cast<int>(wires.size())) {
    wire_->clear();
    for (const std::string& wire : wires) wire_->addItem(QString::fromStdString(wire));
  }
  const bool wire_phantom = session.document().phantom == Phantom::kWire;
  wire_label_->setText(wire_phantom ? "next dot is wire" : "wire from this frame on");
  const std::string current =
      wire_phantom ? workspace_->NextWire()
                   : WireOfFrame(session.document().wire_ranges, workspace_->current_frame());
  wire_->setCurrentIndex(current.empty() ? -1 : wire_->findText(QString::fromStdString(current)));
  wire_->setEnabled(editable);
  QString running = QString::fromStdString(session.points().running_calibration().status);
  if (session.points().running_calibration_busy()) running += " (recalibrating...)";
  running_->setText("Running calibration: " + running);
}

}  // namespace uscal::ui
