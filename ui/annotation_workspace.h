#pragma once
// The centre of the window for point-target phantoms (issue 8): the AnnotationView of the
// current frame over the FrameStatusStrip timeline and a line saying what the frame holds.
// It turns the view's clicks and keys into the session's annotation requests (the label of a
// click is the wire of the frame's range) and moves through the frames: Enter accepts the
// suggestion and goes on, S skips and goes on, undo and redo go to the frame they changed.
#include <QLabel>
#include <QWidget>

#include "ui/annotation_view.h"
#include "ui/frame_status_strip.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class AnnotationWorkspace : public QWidget {
  Q_OBJECT
 public:
  AnnotationWorkspace(SessionController* controller, QWidget* parent = nullptr);

  AnnotationView* view() { return view_; }
  FrameStatusStrip* strip() { return strip_; }
  int current_frame() const { return frame_; }
  // Shows `frame` (clamped to the data); currentFrameChanged when it changed.
  void SetCurrentFrame(int frame);
  // What a key or button asks for; false when the session refused (it says why).
  bool Execute(AnnotationCommand command);
  // Redraws from the session (the document or the results changed).
  void Refresh();

 signals:
  void currentFrameChanged(int frame);

 private:
  void Click(double u, double v);
  std::string LabelOfFrame(int frame) const;

  SessionController* controller_;
  AnnotationView* view_;
  FrameStatusStrip* strip_;
  QLabel* frame_line_;
  int frame_ = 0;
  int shown_frame_ = -1;  // whose image the view holds
  const TrackedSequence* shown_sequence_ = nullptr;
};

}  // namespace uscal::ui
