#include "ui/live_source_form.h"

#include <QGridLayout>

#include "core/simulation/simulation_options.h"

namespace uscal::ui {

namespace {

struct KindText {
  LiveSourceKind kind;
  const char* title;
  const char* address_label;
  const char* example;  // what the address field holds when the kind is chosen
};

constexpr KindText kKinds[] = {
    {LiveSourceKind::kSimulated, "Simulated ultrasound and tracker", "phantom", "cambridge"},
    {LiveSourceKind::kPlayback, "Playback of a recording (.igs.mha)", "file", ""},
    {LiveSourceKind::kFrameGrabber, "Frame grabber (OpenCV)", "device index or file/URL", "0"},
    {LiveSourceKind::kOpenIgtLink, "OpenIGTLink server (PLUS, Slicer)", "host:port", "127.0.0.1:18944"},
};

constexpr ScanProtocol kProtocols[] = {
    ScanProtocol::kPaper, ScanProtocol::kMinimal, ScanProtocol::kTranslationOnly,
    ScanProtocol::kNoTilt, ScanProtocol::kOperatorTranslationFirst,
    ScanProtocol::kOperatorNoTiltFirst};

const KindText& TextOf(LiveSourceKind kind) {
  for (const KindText& text : kKinds) {
    if (text.kind == kind) return text;
  }
  return kKinds[0];
}

}  // namespace

LiveSourceForm::LiveSourceForm(QWidget* parent) : QWidget(parent) {
  kind_ = new QComboBox(this);
  kind_->setObjectName("liveSourceKind");
  for (const KindText& text : kKinds) kind_->addItem(text.title, static_cast<int>(text.kind));
  address_ = new QLineEdit(this);
  address_->setObjectName("liveSourceAddress");
  tracker_ = new QLineEdit("none", this);
  tracker_->setObjectName("liveTracker");
  tracker_->setToolTip("igtl:HOST:PORT (a PLUS Server streaming the tracker) or none");
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("liveSpeed");
  speed_->setRange(0.1, 50);
  speed_->setValue(1);
  speed_->setSuffix(" x real time");
  protocol_ = new QComboBox(this);
  protocol_->setObjectName("liveProtocol");
  for (ScanProtocol protocol : kProtocols) protocol_->addItem(ProtocolName(protocol));
  protocol_->setToolTip("The simulated probe's motion. The operators first slide the probe "
                        "(translation first) or do not tilt it (no tilt first), then follow "
                        "the advice");
  pedal_ = new QLineEdit(this);
  pedal_->setObjectName("livePedal");
  pedal_->setPlaceholderText("VID:PID, e.g. 05f3:00ff (optional)");
  poses_only_ = new QLineEdit(this);
  poses_only_->setObjectName("livePosesOnly");
  poses_only_->setPlaceholderText("a tool, e.g. StylusToTracker (optional)");
  poses_only_->setToolTip("Record the tracker alone: a frame, without an image, for every pose "
                          "of this tool (a pivot calibration; uscal record --poses-only)");
  // Two columns of labelled fields: four rows instead of six leave the Live tab's height to
  // the image and the live calibration.
  address_label_ = new QLabel(this);
  address_label_->setObjectName("liveSourceAddressLabel");
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(3, 1);
  grid->addWidget(new QLabel("source", this), 0, 0);
  grid->addWidget(kind_, 0, 1, 1, 3);
  grid->addWidget(address_label_, 1, 0);
  grid->addWidget(address_, 1, 1);
  grid->addWidget(new QLabel("tracker", this), 1, 2);
  grid->addWidget(tracker_, 1, 3);
  grid->addWidget(new QLabel("speed", this), 2, 0);
  grid->addWidget(speed_, 2, 1);
  grid->addWidget(new QLabel("foot pedal", this), 2, 2);
  grid->addWidget(pedal_, 2, 3);
  grid->addWidget(new QLabel("scan", this), 3, 0);
  grid->addWidget(protocol_, 3, 1);
  grid->addWidget(new QLabel("poses only", this), 3, 2);
  grid->addWidget(poses_only_, 3, 3);
  connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
    address_->setText(TextOf(kind()).example);
    ShowKind();
  });
  address_->setText(TextOf(LiveSourceKind::kSimulated).example);
  ShowKind();
}

void LiveSourceForm::SetKind(LiveSourceKind kind) {
  kind_->setCurrentIndex(kind_->findData(static_cast<int>(kind)));
  address_->setText(TextOf(kind).example);
}

LiveSourceKind LiveSourceForm::kind() const {
  return static_cast<LiveSourceKind>(kind_->currentData().toInt());
}

void LiveSourceForm::ShowKind() {
  const LiveSourceKind k = kind();
  address_->setPlaceholderText(TextOf(k).address_label);
  address_label_->setText(TextOf(k).address_label);
  tracker_->setEnabled(k == LiveSourceKind::kFrameGrabber && kind_->isEnabled());
  speed_->setEnabled((k == LiveSourceKind::kSimulated || k == LiveSourceKind::kPlayback) &&
                     kind_->isEnabled());
  protocol_->setEnabled(k == LiveSourceKind::kSimulated && kind_->isEnabled());
}

void LiveSourceForm::SetEditable(bool editable) {
  kind_->setEnabled(editable);
  address_->setEnabled(editable);
  pedal_->setEnabled(editable);
  poses_only_->setEnabled(editable);
  ShowKind();
}

DeviceSetOptions LiveSourceForm::Options() const {
  DeviceSetOptions options;
  const std::string address = address_->text().trimmed().toStdString();
  switch (kind()) {
    case LiveSourceKind::kSimulated:
      options.simulated = address;
      options.simulation = simulation_;
      options.protocol = protocol_->currentText().toStdString();
      break;
    case LiveSourceKind::kPlayback: options.playback = address; break;
    case LiveSourceKind::kFrameGrabber:
      options.video = address;
      options.tracker = tracker_->text().trimmed().toStdString();
      break;
    case LiveSourceKind::kOpenIgtLink: options.igtl = address; break;
  }
  options.speed = speed_->value();
  options.pedal = pedal_->text().trimmed().toStdString();
  options.poses_only = poses_only_->text().trimmed().toStdString();
  return options;
}

}  // namespace uscal::ui
