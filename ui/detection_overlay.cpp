#include "ui/detection_overlay.h"

#include <algorithm>
#include <cmath>

namespace uscal::ui {

namespace {

const QColor kInlier(60, 230, 90);
const QColor kOutlier(255, 70, 70);
const QColor kScanLine(90, 200, 255, 110);

}  // namespace

QString DetectionVerdictText(const LineDetection& detection, double fraction_p,
                             std::optional<bool> by_hand) {
  const QString counts = QString("%1 edge points, consensus %2 of m %3 (needs p\u00b7m = %4)")
                             .arg(detection.num_edges)
                             .arg(detection.consensus)
                             .arg(detection.m)
                             .arg(std::ceil(fraction_p * detection.m - 1e-9));
  const QString detector = detection.accepted
                               ? "accepted: " + counts
                               : QString("rejected (%1): %2")
                                     .arg(QString::fromStdString(detection.reason), counts);
  if (!by_hand || *by_hand == detection.accepted) return detector;
  return QString("%1 by hand (the detector %2)").arg(*by_hand ? "accepted" : "rejected",
                                                      detector);
}

void PaintLineDetection(QPainter* painter, const QTransform& image_to_widget,
                        const LineDetection& detection, double fraction_p,
                        std::optional<bool> by_hand) {
  const bool accepted = by_hand.value_or(detection.accepted);
  painter->save();
  // The scan lines are vertical: filled as one-pixel-wide rectangles, not stroked with
  // antialiasing, which made them the costliest part of a live repaint (40 translucent
  // lines the image's height, 30 times a second).
  for (const ScanLineResult& scan : detection.scan_lines) {
    for (const ColumnSpan& span : scan.spans) {
      const QLineF on_screen =
          image_to_widget.map(QLineF(scan.x, span.top, scan.x, span.bottom));
      const int top = static_cast<int>(std::lround(std::min(on_screen.y1(), on_screen.y2())));
      const int bottom = static_cast<int>(std::lround(std::max(on_screen.y1(), on_screen.y2())));
      painter->fillRect(QRect(static_cast<int>(std::floor(on_screen.x1())), top, 1,
                              bottom - top + 1),
                        kScanLine);
    }
  }
  painter->setRenderHint(QPainter::Antialiasing);
  if (detection.has_line) {
    QPen line_pen(accepted ? kInlier : kOutlier, 2, accepted ? Qt::SolidLine : Qt::DashLine);
    line_pen.setCosmetic(true);
    painter->setPen(line_pen);
    painter->drawLine(image_to_widget.map(QLineF(detection.end1.x(), detection.end1.y(),
                                                 detection.end2.x(), detection.end2.y())));
  }
  for (const ScanLineResult& scan : detection.scan_lines) {
    if (!scan.has_edge) continue;
    const QColor colour = scan.inlier ? kInlier : kOutlier;
    painter->setPen(QPen(colour, 1.5));
    painter->setBrush(scan.above_threshold ? QBrush(colour) : QBrush(Qt::NoBrush));
    painter->drawEllipse(image_to_widget.map(QPointF(scan.x, scan.edge_y)), 3.5, 3.5);
  }
  // The verdict in the top-left corner, on a dark band so it reads on any image.
  const QString text = DetectionVerdictText(detection, fraction_p, by_hand);
  painter->resetTransform();
  QFont font = painter->font();
  font.setBold(true);
  painter->setFont(font);
  const QRectF band(6, 6, painter->fontMetrics().horizontalAdvance(text) + 12,
                    painter->fontMetrics().height() + 6);
  painter->setPen(Qt::NoPen);
  painter->setBrush(QColor(0, 0, 0, 170));
  painter->drawRect(band);
  painter->setPen(accepted ? kInlier : kOutlier);
  painter->drawText(band, Qt::AlignCenter, text);
  painter->restore();
}

}  // namespace uscal::ui
