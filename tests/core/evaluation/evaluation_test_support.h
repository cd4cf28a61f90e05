#pragma once
// Small hand-made inputs for the evaluation tests.
#include <Eigen/Core>
#include <string>

#include "core/data/tracked_point.h"
#include "core/geometry/probe_from_image.h"

namespace uscal::testing {

// A view of an image point (u, v) with the probe translated by `probe_position` (no rotation).
inline TrackedPoint View(double u, double v,
                         const Eigen::Vector3d& probe_position = Eigen::Vector3d::Zero(),
                         const std::string& label = "") {
  TrackedPoint p;
  p.u = u;
  p.v = v;
  p.label = label;
  p.tracker_from_probe.topRightCorner<3, 1>() = probe_position;
  return p;
}

// A view of the target named `label`, probe at the tracker origin.
inline TrackedPoint LabelledView(double u, double v, const std::string& label) {
  return View(u, v, Eigen::Vector3d::Zero(), label);
}

// pixel (u, v) -> (sx u, sy v, 0) + t in the Probe frame.
inline ProbeFromImage AxisAlignedCalibration(double sx, double sy,
                                             const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  return ProbeFromImage(Eigen::Matrix3d::Identity(), t, sx, sy);
}

inline Eigen::Matrix4d Translation(const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRightCorner<3, 1>() = t;
  return m;
}

}  // namespace uscal::testing
