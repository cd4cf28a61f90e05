#pragma once
// What the calibration equations are written for. Point target, pointer and wire
// observations are TrackedPoint rows (docs/formats.md 2.1); a plane observation is one frame's
// detected line (Prager 1998, eq. 8: two points on the line give two equations per B-scan).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/data/line_record.h"
#include "core/data/tracked_frame.h"
#include "core/data/tracked_point.h"

namespace uscal {

struct PlaneObservation {
  int frame = -1;
  // Points of the line in pixels: its two ends (docs/formats.md 2.2), or several inlier points.
  std::vector<Eigen::Vector2d> points;
  Eigen::Matrix4d tracker_from_probe = Eigen::Matrix4d::Identity();
  std::optional<Eigen::Matrix4d> tracker_from_phantom;  // a phantom with its own sensor
};

using PlaneObservations = std::vector<PlaneObservation>;

// The frame the equations are written in: the tracker for a stationary phantom, the
// phantom's sensor when the point carries tracker_from_phantom (Yaniv 2011, App. A and B.3:
// T2 = P-DRF_from_T * T_from_US-DRF).
Eigen::Matrix4d ReferenceFromProbe(const Eigen::Matrix4d& tracker_from_probe,
                                   const std::optional<Eigen::Matrix4d>& tracker_from_phantom);

// The probe's pose as the recording names it: ProbeToTracker, or else ProbeToReference (a
// recording of the probe relative to a reference sensor, `record --probe-device
// ProbeToReference`; the equations are then written in the Reference frame, which is fixed
// to the phantom as the tracker is).
TransformName ProbePoseIn(const TrackedSequence& sequence);

// One plane observation per accepted line with both ends whose frame has an OK probe pose
// (ProbePoseIn; and PhantomToTracker when the sequence has one). Throws InputError naming
// `lines_source` when a line refers to a frame the sequence does not have.
PlaneObservations PlaneObservationsFromLines(const TrackedSequence& sequence,
                                             const LineRecords& lines,
                                             const std::string& lines_source);

// Groups the points CSV rows by frame (rows without a frame are one observation each):
// line ends written as points. Throws InputError naming `source` when a frame has fewer
// than two points or rows of one frame disagree on the pose.
PlaneObservations PlaneObservationsFromPoints(const TrackedPoints& points,
                                              const std::string& source);

// Throws InputError naming `source` and the row when a pose is not a rigid transform
// (rotation block orthonormal to 1e-3, last row 0 0 0 1) or a number is not finite.
void CheckRigid(const Eigen::Matrix4d& pose, const std::string& source, int row,
                const std::string& what);
void CheckTrackedPoints(const TrackedPoints& points, const std::string& source);
void CheckPlaneObservations(const PlaneObservations& observations, const std::string& source);

}  // namespace uscal
