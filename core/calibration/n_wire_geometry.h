#pragma once
// The geometry of an N-wire pattern (Multi-N phantoms, PLUS fCal; Pagoulatos et al. 2001,
// Chen et al. 2009): two parallel side wires and a diagonal between them. Where the image
// plane cuts the pattern, the middle dot divides the segment between the side dots in the
// ratio alpha = |p2 - p1| / |p3 - p1|, and the middle wire's point in the Phantom frame is
// then known without the probe's pose: P12 + alpha (P32 - P12), P12 and P32 being where the
// diagonal's line meets the side wires' lines. This is the point PLUS's calibration and its
// validation measure (the "3-D reprojection error") use for each pattern.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"

namespace uscal {

// Where the diagonal's line meets each side wire's line (the points of closest approach,
// the same point when the pattern is planar).
struct NWireIntersections {
  Eigen::Vector3d diagonal_at_first = Eigen::Vector3d::Zero();
  Eigen::Vector3d diagonal_at_last = Eigen::Vector3d::Zero();
};

// Throws InputError naming the pattern when the diagonal is parallel to a side wire.
NWireIntersections DiagonalIntersections(const PhantomDefinition& phantom,
                                         const NWirePattern& pattern);

// The middle wire's point in the Phantom frame from the three dots (pixels) of one frame.
Eigen::Vector3d MiddleWirePoint(const NWireIntersections& intersections,
                                const Eigen::Vector2d& first, const Eigen::Vector2d& middle,
                                const Eigen::Vector2d& last);

// For every frame and pattern of `phantom` whose three dots are all labelled: one row, the middle
// dot with its frame's poses, label the diagonal's name, TipInTracker the middle wire's point in
// the Tracker frame (through PhantomToTracker; the Phantom is the Tracker on rows without). These
// rows are the calibrated-pointer equations of PLUS's cost and the point targets of its validation
// measure. Throws InputError when the phantom has no N patterns.
TrackedPoints MiddleWirePoints(const TrackedPoints& dots, const PhantomDefinition& phantom);

}  // namespace uscal
