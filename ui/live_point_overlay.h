#pragma once
// Over the Live tab's image during a live calibration of a point phantom (issue 20): the
// newest segmented frame's labelled wire dots (N-wire), or the cross-wire's suggestion with
// "press space or the pedal to confirm". A transparent child of the ImageView, drawn with
// the view's image-to-widget transform; it never takes the mouse. It only draws what the
// component found.
#include <QWidget>
#include <optional>

#include "core/session/live_frame_segmenter.h"

namespace uscal::ui {

class ImageView;

class LivePointOverlay : public QWidget {
  Q_OBJECT
 public:
  explicit LivePointOverlay(ImageView* view);

  // nullopt (or a frame of the plane phantoms, drawn by the view itself): nothing.
  // `confirmed`: the points confirmed so far (cross-wire), said beside the suggestion.
  void SetFrame(const std::optional<LiveSegmentedFrame>& frame, long long confirmed = 0);
  const std::optional<LiveSegmentedFrame>& frame() const { return frame_; }
  // What the overlay says beside the suggestion or the dots ("" when it draws nothing).
  QString Caption() const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  ImageView* view_;
  std::optional<LiveSegmentedFrame> frame_;
  long long confirmed_ = 0;
};

}  // namespace uscal::ui
