#pragma once
// What the 3-D view shows, in the Tracker frame (mm): the B-scans placed by a calibration
// (tracker_from_image = tracker_from_probe * probe_from_image, for each frame), the
// phantom's geometry and the reconstructed feature points. Built in core so the view only
// draws: it never composes a transform itself.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace uscal {

struct SceneQuad {
  std::array<Eigen::Vector3d, 4> corners;  // in order around the quad
};

struct SceneSegment {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
};

struct CalibrationScene {
  std::vector<SceneQuad> scan_planes;         // image rectangles of the used frames
  std::vector<SceneQuad> phantom_planes;      // plane phantoms: the plane, clipped to the scans
  std::vector<SceneSegment> phantom_wires;    // wire phantoms
  std::vector<Eigen::Vector3d> feature_points;  // detected or clicked features, mapped
  bool empty() const {
    return scan_planes.empty() && phantom_planes.empty() && phantom_wires.empty() &&
           feature_points.empty();
  }
};

}  // namespace uscal

#include <optional>

#include "core/data/line_record.h"
#include "core/data/tracked_frame.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

// The scene of a plane-phantom calibration: the image rectangle of up to `max_scan_planes`
// accepted frames (evenly spread over them), both ends of every accepted line, and, when
// the calibration estimated the plane (phantom_from_tracker: the plane is z = 0 of the
// Phantom frame, Prager 1998 Fig. 3), the part of the plane under the reconstructed points.
// Frames without an OK tracker_from_probe are left out.
CalibrationScene BuildPlaneScene(const TrackedSequence& sequence, const LineRecords& lines,
                                 const ProbeFromImage& probe_from_image,
                                 const std::optional<Eigen::Matrix4d>& phantom_from_tracker,
                                 int max_scan_planes = 40);

}  // namespace uscal
