#pragma once
// The annotation timeline (issue 8): one cell per frame, coloured by its status (left grey,
// annotated green, skipped amber, a red tick where the running calibration puts a point far
// off), the current frame outlined; a click jumps to the frame under it.
#include <QWidget>
#include <vector>

#include "core/session/frame_annotation.h"

namespace uscal::ui {

class FrameStatusStrip : public QWidget {
  Q_OBJECT
 public:
  explicit FrameStatusStrip(QWidget* parent = nullptr);

  // `suspicious`: frames whose residual stands out (may be empty).
  void SetStatuses(std::vector<FrameStatus> statuses, std::vector<bool> suspicious, int current);
  const std::vector<FrameStatus>& statuses() const { return statuses_; }
  // The frame drawn at widget x (clamped to the frames), -1 without frames.
  int FrameAt(double x) const;
  // The centre of `frame`'s cell, for clicking on it.
  QPoint CellCentre(int frame) const;

 signals:
  void frameClicked(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  QSize sizeHint() const override { return {600, 22}; }

 private:
  std::vector<FrameStatus> statuses_;
  std::vector<bool> suspicious_;
  int current_ = -1;
};

}  // namespace uscal::ui
