#include "core/calibration/observations.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/geometry/frames.h"
#include "core/util/errors.h"

namespace uscal {

Eigen::Matrix4d ReferenceFromProbe(const Eigen::Matrix4d& tracker_from_probe,
                                   const std::optional<Eigen::Matrix4d>& tracker_from_phantom) {
  if (!tracker_from_phantom) return tracker_from_probe;
  Eigen::Matrix4d phantom_from_tracker = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d rotation = tracker_from_phantom->topLeftCorner<3, 3>();
  phantom_from_tracker.topLeftCorner<3, 3>() = rotation.transpose();
  phantom_from_tracker.topRightCorner<3, 1>() =
      -rotation.transpose() * tracker_from_phantom->topRightCorner<3, 1>();
  return phantom_from_tracker * tracker_from_probe;
}

void CheckRigid(const Eigen::Matrix4d& pose, const std::string& source, int row,
                const std::string& what) {
  const auto fail = [&](const std::string& message) {
    ThrowInputError(source, 0, "row " + std::to_string(row) + ": " + what + " " + message);
  };
  if (!pose.allFinite()) fail("has a number that is not finite");
  const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      r.determinant() < 0) {
    fail("is not a rigid transform (its rotation part is not orthonormal)");
  }
  if ((pose.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    fail("has a last row other than 0 0 0 1");
  }
}

void CheckTrackedPoints(const TrackedPoints& points, const std::string& source) {
  for (size_t i = 0; i < points.size(); ++i) {
    const TrackedPoint& p = points[i];
    const int row = static_cast<int>(i) + 1;
    if (!std::isfinite(p.u) || !std::isfinite(p.v)) {
      ThrowInputError(source, 0, "row " + std::to_string(row) + ": u or v is not finite");
    }
    CheckRigid(p.tracker_from_probe, source, row, "ProbeToTracker");
    if (p.tracker_from_phantom) CheckRigid(*p.tracker_from_phantom, source, row, "PhantomToTracker");
    if (p.tip_in_tracker && !p.tip_in_tracker->allFinite()) {
      ThrowInputError(source, 0, "row " + std::to_string(row) + ": TipInTracker is not finite");
    }
  }
}

void CheckPlaneObservations(const PlaneObservations& observations, const std::string& source) {
  for (size_t i = 0; i < observations.size(); ++i) {
    const PlaneObservation& o = observations[i];
    const int row = static_cast<int>(i) + 1;
    if (o.points.size() < 2) {
      ThrowInputError(source, 0, "observation " + std::to_string(row) + " (frame " +
                                     std::to_string(o.frame) + ") has fewer than two points");
    }
    for (const Eigen::Vector2d& p : o.points) {
      if (!p.allFinite()) {
        ThrowInputError(source, 0, "observation " + std::to_string(row) + ": a point is not finite");
      }
    }
    CheckRigid(o.tracker_from_probe, source, row, "ProbeToTracker");
    if (o.tracker_from_phantom) CheckRigid(*o.tracker_from_phantom, source, row, "PhantomToTracker");
  }
}

TransformName ProbePoseIn(const TrackedSequence& sequence) {
  const TransformName relative_to_reference{"Probe", "Reference"};
  const std::vector<std::string> names = sequence.TransformNames();
  const auto has = [&names](const TransformName& name) {
    return std::find(names.begin(), names.end(), name.PlusName()) != names.end();
  };
  return !has(kTrackerFromProbe) && has(relative_to_reference) ? relative_to_reference
                                                                 : kTrackerFromProbe;
}

PlaneObservations PlaneObservationsFromLines(const TrackedSequence& sequence,
                                             const LineRecords& lines,
                                             const std::string& lines_source) {
  const TransformName probe_pose = ProbePoseIn(sequence);
  PlaneObservations observations;
  for (const LineRecord& line : lines) {
    if (!line.accepted || !line.has_line) continue;
    if (line.frame < 0 || line.frame >= static_cast<int>(sequence.frames.size())) {
      ThrowInputError(lines_source, 0,
                      "frame " + std::to_string(line.frame) + " is not in the sequence (it has " +
                          std::to_string(sequence.frames.size()) + " frames)");
    }
    const TrackedFrame& frame = sequence.frames[line.frame];
    const std::optional<Eigen::Matrix4d> probe = frame.Pose(probe_pose);
    if (!probe) continue;
    PlaneObservation o;
    o.frame = line.frame;
    o.points = {Eigen::Vector2d(line.x1, line.y1), Eigen::Vector2d(line.x2, line.y2)};
    o.tracker_from_probe = *probe;
    if (frame.FindTransform(kTrackerFromPhantom) != nullptr) {
      o.tracker_from_phantom = frame.Pose(kTrackerFromPhantom);
      if (!o.tracker_from_phantom) continue;  // the phantom's pose is INVALID in this frame
    }
    observations.push_back(std::move(o));
  }
  return observations;
}

PlaneObservations PlaneObservationsFromPoints(const TrackedPoints& points,
                                              const std::string& source) {
  PlaneObservations observations;
  std::map<int, size_t> index_of_frame;
  for (size_t i = 0; i < points.size(); ++i) {
    const TrackedPoint& p = points[i];
    const auto found = p.frame >= 0 ? index_of_frame.find(p.frame) : index_of_frame.end();
    if (found == index_of_frame.end()) {
      if (p.frame >= 0) index_of_frame[p.frame] = observations.size();
      PlaneObservation o;
      o.frame = p.frame >= 0 ? p.frame : static_cast<int>(i);
      o.tracker_from_probe = p.tracker_from_probe;
      o.tracker_from_phantom = p.tracker_from_phantom;
      o.points.emplace_back(p.u, p.v);
      observations.push_back(std::move(o));
      continue;
    }
    PlaneObservation& o = observations[found->second];
    if ((o.tracker_from_probe - p.tracker_from_probe).cwiseAbs().maxCoeff() > 1e-6) {
      ThrowInputError(source, 0, "row " + std::to_string(i + 1) + ": frame " +
                                     std::to_string(p.frame) +
                                     " has two different ProbeToTracker poses");
    }
    o.points.emplace_back(p.u, p.v);
  }
  CheckPlaneObservations(observations, source);
  return observations;
}

}  // namespace uscal
