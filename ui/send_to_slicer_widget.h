#pragma once
// "Send to Slicer": publishes the session's calibration as the OpenIGTLink TRANSFORM
// ImageToProbe (devices/igtl_transform_server.h) for 3D Slicer's OpenIGTLinkIF, which
// connects as a client to 127.0.0.1:PORT. While on, every new calibration the session gets
// is sent again to every client. The widget requests (start, stop) and observes (the
// session's documentChanged, the server's client events); the server does the sending on
// its own thread.
#include <Eigen/Core>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QWidget>
#include <memory>
#include <optional>

#include "devices/igtl_transform_server.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class SendToSlicerWidget : public QWidget {
  Q_OBJECT
 public:
  explicit SendToSlicerWidget(SessionController* controller, QWidget* parent = nullptr);
  ~SendToSlicerWidget() override;

  // Listens on 127.0.0.1:`port` (0: a free port) and sends the current calibration; false
  // (with the reason shown) when the port cannot be bound.
  bool StartSending(int port);
  void StopSending();
  // The port clients connect to; 0 when not sending.
  int sending_port() const { return server_ ? server_->port() : 0; }

 private:
  void SendCurrentCalibration();
  void ShowState();

  SessionController* controller_;
  QPushButton* send_;
  QSpinBox* port_;
  QLabel* status_;
  std::unique_ptr<IgtlTransformServer> server_;
  std::optional<Eigen::Matrix4d> sent_;  // what the clients have
  QString problem_;
};

}  // namespace uscal::ui
