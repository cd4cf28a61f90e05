#pragma once
// The live view's source chooser: the simulated device pair (the default; with its scan
// protocol, among them the operators who start with a poor motion), a recording
// played back, a frame grabber (capture device index or video file/URL, with an OpenIGTLink
// tracker or none), or an OpenIGTLink server; optionally a USB HID foot pedal. It fills the
// DeviceSetOptions that `uscal record`'s flags fill (devices/device_set.h).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QWidget>

#include "devices/device_set.h"

namespace uscal::ui {

enum class LiveSourceKind { kSimulated, kPlayback, kFrameGrabber, kOpenIgtLink };

class LiveSourceForm : public QWidget {
  Q_OBJECT
 public:
  explicit LiveSourceForm(QWidget* parent = nullptr);

  void SetKind(LiveSourceKind kind);  // also resets the address field to the kind's example
  LiveSourceKind kind() const;
  DeviceSetOptions Options() const;
  // The source can be changed only while no devices run.
  void SetEditable(bool editable);
  // The simulated scan's size, rate and length (the form chooses its phantom and protocol;
  // the defaults are simulate's). `uscal-studio --bench-live` asks for 820 x 616 at 30/s.
  void SetSimulation(const SimulationOptions& simulation) { simulation_ = simulation; }

 private:
  void ShowKind();

  QComboBox* kind_;
  QLabel* address_label_;  // says what the address holds for the kind ("phantom", "file")
  QLineEdit* address_;  // phantom name, file, index/URL or HOST:PORT, by kind
  QLineEdit* tracker_;  // the frame grabber's tracker
  QDoubleSpinBox* speed_;
  QComboBox* protocol_;  // the simulated operator's scan (`uscal record --protocol`)
  QLineEdit* pedal_;
  QLineEdit* poses_only_;  // a tool: a frame per pose, no images (`uscal record --poses-only`)
  SimulationOptions simulation_;
};

}  // namespace uscal::ui
