#include "core/segmentation/wire_overlay.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/segmentation/overlay_drawing.h"

namespace uscal {

namespace {
// BGR.
const cv::Scalar kClipColour(0, 220, 255);       // amber
const cv::Scalar kCandidateColour(0, 255, 255);  // yellow
const cv::Scalar kTripletColour(150, 150, 150);  // grey
const cv::Scalar kAcceptedColour(60, 220, 60);   // green
const cv::Scalar kLabelColour(255, 255, 0);      // cyan
const cv::Scalar kFailedColour(60, 60, 255);     // red
}  // namespace

cv::Mat DrawWireOverlay(const GrayImage& image, const WireSegmenter& segmenter,
                        const WireSegmentation& segmentation, const std::string& title) {
  cv::Mat picture = GreyPicture(image);
  cv::rectangle(picture, segmenter.setup().search, kClipColour, 1);
  const std::vector<DotCandidate>& candidates = segmentation.candidates;
  for (const DotTriplet& triplet : segmentation.triplets) {
    DrawSegment(&picture, candidates[triplet.dots[0]].position,
                candidates[triplet.dots[2]].position, kTripletColour, 1);
  }
  for (const int index : segmentation.accepted_triplets) {
    const DotTriplet& triplet = segmentation.triplets[index];
    DrawSegment(&picture, candidates[triplet.dots[0]].position,
                candidates[triplet.dots[2]].position, kAcceptedColour, 2);
  }
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Eigen::Vector2d& p = candidates[i].position;
    cv::circle(picture, OverlayPoint(p.x(), p.y()), 7 << kOverlayShift, kCandidateColour, 1,
               cv::LINE_AA, kOverlayShift);
    DrawCaption(&picture, std::to_string(i + 1),
                cv::Point(static_cast<int>(p.x()) + 8, static_cast<int>(p.y()) - 8), 0.35,
                kCandidateColour);
  }
  for (const LabelledWireDot& dot : segmentation.dots) {
    const Eigen::Vector2d& p = dot.position;
    cv::drawMarker(
        picture,
        cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))),
        kLabelColour, cv::MARKER_CROSS, 9, 1);
    DrawCaption(&picture, dot.label,
                cv::Point(static_cast<int>(p.x()) - 20, static_cast<int>(p.y()) + 22), 0.45,
                kLabelColour);
  }
  const std::string status = segmentation.BriefReport();
  DrawCaption(&picture, title.empty() ? status : title + "  " + status, cv::Point(10, 24), 0.7,
              segmentation.ok() ? kAcceptedColour : kFailedColour);
  return picture;
}

}  // namespace uscal
