#include "core/segmentation/line_overlay.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>
#include <vector>

#include "core/segmentation/overlay_drawing.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// BGR.
const cv::Scalar kRoiColour(0, 220, 255);        // amber
const cv::Scalar kScanLineColour(150, 110, 70);  // dim blue
const cv::Scalar kInlierColour(60, 220, 60);     // green
const cv::Scalar kOutlierColour(60, 60, 255);    // red
const cv::Scalar kAcceptedLineColour(255, 255, 0);  // cyan
const cv::Scalar kRejectedLineColour(255, 0, 255);  // magenta

}  // namespace

cv::Mat DrawLineOverlay(const GrayImage& image, const RegionOfInterest& roi,
                        const LineDetection& detection, const std::string& title) {
  cv::Mat picture = GreyPicture(image);
  const std::vector<Eigen::Vector2d>& boundary = roi.boundary();
  for (size_t i = 0; i < boundary.size(); ++i) {
    DrawSegment(&picture, boundary[i], boundary[(i + 1) % boundary.size()], kRoiColour, 1);
  }
  for (const ScanLineResult& s : detection.scan_lines) {
    for (const ColumnSpan& span : s.spans) {
      DrawSegment(&picture, {s.x, span.top}, {s.x, span.bottom}, kScanLineColour, 1);
    }
  }
  if (detection.has_line) {
    const cv::Scalar& colour = detection.accepted ? kAcceptedLineColour : kRejectedLineColour;
    DrawSegment(&picture, detection.end1, detection.end2, colour, 1);
    for (const Eigen::Vector2d& end : {detection.end1, detection.end2}) {
      cv::circle(picture, OverlayPoint(end.x(), end.y()), 6 << kOverlayShift, colour, 2,
                 cv::LINE_AA, kOverlayShift);
    }
  }
  for (const ScanLineResult& s : detection.scan_lines) {
    if (!s.has_edge) continue;
    // Filled when the edge exceeds T, hollow for the fallback largest maximum.
    cv::circle(picture, OverlayPoint(s.x, s.edge_y), 3 << kOverlayShift,
               s.inlier ? kInlierColour : kOutlierColour, s.above_threshold ? cv::FILLED : 1,
               cv::LINE_AA, kOverlayShift);
  }
  std::string verdict = detection.accepted ? "accepted" : "rejected: " + detection.reason;
  // The figure that decided: the tilt for a steep line, else the consensus against m.
  if (detection.reason == kReasonTooSteep) {
    verdict += "  tilt " + std::to_string(std::lround(detection.tilt_deg)) + " deg";
  } else {
    verdict += "  consensus " + std::to_string(detection.consensus) + " of m " +
               std::to_string(detection.m);
  }
  const std::string text = title.empty() ? verdict : title + "  " + verdict;
  const cv::Scalar& text_colour = detection.accepted ? kInlierColour : kOutlierColour;
  DrawCaption(&picture, text, cv::Point(10, 24), 0.7, text_colour);
  return picture;
}

void WritePng(const cv::Mat& picture, const std::string& path) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", picture, bytes)) ThrowInputError(path, 0, "cannot encode the PNG");
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace uscal
