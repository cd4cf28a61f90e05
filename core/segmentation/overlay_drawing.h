#pragma once
// Drawing helpers shared by the overlays (line_overlay, wire_overlay): sub-pixel positions
// drawn where they are, and a caption that reads on any background.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "core/data/gray_image.h"

namespace uscal {

// cv::line and cv::circle take fixed-point coordinates with this many fractional bits.
constexpr int kOverlayShift = 4;
cv::Point OverlayPoint(double u, double v);

// Not anti-aliased: a one-pixel line keeps its colour, so the overlay reads unambiguously.
void DrawSegment(cv::Mat* picture, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const cv::Scalar& colour, int thickness);

// Text with a dark outline at `origin` (its baseline's left end).
void DrawCaption(cv::Mat* picture, const std::string& text, const cv::Point& origin, double scale,
                 const cv::Scalar& colour);

// The B-scan in grey as BGR; a black 640 x 480 picture when the image is empty.
cv::Mat GreyPicture(const GrayImage& image);

}  // namespace uscal
