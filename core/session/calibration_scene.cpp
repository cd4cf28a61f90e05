#include "core/session/calibration_scene.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace uscal {

namespace {

Eigen::Vector3d Apply(const Eigen::Matrix4d& transform, const Eigen::Vector3d& point) {
  return (transform * point.homogeneous()).head<3>();
}

}  // namespace

CalibrationScene BuildPlaneScene(const TrackedSequence& sequence, const LineRecords& lines,
                                 const ProbeFromImage& probe_from_image,
                                 const std::optional<Eigen::Matrix4d>& phantom_from_tracker,
                                 int max_scan_planes) {
  CalibrationScene scene;
  std::vector<std::pair<const LineRecord*, Eigen::Matrix4d>> used;
  for (const LineRecord& line : lines) {
    if (!line.accepted || !line.has_line || line.frame < 0 ||
        line.frame >= static_cast<int>(sequence.frames.size())) {
      continue;
    }
    const auto tracker_from_probe = sequence.frames[line.frame].Pose(kTrackerFromProbe);
    if (tracker_from_probe) used.push_back({&line, *tracker_from_probe});
  }
  // tracker_from_image = tracker_from_probe * probe_from_image (architecture.md, names).
  const Eigen::Matrix4d probe_from_image_4 = probe_from_image.Matrix4();
  const double u_max = sequence.width - 1, v_max = sequence.height - 1;
  const size_t step = std::max<size_t>(1, (used.size() + max_scan_planes - 1) /
                                              std::max(1, max_scan_planes));
  for (size_t i = 0; i < used.size(); ++i) {
    const Eigen::Matrix4d tracker_from_image = used[i].second * probe_from_image_4;
    const LineRecord& line = *used[i].first;
    scene.feature_points.push_back(Apply(tracker_from_image, {line.x1, line.y1, 0}));
    scene.feature_points.push_back(Apply(tracker_from_image, {line.x2, line.y2, 0}));
    if (i % step != 0) continue;
    SceneQuad quad;
    quad.corners = {Apply(tracker_from_image, {0, 0, 0}), Apply(tracker_from_image, {u_max, 0, 0}),
                    Apply(tracker_from_image, {u_max, v_max, 0}),
                    Apply(tracker_from_image, {0, v_max, 0})};
    scene.scan_planes.push_back(quad);
  }
  if (phantom_from_tracker && !scene.feature_points.empty()) {
    // The plane z = 0 of the Phantom frame, over the reconstructed points' extent + 10%.
    Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = -low;
    for (const Eigen::Vector3d& p : scene.feature_points) {
      const Eigen::Vector3d in_phantom = Apply(*phantom_from_tracker, p);
      low = low.cwiseMin(in_phantom.head<2>());
      high = high.cwiseMax(in_phantom.head<2>());
    }
    const Eigen::Vector2d margin = 0.1 * (high - low) + Eigen::Vector2d::Constant(5);
    low -= margin;
    high += margin;
    const Eigen::Matrix4d tracker_from_phantom = phantom_from_tracker->inverse();
    SceneQuad plane;
    plane.corners = {Apply(tracker_from_phantom, {low.x(), low.y(), 0}),
                     Apply(tracker_from_phantom, {high.x(), low.y(), 0}),
                     Apply(tracker_from_phantom, {high.x(), high.y(), 0}),
                     Apply(tracker_from_phantom, {low.x(), high.y(), 0})};
    scene.phantom_planes.push_back(plane);
  }
  return scene;
}

}  // namespace uscal
