#include "core/session/annotated_points.h"

#include "core/util/errors.h"

namespace uscal {

AnnotatedTrackedPoints TrackedPointsFromAnnotations(
    const TrackedSequence& sequence, const FrameAnnotations& annotations,
    const std::optional<Eigen::Vector3d>& tip_in_stylus,
    const std::optional<Eigen::Matrix4d>& reference_from_phantom) {
  AnnotatedTrackedPoints result;
  for (const auto& [frame, annotation] : annotations) {
    if (annotation.skipped || annotation.points.empty()) continue;
    if (frame < 0 || frame >= static_cast<int>(sequence.frames.size())) continue;
    const TrackedFrame& tracked = sequence.frames[frame];
    const std::optional<Eigen::Matrix4d> tracker_from_probe = tracked.Pose(kTrackerFromProbe);
    std::optional<Eigen::Vector3d> tip_in_tracker;
    if (tip_in_stylus) {
      if (const auto tracker_from_stylus = tracked.Pose(kTrackerFromStylus)) {
        tip_in_tracker = tracker_from_stylus->topLeftCorner<3, 3>() * *tip_in_stylus +
                         tracker_from_stylus->topRightCorner<3, 1>();
      }
    }
    if (!tracker_from_probe || (tip_in_stylus && !tip_in_tracker)) {
      result.frames_without_pose.push_back(frame);
      continue;
    }
    std::optional<Eigen::Matrix4d> tracker_from_phantom = tracked.Pose(kTrackerFromPhantom);
    if (!tracker_from_phantom && reference_from_phantom) {
      if (const auto tracker_from_reference = tracked.Pose(kTrackerFromReference)) {
        tracker_from_phantom = *tracker_from_reference * *reference_from_phantom;
      }
    }
    for (const AnnotatedPoint& clicked : annotation.points) {
      TrackedPoint point;
      point.frame = frame;
      point.label = clicked.label;
      point.u = clicked.u;
      point.v = clicked.v;
      point.tracker_from_probe = *tracker_from_probe;
      point.tracker_from_phantom = tracker_from_phantom;
      point.tip_in_tracker = tip_in_tracker;
      result.points.push_back(std::move(point));
    }
  }
  return result;
}

FrameAnnotations AnnotationsFromTrackedPoints(const TrackedPoints& points,
                                              const TrackedSequence& sequence,
                                              const std::string& path) {
  // Poses are printed shortest-exact (docs/formats.md 2.1); 1e-6 mm allows for any other writer
  // of the same data, and is far below any real difference between two recordings.
  constexpr double kPoseTolerance = 1e-6;
  const int frame_count = static_cast<int>(sequence.frames.size());
  FrameAnnotations annotations;
  for (size_t i = 0; i < points.size(); ++i) {
    const TrackedPoint& point = points[i];
    const std::string row = "row " + std::to_string(i + 1) + ": ";
    if (point.frame < 0) {
      ThrowInputError(path, 0, row + "no frame: annotations need the frame column");
    }
    if (point.frame >= frame_count) {
      ThrowInputError(path, 0, row + "frame " + std::to_string(point.frame) +
                                   " is beyond the sequence's " + std::to_string(frame_count) +
                                   " frames");
    }
    const std::optional<Eigen::Matrix4d> pose =
        sequence.frames[point.frame].Pose(kTrackerFromProbe);
    if (!pose || !(*pose - point.tracker_from_probe).topRows<3>().isZero(kPoseTolerance)) {
      ThrowInputError(path, 0, row + "ProbeToTracker differs from frame " +
                                   std::to_string(point.frame) +
                                   "'s in the sequence: these points belong to other data");
    }
    FrameAnnotation& annotation = annotations[point.frame];
    if (annotation.Find(point.label) != nullptr) {
      ThrowInputError(path, 0, row + "a second point on frame " + std::to_string(point.frame) +
                                   (point.label.empty() ? "" : " with label " + point.label));
    }
    annotation.Place({point.label, point.u, point.v, false});
  }
  return annotations;
}

}  // namespace uscal
