#pragma once
// The centre of the window for point-target phantoms (issue 8): the AnnotationView of the
// current frame over the FrameStatusStrip timeline and a line saying what the frame holds.
// It turns the view's clicks and keys into the session's annotation requests (the label of a
// click is the wire of the frame's range) and moves through the frames: Enter accepts the
// suggestion and goes on, S skips and goes on, undo and redo go to the frame they changed.
// A wire phantom shows all its wires in every frame: each click takes the next wire without
// a dot on the frame, in the phantom's order (issue 18: click the dots in the order shown,
// no wire to pick first); a wire chosen by hand labels the next click instead (relabel),
// and once every wire has its dot a click moves the nearest one.
#include <QLabel>
#include <QWidget>

#include "ui/annotation_view.h"
#include "ui/elided_label.h"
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
  // Wire phantoms: the wire the next click labels ("" for other phantoms), and choosing it.
  std::string NextWire() const;
  void ChooseNextWire(const std::string& wire);

 signals:
  void currentFrameChanged(int frame);

 private:
  void Click(double u, double v);
  std::string LabelOfFrame(int frame) const;
  bool ClicksTakeNextWire() const;
  // The label of the dot nearest (u, v) on the current frame ("" without dots).
  std::string NearestLabel(double u, double v) const;

  SessionController* controller_;
  AnnotationView* view_;
  FrameStatusStrip* strip_;
  ElidedLabel* frame_line_;  // one line: a longer text must not widen the pane
  int frame_ = 0;
  std::string chosen_wire_;  // for the next click on frame_ (wire phantoms), "" for the order
  int shown_frame_ = -1;  // whose image the view holds
  const TrackedSequence* shown_sequence_ = nullptr;
};

}  // namespace uscal::ui
