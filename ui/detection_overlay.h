#pragma once
// Draws what the line detector saw on one frame (Prager 1998, Fig. 14) over the image: the
// sampled scan lines inside the ROI, the edge point of each (green in the consensus set,
// red outside it, hollow when only the fallback maximum below T was found), the fitted line
// (solid green when accepted, dashed red when rejected) and the verdict with its reason.
#include <QPainter>
#include <QTransform>
#include <optional>

#include "core/segmentation/line_detection.h"

namespace uscal::ui {

// `by_hand`: the user's verdict on the frame when it overrides the detector's (issue 18: the
// label follows a hand rejection).
void PaintLineDetection(QPainter* painter, const QTransform& image_to_widget,
                        const LineDetection& detection, double fraction_p,
                        std::optional<bool> by_hand = std::nullopt);

// "accepted: consensus 38 of m 40 (needs p m = 24)", "rejected (low_consensus): ...",
// "rejected by hand (the detector accepted: ...)".
QString DetectionVerdictText(const LineDetection& detection, double fraction_p,
                             std::optional<bool> by_hand = std::nullopt);

}  // namespace uscal::ui
