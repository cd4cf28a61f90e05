#pragma once
// The picture of one line detection (the `--overlay DIR` PNGs, and what the GUI shows):
// the ROI outline, the scan lines inside it, each edge point (green: in the consensus set,
// red: outlier; hollow when it is only the fallback "largest local maximum", below T), the
// fitted line with its two ends, and the verdict as text.
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/data/gray_image.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/region_of_interest.h"

namespace uscal {

// A BGR image: the B-scan in grey with the detection drawn over it. `title` (e.g. "frame 12")
// goes before the verdict.
cv::Mat DrawLineOverlay(const GrayImage& image, const RegionOfInterest& roi,
                        const LineDetection& detection, const std::string& title);

// PNG-encodes `picture` and writes it atomically; InputError naming the path on failure.
void WritePng(const cv::Mat& picture, const std::string& path);

}  // namespace uscal
