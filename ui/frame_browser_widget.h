#pragma once
// Moving through the frames: a slider and a frame number, play/pause at the recording's
// rate, and the current frame's status (image and pose OK or INVALID, timestamp, the line
// detector's verdict) with its pose printed with the frames named:
// tracker_from_probe (ProbeToTracker in the file), mm.
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QWidget>

#include "ui/session_controller.h"

namespace uscal::ui {

class FrameBrowserWidget : public QWidget {
  Q_OBJECT
 public:
  FrameBrowserWidget(SessionController* controller, QWidget* parent = nullptr);

  int current_frame() const { return slider_->value(); }
  void SetCurrentFrame(int frame);

 signals:
  void currentFrameChanged(int frame);

 private:
  void Refresh();           // after the data or the document changed
  void ShowFrame(int frame);
  void TogglePlay();

  SessionController* controller_;
  QSlider* slider_;
  QSpinBox* frame_box_;
  QPushButton* play_;
  QTimer play_timer_;
  QLabel* status_;
  QLabel* pose_;
  int frame_count_ = -1;
};

}  // namespace uscal::ui
