#pragma once
// One B-scan on screen: zoom (wheel, about the cursor), pan (middle drag), window/level
// (automatic on new data: the 1st to 99.5th percentile of the grey levels, so a dark
// recording is readable at once; right drag: horizontal = window, vertical = level; A goes
// back to automatic; the readout is in the bottom-left corner), the ROI with its editor
// (left button) and the line detector's overlay. Pixel (u, v) is drawn centred on image
// coordinate (u, v), as core/ counts pixels.
#include <QImage>
#include <QWidget>
#include <optional>

#include "core/data/gray_image.h"
#include "core/segmentation/line_detection.h"
#include "ui/gray_image_renderer.h"
#include "ui/roi_editor.h"

namespace uscal::ui {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);

  void SetImage(const GrayImage& image);
  // What the view says while it has no image.
  void SetEmptyText(const QString& text);
  void SetRoi(const std::optional<RoiShape>& roi);
  // The ROI can be edited only when the session accepts a new one.
  void SetRoiEditable(bool editable);
  void SetRoiTool(RoiTool tool);
  // `by_hand`: the user's verdict when it overrides the detector's.
  void SetDetection(const std::optional<LineDetection>& detection, double fraction_p,
                    std::optional<bool> by_hand = std::nullopt);
  void SetWindowLevel(double window, double level);
  double window() const { return window_; }
  double level() const { return level_; }
  // Fit the image to the widget, window/level automatic (new data).
  void ResetView();
  // Window/level from the shown image's percentiles (kLowPercentile to kHighPercentile).
  void AutoWindowLevel();
  bool automatic_window() const { return automatic_window_; }
  // "window 12-87 (automatic)": what the readout says.
  QString WindowLevelText() const;
  static constexpr double kLowPercentile = 1, kHighPercentile = 99.5;

  // Image coordinates <-> widget coordinates with the current zoom and pan.
  QTransform ImageToWidget() const;
  Eigen::Vector2d WidgetToImage(const QPointF& point) const;
  const RoiEditor& roi_editor() const { return editor_; }
  const std::optional<LineDetection>& detection() const { return detection_; }
  // Paints that put an image given to SetImage since the previous paint on screen: the
  // frames shown, counted where they are drawn (`uscal bench live`). An image replaced
  // before it was painted is not counted.
  long long new_images_painted() const { return new_images_painted_; }

 signals:
  // A finished ROI edit (drawn shape closed, handle or shape released after a drag).
  void roiEdited(const RoiShape& roi);
  void windowLevelChanged(double window, double level);

 protected:
  // The frame as drawn (window/level applied), for views that draw more of it.
  const QImage& shown_image() const { return qimage_; }
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void RebuildColourTable();
  double GrabRadius() const;  // 8 screen pixels, in image pixels

  GrayImage image_;  // shares the sequence's pixels
  QImage qimage_;
  QString empty_text_ = "No frames yet: choose the simulated scan or open a sequence (step 1).";
  std::optional<LineDetection> detection_;
  double fraction_p_ = 0;
  std::optional<bool> by_hand_;
  RoiEditor editor_;
  bool roi_editable_ = false;
  double zoom_ = 1;            // on top of the fit-to-widget scale
  QPointF pan_{0, 0};          // widget pixels
  double window_ = 255, level_ = 127.5;
  bool automatic_window_ = true;
  enum class Drag { kNone, kPan, kWindowLevel, kRoi };
  Drag drag_ = Drag::kNone;
  QPointF drag_last_;
  // The frame as put on screen (RenderGrayImage), redrawn only when the frame, the table or
  // the view's zoom, pan or size changed: a repaint for the overlay or the ROI is a blit.
  struct ScreenKey {
    long long image_serial = -1, table_serial = -1;
    double scale = 0, offset_x = 0, offset_y = 0;
    QRect target;
    bool operator==(const ScreenKey& o) const {
      return image_serial == o.image_serial && table_serial == o.table_serial &&
             scale == o.scale && offset_x == o.offset_x && offset_y == o.offset_y &&
             target == o.target;
    }
  };
  GreyTable table_{};
  long long table_serial_ = 0;
  QImage screen_;
  QRect screen_rect_;
  ScreenKey screen_key_;
  long long image_serial_ = 0;    // SetImage calls
  long long painted_serial_ = 0;  // the serial of the image painted last
  long long new_images_painted_ = 0;
};

}  // namespace uscal::ui
