#pragma once
// Draws what the line detector saw on one frame (seed 000, Fig. 14) over the image: the
// sampled scan lines inside the ROI, the edge point of each (green in the consensus set,
// red outside it, hollow when only the fallback maximum below T was found), the fitted line
// (solid green when accepted, dashed red when rejected) and the verdict with its reason.
#include <QPainter>
#include <QTransform>

#include "core/segmentation/line_detection.h"

namespace uscal::ui {

void PaintLineDetection(QPainter* painter, const QTransform& image_to_widget,
                        const LineDetection& detection, double fraction_p);

// "accepted: consensus 38 of m 40 (needs p m = 24)" or "rejected (low_consensus): ...".
QString DetectionVerdictText(const LineDetection& detection, double fraction_p);

}  // namespace uscal::ui
