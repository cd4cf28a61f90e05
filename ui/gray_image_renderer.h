#pragma once
// A grey B-scan drawn on screen without Qt's image scaling: the part of the image that falls
// inside `target` (widget pixels) is written into a reused RGB32 image, through the
// window/level table, in one pass. Shrinking averages the source pixels each screen pixel
// covers (a box filter: every source pixel counts, nothing aliases away); enlarging repeats
// them (each image pixel a block, as an analyst wants to see it). Qt's smooth path would
// convert the whole 8-bit frame to 32 bits and filter it on every paint; this costs about a
// millisecond for an 820 x 616 frame on a 640 x 480 view, and allocates only when the
// target's size changes (the live video's 30 frames/s on the GUI thread, issue 20).
#include <QImage>
#include <QRect>
#include <array>

#include "core/data/gray_image.h"

namespace uscal::ui {

using GreyTable = std::array<QRgb, 256>;

// Image pixel (u, v) is centred at widget point (offset_x + scale * u, offset_y + scale * v)
// and covers a square of side `scale` around it. `target` is clipped to where the image
// lies; `out` is resized to the clipped target when its size differs and returned as the
// rectangle it fills (empty when the image is not in `target`).
QRect RenderGrayImage(const GrayImage& image, const GreyTable& table, double scale,
                      double offset_x, double offset_y, const QRect& target, QImage* out);

}  // namespace uscal::ui
