#include "core/session/live_frame_segmenter.h"

#include <stdexcept>

#include "core/geometry/frames.h"
#include "core/segmentation/line_detector.h"
#include "core/segmentation/wire_segmenter.h"
#include "core/session/roi_shape.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

// The phantom's pose a frame records (a phantom with its own sensor); nullopt when it
// records none or an invalid one.
std::optional<Eigen::Matrix4d> RecordedPhantomPose(const TrackedFrame& frame) {
  if (frame.FindTransform(kTrackerFromPhantom) == nullptr) return std::nullopt;
  return frame.Pose(kTrackerFromPhantom);
}

}  // namespace

bool LiveSegmentedFrame::has_features() const {
  if (!has_pose) return false;
  switch (features) {
    case LiveFeatures::kLines: return detection.accepted;
    case LiveFeatures::kWireDots: return wires.ok();
    case LiveFeatures::kSuggestions: return false;
  }
  return false;
}

LiveFrameSegmenter::LiveFrameSegmenter(const LiveCalibrationOptions& options, int width,
                                       int height)
    : features_(options.features()), width_(width), height_(height) {
  roi_ = options.detector.roi;
  if (roi_.boundary().empty()) {
    // The session's default: the middle 80 % (docs/line-detection.md).
    roi_ = RoiShape::DefaultFor(width, height).ToRegion();
  }
  if (features_ != LiveFeatures::kWireDots && !roi_.FitsInImage(width, height)) {
    throw InputError("the ROI " + roi_.description() + " extends beyond the " +
                     std::to_string(width) + " x " + std::to_string(height) + " image");
  }
  if (width > 1) {
    roi_width_fraction_ = (roi_.max_corner().x() - roi_.min_corner().x()) / (width - 1);
  }
  std::string why;
  switch (features_) {
    case LiveFeatures::kLines: {
      LineDetectorOptions detector = options.detector;
      detector.roi = roi_;
      if (!detector.IsValid(&why)) throw InputError("line detector: " + why);
      lines_ = std::make_unique<LineDetector>(detector, width, height);
      break;
    }
    case LiveFeatures::kWireDots: {
      // The wire segmentation has its own search rectangle (PLUS's clip rectangle).
      const WirePhantomSetup& setup = *options.wire_setup;
      why = WireSegmentationProblem(setup.phantom, setup.parameters, width, height);
      if (!why.empty()) throw InputError("wire segmentation: " + why);
      wires_ = std::make_unique<WireSegmenter>(setup.phantom, setup.parameters, width, height);
      buffers_ = std::make_unique<WireDotFinderBuffers>();
      reference_from_phantom_ = setup.reference_from_phantom;
      roi_width_fraction_ = 1;
      break;
    }
    case LiveFeatures::kSuggestions: {
      PointTargetDetectorOptions detector = options.point_detector;
      detector.shape = PointTargetDetectorOptions::Shape::kCross;
      if (!detector.IsValid(&why)) throw InputError("point-target detector: " + why);
      points_ = std::make_unique<PointTargetDetector>(detector);
      break;
    }
  }
}

LiveFrameSegmenter::~LiveFrameSegmenter() = default;

LiveSegmentedFrame LiveFrameSegmenter::Segment(const TrackedFrame& frame, long long index) {
  LiveSegmentedFrame result;
  result.index = index;
  result.timestamp = frame.timestamp;
  result.features = features_;
  result.has_pose = frame.Pose(kTrackerFromProbe).has_value();
  static const GrayImage kNoImage;
  const GrayImage& image = frame.image_ok ? frame.image : kNoImage;
  switch (features_) {
    case LiveFeatures::kLines: result.detection = lines_->Detect(image); break;
    case LiveFeatures::kWireDots: result.wires = wires_->Segment(image, buffers_.get()); break;
    case LiveFeatures::kSuggestions:
      if (!image.empty()) result.suggestions = points_->Detect(image, roi_);
      break;
  }
  return result;
}

TrackedPoints LiveFrameSegmenter::WireDots(const LiveSegmentedFrame& segmented,
                                           const TrackedFrame& frame) const {
  TrackedPoints dots;
  const std::optional<Eigen::Matrix4d> tracker_from_probe = frame.Pose(kTrackerFromProbe);
  if (!segmented.wires.ok() || !tracker_from_probe) return dots;
  std::optional<Eigen::Matrix4d> tracker_from_phantom = RecordedPhantomPose(frame);
  const std::optional<Eigen::Matrix4d> tracker_from_reference = frame.Pose(kTrackerFromReference);
  if (!tracker_from_phantom && reference_from_phantom_ && tracker_from_reference) {
    tracker_from_phantom = *tracker_from_reference * *reference_from_phantom_;
  }
  for (const LabelledWireDot& dot : segmented.wires.dots) {
    TrackedPoint point;
    point.frame = static_cast<int>(segmented.index);
    point.label = dot.label;
    point.u = dot.position.x();
    point.v = dot.position.y();
    point.tracker_from_probe = *tracker_from_probe;
    point.tracker_from_phantom = tracker_from_phantom;
    dots.push_back(point);
  }
  return dots;
}

TrackedPoint ConfirmedPoint(const PointTargetCandidate& suggestion, const TrackedFrame& frame,
                            long long index) {
  TrackedPoint point;
  point.frame = static_cast<int>(index);
  point.u = suggestion.u;
  point.v = suggestion.v;
  point.tracker_from_probe = frame.Pose(kTrackerFromProbe).value_or(Eigen::Matrix4d::Identity());
  point.tracker_from_phantom = RecordedPhantomPose(frame);
  return point;
}

}  // namespace uscal
