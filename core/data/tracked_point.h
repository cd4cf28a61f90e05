#pragma once
// One image point with the poses it was seen with: a row of the tracked points CSV
// (docs/formats.md 2.1). A clicked cross centre, a wire dot, a line end or a pointer tip.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace uscal {

struct TrackedPoint {
  int frame = -1;      // index into the source sequence; -1 when unknown
  std::string label;   // wire name for wire phantoms, empty otherwise
  double u = 0, v = 0; // pixels, origin at the top-left pixel centre, u right, v down
  Eigen::Matrix4d tracker_from_probe = Eigen::Matrix4d::Identity();
  std::optional<Eigen::Matrix4d> tracker_from_phantom;  // moving or registered phantom
  std::optional<Eigen::Vector3d> tip_in_tracker;        // calibrated pointer method
};

using TrackedPoints = std::vector<TrackedPoint>;

}  // namespace uscal
