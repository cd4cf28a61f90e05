#include "core/segmentation/overlay_drawing.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace uscal {

cv::Point OverlayPoint(double u, double v) {
  return cv::Point(static_cast<int>(std::lround(u * (1 << kOverlayShift))),
                   static_cast<int>(std::lround(v * (1 << kOverlayShift))));
}

void DrawSegment(cv::Mat* picture, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const cv::Scalar& colour, int thickness) {
  cv::line(*picture, OverlayPoint(a.x(), a.y()), OverlayPoint(b.x(), b.y()), colour, thickness,
           cv::LINE_8, kOverlayShift);
}

void DrawCaption(cv::Mat* picture, const std::string& text, const cv::Point& origin, double scale,
                 const cv::Scalar& colour) {
  const int thickness = scale >= 0.6 ? 2 : 1;
  cv::putText(*picture, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0),
              thickness + 2, cv::LINE_AA);
  cv::putText(*picture, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness,
              cv::LINE_AA);
}

cv::Mat GreyPicture(const GrayImage& image) {
  if (image.empty()) return cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat picture;
  cv::cvtColor(image.AsMat(), picture, cv::COLOR_GRAY2BGR);
  return picture;
}

}  // namespace uscal
