#include "ui/data_source_widget.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "core/simulation/demo_scans.h"

namespace uscal::ui {

DataSourceWidget::DataSourceWidget(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  phantom_ = new QComboBox(this);
  phantom_->setObjectName("phantomChoice");
  for (Phantom p : kCalibrationPhantoms) phantom_->addItem(PhantomName(p), static_cast<int>(p));
  seed_ = new QSpinBox(this);
  seed_->setObjectName("simulationSeed");
  seed_->setRange(0, 1 << 30);
  seed_->setValue(1);
  frames_ = new QSpinBox(this);
  frames_->setObjectName("simulationFrames");
  frames_->setRange(0, 5000);
  frames_->setSpecialValueText("demo size");
  simulate_ = new QPushButton("Simulated scan", this);
  simulate_->setObjectName("simulateButton");
  simulate_->setToolTip("Simulate a tracked scan of the chosen phantom in-process");
  open_sequence_ = new QPushButton("Open sequence...", this);
  open_sequence_->setObjectName("openSequenceButton");
  open_session_ = new QPushButton("Open session...", this);
  open_session_->setObjectName("openSessionButton");
  phantom_definition_ = new QPushButton("Phantom definition...", this);
  phantom_definition_->setObjectName("phantomDefinitionButton");
  phantom_definition_->setToolTip("The wires of the phantom a recorded sequence shows, in the "
                                  "Phantom frame: a JSON file (docs/formats-conventions.md, Phantom "
                                  "definition JSON) or a PLUS device set (PlusDeviceSet_*.xml), "
                                  "whose N-wire recordings are segmented automatically");
  phantom_definition_label_ = new ElidedLabel(this);
  phantom_definition_label_->setObjectName("phantomDefinitionLabel");
  source_ = new QLabel(this);
  source_->setObjectName("dataSourceLabel");
  source_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow("phantom", phantom_);
  auto* simulation = new QHBoxLayout;
  simulation->addWidget(new QLabel("seed", this));
  simulation->addWidget(seed_);
  simulation->addWidget(new QLabel("frames", this));
  simulation->addWidget(frames_);
  form->addRow("simulator", simulation);
  auto* definition = new QHBoxLayout;
  definition->addWidget(phantom_definition_);
  definition->addWidget(phantom_definition_label_, 1);
  form->addRow("wires", definition);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(simulate_);
  buttons->addWidget(open_sequence_);
  buttons->addWidget(open_session_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(source_);

  connect(simulate_, &QPushButton::clicked, this, &DataSourceWidget::LoadSimulated);
  connect(open_sequence_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, "Open a tracked sequence", {},
        "PLUS sequences (*.igs.mha *.igs.mhd *.igs.nrrd *.mha *.mhd *.nrrd)");
    if (!path.isEmpty()) OpenSequence(path);
  });
  connect(open_session_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a session", {},
                                                      "uscal sessions (*.json)");
    if (!path.isEmpty()) emit openSessionRequested(path);
  });
  connect(phantom_definition_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a phantom definition", {},
                                                      "Phantom definitions and PLUS device sets (*.json *.xml)");
    if (!path.isEmpty()) SetPhantomDefinition(path);
  });
  connect(phantom_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    ShowPhantomDefinition();
    // With data loaded, the choice says what the frames show (a sequence's phantom).
    if (controller_->Accepts(SessionInput::kRequestSetPhantom) &&
        controller_->session().document().phantom != phantom()) {
      controller_->session().RequestSetPhantom(phantom());
    }
  });
  connect(controller_, &SessionController::stateChanged, this, &DataSourceWidget::ShowState);
  connect(controller_, &SessionController::documentChanged, this, &DataSourceWidget::ShowDocument);
  ShowState();
  ShowDocument();
}

Phantom DataSourceWidget::phantom() const {
  return static_cast<Phantom>(phantom_->currentData().toInt());
}

void DataSourceWidget::LoadSimulated() {
  SimulationOptions options = DemoOptions(phantom());
  options.seed = static_cast<uint64_t>(seed_->value());
  if (frames_->value() > 0) options.frames = frames_->value();
  controller_->session().RequestLoadSimulated(options);
}

void DataSourceWidget::OpenSequence(const QString& path) {
  controller_->session().RequestLoadSequence(path.toStdString(), phantom());
}

bool DataSourceWidget::SetPhantomDefinition(const QString& path) {
  return controller_->session().RequestSetPhantomDefinition(path.toStdString());
}

void DataSourceWidget::ShowPhantomDefinition() {
  const CalibrationSessionComponent& session = controller_->session();
  const SessionDocument& document = session.document();
  const bool simulated = session.sequence() && document.source.kind == DataSourceKind::kSimulated;
  const WireSource wires = WireSourceOf(document, phantom(), simulated);
  phantom_definition_->setEnabled(wires != WireSource::kNoWires && !simulated &&
                                  controller_->Accepts(SessionInput::kRequestSetPhantomDefinition));
  QString text;
  switch (wires) {
    case WireSource::kNoWires: text = "only for wire phantoms"; break;
    case WireSource::kSimulation: text = "the simulated scan's own"; break;
    case WireSource::kFile:
      text = QString("%1 (%2 wires)")
                 .arg(QFileInfo(QString::fromStdString(document.phantom_definition_path))
                          .fileName())
                 .arg(document.phantom_definition->wires.size());
      if (!document.plus_configuration.empty()) text += ", PLUS device set";
      break;
    case WireSource::kDefault: text = "the built-in three-wire phantom"; break;
    case WireSource::kMissing:
      text = "none yet: needed to calibrate a recorded wire phantom";
      break;
  }
  phantom_definition_label_->SetFullText(text);
}

void DataSourceWidget::ShowState() {
  simulate_->setEnabled(controller_->Accepts(SessionInput::kRequestLoadSimulated));
  open_sequence_->setEnabled(controller_->Accepts(SessionInput::kRequestLoadSequence));
  open_session_->setEnabled(controller_->Accepts(SessionInput::kRequestOpenSession));
  ShowDocument();
}

void DataSourceWidget::ShowDocument() {
  const CalibrationSessionComponent& session = controller_->session();
  if (!session.sequence()) {
    source_->setText(session.state() == SessionState::kLoading ? "Loading..." : "No data loaded.");
    ShowPhantomDefinition();
    return;
  }
  const QSignalBlocker block(phantom_);
  phantom_->setCurrentIndex(phantom_->findData(static_cast<int>(session.document().phantom)));
  source_->setText(QString("%1: %2 frames of %3 x %4 pixels")
                       .arg(QString::fromStdString(session.document().source.Description()))
                       .arg(session.frame_count())
                       .arg(session.sequence()->width)
                       .arg(session.sequence()->height));
  ShowPhantomDefinition();  // after the choice shows the session's phantom
}

}  // namespace uscal::ui
