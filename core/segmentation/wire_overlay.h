#pragma once
// The picture of one wire segmentation (the `--overlay DIR` PNGs): the clip rectangle, every
// candidate dot (yellow circle, its rank by brightness), every collinear triplet (thin grey
// line), the accepted triplets (green) and each labelled dot with its wire's name, and the
// status as text.
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/data/gray_image.h"
#include "core/segmentation/wire_segmentation.h"
#include "core/segmentation/wire_segmenter.h"

namespace uscal {

// A BGR image. `title` (e.g. "frame 12") goes before the status.
cv::Mat DrawWireOverlay(const GrayImage& image, const WireSegmenter& segmenter,
                        const WireSegmentation& segmentation, const std::string& title);

}  // namespace uscal
