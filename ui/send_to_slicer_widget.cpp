#include "ui/send_to_slicer_widget.h"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "core/util/errors.h"

namespace uscal::ui {

SendToSlicerWidget::SendToSlicerWidget(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  send_ = new QPushButton("Send to Slicer", this);
  send_->setObjectName("sendToSlicerButton");
  send_->setCheckable(true);
  send_->setToolTip(
      "Serve the calibration as the OpenIGTLink transform ImageToProbe on this "
      "machine; in Slicer, add an OpenIGTLinkIF client connector to this port");
  port_ = new QSpinBox(this);
  port_->setObjectName("sendToSlicerPort");
  port_->setRange(1, 65535);
  port_->setValue(18944);
  port_->setPrefix("port ");
  status_ = new QLabel(this);
  status_->setObjectName("sendToSlicerStatus");
  status_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(send_);
  row->addWidget(port_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(status_);

  connect(send_, &QPushButton::toggled, this, [this](bool on) {
    if (on && !server_) {
      StartSending(port_->value());
    } else if (!on && server_) {
      StopSending();
    }
  });
  connect(controller_, &SessionController::documentChanged, this,
          &SendToSlicerWidget::SendCurrentCalibration);
  connect(controller_, &SessionController::stateChanged, this, &SendToSlicerWidget::ShowState);
  ShowState();
}

SendToSlicerWidget::~SendToSlicerWidget() = default;

bool SendToSlicerWidget::StartSending(int port) {
  IgtlServerOptions options;
  options.port = port;
  problem_.clear();
  try {
    // Client events arrive on the server's thread: shown from the GUI's.
    server_ = std::make_unique<IgtlTransformServer>(options, [this](const std::string&) {
      QMetaObject::invokeMethod(this, &SendToSlicerWidget::ShowState, Qt::QueuedConnection);
    });
  } catch (const InputError& e) {
    problem_ = QString::fromStdString(e.what());
  }
  sent_.reset();
  SendCurrentCalibration();
  const QSignalBlocker blocker(send_);
  send_->setChecked(server_ != nullptr);
  ShowState();
  return server_ != nullptr;
}

void SendToSlicerWidget::StopSending() {
  server_.reset();
  sent_.reset();
  const QSignalBlocker blocker(send_);
  send_->setChecked(false);
  ShowState();
}

void SendToSlicerWidget::SendCurrentCalibration() {
  const auto& result = controller_->session().document().result;
  if (server_ && result && (!sent_ || *sent_ != result->probe_from_image)) {
    server_->SetTransform(result->probe_from_image);
    sent_ = result->probe_from_image;
  }
  ShowState();
}

void SendToSlicerWidget::ShowState() {
  const bool calibrated = controller_->session().document().result.has_value();
  send_->setEnabled(calibrated || server_ != nullptr);
  port_->setEnabled(server_ == nullptr);
  if (!problem_.isEmpty()) {
    status_->setText(problem_);
  } else if (!server_) {
    status_->setText(calibrated ? "" : "Calibrate first: then Slicer can show it live.");
  } else {
    const int clients = server_->client_count();
    status_->setText(QString("Sending %1 on %2 to %3 client%4")
                         .arg(QString::fromStdString(server_->device()),
                              QString::fromStdString(server_->address()))
                         .arg(clients)
                         .arg(clients == 1 ? "" : "s") +
                     (sent_ ? "" : " (no calibration yet)"));
  }
}

}  // namespace uscal::ui
